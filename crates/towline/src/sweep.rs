//! `towline sweep`: one scenario run from many tow points, sharing one vehicle state's flow
//! field (SPEC §5 "later: towline sweep"; SPEC §7's region map needs these sweeps).
//!
//! Each tow point's run writes its usual results into `OUT/<tow point>/`; the sweep writes
//! `OUT/sweep.csv` (one row per tow point: cable angle, lateral deviation, least clearance,
//! attached length, tension, steadiness) and `OUT/sweep.svg` (every final shape over the hull).

use crate::cli::SweepArgs;
use crate::outputs::{load_scenario, output_failure, say_notes};
use crate::{case, run, Failure};
use std::sync::Arc;
use towline_io::output::{sweep_shapes_svg, ResultState, ResultsDir};
use towline_io::scenario::{FlowModel, Scenario};

/// The twelve tow points of the paper's Table 2.
pub fn paper_points() -> Vec<String> {
    (1..=12).map(|k| format!("paper-{k}")).collect()
}

fn load(args: &SweepArgs, extra: &[String]) -> Result<Scenario, Failure> {
    let mut set = args.set.clone();
    set.extend_from_slice(extra);
    load_scenario(args.scenario.as_deref(), &set)
}

/// A folder name for a tow point label (`[x, y, z]` lists become `point-<k>`).
fn folder(label: &str, k: usize) -> String {
    if label.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') {
        label.to_string()
    } else {
        format!("point-{}", k + 1)
    }
}

/// Runs the `sweep` command.
pub fn run(args: &SweepArgs) -> Result<(), Failure> {
    let points = if args.tow_points.is_empty() { paper_points() } else { args.tow_points.clone() };
    // Every tow point's scenario is read (and checked) before anything runs or is written.
    let scenarios: Vec<Scenario> = points.iter().map(|p| load(args, &[format!("vehicle.tow_point={p}")])).collect::<Result<_, _>>()?;
    let first = &scenarios[0];
    let folders: Vec<String> = points.iter().enumerate().map(|(k, p)| folder(p, k)).collect();
    let mut entries: Vec<&str> = vec!["sweep.csv", "sweep.svg"];
    entries.extend(folders.iter().map(String::as_str));
    let staged = ResultsDir::prepare(&args.out, "sweep", &entries, args.force).map_err(output_failure)?;
    say_notes(staged.notes());
    let shared = match first.flow.model {
        FlowModel::Suboff => {
            let motion = case::build_motion_for(first)?;
            Some(Arc::new(case::suboff_flow(first, motion.as_ref())?))
        }
        _ => None,
    };
    let cases: Vec<case::Case> = scenarios.iter().map(|s| case::build_with(s, shared.clone())).collect::<Result<_, _>>()?;
    let mut table = String::from(
        "tow_point,xb,yb,zb,cable_angle_deg,lateral_deviation_deg,min_clearance,attached_length,tow_tension,steady,partial,wall_time_s\n",
    );
    let mut shapes = Vec::new();
    let mut failed = Vec::new();
    for (k, ((label, s), c)) in points.iter().zip(&scenarios).zip(&cases).enumerate() {
        let done = run::simulate(s, c, true)?;
        run::write_outputs(&staged.path(&folders[k]), s, &done).map_err(Failure::RunFailed)?;
        let m = &done.summary;
        let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6}"));
        let name = if label.contains(',') { format!("\"{label}\"") } else { label.clone() };
        table.push_str(&format!(
            "{name},{:.4},{:.4},{:.4},{:.4},{:.4},{},{},{:.4},{},{},{:.3}\n",
            m.tow_point_body[0],
            m.tow_point_body[1],
            m.tow_point_body[2],
            m.cable_angle_deg,
            m.lateral_deviation_deg,
            opt(m.min_clearance),
            opt(m.attached_length),
            m.tow_tension,
            m.steady,
            m.partial,
            m.wall_time_s
        ));
        if !args.quiet {
            eprintln!(
                "towline sweep: {label}: cable angle {:.2}°, lateral {:.2}°, clearance {}, tension {:.2} N, steady {}",
                m.cable_angle_deg,
                m.lateral_deviation_deg,
                opt(m.min_clearance),
                m.tow_tension,
                m.steady
            );
        }
        if let Some(e) = &done.error {
            failed.push(format!("{label}: {e}"));
        }
        shapes.push((label.clone(), done.shape_body.iter().map(|p| [p.x, p.y, p.z]).collect()));
    }
    staged.write("sweep.csv", table.as_bytes()).map_err(output_failure)?;
    let title = format!("{}: final cable shapes from {} tow points", first.name, points.len());
    match sweep_shapes_svg(&shapes, &title, first.vehicle.model.outlines().as_ref()) {
        Ok(svg) => staged.write("sweep.svg", svg.as_bytes()).map_err(output_failure)?,
        Err(e) => eprintln!("towline: note: no sweep plot: {e}"),
    }
    // A sweep with a failed run is partial: it never replaces a complete sweep.
    let state = if failed.is_empty() { ResultState::Complete } else { ResultState::Partial };
    let dir = staged.commit(state).map_err(output_failure)?.dir;
    println!("{}: {} tow points; table in {}", first.name, points.len(), dir.join("sweep.csv").display());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(Failure::RunFailed(format!("{} of the runs stopped early (partial results kept): {}", failed.len(), failed.join("; "))))
    }
}
