//! `towline foam case | run` (issue 5): OpenFOAM as the high-fidelity flow engine. `case` writes
//! a complete OpenFOAM case for the scenario's vehicle in its state at t = 0 (crates/towline-foam,
//! docs/openfoam.md); `run` meshes and solves it, serially or on MPI ranks, with progress, one
//! log per step and a resume that skips finished steps. The result is read back with
//! `[flow] model = "openfoam"`, `case = "DIR"`.

use crate::case;
use crate::cli::{FoamCaseArgs, FoamCommand, FoamRunArgs};
use crate::Failure;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::Path;
use towline_flow::suboff_model::ThrustOption;
use towline_foam::{CaseSpec, FoamError, Progress, Propeller, RunOptions};
use towline_io::scenario::{Scenario, VehicleModel};

/// Runs a `foam` subcommand.
pub fn run(cmd: &FoamCommand) -> Result<(), Failure> {
    match cmd {
        FoamCommand::Case(a) => write(a),
        FoamCommand::Run(a) => solve(a),
    }
}

fn failure(e: FoamError) -> Failure {
    match e {
        FoamError::InvalidSpec { .. }
        | FoamError::DirectoryNotEmpty { .. }
        | FoamError::NotAFolder { .. }
        | FoamError::WouldReplace { .. }
        | FoamError::NotACase { .. } => Failure::BadInput(e.to_string()),
        other => Failure::RunFailed(other.to_string()),
    }
}

/// The case description of a scenario: the vehicle's body-frame state at t = 0, the water, and
/// the propeller's thrust set as in the built-in model (T = R/(1 − t) with the built-in model's
/// own resistance R, or ρ n² D⁴ K_T).
pub fn case_spec(s: &Scenario, cells: usize, np: usize, iterations: Option<usize>) -> Result<CaseSpec, Failure> {
    let vehicle = match s.vehicle.model {
        VehicleModel::SuboffAff1 | VehicleModel::SuboffAff8 => s.vehicle.model,
        VehicleModel::None => {
            return Err(Failure::BadInput(
                s.invalid("vehicle.model", "\"none\"", "an OpenFOAM case needs a vehicle (\"suboff-aff1\" or \"suboff-aff8\")").to_string(),
            ))
        }
    };
    let motion = case::build_motion_for(s)?;
    let (velocity, angular_velocity) = case::body_state(s, motion.as_ref());
    let propeller = if s.flow.propeller {
        let thrust = match s.flow.propeller_rps_kt {
            Some((n, kt)) => ThrustOption::Coefficient { rps: n, kt },
            None => ThrustOption::SelfPropulsion { thrust_deduction: s.flow.thrust_deduction },
        };
        let t = match thrust {
            ThrustOption::Coefficient { rps, kt } => s.environment.density * rps * rps * s.flow.propeller_diameter.powi(4) * kt,
            ThrustOption::SelfPropulsion { .. } => {
                let mut s0 = s.clone();
                s0.flow.grid_spacing = f64::INFINITY;
                case::suboff_flow(&s0, motion.as_ref())?.forces().thrust
            }
        };
        Some(Propeller { diameter: s.flow.propeller_diameter, ..Propeller::with_thrust(t) })
    } else {
        None
    };
    let mut spec = CaseSpec {
        name: s.name.clone(),
        vehicle,
        velocity,
        angular_velocity,
        density: s.environment.density,
        kinematic_viscosity: s.environment.kinematic_viscosity,
        propeller,
        cells,
        ranks: np.max(1),
        ..CaseSpec::default()
    };
    if let Some(n) = iterations {
        spec.controls.iterations = n;
    }
    if vehicle == VehicleModel::SuboffAff8 {
        // The sail and fin junctions leave snapped cells up to ~63° non-orthogonal; SIMPLEC at
        // U 0.9 diverged there on a 450k-cell mesh (iteration 37). 0.7 / 0.5 is robust.
        spec.controls.relax_u = spec.controls.relax_u.min(0.7);
        spec.controls.relax_turbulence = spec.controls.relax_turbulence.min(0.5);
    }
    spec.validate().map_err(|e| Failure::BadInput(format!("{}: {e}", s.origin("vehicle"))))?;
    Ok(spec)
}

fn write(a: &FoamCaseArgs) -> Result<(), Failure> {
    let s = crate::outputs::load_scenario(a.scenario.as_deref(), &a.set)?;
    // The folder is checked before the propeller's thrust is computed (a flow-model run).
    towline_foam::check_case_dir(&a.out, a.force).map_err(failure)?;
    let spec = case_spec(&s, a.cells, a.np, a.iterations)?;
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
    let report = towline_foam::run_case(&a.dir, RunOptions { np: a.np.max(1), resume: !a.fresh, progress: Some(Box::new(progress)) });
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

/// Resistance of an OpenFOAM case from its forces function object, for `towline flow forces`.
pub fn case_forces(dir: &Path) -> Result<(towline_foam::Forces, Option<f64>), Failure> {
    let f = towline_foam::read_forces(dir).map_err(failure)?;
    let thrust = towline_foam::Manifest::read(dir).ok().and_then(|m| m.spec.propeller.map(|p| p.thrust));
    Ok((f, thrust))
}
