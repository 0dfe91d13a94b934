//! End to end with the real OpenFOAM (compiled as ignored where it is not installed,
//! build/tools.rs): a tiny AFF-8 case at 4 m/s, meshed and solved serially, then its forces and
//! probes checked for physical sense.

mod common;

use std::time::Instant;
use towline_core::Vec3;
use towline_foam::runner::markers;
use towline_foam::{read_forces, read_probes, run_case, write_case, CaseSpec, Progress, RunOptions, StepOutcome};
use towline_vehicle::vehicle::VehicleModel;

#[test]
#[cfg_attr(not(has_openfoam), ignore = "needs Debian's openfoam (apt-get install openfoam)")]
fn tiny_aff8_case_runs_and_gives_plausible_forces_and_wake() {
    let dir = common::scratch("aff8");
    let mut spec = CaseSpec::straight(VehicleModel::SuboffAff8, 4.0);
    spec.name = "it-aff8".into();
    spec.cells = 20_000;
    spec.controls.iterations = 100;
    let started = Instant::now();
    let info = write_case(&dir, &spec).unwrap();

    let mut iterations = Vec::new();
    let opts = RunOptions {
        np: 1,
        resume: false,
        progress: Some(Box::new(|p: &Progress| {
            if let Progress::Solver(s) = p {
                iterations.push((s.iteration, s.force));
            }
        })),
        launcher: None,
    };
    let report = run_case(&dir, opts).unwrap();
    let wall = started.elapsed().as_secs_f64();
    let cells = report.mesh.cells.unwrap();
    println!("target {} cells, estimate {}, meshed {cells}; wall {wall:.1} s", spec.cells, info.mesh.estimated_cells);
    for s in &report.steps {
        if let StepOutcome::Ran(t) = s.outcome {
            println!("  {:<22} {t:6.1} s", s.name);
        }
    }

    // The mesh is near its target and the solver reported every iteration live.
    assert!((10_000..40_000).contains(&cells), "{cells} cells");
    assert_eq!(report.mesh.failed_checks, Some(0));
    assert_eq!(iterations.len(), 100);
    assert_eq!(iterations.last().unwrap().0, 100);
    assert!(iterations.last().unwrap().1.is_some());

    // Resistance: positive and of a plausible magnitude. Tow-tank AFF-1 is about 150 N at
    // 4 m/s and AFF-8 more; this 20k-cell mesh over-predicts the pressure part (about 320 N
    // converged, 250 N at 50k cells) while the friction part is already close to ITTC-57's
    // 140 N.
    let f = read_forces(&dir).unwrap();
    println!("resistance {:.1} N (pressure {:.1}, friction {:.1})", f.resistance(), f.pressure_resistance(), f.friction_resistance());
    assert_eq!(f.iteration, 100.0);
    assert!((100.0..600.0).contains(&f.resistance()), "{}", f.resistance());
    assert!((80.0..220.0).contains(&f.friction_resistance()), "{}", f.friction_resistance());
    assert!(f.resistance() > 0.0 && f.pressure_resistance() > 0.0);

    // Probes: the far field reads the free stream, the stern wake a deficit that recovers.
    let p = read_probes(&dir).unwrap();
    let u_inf = Vec3::new(-4.0, 0.0, 0.0);
    for name in ["farUpstream", "farSide", "farAbove"] {
        let u = p.velocity_at(name).unwrap();
        assert!((u - u_inf).norm() < 0.03 * 4.0, "{name}: {u:?}");
    }
    let near = p.velocity_at("sternWake1D").unwrap();
    let far = p.velocity_at("sternWake1L").unwrap();
    println!("stern wake u/U: 1 D {:.3}, 1 L {:.3}", -near.x / 4.0, -far.x / 4.0);
    assert!(-near.x < 0.9 * 4.0 && near.x < 0.0, "{near:?}");
    assert!(-far.x > -near.x && -far.x < 4.0, "{far:?}");
    let sail = p.velocity_at("sailWakeMid").unwrap();
    assert!(-sail.x < 0.97 * 4.0, "sail wake {sail:?}");

    // The other outputs: line samples, y+, cell centres; every step has its marker.
    let t = dir.join("100");
    assert!(t.join("U").is_file() && t.join("C").is_file());
    assert!(dir.join("postProcessing/wakeLines/100/sternWake_U.xy").is_file());
    for s in &report.steps {
        assert!(markers::is_done(&dir, &s.name), "{}", s.name);
    }

    // Resuming a finished case runs nothing.
    let again = run_case(&dir, RunOptions { resume: true, ..RunOptions::default() }).unwrap();
    assert!(again.steps.iter().all(|s| s.outcome == StepOutcome::Skipped));
    assert_eq!(read_forces(&dir).unwrap(), f);
    let _ = std::fs::remove_dir_all(&dir);
}
