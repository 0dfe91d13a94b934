//! A manoeuvre as a sequence of phases (docs/kinematics.md), e.g. 10 s straight, then a steady turn.
//!
//! Each phase holds constant body velocities V_b = (u, v, w) of the body origin (m/s) and body
//! rates ω_b = (p, q, r) (rad/s) for its duration. Phase k starts at T_k = Σ_{j<k} d_j (T_0 = 0)
//! and keeps the values of phase k − 1 until T_k; over the first `blend_time` b of phase k the
//! values pass to those of phase k by the smoothstep
//!
//! x(t) = x_{k−1} + (x_k − x_{k−1}) S((t − T_k)/b),   S(s) = 3s² − 2s³,
//!
//! which is C¹ (the body accelerations stay finite), so position, velocity and attitude are
//! continuous across a transition and every phase before a transition is exactly its own steady
//! motion. Where the direction of the body velocity changes (a phase at another angle of attack
//! or drift), the body rotates with it by the extra rate ω_align = (dV_b/dt × V_b)/|V_b|², so the
//! path keeps its direction and the body pitches or yaws into its new incidence: after the blend
//! a straight → angle-of-attack change is exactly the steady angle-of-attack motion. After the last phase its values hold. The pose is the integral of the kinematic
//! equations ([`super::integrate`]) from the identity pose at t = 0, precomputed at construction
//! up to `end_time` and interpolated at query ([`super::hermite`]); beyond the grid the first or
//! last values continue in closed form.

use super::error::{finite, MotionError};
use super::hermite::KnotTrack;
use super::integrate::{integrate, DEFAULT_GRID_STEP};
use super::turn::Turn;
use towline_core::kinematics::{Motion, Pose};
use towline_core::Vec3;

/// The C¹ blend of a phase transition, `S(s) = 3s² − 2s³` for `s` in [0, 1] (module docs); the
/// flow's blend between the phases' disturbance fields is this same function.
pub fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

/// Default time over which one phase blends into the next, s.
pub const DEFAULT_BLEND_TIME: f64 = 2.0;

/// One phase of a manoeuvre: constant body velocities and body rates for a duration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase {
    /// Duration, s (> 0).
    pub duration: f64,
    /// Velocity of the body origin in body axes (u, v, w), m/s.
    pub velocity: Vec3,
    /// Body rates (p, q, r) about the body x, y, z axes, rad/s.
    pub rates: Vec3,
}

impl Phase {
    /// A phase of `duration` s with body velocity `velocity` (m/s) and body rates `rates`
    /// (rad/s).
    pub fn new(duration: f64, velocity: Vec3, rates: Vec3) -> Self {
        Self { duration, velocity, rates }
    }

    /// A straight run at `speed` (m/s) along the body x axis for `duration` s.
    pub fn straight(duration: f64, speed: f64) -> Self {
        Self::new(duration, Vec3::new(speed, 0.0, 0.0), Vec3::zeros())
    }

    /// A run at angle of attack `alpha_deg` and drift `drift_deg` (deg, as
    /// [`super::SteadyMotion::angle_of_attack`]) at `speed` for `duration` s: the body velocity of
    /// that motion, no rates; the blend into it pitches the body (module docs).
    pub fn angle_of_attack(duration: f64, speed: f64, alpha_deg: f64, drift_deg: f64) -> Result<Self, MotionError> {
        let m = super::SteadyMotion::angle_of_attack(speed, alpha_deg, drift_deg)?;
        Ok(Self::new(duration, m.body_velocity(), Vec3::zeros()))
    }

    /// The steady turn `turn` held for `duration` s.
    pub fn turn(duration: f64, turn: &Turn) -> Self {
        Self::new(duration, turn.body_velocity(), turn.body_rates())
    }
}

/// Options of a precomputed manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseOptions {
    /// Time over which each phase blends into the next, s (≥ 0, default
    /// [`DEFAULT_BLEND_TIME`]). 0 switches abruptly (the rates jump; the pose stays continuous).
    pub blend_time: f64,
    /// Largest step of the precomputed grid, s (> 0, default [`DEFAULT_GRID_STEP`]).
    pub grid_step: f64,
}

impl Default for PhaseOptions {
    fn default() -> Self {
        Self { blend_time: DEFAULT_BLEND_TIME, grid_step: DEFAULT_GRID_STEP }
    }
}

/// A manoeuvre built from [`Phase`]s (`motion.type = "phases"`).
#[derive(Debug, Clone, PartialEq)]
pub struct PhasedMotion {
    phases: Vec<Phase>,
    starts: Vec<f64>,
    blend_time: f64,
    track: KnotTrack,
}

impl PhasedMotion {
    /// The manoeuvre of `phases`, precomputed from t = 0 to `end_time` (s) with the default
    /// options.
    pub fn new(phases: Vec<Phase>, end_time: f64) -> Result<Self, MotionError> {
        Self::with_options(phases, end_time, PhaseOptions::default())
    }

    /// The manoeuvre of `phases`, precomputed from t = 0 to `end_time` (s) with `options`.
    pub fn with_options(phases: Vec<Phase>, end_time: f64, options: PhaseOptions) -> Result<Self, MotionError> {
        if phases.is_empty() {
            return Err(MotionError::NoPhases);
        }
        let end_time = positive("end time (s)", end_time)?;
        let grid_step = positive("grid step (s)", options.grid_step)?;
        let blend_time = finite("blend time (s)", options.blend_time)?;
        if blend_time < 0.0 {
            return Err(MotionError::OutOfRange { parameter: "blend time (s)", value: blend_time, rule: "must not be negative" });
        }
        let mut starts = Vec::with_capacity(phases.len());
        let mut t = 0.0;
        for (k, phase) in phases.iter().enumerate() {
            positive("phase duration (s)", phase.duration)?;
            for x in phase.velocity.iter().chain(phase.rates.iter()) {
                finite("phase velocity (m/s) or rate (rad/s)", *x)?;
            }
            if k > 0 && blend_time > phase.duration {
                return Err(MotionError::BlendLongerThanPhase { phase: k, blend_time, duration: phase.duration });
            }
            starts.push(t);
            t += phase.duration;
        }
        // Breakpoints: each phase start, each blend end, and the end time.
        let mut breakpoints = vec![0.0];
        for &s in &starts[1..] {
            breakpoints.extend([s, s + blend_time]);
        }
        breakpoints.retain(|&b| b < end_time);
        breakpoints.push(end_time);
        breakpoints.dedup();
        let track = {
            let schedule = Schedule { phases: &phases, starts: &starts, blend_time };
            integrate(|t| schedule.at(t), &breakpoints, grid_step)?
        };
        Ok(Self { phases, starts, blend_time, track })
    }

    /// The phases.
    pub fn phases(&self) -> &[Phase] {
        &self.phases
    }

    /// Body velocity (m/s) and body rates (rad/s) prescribed at time `t` (s).
    pub fn body_velocity_and_rates(&self, t: f64) -> (Vec3, Vec3) {
        Schedule { phases: &self.phases, starts: &self.starts, blend_time: self.blend_time }.at(t)
    }

    /// Times covered by the precomputed grid, s.
    pub fn span(&self) -> (f64, f64) {
        self.track.span()
    }
}

fn positive(parameter: &'static str, value: f64) -> Result<f64, MotionError> {
    let value = finite(parameter, value)?;
    if value <= 0.0 {
        return Err(MotionError::OutOfRange { parameter, value, rule: "must be positive" });
    }
    Ok(value)
}

struct Schedule<'a> {
    phases: &'a [Phase],
    starts: &'a [f64],
    blend_time: f64,
}

impl Schedule<'_> {
    fn at(&self, t: f64) -> (Vec3, Vec3) {
        let k = self.starts.partition_point(|&s| s <= t).max(1) - 1;
        let phase = &self.phases[k];
        let into = t - self.starts[k];
        if k == 0 || into >= self.blend_time {
            return (phase.velocity, phase.rates);
        }
        let before = &self.phases[k - 1];
        let s = into / self.blend_time;
        let w = smoothstep(s);
        let velocity = before.velocity.lerp(&phase.velocity, w);
        // The body turns with its velocity's direction in body axes, so that the path keeps
        // its direction through the blend (a change of incidence or drift pitches or yaws the
        // body, it does not bend the path): ω_align = (dV_b/dt × V_b)/|V_b|².
        let dv = (phase.velocity - before.velocity) * (6.0 * s * (1.0 - s) / self.blend_time);
        let v2 = velocity.norm_squared();
        let align = if v2 > 0.0 { dv.cross(&velocity) / v2 } else { Vec3::zeros() };
        (velocity, before.rates.lerp(&phase.rates, w) + align)
    }
}

impl Motion for PhasedMotion {
    fn pose(&self, t: f64) -> Pose {
        self.track.pose(t)
    }

    fn is_steady(&self) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_phases_are_errors() {
        assert_eq!(PhasedMotion::new(vec![], 10.0), Err(MotionError::NoPhases));
        assert!(PhasedMotion::new(vec![Phase::straight(-1.0, 4.0)], 10.0).is_err());
        assert!(PhasedMotion::new(vec![Phase::straight(10.0, 4.0), Phase::straight(1.0, 2.0)], 20.0).is_err());
        assert!(PhasedMotion::new(vec![Phase::straight(10.0, f64::NAN)], 20.0).is_err());
        assert!(PhasedMotion::new(vec![Phase::straight(10.0, 4.0)], 0.0).is_err());
    }

    #[test]
    fn blend_is_smooth_and_complete() {
        let m = PhasedMotion::new(vec![Phase::straight(10.0, 4.0), Phase::straight(10.0, 2.0)], 30.0).unwrap();
        assert_eq!(m.body_velocity_and_rates(9.999).0.x, 4.0);
        assert!((m.body_velocity_and_rates(11.0).0.x - 3.0).abs() < 1e-12);
        assert_eq!(m.body_velocity_and_rates(12.0).0.x, 2.0);
        assert_eq!(m.body_velocity_and_rates(100.0).0.x, 2.0);
        // Distance: 40 m, then the blend (mean speed 3 m/s over 2 s), then 2 m/s.
        let p = m.pose(20.0).position;
        assert!((p.x - (40.0 + 6.0 + 16.0)).abs() < 1e-9, "{}", p.x);
    }

    #[test]
    fn a_blend_into_incidence_pitches_the_body_and_keeps_the_path() {
        let speed = 4.0;
        let aoa = Phase::angle_of_attack(20.0, speed, 6.0, 0.0).unwrap();
        let m = PhasedMotion::new(vec![Phase::straight(10.0, speed), aoa], 40.0).unwrap();
        let steady = crate::kinematics::SteadyMotion::angle_of_attack(speed, 6.0, 0.0).unwrap();
        let p = m.pose(20.0);
        let off = (p.rotation.matrix() - steady.rotation().matrix()).norm();
        assert!(off < 1e-6, "attitude off by {off}");
        assert!((p.velocity - Vec3::new(speed, 0.0, 0.0)).norm() < 1e-6, "{}", p.velocity);
        // The path stayed level through the blend (the speed dips by O(α²) on the chord).
        assert!(p.position.z.abs() < 1e-6 && p.position.y.abs() < 1e-9, "{}", p.position);
    }
}
