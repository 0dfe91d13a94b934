//! The scenario's manoeuvre: the vehicle's prescribed motion, and the stretches of it in which
//! one state is commanded (the flow needs a field for each state; docs/theory.md).

use crate::error::{AppError, Result};
use std::sync::Arc;
use towline_core::kinematics::{FixedMotion, Motion, StraightMotion};
use towline_io::scenario::{MotionKind, PhaseFlow, PhaseKind, Scenario, TurnSpec};
use towline_vehicle::kinematics::{MotionError, Phase, PhaseOptions, PhasedMotion, SteadyMotion, TableMotion, Turn};

/// A stretch of the manoeuvre with one commanded state: one phase, or all of a steady motion
/// or table. Over `[start, hold_from)` the state blends in from the previous stretch's.
#[derive(Debug, Clone, PartialEq)]
pub struct Stretch {
    /// When it starts, s.
    pub start: f64,
    /// When its own state is reached (the end of the blend), s.
    pub hold_from: f64,
    /// When it ends, s (the next stretch's start, or the end of the run).
    pub end: f64,
    /// Rudder deflection, rad.
    pub rudder: f64,
    /// The stretch's own imported field (`[[vehicle.motion.phases]]` `flow`), if any.
    pub flow: Option<PhaseFlow>,
}

/// The vehicle's motion and its stretches.
#[derive(Clone)]
pub struct Manoeuvre {
    /// The prescribed motion.
    pub motion: Arc<dyn Motion>,
    /// The stretches, in time order, covering the run.
    pub stretches: Vec<Stretch>,
}

fn turn(speed: f64, spec: &TurnSpec) -> std::result::Result<Turn, MotionError> {
    match *spec {
        TurnSpec::YawRate { yaw_rate_deg_s, drift_deg } => Turn::new(speed, yaw_rate_deg_s.to_radians(), drift_deg),
        TurnSpec::Radius { radius, drift_deg } => Turn::from_radius(speed, radius, drift_deg),
        TurnSpec::Rudder { rudder_deg } => Turn::from_rudder(speed, rudder_deg),
    }
}

fn rudder(spec: Option<&TurnSpec>) -> f64 {
    match spec {
        Some(TurnSpec::Rudder { rudder_deg }) => rudder_deg.to_radians(),
        _ => 0.0,
    }
}

/// The end of the time a run can reach, s (its duration and a margin).
pub fn horizon(s: &Scenario) -> f64 {
    s.simulation.duration + 1.0
}

impl Manoeuvre {
    /// The manoeuvre of scenario `s`; parameter errors are bad input naming `vehicle.motion`.
    pub fn of(s: &Scenario) -> Result<Self> {
        let speed = s.vehicle.speed;
        let end = horizon(s);
        let bad =
            |e: &dyn std::fmt::Display| AppError::from(s.invalid("vehicle.motion", format!("type = \"{}\"", s.vehicle.motion.name()), e));
        let whole = |rudder: f64| vec![Stretch { start: 0.0, hold_from: 0.0, end, rudder, flow: None }];
        Ok(match &s.vehicle.motion {
            MotionKind::Fixed => Self { motion: Arc::new(FixedMotion), stretches: whole(0.0) },
            MotionKind::Straight => Self { motion: Arc::new(StraightMotion { speed }), stretches: whole(0.0) },
            MotionKind::AngleOfAttack { alpha_deg, drift_deg } => Self {
                motion: Arc::new(SteadyMotion::angle_of_attack(speed, *alpha_deg, *drift_deg).map_err(|e| bad(&e))?),
                stretches: whole(0.0),
            },
            MotionKind::Turn(spec) => {
                Self { motion: Arc::new(turn(speed, spec).map_err(|e| bad(&e))?), stretches: whole(rudder(Some(spec))) }
            }
            MotionKind::Phases { blend_time, phases } => {
                let mut list = Vec::with_capacity(phases.len());
                let mut stretches = Vec::with_capacity(phases.len());
                let mut t = 0.0;
                for (k, p) in phases.iter().enumerate() {
                    list.push(match &p.kind {
                        PhaseKind::Straight => Phase::straight(p.duration, speed),
                        PhaseKind::Turn(spec) => Phase::turn(p.duration, &turn(speed, spec).map_err(|e| bad(&e))?),
                        PhaseKind::AngleOfAttack { alpha_deg, drift_deg } => {
                            Phase::angle_of_attack(p.duration, speed, *alpha_deg, *drift_deg).map_err(|e| bad(&e))?
                        }
                    });
                    let hold_from = if k == 0 { t } else { t + blend_time };
                    let stop = if k + 1 == phases.len() { end.max(t + p.duration) } else { t + p.duration };
                    let spec = match &p.kind {
                        PhaseKind::Turn(spec) => Some(spec),
                        _ => None,
                    };
                    stretches.push(Stretch { start: t, hold_from, end: stop, rudder: rudder(spec), flow: p.flow.clone() });
                    t += p.duration;
                }
                let options = PhaseOptions { blend_time: *blend_time, ..PhaseOptions::default() };
                Self { motion: Arc::new(PhasedMotion::with_options(list, end, options).map_err(|e| bad(&e))?), stretches }
            }
            MotionKind::Table { path } => {
                let table = TableMotion::from_path(path)
                    .map_err(|e| AppError::from(s.invalid("vehicle.motion.path", format!("\"{}\"", path.display()), e)))?;
                Self { motion: Arc::new(table), stretches: whole(0.0) }
            }
        })
    }
}
