//! `towline run`: simulate a scenario and write its results (docs/outputs.md).

use crate::cli::RunArgs;
use crate::outputs::{failure, flow_cache, load_scenario, say_notes};
use crate::progress::Progress;
use crate::Failure;
use towline_app::{prepare_results, run as run_case, Case};

/// Runs the `run` command.
pub fn run(args: &RunArgs) -> Result<(), Failure> {
    let scenario = load_scenario(args.scenario.as_deref(), &args.set)?;
    // The destination is checked, and its staging folder made, before any work.
    let results = prepare_results(&scenario, args.out.as_deref(), args.force).map_err(failure)?;
    say_notes(results.notes());
    let cache = flow_cache();
    let case = Case::build(&scenario, &cache).map_err(failure)?;
    say_notes(case.notes());
    let mut progress = Progress::new(scenario.simulation.duration, args.quiet);
    let outcome = run_case(&case, &mut progress);
    progress.finish();
    let committed = outcome.commit(&scenario, results).map_err(failure)?;
    let dir = committed.dir.display();
    let summary = &outcome.summary;
    match outcome.failure() {
        None => {
            println!(
                "{}: tow tension {:.3} N, end at [{:.3}, {:.3}, {:.3}] m (body frame), cable angle {:.2}°, steady: {}{}; {} steps {} in {:.2} s; results in {}",
                scenario.name,
                summary.tow_tension,
                summary.end_position_body[0],
                summary.end_position_body[1],
                summary.end_position_body[2],
                summary.cable_angle_deg,
                summary.steady,
                summary.regime.as_ref().map_or(String::new(), |r| format!(", {r}")),
                summary.steps,
                step_words(summary),
                summary.wall_time_s,
                dir
            );
            Ok(())
        }
        Some(e) => {
            let kept = committed.kept.map_or(String::new(), |k| format!("; the complete results in {} were kept", k.display()));
            Err(Failure::RunFailed(format!("{e}. Partial results (summary.json has \"partial\": true) in {dir}{kept}")))
        }
    }
}

/// How the steps were taken, in words: "of 1.000e-4 s", or for adaptive steps their range.
fn step_words(summary: &towline_io::output::Summary) -> String {
    if summary.step_control == "adaptive" {
        format!("(adaptive, {:.3e}–{:.3e} s, {} rejected)", summary.smallest_step, summary.largest_step, summary.rejected_steps)
    } else {
        format!("of {:.3e} s", summary.time_step)
    }
}
