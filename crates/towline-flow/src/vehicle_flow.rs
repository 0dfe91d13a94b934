//! The flow that follows the vehicle through a manoeuvre (docs/theory.md, "The flow follows the
//! vehicle's state").
//!
//! At time t the fluid velocity at a point x of frame E is the undisturbed water — at rest in E,
//! plus the uniform current `c` fixed in E — plus the vehicle's disturbance *for its state at t*:
//!
//! `u_E(x, t) = c + R_ES(t) d(x_b, t)`,   `x_b = R_ES(t)ᵀ (x − P(t))`,
//!
//! where a disturbance field is a body-frame flow minus the onset it was computed for,
//! `d_k(x_b) = u_rel,k(x_b) − (−V_k − Ω_k × x_b)`. Written this way the far water is exactly at
//! rest in E (plus `c`) in any manoeuvre: nothing of a field's onset survives when the state
//! changes. (A field frozen at the state of t = 0 and carried as `R u_rel + V + ω × r` makes the
//! water far away turn with the vehicle as soon as the state changes.)
//!
//! A manoeuvre passes through several states. [`DisturbanceTrack`] holds one field per distinct
//! state and, for each time, the one or two that act with their weights:
//!
//! - [`Blend::Hold`]: one field between two anchors of the same state;
//! - [`Blend::Smoothstep`]: a phase transition, `d = (1 − S) d_a + S d_b` with
//!   `S(s) = 3s² − 2s³` of the time through the transition — the very blend the kinematics
//!   apply to the body velocities and rates (towline_vehicle::kinematics::phases);
//! - [`Blend::Projection`]: between two sampled states of a continuously varying state (a turn
//!   in a current, a table), the weight is the projection of the present state on the segment
//!   between them, so a disturbance that is linear in the state (the potential flow is, exactly)
//!   is reproduced wherever the state lies on the segment;
//! - [`Blend::Linear`]: linear in time (a time series of CFD results).

use crate::body_frame::BodyField;
use std::sync::Arc;
use towline_core::flow::FlowField;
use towline_core::kinematics::{Motion, Pose};
use towline_core::onset::Onset;
use towline_core::Vec3;
use towline_vehicle::kinematics::smoothstep;

/// A body-frame flow and the vehicle state it was computed for.
#[derive(Clone)]
pub struct StateField {
    /// The flow relative to the body, body frame, m/s.
    pub field: Arc<dyn BodyField>,
    /// The vehicle's velocity and rotation relative to the water for which `field` holds.
    pub onset: Onset,
}

impl StateField {
    /// The disturbance at body-frame point `p`: the field minus its onset, m/s.
    #[inline]
    pub fn disturbance(&self, p: &Vec3) -> Vec3 {
        self.field.relative_velocity(p) - self.onset.at(p)
    }
}

/// A vehicle state as a vector for interpolation: body velocity relative to the water (m/s)
/// and body rates times the hull length (m/s), `[u, v, w, pL, qL, rL]`.
pub type StateVector = [f64; 6];

/// The state vector of a vehicle moving at body velocity `velocity` (m/s, relative to the
/// water) and body rates `rates` (rad/s), rates scaled by `length` (m).
pub fn state_vector(velocity: &Vec3, rates: &Vec3, length: f64) -> StateVector {
    [velocity.x, velocity.y, velocity.z, rates.x * length, rates.y * length, rates.z * length]
}

/// How the disturbance passes from one anchor to the next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Blend {
    /// The anchors share a field: it acts alone.
    Hold,
    /// `S(s) = 3s² − 2s³` of the time between the anchors (a phase transition).
    Smoothstep,
    /// The projection of the present state on the segment between the anchors' states,
    /// clamped to [0, 1]; linear in time where the anchors' states coincide.
    Projection,
    /// Linear in time.
    Linear,
}

/// A point of the track: from `time` on, the state `state` with field `field`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    /// Time, s.
    pub time: f64,
    /// The vehicle's state there.
    pub state: StateVector,
    /// Index into the track's fields.
    pub field: usize,
}

/// Errors in building a track.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackError {
    /// No anchors, or the blends do not fit between them.
    #[error("a disturbance track needs at least one anchor and one blend between each two")]
    Shape,
    /// Anchor times must increase.
    #[error("anchor times must increase; anchor {index} is at {time} s")]
    Order {
        /// The anchor.
        index: usize,
        /// Its time, s.
        time: f64,
    },
    /// An anchor names a field the track does not have.
    #[error("anchor {index} names field {field}, but there are {fields}")]
    Field {
        /// The anchor.
        index: usize,
        /// The field it names.
        field: usize,
        /// How many fields there are.
        fields: usize,
    },
}

/// The vehicle's disturbance over a manoeuvre: fields at anchor states and the rule between
/// each two anchors (module docs). Before the first anchor the first field acts, after the last
/// the last.
#[derive(Clone)]
pub struct DisturbanceTrack {
    fields: Vec<StateField>,
    anchors: Vec<Anchor>,
    blends: Vec<Blend>,
    length: f64,
}

/// The fields acting at one time: `(a, b, λ)` gives `(1 − λ) d_a + λ d_b`.
pub type Weights = (usize, usize, f64);

impl DisturbanceTrack {
    /// One field for all time.
    pub fn steady(field: StateField) -> Self {
        Self { fields: vec![field], anchors: vec![Anchor { time: 0.0, state: [0.0; 6], field: 0 }], blends: Vec::new(), length: 1.0 }
    }

    /// A track from its fields, anchors and the blends between consecutive anchors
    /// (`blends.len() + 1 == anchors.len()`); `length` (m) scales the rates in the states.
    pub fn new(fields: Vec<StateField>, anchors: Vec<Anchor>, blends: Vec<Blend>, length: f64) -> Result<Self, TrackError> {
        if anchors.is_empty() || blends.len() + 1 != anchors.len() {
            return Err(TrackError::Shape);
        }
        for (k, a) in anchors.iter().enumerate() {
            if a.field >= fields.len() {
                return Err(TrackError::Field { index: k, field: a.field, fields: fields.len() });
            }
            if k > 0 && a.time.partial_cmp(&anchors[k - 1].time) != Some(std::cmp::Ordering::Greater) {
                return Err(TrackError::Order { index: k, time: a.time });
            }
        }
        Ok(Self { fields, anchors, blends, length })
    }

    /// The fields.
    pub fn fields(&self) -> &[StateField] {
        &self.fields
    }

    /// The anchors.
    pub fn anchors(&self) -> &[Anchor] {
        &self.anchors
    }

    /// The fields acting at time `t` when the vehicle's state is `state`.
    pub fn weights(&self, t: f64, state: &StateVector) -> Weights {
        let a = &self.anchors;
        let k = a.partition_point(|x| x.time <= t);
        if k == 0 {
            return (a[0].field, a[0].field, 0.0);
        }
        if k == a.len() {
            let f = a[k - 1].field;
            return (f, f, 0.0);
        }
        let (p, q) = (&a[k - 1], &a[k]);
        let s = ((t - p.time) / (q.time - p.time)).clamp(0.0, 1.0);
        let lambda = match self.blends[k - 1] {
            Blend::Hold => 0.0,
            Blend::Smoothstep => smoothstep(s),
            Blend::Linear => s,
            Blend::Projection => {
                let (mut num, mut den) = (0.0, 0.0);
                for i in 0..6 {
                    let d = q.state[i] - p.state[i];
                    num += (state[i] - p.state[i]) * d;
                    den += d * d;
                }
                if den > 0.0 {
                    (num / den).clamp(0.0, 1.0)
                } else {
                    s
                }
            }
        };
        (p.field, q.field, lambda)
    }

    /// The disturbance (body frame, m/s) at body-frame point `p` for weights `w`.
    #[inline]
    pub fn disturbance(&self, w: &Weights, p: &Vec3) -> Vec3 {
        let (a, b, lambda) = *w;
        if a == b || lambda == 0.0 {
            self.fields[a].disturbance(p)
        } else if lambda == 1.0 {
            self.fields[b].disturbance(p)
        } else {
            self.fields[a].disturbance(p) * (1.0 - lambda) + self.fields[b].disturbance(p) * lambda
        }
    }

    /// The propeller's part of the disturbance (body frame, m/s) at `p` for weights `w`.
    pub fn propeller(&self, w: &Weights, p: &Vec3) -> Vec3 {
        let (a, b, lambda) = *w;
        let pa = self.fields[a].field.propeller_velocity(p);
        if a == b || lambda == 0.0 {
            pa
        } else {
            pa * (1.0 - lambda) + self.fields[b].field.propeller_velocity(p) * lambda
        }
    }

    /// The state vector of a pose relative to water moving at `current` (frame E).
    pub fn state_of(&self, pose: &Pose, current: &Vec3) -> StateVector {
        let inv = pose.rotation.inverse();
        state_vector(&(inv * (pose.velocity - current)), &(inv * pose.angular_velocity), self.length)
    }
}

/// The fluid velocity in frame E around a vehicle following `motion` in water moving at
/// `current`, with the vehicle's disturbance from `track` (module docs).
pub struct VehicleFlow {
    /// The vehicle's motion.
    pub motion: Arc<dyn Motion>,
    /// The undisturbed water velocity, frame E, m/s (a uniform current).
    pub current: Vec3,
    /// The disturbance fields over the manoeuvre.
    pub track: DisturbanceTrack,
}

impl VehicleFlow {
    /// The disturbance (body frame) at body-frame point `p` at time `t`.
    pub fn disturbance_at(&self, t: f64, p: &Vec3) -> Vec3 {
        let pose = self.motion.pose(t);
        let w = self.track.weights(t, &self.track.state_of(&pose, &self.current));
        self.track.disturbance(&w, p)
    }
}

impl FlowField for VehicleFlow {
    fn free_stream(&self, _t: f64) -> Option<Vec3> {
        Some(self.current)
    }

    fn velocities(&self, t: f64, points: &[Vec3], out: &mut [Vec3]) {
        let pose = self.motion.pose(t);
        let w = self.track.weights(t, &self.track.state_of(&pose, &self.current));
        let inv = pose.rotation.inverse();
        for (x, o) in points.iter().zip(out.iter_mut()) {
            let d = self.track.disturbance(&w, &(inv * (x - pose.position)));
            *o = self.current + pose.rotation * d;
        }
    }

    fn propeller_velocities(&self, t: f64, points: &[Vec3], out: &mut [Vec3]) {
        let pose = self.motion.pose(t);
        let w = self.track.weights(t, &self.track.state_of(&pose, &self.current));
        let inv = pose.rotation.inverse();
        for (x, o) in points.iter().zip(out.iter_mut()) {
            *o = pose.rotation * self.track.propeller(&w, &(inv * (x - pose.position)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use towline_core::kinematics::StraightMotion;

    /// Potential flow about a sphere of radius a at the origin for onset `o`: a linear
    /// disturbance in the state (the doublet), so interpolation between states is exact.
    struct Sphere {
        a: f64,
        onset: Onset,
    }

    impl BodyField for Sphere {
        fn relative_velocity(&self, p: &Vec3) -> Vec3 {
            let u = self.onset.at(&Vec3::zeros());
            let r2 = p.norm_squared();
            let a3 = self.a.powi(3);
            // Doublet of strength a³/2 aligned with u.
            u + (u * r2 - 3.0 * p * p.dot(&u)) * (0.5 * a3 / (r2 * r2 * r2.sqrt()))
        }
    }

    fn sphere(v: Vec3) -> StateField {
        let onset = Onset::new(v, Vec3::zeros());
        StateField { field: Arc::new(Sphere { a: 0.5, onset }), onset }
    }

    #[test]
    fn the_far_water_of_a_steady_track_is_at_rest_and_the_wall_is_impermeable() {
        let flow = VehicleFlow {
            motion: Arc::new(StraightMotion { speed: 4.0 }),
            current: Vec3::zeros(),
            track: DisturbanceTrack::steady(sphere(Vec3::new(4.0, 0.0, 0.0))),
        };
        let mut out = [Vec3::zeros(); 2];
        flow.velocities(3.0, &[Vec3::new(12.0 + 30.0, 0.0, 0.0), Vec3::new(12.0, 0.5, 0.0)], &mut out);
        assert!(out[0].norm() < 1e-4, "{}", out[0]);
        // On the sphere's side the fluid moves with 1.5 U relative to the body: −2 m/s in E.
        assert!((out[1] - Vec3::new(-2.0, 0.0, 0.0)).norm() < 1e-9, "{}", out[1]);
    }

    #[test]
    fn projection_blend_reproduces_a_linear_disturbance_between_states() {
        let (s0, s1) = (Vec3::new(4.0, 0.0, 0.0), Vec3::new(2.0, 1.0, 0.0));
        let anchors = vec![
            Anchor { time: 0.0, state: state_vector(&s0, &Vec3::zeros(), 1.0), field: 0 },
            Anchor { time: 10.0, state: state_vector(&s1, &Vec3::zeros(), 1.0), field: 1 },
        ];
        let track = DisturbanceTrack::new(vec![sphere(s0), sphere(s1)], anchors, vec![Blend::Projection], 1.0).unwrap();
        let mid = s0 * 0.3 + s1 * 0.7;
        let w = track.weights(2.0, &state_vector(&mid, &Vec3::zeros(), 1.0));
        assert!((w.2 - 0.7).abs() < 1e-12, "{w:?}");
        let p = Vec3::new(0.3, 0.6, -0.2);
        let direct = sphere(mid).disturbance(&p);
        assert!((track.disturbance(&w, &p) - direct).norm() < 1e-12);
    }

    #[test]
    fn smoothstep_blend_is_the_kinematics_blend_and_ends_hold() {
        let s = [Vec3::new(4.0, 0.0, 0.0), Vec3::new(3.0, 0.0, 0.0)];
        let anchors = vec![
            Anchor { time: 10.0, state: state_vector(&s[0], &Vec3::zeros(), 1.0), field: 0 },
            Anchor { time: 12.0, state: state_vector(&s[1], &Vec3::zeros(), 1.0), field: 1 },
        ];
        let track = DisturbanceTrack::new(vec![sphere(s[0]), sphere(s[1])], anchors, vec![Blend::Smoothstep], 1.0).unwrap();
        let z = [0.0; 6];
        assert_eq!(track.weights(5.0, &z), (0, 0, 0.0));
        assert_eq!(track.weights(11.0, &z), (0, 1, 0.5));
        let w = track.weights(10.5, &z).2;
        assert!((w - (3.0 * 0.0625 - 2.0 * 0.015625)).abs() < 1e-12, "{w}");
        assert_eq!(track.weights(20.0, &z), (1, 1, 0.0));
        assert!(DisturbanceTrack::new(vec![sphere(s[0])], vec![], vec![], 1.0).is_err());
    }
}
