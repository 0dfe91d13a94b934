//! A motion from a CSV time table (docs/kinematics.md, `motion.type = "table"`), in one of two forms told
//! apart by the header (column names are trimmed and case-insensitive, in any order; `#` starts
//! a comment line):
//!
//! - `t,u,v,w,p,q,r`: body velocities of the body origin (u, v, w), m/s, and body rates
//!   (p, q, r) about the body x, y, z axes, **deg/s**. Between rows the values are interpolated
//!   linearly, before the first and after the last they are held, and the kinematic equations are
//!   integrated from the identity pose at the origin at the first row's time, exactly like a
//!   [`super::PhasedMotion`].
//! - `t,x,y,z,roll_deg,pitch_deg,yaw_deg`: poses, the body origin's position in E (m) and the
//!   Euler angles of [`super::euler`] (deg). Positions and angles are interpolated by cubic
//!   Hermite polynomials through every row, with slopes from the three-point formula
//!   f'_i = (h₁ d₀ + h₀ d₁)/(h₀ + h₁) (d the divided differences either side, h the intervals;
//!   second-order one-sided slopes at the ends), so that the table's poses are reproduced at its
//!   rows; the velocity and angular velocity are the interpolant's derivatives (angular velocity
//!   through the Euler-rate relation). Roll and yaw are unwrapped, so a heading may pass ±180°.
//!   Near pitch ±90° use the velocity form instead. Outside the table the end velocities and
//!   rates continue.
//!
//! Times are in seconds and must increase strictly; at least two rows are needed. Errors name the
//! file, the line and the problem, and no input makes this module panic.

use super::error::MotionError;
use super::euler;
use super::hermite::{Knot, KnotTrack};
use super::integrate::{integrate, DEFAULT_GRID_STEP};
use nalgebra::UnitQuaternion;
use std::path::Path;
use towline_core::kinematics::{Motion, Pose};
use towline_core::Vec3;

const VELOCITY_COLUMNS: [&str; 7] = ["t", "u", "v", "w", "p", "q", "r"];
const POSE_COLUMNS: [&str; 7] = ["t", "x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"];

/// Why a motion table could not be read.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// The file could not be opened.
    #[error("{file}: cannot open: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// The text is not well-formed CSV (for example a row with the wrong number of fields).
    #[error("{file}{}: malformed CSV: {source}", line.map(|l| format!(": line {l}")).unwrap_or_default())]
    Csv {
        /// The file.
        file: String,
        /// The line, where known.
        line: Option<u64>,
        /// The cause.
        #[source]
        source: csv::Error,
    },
    /// The header names neither form's columns.
    #[error("{file}: columns {found:?} are neither `t,u,v,w,p,q,r` (body velocities in m/s and rates in deg/s) nor `t,x,y,z,roll_deg,pitch_deg,yaw_deg` (poses in m and deg)")]
    Columns {
        /// The file.
        file: String,
        /// The column names found.
        found: Vec<String>,
    },
    /// A field is not a number.
    #[error("{file}: line {line}, column `{column}`: `{value}` is not a number")]
    NotANumber {
        /// The file.
        file: String,
        /// The line (1 = header).
        line: u64,
        /// The column.
        column: &'static str,
        /// The text found.
        value: String,
    },
    /// A field is NaN or infinite.
    #[error("{file}: line {line}, column `{column}`: {value} is not a finite number")]
    NotFinite {
        /// The file.
        file: String,
        /// The line.
        line: u64,
        /// The column.
        column: &'static str,
        /// The value found.
        value: f64,
    },
    /// Time does not increase from one row to the next.
    #[error("{file}: line {line}: time {time} s does not increase (the previous row has {previous} s)")]
    NonIncreasingTime {
        /// The file.
        file: String,
        /// The line.
        line: u64,
        /// The time on that line, s.
        time: f64,
        /// The time on the previous row, s.
        previous: f64,
    },
    /// Fewer than two data rows.
    #[error("{file}: needs at least two data rows, found {rows}")]
    TooFewRows {
        /// The file.
        file: String,
        /// Data rows found.
        rows: usize,
    },
    /// The motion could not be built (for example a table too long for the grid step).
    #[error("{file}: {source}")]
    Motion {
        /// The file.
        file: String,
        /// The cause.
        #[source]
        source: MotionError,
    },
}

/// The two forms of a motion table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableForm {
    /// `t,u,v,w,p,q,r`: body velocities and rates, integrated.
    Velocities,
    /// `t,x,y,z,roll_deg,pitch_deg,yaw_deg`: poses, interpolated.
    Poses,
}

/// A motion read from a CSV table.
#[derive(Debug, Clone, PartialEq)]
pub struct TableMotion {
    form: TableForm,
    track: KnotTrack,
}

impl TableMotion {
    /// Reads the table in the file at `path`, with the default grid step for the velocity form.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, TableError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let reader = std::fs::File::open(path).map_err(|source| TableError::Io { file: file.clone(), source })?;
        Self::from_reader(reader, &file)
    }

    /// Reads a table from `reader`; `name` names it in errors.
    pub fn from_reader<R: std::io::Read>(reader: R, name: &str) -> Result<Self, TableError> {
        Self::from_reader_with_step(reader, name, DEFAULT_GRID_STEP)
    }

    /// Reads a table from `reader` (`name` names it in errors), integrating the velocity form on
    /// a grid no coarser than `grid_step` (s, > 0).
    pub fn from_reader_with_step<R: std::io::Read>(reader: R, name: &str, grid_step: f64) -> Result<Self, TableError> {
        if !(grid_step.is_finite() && grid_step > 0.0) {
            let source = MotionError::OutOfRange { parameter: "grid step (s)", value: grid_step, rule: "must be positive" };
            return Err(TableError::Motion { file: name.to_string(), source });
        }
        let (form, rows) = read_rows(reader, name)?;
        let track = match form {
            TableForm::Velocities => velocity_track(&rows, grid_step),
            TableForm::Poses => Ok(pose_track(&rows)),
        }
        .map_err(|source| TableError::Motion { file: name.to_string(), source })?;
        Ok(Self { form, track })
    }

    /// Which form the table had.
    pub fn form(&self) -> TableForm {
        self.form
    }

    /// First and last times of the table, s.
    pub fn span(&self) -> (f64, f64) {
        self.track.span()
    }
}

impl Motion for TableMotion {
    fn pose(&self, t: f64) -> Pose {
        self.track.pose(t)
    }

    fn is_steady(&self) -> bool {
        false
    }
}

/// A data row: the time and six values, in the form's column order.
type Row = [f64; 7];

fn read_rows<R: std::io::Read>(reader: R, name: &str) -> Result<(TableForm, Vec<Row>), TableError> {
    let file = || name.to_string();
    let mut csv = csv::ReaderBuilder::new().trim(csv::Trim::All).comment(Some(b'#')).from_reader(reader);
    let headers = csv.headers().map_err(|source| TableError::Csv { file: file(), line: source.position().map(|p| p.line()), source })?;
    let found: Vec<String> = headers.iter().map(|h| h.to_ascii_lowercase()).collect();
    let (form, names, columns) = if let Some(order) = column_order(&found, &VELOCITY_COLUMNS) {
        (TableForm::Velocities, VELOCITY_COLUMNS, order)
    } else if let Some(order) = column_order(&found, &POSE_COLUMNS) {
        (TableForm::Poses, POSE_COLUMNS, order)
    } else {
        return Err(TableError::Columns { file: file(), found });
    };
    let mut rows: Vec<Row> = Vec::new();
    for record in csv.records() {
        let record = record.map_err(|source| TableError::Csv { file: file(), line: source.position().map(|p| p.line()), source })?;
        let line = record.position().map_or(0, |p| p.line());
        let mut row = [0.0; 7];
        for (j, value) in row.iter_mut().enumerate() {
            let text = &record[columns[j]];
            let column = names[j];
            *value = text.parse::<f64>().map_err(|_| TableError::NotANumber { file: file(), line, column, value: text.to_string() })?;
            if !value.is_finite() {
                return Err(TableError::NotFinite { file: file(), line, column, value: *value });
            }
        }
        if let Some(previous) = rows.last() {
            if row[0] <= previous[0] {
                return Err(TableError::NonIncreasingTime { file: file(), line, time: row[0], previous: previous[0] });
            }
        }
        rows.push(row);
    }
    if rows.len() < 2 {
        return Err(TableError::TooFewRows { file: file(), rows: rows.len() });
    }
    Ok((form, rows))
}

/// For each expected column, its index among `found`, when `found` holds exactly those names.
fn column_order(found: &[String], expected: &[&str; 7]) -> Option<[usize; 7]> {
    if found.len() != expected.len() {
        return None;
    }
    let mut order = [0; 7];
    for (slot, name) in order.iter_mut().zip(expected) {
        *slot = found.iter().position(|f| f == name)?;
    }
    Some(order)
}

fn velocity_track(rows: &[Row], grid_step: f64) -> Result<KnotTrack, MotionError> {
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let values: Vec<(Vec3, Vec3)> =
        rows.iter().map(|r| (Vec3::new(r[1], r[2], r[3]), Vec3::new(r[4], r[5], r[6]).map(f64::to_radians))).collect();
    let history = |t: f64| {
        let k = times.partition_point(|&s| s <= t);
        if k == 0 {
            return values[0];
        }
        if k == times.len() {
            return values[k - 1];
        }
        let s = (t - times[k - 1]) / (times[k] - times[k - 1]);
        let (a, b) = (&values[k - 1], &values[k]);
        (a.0.lerp(&b.0, s), a.1.lerp(&b.1, s))
    };
    integrate(history, &times, grid_step)
}

fn pose_track(rows: &[Row]) -> KnotTrack {
    // Unwrap roll and yaw so that consecutive rows differ by less than 180°.
    let mut angles: Vec<Vec3> = Vec::with_capacity(rows.len());
    for r in rows {
        let mut a = Vec3::new(r[4], r[5], r[6]).map(f64::to_radians);
        if let Some(prev) = angles.last() {
            a.x = unwrap(prev.x, a.x);
            a.z = unwrap(prev.z, a.z);
        }
        angles.push(a);
    }
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let positions: Vec<Vec3> = rows.iter().map(|r| Vec3::new(r[1], r[2], r[3])).collect();
    let mut knots = Vec::with_capacity(rows.len());
    let mut previous: Option<UnitQuaternion<f64>> = None;
    for i in 0..rows.len() {
        let velocity = slope(&times, &positions, i);
        let a = angles[i];
        let rates = euler::body_rates(a.x, a.y, a.z, slope(&times, &angles, i));
        let mut q = UnitQuaternion::from_rotation_matrix(&euler::rotation(a.x, a.y, a.z));
        if previous.is_some_and(|p| p.coords.dot(&q.coords) < 0.0) {
            q = UnitQuaternion::new_unchecked(-q.into_inner());
        }
        previous = Some(q);
        knots.push(Knot::new(times[i], positions[i], q, &(q.inverse() * velocity), &rates));
    }
    KnotTrack::new(knots)
}

/// `angle` shifted by a multiple of 2π to lie within π of `previous`.
fn unwrap(previous: f64, angle: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    angle - ((angle - previous) / tau).round() * tau
}

/// Slope at knot i of the three-point (locally quadratic) Hermite interpolant.
fn slope(t: &[f64], f: &[Vec3], i: usize) -> Vec3 {
    let n = t.len();
    let d = |k: usize| (f[k + 1] - f[k]) / (t[k + 1] - t[k]);
    let h = |k: usize| t[k + 1] - t[k];
    if n == 2 {
        return d(0);
    }
    if i == 0 {
        return (d(0) * (2.0 * h(0) + h(1)) - d(1) * h(0)) / (h(0) + h(1));
    }
    if i == n - 1 {
        let (a, b) = (n - 3, n - 2);
        return (d(b) * (2.0 * h(b) + h(a)) - d(a) * h(b)) / (h(a) + h(b));
    }
    (d(i - 1) * h(i) + d(i) * h(i - 1)) / (h(i - 1) + h(i))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<TableMotion, TableError> {
        TableMotion::from_reader(text.as_bytes(), "test.csv")
    }

    #[test]
    fn forms_are_told_apart_by_the_header() {
        assert_eq!(read("t,u,v,w,p,q,r\n0,1,0,0,0,0,0\n1,1,0,0,0,0,0\n").unwrap().form(), TableForm::Velocities);
        let poses = "# a comment\n T , X, y, z, roll_deg, pitch_deg, yaw_deg\n0,0,0,0,0,0,0\n1,1,0,0,0,0,0\n";
        assert_eq!(read(poses).unwrap().form(), TableForm::Poses);
    }

    #[test]
    fn errors_name_the_line_and_problem() {
        let e = read("t,u,v,w,p,q,r\n0,1,0,0,0,0,0\n0,1,0,0,0,0,0\n").unwrap_err();
        assert!(matches!(e, TableError::NonIncreasingTime { line: 3, .. }), "{e}");
        let e = read("t,u,v,w,p,q,r\n0,1,0,0,0,0,0\n1,NaN,0,0,0,0,0\n").unwrap_err();
        assert!(matches!(e, TableError::NotFinite { line: 3, column: "u", .. }), "{e}");
        let e = read("t,u,v,w,p,q,r\n0,1,0,0,0,0,0\n1,x,0,0,0,0,0\n").unwrap_err();
        assert!(matches!(e, TableError::NotANumber { line: 3, .. }), "{e}");
        assert!(e.to_string().starts_with("test.csv: line 3"));
        let e = read("t,u,v,w,p,q\n0,1,0,0,0,0\n1,1,0,0,0,0\n").unwrap_err();
        assert!(matches!(e, TableError::Columns { .. }), "{e}");
        let e = read("t,u,v,w,p,q,r\n0,1,0,0,0,0,0\n1,1,0,0,0,0\n").unwrap_err();
        assert!(matches!(e, TableError::Csv { line: Some(3), .. }), "{e}");
        let e = read("t,u,v,w,p,q,r\n0,1,0,0,0,0,0\n").unwrap_err();
        assert!(matches!(e, TableError::TooFewRows { rows: 1, .. }), "{e}");
        assert!(matches!(read(""), Err(TableError::Columns { .. })));
        assert!(matches!(TableMotion::from_path("/nonexistent/motion.csv"), Err(TableError::Io { .. })));
    }

    #[test]
    fn yaw_unwraps_through_180_degrees() {
        let m = read("t,x,y,z,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,0,0,170\n1,0,0,0,0,0,-170\n2,0,0,0,0,0,-150\n").unwrap();
        // Turning to port at about 20 deg/s, not swinging back through 0.
        let w = m.pose(0.5).angular_velocity;
        assert!((w.z.to_degrees() - 20.0).abs() < 1.0, "{}", w.z.to_degrees());
        let (_, _, psi) = euler::euler_angles(&m.pose(0.5).rotation);
        assert!(psi.to_degrees().abs() > 175.0);
    }
}
