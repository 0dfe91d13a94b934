//! Writes (and optionally runs) a SUBOFF case:
//!
//! ```text
//! cargo run -p towline-foam --example foam_case -- DIR [--cells N] [--aff1] [--speed U]
//!     [--alpha DEG] [--beta DEG] [--yaw-rate R] [--thrust T] [--iterations N] [--run] [--np N]
//! ```

use std::path::PathBuf;
use towline_foam::{run_case, write_case, CaseSpec, Progress, Propeller, RunOptions};
use towline_vehicle::vehicle::VehicleModel;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(dir) = args.first().map(PathBuf::from) else {
        eprintln!("usage: foam_case DIR [--cells N] [--aff1] [--speed U] [--alpha DEG] [--beta DEG] [--yaw-rate R] [--thrust T] [--iterations N] [--run] [--np N]");
        std::process::exit(2);
    };
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).and_then(|v| v.parse::<f64>().ok());
    let vehicle = if args.iter().any(|a| a == "--aff1") { VehicleModel::SuboffAff1 } else { VehicleModel::SuboffAff8 };
    let mut spec =
        CaseSpec::oblique(vehicle, value("--speed").unwrap_or(4.0), value("--alpha").unwrap_or(0.0), value("--beta").unwrap_or(0.0));
    if let Some(n) = value("--cells") {
        spec.cells = n as usize;
    }
    if let Some(r) = value("--yaw-rate") {
        spec.angular_velocity.z = r;
    }
    if let Some(t) = value("--thrust") {
        spec.propeller = Some(Propeller::with_thrust(t));
    }
    if let Some(n) = value("--iterations") {
        spec.controls.iterations = n as usize;
    }
    let info = match write_case(&dir, &spec) {
        Ok(i) => i,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    println!(
        "wrote {} ({}, estimate {} cells, background {:?} h0 {:.3} m, surface level {} = {:.4} m, {} STL triangles)",
        dir.display(),
        info.solver,
        info.mesh.estimated_cells,
        info.mesh.divisions,
        info.mesh.background_size,
        info.mesh.surface_level,
        info.mesh.surface_cell(),
        info.stl_triangles
    );
    if args.iter().any(|a| a == "--run") {
        let np = value("--np").unwrap_or(1.0) as usize;
        let opts = RunOptions {
            np,
            resume: args.iter().any(|a| a == "--resume"),
            progress: Some(Box::new(|p: &Progress| match p {
                Progress::StepStarted { step, index, count } => println!("[{}/{}] {step}", index + 1, count),
                Progress::StepSkipped { step, .. } => println!("      {step} (done before)"),
                Progress::StepFinished { step, seconds, .. } => println!("      {step} {seconds:.1} s"),
                Progress::Solver(s) if s.iteration % 10 == 0 || s.converged => {
                    println!(
                        "      it {} / {}  max residual {:.2e}  force {:?}",
                        s.iteration,
                        s.end_iteration,
                        s.max_residual().unwrap_or(0.0),
                        s.force.map(|f| [f.x, f.y, f.z])
                    )
                }
                Progress::Solver(_) => {}
            })),
            launcher: None,
        };
        match run_case(&dir, opts) {
            Ok(r) => {
                println!("cells {:?}, wall {:.1} s", r.mesh.cells, r.wall_seconds);
                if let Some(f) = r.forces {
                    println!(
                        "resistance {:.2} N (pressure {:.2}, friction {:.2})",
                        f.resistance(),
                        f.pressure_resistance(),
                        f.friction_resistance()
                    );
                }
            }
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(1);
            }
        }
    }
}
