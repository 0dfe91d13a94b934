//! `towline.sample_flow` and `towline.flow_forces`: the scenario's flow relative to the body
//! at t = 0, as `towline flow sample` and `towline flow forces` give it.

use crate::errors::{input, to_py};
use crate::source::load;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use rayon::prelude::*;
use towline_app::flow_query::{forces, RelativeFlow, Sample};
use towline_core::Vec3;

/// The flow at `points` (body frame, m): (velocities n × 3, cp n, inside n, outside n) as
/// float64 bytes and flags; points are sampled in parallel with the GIL released.
#[pyfunction]
#[pyo3(signature = (points, path=None, text=None, origin="<scenario built in Python>", set=Vec::new()))]
#[allow(clippy::type_complexity)]
pub fn sample_flow<'py>(
    py: Python<'py>,
    points: Vec<[f64; 3]>,
    path: Option<String>,
    text: Option<String>,
    origin: &str,
    set: Vec<String>,
) -> PyResult<(Bound<'py, PyBytes>, Bound<'py, PyBytes>, Vec<bool>, Vec<bool>)> {
    // The same rule, in the same words, as a points file's (`towline flow sample --points`).
    for (i, p) in points.iter().enumerate() {
        for (axis, v) in ["x", "y", "z"].iter().zip(p) {
            if !v.is_finite() {
                return Err(input(format!("points[{i}]: {axis} = {v}: every coordinate must be a finite number (m, body frame)")));
            }
        }
    }
    let origin = origin.to_string();
    let samples: Vec<Sample> = py.detach(move || {
        let scenario = load(path.as_deref(), text.as_deref(), &origin, &set)?;
        let flow = RelativeFlow::of(&scenario, &crate::cache::shared()).map_err(to_py)?;
        Ok::<_, PyErr>(points.par_iter().map(|p| flow.sample(&Vec3::new(p[0], p[1], p[2]))).collect())
    })?;
    let mut velocity = Vec::with_capacity(samples.len() * 24);
    let mut cp = Vec::with_capacity(samples.len() * 8);
    for s in &samples {
        for c in s.velocity.iter() {
            velocity.extend_from_slice(&c.to_le_bytes());
        }
        cp.extend_from_slice(&s.cp.to_le_bytes());
    }
    Ok((
        PyBytes::new(py, &velocity),
        PyBytes::new(py, &cp),
        samples.iter().map(|s| s.inside).collect(),
        samples.iter().map(|s| s.outside).collect(),
    ))
}

/// The vehicle's forces in the scenario's state, as the JSON of `towline flow forces`.
#[pyfunction]
#[pyo3(signature = (path=None, text=None, origin="<scenario built in Python>", set=Vec::new()))]
pub fn flow_forces(py: Python<'_>, path: Option<String>, text: Option<String>, origin: &str, set: Vec<String>) -> PyResult<String> {
    let origin = origin.to_string();
    py.detach(move || {
        let scenario = load(path.as_deref(), text.as_deref(), &origin, &set)?;
        let value = forces(&scenario, &crate::cache::shared()).map_err(to_py)?;
        Ok(value.to_string())
    })
}

/// Velocity and vorticity along lines behind the sail (`towline flow lines`): the table of
/// its CSV as (columns, float64 bytes, rows). `heights` (m above the hull top), `x_from`,
/// `x_to` (body-frame x, m) and `points` replace the defaults where given.
#[pyfunction]
#[pyo3(signature = (heights=None, x_from=None, x_to=None, points=None, path=None, text=None, origin="<scenario built in Python>", set=Vec::new()))]
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub fn flow_lines<'py>(
    py: Python<'py>,
    heights: Option<Vec<f64>>,
    x_from: Option<f64>,
    x_to: Option<f64>,
    points: Option<usize>,
    path: Option<String>,
    text: Option<String>,
    origin: &str,
    set: Vec<String>,
) -> PyResult<(Vec<String>, Bound<'py, PyBytes>, usize)> {
    use towline_app::flow_lines::{lines_csv, sample_lines, LineSet};
    let scenario = load(path.as_deref(), text.as_deref(), origin, &set)?;
    let lines = LineSet::with(heights, x_from, x_to, points).map_err(|e| input(format!("heights/x_from/x_to/points: {e}")))?;
    let csv = py.detach(|| {
        let flow = RelativeFlow::of(&scenario, &crate::cache::shared()).map_err(to_py)?;
        sample_lines(&flow, &lines).map(|p| lines_csv(&p)).map_err(input)
    })?;
    Ok(crate::outcome::numeric_table(py, &csv))
}
