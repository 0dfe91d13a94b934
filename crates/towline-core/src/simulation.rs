//! Running a system forward in time: fixed steps, output sampling, divergence checks and the
//! steady-state test. No I/O: the caller receives each output frame through a callback.

use crate::cable::CableState;
use crate::error::TowlineError;
use crate::integrate::{DivergenceLimits, Integrator, StepControl, StepInfo};
use crate::system::{CableSystem, Workspace};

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
    /// Attempts rejected by the error control (adaptive steps).
    pub rejected_steps: usize,
    /// Smallest step taken, s (0 before the first step).
    pub smallest_step: f64,
    /// Largest step taken, s.
    pub largest_step: f64,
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
    run_controlled(system, state, integrator, params, &StepControl::Fixed(params.time_step), on_output, report)
}

/// Advances `state` for `params.duration` seconds with steps chosen by `control`: fixed steps
/// (`params.time_step` is ignored for [`StepControl::Adaptive`]), or the integrator's error
/// control, every step ending on the output times. Totals go to `report` whatever happens.
pub fn run_controlled(
    system: &CableSystem,
    state: &mut CableState,
    integrator: &mut dyn Integrator,
    params: &RunParameters,
    control: &StepControl,
    on_output: &mut dyn FnMut(&CableState, &RunReport) -> bool,
    report: &mut RunReport,
) -> Result<(), TowlineError> {
    run_stepping(system, state, integrator, params, control, &mut |_, _| {}, on_output, report)
}

/// [`run_controlled`], calling `on_step` after every accepted step with the new state and, where
/// the integrator has it at no cost, a workspace evaluated there ([`Integrator::evaluated`]; e.g.
/// to integrate an energy budget, `crate::energy_budget`).
#[allow(clippy::too_many_arguments)]
pub fn run_stepping(
    system: &CableSystem,
    state: &mut CableState,
    integrator: &mut dyn Integrator,
    params: &RunParameters,
    control: &StepControl,
    on_step: &mut dyn FnMut(&CableState, Option<&Workspace>),
    on_output: &mut dyn FnMut(&CableState, &RunReport) -> bool,
    report: &mut RunReport,
) -> Result<(), TowlineError> {
    let t_start = state.time;
    let t_end = t_start + params.duration;
    let l0 = system.cable.segment_length;
    let mut last_good = state.clone();
    if !on_output(state, report) {
        return Ok(());
    }
    let mut k_output = 1usize;
    let output_time = |k: usize| (t_start + k as f64 * params.output_interval).min(t_end);
    let (mut h, fixed) = match control {
        StepControl::Fixed(dt) => (*dt, true),
        StepControl::Adaptive(a) => (a.initial_step.min(a.max_step), false),
    };
    // Times closer than this are the same (round-off of sums of many steps).
    let eps = 1e-6 * h.min(params.output_interval);
    let total_fixed = if fixed { (params.duration / h - 1e-9).ceil().max(0.0) as usize } else { 0 };
    let mut k = 0usize;
    while state.time < t_end - eps {
        let target = output_time(k_output);
        let step = if fixed {
            if k + 1 == total_fixed {
                t_end - state.time
            } else {
                h
            }
        } else {
            h.min(target - state.time)
        };
        last_good.copy_from(state);
        let result = match control {
            StepControl::Fixed(_) => integrator.step(system, state, step),
            StepControl::Adaptive(a) => integrator.step_adaptive(system, state, step, a),
        };
        let info: StepInfo = match result {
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
        on_step(state, integrator.evaluated());
        k += 1;
        report.steps += 1;
        report.newton_iterations += info.iterations;
        report.halved_steps += usize::from(info.halvings > 0);
        report.rejected_steps += info.rejected;
        report.max_residual = report.max_residual.max(info.residual);
        report.smallest_step = if report.smallest_step == 0.0 { info.dt } else { report.smallest_step.min(info.dt) };
        report.largest_step = report.largest_step.max(info.dt);
        if !fixed {
            // A step shortened to land on an output time does not shrink the proposal.
            h = if info.dt == step && step < h { info.next.max(h) } else { info.next };
        }
        let last = state.time >= t_end - eps || (fixed && k == total_fixed);
        if last || state.time >= target - eps {
            while output_time(k_output) <= state.time + eps && output_time(k_output) < t_end {
                k_output += 1;
            }
            if !on_output(state, report) || last {
                break;
            }
        }
    }
    Ok(())
}
