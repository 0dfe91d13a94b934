//! `final_shape.svg`: the final cable in the body frame, side view (x–z) and plan view (x–y),
//! and the tension along the cable, for a person to look at.

use super::Frame;
use plotters::prelude::*;

/// Renders the plot as SVG text.
/// `outlines` are the vehicle's side (x, z) and plan (x, y) outlines, if it has a body.
pub fn final_shape_svg(
    frame: &Frame,
    segment_length: f64,
    title: &str,
    outlines: Option<&towline_vehicle::vehicle::Outlines>,
) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 760)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(|e| e.to_string())?;
        let (top, bottom) = root.split_vertically(500);
        let (side, plan) = top.split_horizontally(500);
        let b = &frame.body_positions;
        let (mut xmin, mut xmax) = (f64::MAX, f64::MIN);
        let mut span: f64 = 1e-3;
        for p in b {
            xmin = xmin.min(p.x);
            xmax = xmax.max(p.x);
        }
        for p in b {
            span = span.max((p.z - b[0].z).abs()).max((p.y - b[0].y).abs());
        }
        let half = (0.5 * (xmax - xmin)).max(span) * 1.1;
        let xc = 0.5 * (xmin + xmax);
        let views: [(&DrawingArea<SVGBackend, plotters::coord::Shift>, &str, usize); 2] =
            [(&side, "side view: z (m)", 2), (&plan, "plan view: y (m)", 1)];
        for (area, label, axis) in views {
            let centre = b[0][axis];
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(xc - half..xc + half, centre - half..centre + half)
                .map_err(|e| e.to_string())?;
            chart.configure_mesh().x_desc("x, body frame (m)").y_desc(label).draw().map_err(|e| e.to_string())?;
            if let Some(o) = outlines {
                let pts = if axis == 2 { &o.side } else { &o.plan };
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        pts.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>(),
                        RGBColor(200, 200, 210).filled(),
                    )))
                    .map_err(|e| e.to_string())?;
            }
            chart.draw_series(LineSeries::new(b.iter().map(|p| (p.x, p[axis])), BLUE.stroke_width(2))).map_err(|e| e.to_string())?;
            chart.draw_series(std::iter::once(Circle::new((b[0].x, b[0][axis]), 5, RED.filled()))).map_err(|e| e.to_string())?;
            let end = b[b.len() - 1];
            chart.draw_series(std::iter::once(Circle::new((end.x, end[axis]), 5, BLACK.filled()))).map_err(|e| e.to_string())?;
        }
        let tmax = frame.tensions.iter().cloned().fold(1e-9, f64::max) * 1.1;
        let tmin = frame.tensions.iter().cloned().fold(0.0, f64::min);
        let length = segment_length * (frame.tensions.len() - 1) as f64;
        let mut chart = ChartBuilder::on(&bottom)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..length.max(1e-9), tmin..tmax)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("s, unstretched arc length from the tow point (m)")
            .y_desc("tension (N)")
            .draw()
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(LineSeries::new(
                frame.tensions.iter().enumerate().map(|(i, t)| (i as f64 * segment_length, *t)),
                RED.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// The final shapes of a sweep over tow points (body frame, m) over the vehicle's side (x–z)
/// and plan (x–y) outlines, one colour per run, as SVG text.
pub fn sweep_shapes_svg(
    shapes: &[(String, Vec<[f64; 3]>)],
    title: &str,
    outlines: Option<&towline_vehicle::vehicle::Outlines>,
) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(|e| e.to_string())?;
        let (side, plan) = root.split_vertically(450);
        let all = shapes.iter().flat_map(|(_, s)| s.iter());
        let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
        for p in
            all.chain(outlines.iter().flat_map(|o| o.side.iter().map(|q| [q[0], 0.0, q[1]]).collect::<Vec<_>>()).collect::<Vec<_>>().iter())
        {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if lo[0] > hi[0] {
            return Err("nothing to plot".into());
        }
        let pad = 0.05 * (hi[0] - lo[0]).max(1e-3);
        let palette = |k: usize| Palette99::pick(k).to_rgba();
        for (area, axis, label) in [(&side, 2usize, "z, body frame (m)"), (&plan, 1usize, "y, body frame (m)")] {
            let (a, b) = (lo[axis].min(-0.3) - pad, hi[axis].max(0.3) + pad);
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(lo[0] - pad..hi[0] + pad, a..b)
                .map_err(|e| e.to_string())?;
            chart.configure_mesh().x_desc("x, body frame (m)").y_desc(label).draw().map_err(|e| e.to_string())?;
            if let Some(o) = outlines {
                let pts = if axis == 2 { &o.side } else { &o.plan };
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        pts.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>(),
                        RGBColor(200, 200, 210).filled(),
                    )))
                    .map_err(|e| e.to_string())?;
            }
            for (k, (name, s)) in shapes.iter().enumerate() {
                let colour = palette(k);
                let series = chart
                    .draw_series(LineSeries::new(s.iter().map(|p| (p[0], p[axis])), colour.stroke_width(2)))
                    .map_err(|e| e.to_string())?;
                if axis == 2 {
                    series.label(name.clone()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
                }
                if let Some(p0) = s.first() {
                    chart.draw_series(std::iter::once(Circle::new((p0[0], p0[axis]), 3, colour.filled()))).map_err(|e| e.to_string())?;
                }
            }
            if axis == 2 {
                chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(|e| e.to_string())?;
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// A named line of (x, y) points.
pub type Line = (String, Vec<(f64, f64)>);

/// Panels of lines over a shared x axis, stacked, as SVG text: e.g. a run's time histories
/// (tension, end position, energy terms). Each panel is a y-axis label and its lines.
pub fn lines_svg(title: &str, x_label: &str, panels: &[(String, Vec<Line>)]) -> Result<String, String> {
    let (mut x0, mut x1) = (f64::MAX, f64::MIN);
    for (_, lines) in panels {
        for (_, pts) in lines {
            for p in pts.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                x0 = x0.min(p.0);
                x1 = x1.max(p.0);
            }
        }
    }
    if panels.is_empty() || x0 > x1 {
        return Err("nothing to plot".into());
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    let height = 60 + 300 * panels.len() as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(|e| e.to_string())?;
        let areas = root.split_evenly((panels.len(), 1));
        for ((label, lines), area) in panels.iter().zip(areas.iter()) {
            let (mut y0, mut y1) = (f64::MAX, f64::MIN);
            for (_, pts) in lines {
                for p in pts.iter().filter(|p| p.1.is_finite()) {
                    y0 = y0.min(p.1);
                    y1 = y1.max(p.1);
                }
            }
            if y0 > y1 {
                (y0, y1) = (0.0, 1.0);
            }
            let pad = 0.05 * (y1 - y0).max(1e-9 * y1.abs().max(1.0));
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(36)
                .y_label_area_size(70)
                .build_cartesian_2d(x0..x1, y0 - pad..y1 + pad)
                .map_err(|e| e.to_string())?;
            chart.configure_mesh().x_desc(x_label).y_desc(label.as_str()).draw().map_err(|e| e.to_string())?;
            for (k, (name, pts)) in lines.iter().enumerate() {
                let colour = Palette99::pick(k).to_rgba();
                chart
                    .draw_series(LineSeries::new(
                        pts.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()),
                        colour.stroke_width(2),
                    ))
                    .map_err(|e| e.to_string())?
                    .label(name.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
            }
            chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}
