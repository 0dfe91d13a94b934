//! `region_map.svg` of a tow-point study (docs/study.md): every tow point over the vehicle's
//! side silhouette, coloured by its regime, one panel per condition and cable — the paper's
//! Fig. 10 as a table of small maps.

use plotters::prelude::*;

/// One tow point's result in a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionPoint {
    /// The panel (condition and cable).
    pub panel: String,
    /// The tow point, body frame, m.
    pub point: [f64; 3],
    /// `free`, `transition`, `attached`, or anything else (drawn grey: failed or unclassified).
    pub regime: String,
}

/// The colour of a regime.
pub fn regime_colour(regime: &str) -> RGBColor {
    match regime {
        "free" => RGBColor(46, 160, 67),
        "transition" => RGBColor(230, 145, 30),
        "attached" => RGBColor(200, 40, 40),
        _ => RGBColor(140, 140, 140),
    }
}

/// The map as SVG text: panels in the order they first appear, three to a row.
pub fn region_map_svg(
    title: &str,
    points: &[RegionPoint],
    outlines: Option<&towline_vehicle::vehicle::Outlines>,
) -> Result<String, String> {
    let mut panels: Vec<&str> = Vec::new();
    for p in points {
        if !panels.contains(&p.panel.as_str()) {
            panels.push(&p.panel);
        }
    }
    if panels.is_empty() {
        return Err("nothing to plot".into());
    }
    let cols = panels.len().min(3);
    let rows = panels.len().div_ceil(cols);
    let (w, h) = (420u32, 230u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w * cols as u32, h * rows as u32 + 70)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (head, body) = root.split_vertically(70);
        head.draw(&Text::new(title.to_string(), (12, 8), ("sans-serif", 22))).map_err(|e| e.to_string())?;
        for (k, name) in ["free", "transition", "attached", "failed"].iter().enumerate() {
            let x = 12 + 150 * k as i32;
            head.draw(&Circle::new((x + 6, 48), 6, regime_colour(name).filled())).map_err(|e| e.to_string())?;
            head.draw(&Text::new(name.to_string(), (x + 18, 40), ("sans-serif", 16))).map_err(|e| e.to_string())?;
        }
        // The view: the vehicle's side outline (or the points' extent without one).
        let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
        let side: Vec<[f64; 2]> = outlines.map(|o| o.side.clone()).unwrap_or_default();
        for q in side.iter().copied().chain(points.iter().map(|p| [p.point[0], p.point[2]])) {
            for k in 0..2 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let pad = 0.05 * (hi[0] - lo[0]).max(0.1);
        let areas = body.split_evenly((rows, cols));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            let mut chart = ChartBuilder::on(area)
                .caption(*panel, ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(22)
                .y_label_area_size(36)
                .build_cartesian_2d(lo[0] - pad..hi[0] + pad, lo[1] - pad..hi[1] + pad)
                .map_err(|e| e.to_string())?;
            chart.configure_mesh().x_labels(5).y_labels(3).draw().map_err(|e| e.to_string())?;
            if !side.is_empty() {
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        side.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>(),
                        RGBColor(205, 205, 215).filled(),
                    )))
                    .map_err(|e| e.to_string())?;
            }
            chart
                .draw_series(
                    points
                        .iter()
                        .filter(|p| p.panel == *panel)
                        .map(|p| Circle::new((p.point[0], p.point[2]), 5, regime_colour(&p.regime).filled())),
                )
                .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_panel_per_condition_and_one_dot_per_point_in_its_colour() {
        let p = |panel: &str, x: f64, regime: &str| RegionPoint { panel: panel.into(), point: [x, 0.0, 0.3], regime: regime.into() };
        let pts = [p("straight", -1.0, "free"), p("straight", -2.0, "attached"), p("aoa-8", -1.0, "transition")];
        let svg = region_map_svg("study", &pts, None).unwrap();
        // Panel captions are text elements of their own.
        assert!(svg.contains("\nstraight\n") && svg.contains("\naoa-8\n"), "{svg}");
        // Three dots and four legend dots.
        assert_eq!(svg.matches("<circle").count(), 7);
        assert_eq!(svg.matches("fill=\"#C82828\"").count(), 2, "the attached dot and its legend");
    }
}
