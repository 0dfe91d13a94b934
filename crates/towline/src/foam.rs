//! `towline foam case | run` (issue 5): OpenFOAM as the high-fidelity flow engine. `case` writes
//! a complete OpenFOAM case for the scenario's vehicle in its state at t = 0 (crates/towline-foam,
//! docs/openfoam.md); `run` meshes and solves it, serially or on MPI ranks, with progress, one
//! log per step and a resume that skips finished steps. The result is read back with
//! `[flow] model = "openfoam"`, `case = "DIR"`.

use crate::cli::{FoamCaseArgs, FoamCommand, FoamRunArgs};
use crate::Failure;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use towline_app::foam::{case_spec, foam_error, CaseOptions};
use towline_foam::{Progress, RunOptions};

/// Runs a `foam` subcommand.
pub fn run(cmd: &FoamCommand) -> Result<(), Failure> {
    match cmd {
        FoamCommand::Case(a) => write(a),
        FoamCommand::Run(a) => solve(a),
    }
}

fn failure(e: towline_foam::FoamError) -> Failure {
    crate::outputs::failure(foam_error(e))
}

fn write(a: &FoamCaseArgs) -> Result<(), Failure> {
    let s = crate::outputs::load_scenario(a.scenario.as_deref(), &a.set)?;
    // The folder is checked before the propeller's thrust is computed (a flow-model run).
    towline_foam::check_case_dir(&a.out, a.force).map_err(failure)?;
    let options = CaseOptions { cells: a.cells, np: a.np, iterations: a.iterations, mpirun: a.mpirun.clone(), full_mesh: a.full_mesh };
    let spec = case_spec(&s, &options, &crate::outputs::flow_cache()).map_err(crate::outputs::failure)?;
    let info = towline_foam::write_case_into(&a.out, &spec, a.force).map_err(failure)?;
    println!(
        "{}: OpenFOAM case for {} at {:.3} m/s written to {} ({}, about {} cells{}); next: towline foam run {}{}",
        s.name,
        s.vehicle.model.name(),
        spec.velocity.norm(),
        info.dir.display(),
        info.solver,
        spec.cells,
        spec.propeller.map_or(String::new(), |p| format!(", propeller thrust {:.1} N", p.thrust)),
        info.dir.display(),
        if a.np > 1 { format!(" --np {}", a.np) } else { String::new() }
    );
    Ok(())
}

fn solve(a: &FoamRunArgs) -> Result<(), Failure> {
    let bar = ProgressBar::with_draw_target(None, if a.quiet { ProgressDrawTarget::hidden() } else { ProgressDrawTarget::stderr() });
    bar.set_style(ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}").unwrap_or_else(|_| ProgressStyle::default_spinner()));
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    // Step lines go above the bar on a terminal, and to stderr as plain lines otherwise.
    let say = |m: String| {
        if bar.is_hidden() {
            if !a.quiet {
                eprintln!("towline foam: {m}");
            }
        } else {
            bar.println(m);
        }
    };
    let progress = |p: &Progress| match p {
        Progress::StepStarted { step, index, count } => bar.set_message(format!("step {}/{count}: {step}", index + 1)),
        Progress::StepSkipped { step, index, count } => say(format!("step {}/{count}: {step} done earlier, skipped", index + 1)),
        Progress::StepFinished { step, index, count, seconds } => {
            say(format!("step {}/{count}: {step} finished in {seconds:.1} s", index + 1))
        }
        Progress::Solver(sp) => bar.set_message(format!(
            "solver iteration {}/{}: max residual {}, force {}",
            sp.iteration,
            sp.end_iteration,
            sp.max_residual().map_or("-".into(), |r| format!("{r:.2e}")),
            sp.force.map_or("-".into(), |f| format!("[{:.1}, {:.1}, {:.1}] N", f.x, f.y, f.z)),
        )),
    };
    let launcher = if a.np > 1 { Some(towline_foam::launcher::Launcher::choose(a.mpirun.as_deref()).map_err(failure)?) } else { None };
    let report =
        towline_foam::run_case(&a.dir, RunOptions { np: a.np.max(1), resume: !a.fresh, progress: Some(Box::new(progress)), launcher });
    bar.finish_and_clear();
    let report = report.map_err(failure)?;
    let f = report.forces;
    println!(
        "{}: {} cells, {} solver iterations{}; {:.1} s; read it with [flow] model = \"openfoam\", case = \"{}\"",
        a.dir.display(),
        report.mesh.cells.map_or("?".to_string(), |c| c.to_string()),
        report.solver.as_ref().map_or(0, |p| p.iteration),
        f.map_or(String::new(), |f| format!(
            ", resistance {:.1} N (friction {:.1}, pressure {:.1})",
            f.resistance(),
            f.friction_resistance(),
            f.pressure_resistance()
        )),
        report.wall_seconds,
        a.dir.display()
    );
    Ok(())
}
