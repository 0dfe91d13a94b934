//! Running a system forward in time: fixed steps, output sampling, divergence checks and the
//! steady-state test. No I/O: the caller receives each output frame through a callback.

use crate::cable::CableState;
use crate::error::TowlineError;
use crate::integrate::{DivergenceLimits, Integrator, StepInfo};
use crate::system::CableSystem;

/// Parameters of a time-domain run (docs/scenario.md `[simulation]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunParameters {
    /// Simulated duration, s.
    pub duration: f64,
    /// Time step, s.
    pub time_step: f64,
    /// Interval between output frames, s (a frame is also written at t = 0 and at the end).
    pub output_interval: f64,
    /// Divergence bounds.
    pub limits: DivergenceLimits,
}

/// Totals of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunReport {
    /// Steps taken.
    pub steps: usize,
    /// Newton iterations in all (implicit only).
    pub newton_iterations: usize,
    /// Steps that had to be halved.
    pub halved_steps: usize,
    /// Largest Newton residual left in any step, N.
    pub max_residual: f64,
}

/// Whether the cable is at rest in the frame moving with the tow point: every node's speed
/// relative to a point rigidly attached to the vehicle is below `tolerance` m/s.
pub fn is_steady(system: &CableSystem, state: &CableState, tolerance: f64) -> bool {
    let pose = system.motion.pose(state.time);
    state.positions.iter().zip(&state.velocities).all(|(x, v)| {
        let rigid = pose.velocity + pose.angular_velocity.cross(&(x - pose.position));
        (v - rigid).norm() < tolerance
    })
}

/// Advances `state` for `params.duration` seconds. `on_output(state, report)` is called at
/// t = 0, at every output time and at the end; returning `false` from it stops the run early.
/// On divergence the state is left at the last good step and the error says when, where and
/// what.
pub fn run(
    system: &CableSystem,
    state: &mut CableState,
    integrator: &mut dyn Integrator,
    params: &RunParameters,
    on_output: &mut dyn FnMut(&CableState, &RunReport) -> bool,
) -> Result<RunReport, TowlineError> {
    let mut report = RunReport::default();
    run_counting(system, state, integrator, params, on_output, &mut report).map(|()| report)
}

/// [`run`], with the totals kept in `report` whatever happens: a run that diverges still says
/// how many steps and Newton iterations it took.
pub fn run_counting(
    system: &CableSystem,
    state: &mut CableState,
    integrator: &mut dyn Integrator,
    params: &RunParameters,
    on_output: &mut dyn FnMut(&CableState, &RunReport) -> bool,
    report: &mut RunReport,
) -> Result<(), TowlineError> {
    let t_start = state.time;
    let t_end = t_start + params.duration;
    let dt = params.time_step;
    let total_steps = (params.duration / dt - 1e-9).ceil().max(0.0) as usize;
    let l0 = system.cable.segment_length;
    let mut last_good = state.clone();
    if !on_output(state, report) {
        return Ok(());
    }
    let mut next_output = t_start + params.output_interval;
    for k in 0..total_steps {
        let h = if k + 1 == total_steps { t_end - state.time } else { dt };
        last_good.copy_from(state);
        let info: StepInfo = match integrator.step(system, state, h) {
            Ok(info) => info,
            Err(e) => {
                state.copy_from(&last_good);
                return Err(e);
            }
        };
        if let Err(e) = params.limits.check(state, l0) {
            state.copy_from(&last_good);
            return Err(e);
        }
        report.steps += 1;
        report.newton_iterations += info.iterations;
        report.halved_steps += usize::from(info.halvings > 0);
        report.max_residual = report.max_residual.max(info.residual);
        let last = k + 1 == total_steps;
        if last || state.time >= next_output - 1e-9 * dt {
            while next_output <= state.time + 1e-9 * dt {
                next_output += params.output_interval;
            }
            if !on_output(state, report) {
                break;
            }
        }
    }
    Ok(())
}
