//! The tension along the cable over a run: its range graph (least, mean and greatest tension at
//! each node over the recorded frames) and the summary statistics in summary.json `tension`
//! (docs/outputs.md).

use super::Frame;
use serde::Serialize;

/// Least, mean and greatest tension at each node over the recorded frames, N; `s` the unstretched
/// arc length of each node from the tow point, m. Means are over the output times (equally
/// spaced), the initial frame included.
#[derive(Debug, Clone, PartialEq)]
pub struct TensionRange {
    /// Arc length, m.
    pub s: Vec<f64>,
    /// Least tension, N.
    pub min: Vec<f64>,
    /// Mean tension, N.
    pub mean: Vec<f64>,
    /// Greatest tension, N.
    pub max: Vec<f64>,
}

impl TensionRange {
    /// The range over `frames` (all with the same node count) of a cable of unstretched segment
    /// length `segment_length` (m). Empty for no frames.
    pub fn of(frames: &[Frame], segment_length: f64) -> Self {
        let n = frames.first().map_or(0, |f| f.tensions.len());
        let mut r = Self {
            s: (0..n).map(|i| i as f64 * segment_length).collect(),
            min: vec![f64::INFINITY; n],
            mean: vec![0.0; n],
            max: vec![f64::NEG_INFINITY; n],
        };
        for f in frames {
            for (i, &t) in f.tensions.iter().enumerate().take(n) {
                r.min[i] = r.min[i].min(t);
                r.max[i] = r.max[i].max(t);
                r.mean[i] += t / frames.len() as f64;
            }
        }
        r
    }
}

/// summary.json `tension`: the tension over the whole run, from the recorded frames.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TensionStats {
    /// Least tension at the tow point over the run, N.
    pub tow_min: f64,
    /// Mean tension at the tow point over the output times, N.
    pub tow_mean: f64,
    /// Greatest tension at the tow point over the run, N.
    pub tow_max: f64,
    /// Greatest tension anywhere along the cable over the run, N.
    pub cable_max: f64,
    /// Where it was, unstretched arc length from the tow point, m.
    pub cable_max_s: f64,
    /// When it was, s.
    pub cable_max_time: f64,
}

impl TensionStats {
    /// The statistics over `frames`; `None` for no frames or a cable without nodes.
    pub fn of(frames: &[Frame], segment_length: f64) -> Option<Self> {
        let first = frames.first()?.tensions.first()?;
        let mut out =
            Self { tow_min: *first, tow_mean: 0.0, tow_max: *first, cable_max: f64::NEG_INFINITY, cable_max_s: 0.0, cable_max_time: 0.0 };
        for f in frames {
            let tow = f.tensions.first().copied().unwrap_or(f64::NAN);
            out.tow_min = out.tow_min.min(tow);
            out.tow_max = out.tow_max.max(tow);
            out.tow_mean += tow / frames.len() as f64;
            for (i, &t) in f.tensions.iter().enumerate() {
                if t > out.cable_max {
                    out.cable_max = t;
                    out.cable_max_s = i as f64 * segment_length;
                    out.cable_max_time = f.time;
                }
            }
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use towline_core::Vec3;

    fn frame(time: f64, tensions: Vec<f64>) -> Frame {
        let n = tensions.len();
        Frame {
            time,
            positions: vec![Vec3::zeros(); n],
            body_positions: vec![Vec3::zeros(); n],
            velocities: vec![Vec3::zeros(); n],
            tensions,
        }
    }

    #[test]
    fn range_and_statistics_follow_the_frames() {
        let frames = vec![frame(0.0, vec![3.0, 2.0, 0.0]), frame(1.0, vec![5.0, 1.0, 0.5]), frame(2.0, vec![4.0, 6.0, 0.0])];
        let r = TensionRange::of(&frames, 0.5);
        assert_eq!(r.s, vec![0.0, 0.5, 1.0]);
        assert_eq!(r.min, vec![3.0, 1.0, 0.0]);
        assert_eq!(r.max, vec![5.0, 6.0, 0.5]);
        assert!((r.mean[0] - 4.0).abs() < 1e-12 && (r.mean[1] - 3.0).abs() < 1e-12);
        let s = TensionStats::of(&frames, 0.5).expect("stats");
        assert_eq!((s.tow_min, s.tow_max), (3.0, 5.0));
        assert!((s.tow_mean - 4.0).abs() < 1e-12);
        assert_eq!((s.cable_max, s.cable_max_s, s.cable_max_time), (6.0, 0.5, 2.0));
        assert!(TensionStats::of(&[], 0.5).is_none());
    }
}
