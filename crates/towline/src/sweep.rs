//! `towline sweep`: one scenario run from many tow points, sharing one vehicle state's flow
//! field (docs/outputs.md for the folder's layout).
//!
//! Each tow point's run writes its usual results into `OUT/<tow point>/`; the sweep writes
//! `OUT/sweep.csv` (one row per tow point: cable angle, lateral deviation, least clearance,
//! attached length, tension, steadiness) and `OUT/sweep.svg` (every final shape over the hull).

use crate::cli::SweepArgs;
use crate::outputs::{failure, flow_cache, say_notes};
use crate::Failure;
use towline_app::scenario_notes;
use towline_app::sweep::{commit, paper_points, run_sweep, sweep_entries, sweep_scenarios};
use towline_io::output::ResultsDir;

/// Runs the `sweep` command.
pub fn run(args: &SweepArgs) -> Result<(), Failure> {
    let points = if args.tow_points.is_empty() { paper_points() } else { args.tow_points.clone() };
    // Every tow point's scenario is read (and checked) before anything runs or is written.
    let scenarios = sweep_scenarios(args.scenario.as_deref(), &args.set, &points).map_err(failure)?;
    for (_, s) in &scenarios {
        say_notes(&scenario_notes(s));
    }
    let entries = sweep_entries(&points);
    let entries: Vec<&str> = entries.iter().map(String::as_str).collect();
    let staged = ResultsDir::prepare(&args.out, "sweep", &entries, args.force).map_err(|e| failure(e.into()))?;
    say_notes(staged.notes());
    let name = scenarios[0].1.name.clone();
    let cache = flow_cache();
    let quiet = args.quiet;
    let runs = run_sweep(scenarios, &cache, &mut |r| {
        let m = &r.outcome.summary;
        if !quiet {
            let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6}"));
            eprintln!(
                "towline sweep: {}: cable angle {:.2}°, lateral {:.2}°, clearance {}, tension {:.2} N, steady {}",
                r.label,
                m.cable_angle_deg,
                m.lateral_deviation_deg,
                opt(m.min_clearance),
                m.tow_tension,
                m.steady
            );
        }
    })
    .map_err(failure)?;
    let failed: Vec<String> = runs.iter().filter_map(|r| r.outcome.failure().map(|e| format!("{}: {e}", r.label))).collect();
    let (committed, note) = commit(&runs, staged).map_err(failure)?;
    if let Some(n) = note {
        say_notes(&[n]);
    }
    println!("{name}: {} tow points; table in {}", points.len(), committed.dir.join("sweep.csv").display());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(Failure::RunFailed(format!("{} of the runs stopped early (partial results kept): {}", failed.len(), failed.join("; "))))
    }
}
