//! The plots of one run (docs/outputs.md): `timeseries.svg`, the time histories of the tension at
//! the tow point, the free end's position in the body frame and the energy budget's running
//! totals; and `tension_range.svg`, the range graph of the tension along the cable over the run.

use towline_io::output::{lines_svg, Frame, Line, TensionRange, TimeseriesRow};

/// `timeseries.svg` of run `name` from its rows and frames (recorded at the same output times).
pub fn timeseries_svg(name: &str, rows: &[TimeseriesRow], frames: &[Frame]) -> Result<String, String> {
    let series =
        |label: &str, f: &dyn Fn(&TimeseriesRow) -> f64| -> Line { (label.to_string(), rows.iter().map(|r| (r.t, f(r))).collect()) };
    let end = |label: &str, k: usize| -> Line {
        (label.to_string(), frames.iter().filter_map(|f| f.body_positions.last().map(|p| (f.time, p[k]))).collect())
    };
    let panels = vec![
        ("tension at the tow point (N)".to_string(), vec![series("tow_tension", &|r| r.tow_tension)]),
        ("free end, body frame (m)".to_string(), vec![end("end xb", 0), end("end yb", 1), end("end zb", 2)]),
        (
            "energy budget, running totals (J)".to_string(),
            vec![
                series("tow_work", &|r| r.budget.tow_work),
                series("drag_work", &|r| r.budget.drag_work),
                series("drag_work_wake", &|r| r.budget.drag_work_wake),
                series("drag_work_propeller", &|r| r.budget.drag_work_propeller),
                series("damping_loss", &|r| r.budget.damping_loss),
                series("contact_loss", &|r| r.budget.contact_loss),
                series("energy_residual", &|r| r.budget.residual),
            ],
        ),
    ];
    lines_svg(&format!("{name}: time histories"), "t (s)", &panels)
}

/// `tension_range.svg` of run `name`: least, mean and greatest tension at each node over the run.
pub fn tension_range_svg(name: &str, range: &TensionRange) -> Result<String, String> {
    let line = |label: &str, v: &[f64]| -> Line { (label.to_string(), range.s.iter().copied().zip(v.iter().copied()).collect()) };
    let panels = vec![(
        "tension over the run (N)".to_string(),
        vec![line("greatest", &range.max), line("mean", &range.mean), line("least", &range.min)],
    )];
    lines_svg(&format!("{name}: tension along the cable, range over the run"), "arc length from the tow point (m)", &panels)
}
