//! `towline flow sample | export | forces | lines`: the scenario's flow field relative to the vehicle,
//! in the body frame, for its state at t = 0 (docs/flow.md).

use crate::cli::{FlowCommand, FlowExportArgs, FlowForcesArgs, FlowLinesArgs, FlowSampleArgs};
use crate::outputs::{failure, flow_cache, load_scenario, output_failure, say_notes};
use crate::progress::Progress;
use crate::Failure;
use std::fmt::Write;
use towline_app::flow_lines::{lines_csv, lines_plot, sample_lines, LineSet};
use towline_app::flow_query::{forces as flow_forces, outside_warning, read_points, Export, RelativeFlow};
use towline_io::output::{
    towline_flow_lines, towline_flow_lines_plot, towline_flow_sample, OutputFile, FLOW_LINES_PLOT_MARK, FLOW_SAMPLE_HEADER,
};

/// Runs a `flow` subcommand.
pub fn run(cmd: &FlowCommand) -> Result<(), Failure> {
    match cmd {
        FlowCommand::Sample(a) => sample(a),
        FlowCommand::Export(a) => export(a),
        FlowCommand::Forces(a) => forces(a),
        FlowCommand::Lines(a) => lines(a),
    }
}

fn lines(a: &FlowLinesArgs) -> Result<(), Failure> {
    let s = load_scenario(Some(&a.scenario), &a.set)?;
    let heights = (!a.heights.is_empty()).then(|| a.heights.clone());
    let set =
        LineSet::with(heights, a.from, a.to, a.points).map_err(|e| Failure::BadInput(format!("--heights/--from/--to/--points: {e}")))?;
    // Both outputs are checked before the flow field is built.
    let out = OutputFile::prepare(&a.out, a.force, towline_flow_lines, &[("SCENARIO", &a.scenario)]).map_err(output_failure)?;
    say_notes(out.notes());
    let plot = match &a.plot {
        Some(p) => Some(
            OutputFile::prepare(p, a.force, towline_flow_lines_plot, &[("SCENARIO", &a.scenario), ("--out", &a.out)])
                .map_err(output_failure)?,
        ),
        None => None,
    };
    let flow = RelativeFlow::of(&s, &flow_cache()).map_err(failure)?;
    let points = sample_lines(&flow, &set).map_err(Failure::BadInput)?;
    if let Some(p) = plot {
        let svg = lines_plot(&format!("{}: behind the sail", s.name), &points, flow.speed).map_err(Failure::RunFailed)?;
        p.write_and_commit(format!("{FLOW_LINES_PLOT_MARK}{svg}").as_bytes()).map_err(output_failure)?;
    }
    out.write_and_commit(lines_csv(&points).as_bytes()).map_err(output_failure)?;
    println!("{}: {} lines × {} points", a.out.display(), set.heights.len(), set.points);
    Ok(())
}

fn sample(a: &FlowSampleArgs) -> Result<(), Failure> {
    let s = load_scenario(Some(&a.scenario), &a.set)?;
    // The points are read, and the output checked, before the flow field is built.
    let points = read_points(&a.points).map_err(failure)?;
    let out = OutputFile::prepare(&a.out, a.force, towline_flow_sample, &[("--points", &a.points), ("SCENARIO", &a.scenario)])
        .map_err(output_failure)?;
    say_notes(out.notes());
    let flow = RelativeFlow::of(&s, &flow_cache()).map_err(failure)?;
    let samples: Vec<_> = points.iter().map(|p| flow.sample(p)).collect();
    // `outside`: 1 where an imported CFD field has no data and the free stream is given instead.
    let mut text = String::from(FLOW_SAMPLE_HEADER);
    for q in &samples {
        let (p, u) = (q.point, q.velocity);
        let _ = writeln!(text, "{},{},{},{},{},{},{},{},{}", p.x, p.y, p.z, u.x, u.y, u.z, q.cp, u8::from(q.inside), u8::from(q.outside));
    }
    if let Some(w) = outside_warning(&flow, &samples) {
        say_notes(&[w]);
    }
    out.write_and_commit(text.as_bytes()).map_err(output_failure)?;
    Ok(())
}

fn export(a: &FlowExportArgs) -> Result<(), Failure> {
    let s = load_scenario(Some(&a.scenario), &a.set)?;
    // The file name, the grid and the destination are checked before the flow field is built.
    let export = Export::prepare(&a.out, a.spacing, a.ascii, a.force, &[("SCENARIO", &a.scenario)]).map_err(failure)?;
    say_notes(export.notes());
    let flow = RelativeFlow::of(&s, &flow_cache()).map_err(failure)?;
    let grid = *export.grid();
    let bar = Progress::count(grid.len() as u64, "sampling the flow", false);
    export.write(&flow, &|n| bar.advance(n)).map_err(failure)?;
    bar.finish();
    println!("{}: {} × {} × {} points at {} m spacing", a.out.display(), grid.nx, grid.ny, grid.nz, grid.h);
    Ok(())
}

fn forces(a: &FlowForcesArgs) -> Result<(), Failure> {
    let s = load_scenario(Some(&a.scenario), &a.set)?;
    let json = flow_forces(&s, &flow_cache()).map_err(failure)?;
    println!("{}", serde_json::to_string_pretty(&json).map_err(|e| Failure::RunFailed(e.to_string()))?);
    Ok(())
}
