//! Finding the steady shape robustly (docs/theory.md "Static solver"): Newton from the physical
//! seed, then from other physical seeds, then continuation in the weight, then pseudo-time
//! relaxation (the time integration itself, heavily damped, until the cable is at rest in the
//! vehicle's frame) polished by Newton. Any steady case a time integration reaches is found, and
//! the report says which way.

use super::seed;
use super::steady::{solve_steady, SteadyParameters, SteadyReport};
use crate::cable::CableState;
use crate::environment::Environment;
use crate::error::TowlineError;
use crate::integrate::{AdaptiveParameters, GeneralizedAlpha, GeneralizedAlphaParameters, StepControl};
use crate::simulation::{is_steady, run_controlled, RunParameters, RunReport};
use crate::system::CableSystem;
use crate::Vec3;

/// How the equilibrium was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Newton from the seed given.
    Newton,
    /// Newton from another physical seed (`"stream"`, `"catenary"`).
    Seed(&'static str),
    /// Newton through a sequence of solves with the weight ramped up in this many stages.
    Continuation {
        /// Stages solved.
        stages: usize,
    },
    /// The damped time integration until rest, then Newton.
    Relaxation {
        /// Simulated time it took, s.
        time: f64,
        /// Steps it took.
        steps: usize,
    },
}

/// What [`find_equilibrium`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumReport {
    /// The last Newton solve's report (its residual, iterations, convergence).
    pub newton: SteadyReport,
    /// Newton iterations in all the attempts.
    pub iterations: usize,
    /// How it was found.
    pub method: Method,
}

/// Parameters of [`find_equilibrium`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumParameters {
    /// The Newton solves'.
    pub newton: SteadyParameters,
    /// The longest pseudo-time relaxation, s. Default 3600.
    pub max_relaxation: f64,
    /// Node speed relative to the vehicle below which the relaxation counts as at rest, m/s.
    /// Default 1e-4.
    pub rest_speed: f64,
    /// The most steps of the relaxation. Default 20 000.
    pub max_relaxation_steps: usize,
}

impl Default for EquilibriumParameters {
    fn default() -> Self {
        Self { newton: SteadyParameters::default(), max_relaxation: 3600.0, rest_speed: 1e-4, max_relaxation_steps: 20_000 }
    }
}

/// Solves for the steady shape at `state.time`, in place, starting from `state` (a seed): the
/// strategies of the module docs in turn. On failure the state is the best one reached.
pub fn find_equilibrium(
    system: &CableSystem,
    state: &mut CableState,
    params: EquilibriumParameters,
) -> Result<EquilibriumReport, TowlineError> {
    let start = state.clone();
    let mut iterations = 0;
    let mut best: Option<(f64, CableState)> = None;
    let mut attempt = |sys: &CableSystem, s: &mut CableState, iterations: &mut usize| -> Option<SteadyReport> {
        match solve_steady(sys, s, params.newton) {
            Ok(r) => {
                *iterations += r.iterations;
                Some(r)
            }
            Err(TowlineError::StaticNotConverged { iterations: it, residual }) => {
                *iterations += it;
                if residual.is_finite() && best.as_ref().is_none_or(|b| residual < b.0) {
                    best = Some((residual, s.clone()));
                }
                None
            }
            Err(_) => None,
        }
    };
    let done = |newton: SteadyReport, iterations: usize, method: Method| Ok(EquilibriumReport { newton, iterations, method });

    // 1. Newton from the seed given.
    if let Some(r) = attempt(system, state, &mut iterations) {
        return done(r, iterations, Method::Newton);
    }
    // 2. Other physical seeds.
    let t = start.time;
    for (name, make) in [("stream", seed_stream as fn(&CableSystem, f64) -> CableState), ("catenary", seed_catenary)] {
        let mut s = make(system, t);
        if let Some(r) = attempt(system, &mut s, &mut iterations) {
            state.copy_from(&s);
            return done(r, iterations, Method::Seed(name));
        }
    }
    // 3. Continuation in the weight: from a weightless cable (which lies along the stream)
    // to the full weight, each stage seeded by the last.
    if system.flow.free_stream(t).is_some() || system.flow.is_uniform() {
        let mut s = seed_stream(system, t);
        let stages = [0.0, 0.1, 0.25, 0.5, 0.75, 1.0];
        let mut solved = 0;
        for &lambda in &stages {
            let env = Environment { gravity: system.env.gravity * lambda, ..system.env };
            let sys = system.with_env(env);
            match attempt(&sys, &mut s, &mut iterations) {
                Some(r) if lambda == 1.0 => {
                    state.copy_from(&s);
                    return done(r, iterations, Method::Continuation { stages: solved + 1 });
                }
                Some(_) => solved += 1,
                None => break,
            }
        }
    }
    // 4. Pseudo-time relaxation from the seed (Newton's best may be a crumpled shape whose
    // motion is violent), then Newton.
    let mut s = start.clone();
    let (time, steps) = relax(system, &mut s, &params);
    let polished = solve_steady(system, &mut s, params.newton);
    let report = match polished {
        Ok(r) => r,
        Err(TowlineError::StaticNotConverged { iterations: it, residual }) => {
            iterations += it;
            // At rest after the relaxation, the time integration's answer stands.
            let at_rest = is_steady(system, &s, params.rest_speed * 10.0);
            if !at_rest {
                if let Some(b) = best {
                    state.copy_from(&b.1);
                }
                return Err(TowlineError::StaticNotConverged { iterations, residual });
            }
            SteadyReport { iterations: it, residual, converged: false }
        }
        Err(e) => return Err(e),
    };
    iterations += report.iterations;
    state.copy_from(&s);
    done(report, iterations, Method::Relaxation { time, steps })
}

/// The straight seed along the stream relative to the tow point.
fn seed_stream(system: &CableSystem, t: f64) -> CableState {
    let dir = seed::stream_direction(system, t);
    seed::straight_line(system, t, &dir, 0.0)
}

/// A catenary in the resultant of weight and drag: the straight seed bent by half the weight
/// drop of a cable hanging between its ends.
fn seed_catenary(system: &CableSystem, t: f64) -> CableState {
    let mut s = seed::straight(system, t);
    let n = s.nodes();
    let l = system.cable.properties.length;
    let sag = 0.1 * l;
    let lift = system.cable.net_buoyancy_per_length(system.env.density, system.env.gravity).signum();
    for (i, x) in s.positions.iter_mut().enumerate().skip(1) {
        let u = i as f64 / (n - 1) as f64;
        *x += Vec3::new(0.0, 0.0, lift * sag * 4.0 * u * (1.0 - u));
    }
    system.apply_boundary(t, &mut s.positions, &mut s.velocities);
    s
}

/// Integrates in time with maximal numerical damping (ρ∞ = 0) from `state` until the cable is at
/// rest in the vehicle's frame (or the step or time limit), and carries the shape back to the starting time (the motion is
/// steady, so the shape in the body frame is the equilibrium's). Returns the simulated time and
/// steps.
fn relax(system: &CableSystem, state: &mut CableState, params: &EquilibriumParameters) -> (f64, usize) {
    let t0 = state.time;
    let pose0 = system.motion.pose(t0);
    let mut s = state.clone();
    let mut integrator = GeneralizedAlpha::new(system, GeneralizedAlphaParameters { rho_infinity: 0.0, ..Default::default() });
    let interval = 0.5;
    let run = RunParameters { duration: params.max_relaxation, time_step: interval, output_interval: interval, limits: Default::default() };
    let control = StepControl::Adaptive(AdaptiveParameters { tolerance: 1e-4, max_step: interval, ..AdaptiveParameters::default() });
    let mut report = RunReport::default();
    let mut rest = false;
    let _ = run_controlled(
        system,
        &mut s,
        &mut integrator,
        &run,
        &control,
        &mut |st, r| {
            rest = st.time > t0 && is_steady(system, st, params.rest_speed);
            !rest && r.steps < params.max_relaxation_steps
        },
        &mut report,
    );
    let pose = system.motion.pose(s.time);
    for (x, y) in state.positions.iter_mut().zip(&s.positions) {
        *x = pose0.to_inertial(&pose.to_body(y));
    }
    state.time = t0;
    system.apply_boundary(t0, &mut state.positions, &mut state.velocities);
    (s.time - t0, report.steps)
}
