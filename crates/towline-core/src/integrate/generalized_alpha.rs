//! The implicit generalised-α integrator (Chung & Hulbert 1993) for `M(x) a = F(x, v, t)`.
//!
//! With spectral radius at infinite step ρ∞ ∈ [0, 1]: `α_m = (2ρ∞ − 1)/(ρ∞ + 1)`,
//! `α_f = ρ∞/(ρ∞ + 1)`, `γ = ½ − α_m + α_f`, `β = ¼ (1 − α_m + α_f)²`, and
//!
//! - `x_{n+1} = x_n + h v_n + h² [(½ − β) a_n + β a_{n+1}]`
//! - `v_{n+1} = v_n + h [(1 − γ) a_n + γ a_{n+1}]`
//! - `M(x_α) [(1 − α_m) a_{n+1} + α_m a_n] = F(x_α, v_α, t_α)`, with `x_α = (1 − α_f) x_{n+1} +
//!   α_f x_n` and likewise v and t.
//!
//! The unknown `x_{n+1}` is found by Newton's method; the Jacobian
//! `(1 − α_m)/(β h²) M − (1 − α_f) [K + γ/(β h) C]` (K = ∂F/∂x, C = ∂F/∂v) is block tridiagonal
//! and solved in O(N). The method is second order for any ρ∞; ρ∞ = 1 is the energy-conserving
//! trapezoidal rule, smaller values damp the unresolved axial modes. With a fixed step, if
//! Newton fails the step is halved (up to [`GeneralizedAlphaParameters::max_halvings`] times)
//! before giving up; with adaptive steps the error control of [`super::adaptive`] chooses them.

use super::adaptive::AdaptiveParameters;
use super::{Integrator, StepInfo};
use crate::blocktri::solve_in_place;
use crate::cable::CableState;
use crate::error::TowlineError;
use crate::system::{CableSystem, Workspace};
use crate::{Mat3, Vec3};

/// Parameters of the generalised-α integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeneralizedAlphaParameters {
    /// Spectral radius at infinite step ρ∞, 0 ≤ ρ∞ ≤ 1. Default 0: the unresolved axial
    /// oscillations of a stiff cable are annihilated within a step (at 0.6 they decayed by 0.6
    /// per step and, re-excited by contact and by changes of step, left tension noise of a few
    /// percent on stiff cables), while the resolved motion stays second order.
    pub rho_infinity: f64,
    /// Newton stops when the largest position update is below this, m. Default 1e-9.
    pub tolerance: f64,
    /// Newton iterations per attempt. Default 15.
    pub max_iterations: usize,
    /// Step halvings allowed when Newton fails. Default 6.
    pub max_halvings: usize,
}

impl Default for GeneralizedAlphaParameters {
    fn default() -> Self {
        Self { rho_infinity: 0.0, tolerance: 1e-9, max_iterations: 15, max_halvings: 6 }
    }
}

/// The integrator with its Newton workspace and the algorithmic acceleration it carries.
#[derive(Debug, Clone)]
pub struct GeneralizedAlpha {
    /// Its parameters.
    pub parameters: GeneralizedAlphaParameters,
    ws: Workspace,
    /// Algorithmic acceleration a_n of every node; `None` until the first step.
    acc: Option<Vec<Vec3>>,
    x_tilde: Vec<Vec3>,
    v_tilde: Vec<Vec3>,
    xa: Vec<Vec3>,
    va: Vec<Vec3>,
    a_new: Vec<Vec3>,
    x1: Vec<Vec3>,
    v1: Vec<Vec3>,
    diag: Vec<Mat3>,
    upper: Vec<Mat3>,
    lower: Vec<Mat3>,
    rhs: Vec<Vec3>,
    /// The last full Newton direction (for the line search).
    step: Vec<Vec3>,
    saved: CableState,
    saved_acc: Vec<Vec3>,
    /// Whether `ws` holds an evaluation at the state the last step ended on: at α_f = 0
    /// (ρ∞ = 0) Newton's last evaluation is at x_{n+1} but for its final update (below the
    /// tolerance).
    at_end: bool,
}

/// Halvings of Newton steps allowed per attempt (the line search).
const MAX_BACKTRACKS: usize = 40;

struct Coefficients {
    am: f64,
    af: f64,
    beta: f64,
    gamma: f64,
}

impl Coefficients {
    fn new(rho: f64) -> Self {
        let am = (2.0 * rho - 1.0) / (rho + 1.0);
        let af = rho / (rho + 1.0);
        let gamma = 0.5 - am + af;
        let beta = 0.25 * (1.0 - am + af).powi(2);
        Self { am, af, beta, gamma }
    }
}

impl GeneralizedAlpha {
    /// Workspace for `system`.
    pub fn new(system: &CableSystem, parameters: GeneralizedAlphaParameters) -> Self {
        let n = system.cable.nodes();
        let z = vec![Vec3::zeros(); n];
        Self {
            parameters,
            ws: system.workspace(),
            acc: None,
            x_tilde: z.clone(),
            v_tilde: z.clone(),
            xa: z.clone(),
            va: z.clone(),
            a_new: z.clone(),
            x1: z.clone(),
            v1: z.clone(),
            diag: vec![Mat3::zeros(); n],
            upper: vec![Mat3::zeros(); n],
            lower: vec![Mat3::zeros(); n],
            rhs: z.clone(),
            step: z.clone(),
            saved: CableState::zeros(n, 0.0),
            at_end: false,
            saved_acc: z,
        }
    }

    /// One attempt at a step of `h`: on success the state is advanced and the step's local error
    /// estimate returned with it; on failure the state is left modified (the caller restores it).
    fn attempt(&mut self, system: &CableSystem, state: &mut CableState, h: f64) -> Result<Attempt, Failed> {
        let p = self.parameters;
        let co = Coefficients::new(p.rho_infinity);
        self.at_end = false;
        let acc = self.acc.as_mut().expect("initialised before attempt");
        let t0 = state.time;
        let t1 = t0 + h;
        let ta = t0 + (1.0 - co.af) * h;
        let free = system.free_nodes();
        let (first, last) = (*free.start(), *free.end());

        for i in 0..state.nodes() {
            self.x_tilde[i] = state.positions[i] + state.velocities[i] * h + acc[i] * (h * h * (0.5 - co.beta));
            self.v_tilde[i] = state.velocities[i] + acc[i] * (h * (1.0 - co.gamma));
        }
        // Prescribed nodes at t_{n+1}; start Newton from the constant-acceleration predictor.
        self.xa.copy_from_slice(&state.positions);
        self.va.copy_from_slice(&state.velocities);
        let (x1, v1) = (&mut self.x1, &mut self.v1);
        x1.copy_from_slice(&state.positions);
        v1.copy_from_slice(&state.velocities);
        system.apply_boundary(t1, x1, v1);
        for i in free.clone() {
            self.a_new[i] = acc[i];
            x1[i] = self.x_tilde[i] + acc[i] * (co.beta * h * h);
        }
        let dv_dx = co.gamma / (co.beta * h);
        let da_dx = 1.0 / (co.beta * h * h);
        let mut worst = first;
        // Newton with a backtracking line search on ‖r‖²: a segment whose strain sits at the
        // slack/taut kink, or a node at the contact onset, can make plain Newton jump back and
        // forth across it; a step that does not decrease the residual is halved instead.
        let mut merit_before = f64::INFINITY;
        let mut lambda = 1.0;
        let mut solves = 0;
        let mut backtracks = 0;
        loop {
            for i in 0..state.nodes() {
                if free.contains(&i) {
                    self.a_new[i] = (x1[i] - self.x_tilde[i]) * da_dx;
                    v1[i] = self.v_tilde[i] + self.a_new[i] * (co.gamma * h);
                }
                self.xa[i] = x1[i] * (1.0 - co.af) + state.positions[i] * co.af;
                self.va[i] = v1[i] * (1.0 - co.af) + state.velocities[i] * co.af;
            }
            system.evaluate(ta, &self.xa, &self.va, &mut self.ws, true);
            let mut residual: f64 = 0.0;
            let mut merit = 0.0;
            let ws = &self.ws;
            for i in free.clone() {
                let am = self.a_new[i] * (1.0 - co.am) + acc[i] * co.am;
                let r = ws.masses[i].apply(&am) - ws.forces[i];
                if r.amax() > residual || r.amax().is_nan() {
                    worst = i;
                }
                residual = residual.max(r.amax());
                merit += r.norm_squared();
                self.rhs[i] = -r;
            }
            let failed = Failed { iterations: solves.max(1), residual, node: worst };
            // Armijo's condition on ‖r‖² along the last direction, whose directional derivative
            // is −2‖r‖².
            let sufficient = merit <= (1.0 - 1e-4 * lambda) * merit_before;
            if solves > 0 && !(merit.is_finite() && sufficient) && backtracks < MAX_BACKTRACKS {
                lambda *= 0.5;
                for i in free.clone() {
                    x1[i] -= self.step[i] * lambda;
                }
                backtracks += 1;
                continue;
            }
            if !residual.is_finite() {
                return Err(failed);
            }
            // A residual at round-off of the tensions after a shortened step: converged (the
            // full Newton update there can stay large across a kink).
            let force_scale = self.ws.segments.iter().map(|s| s.force.abs()).fold(1e-3, f64::max);
            let settled = lambda < 1.0 && residual < 1e-7 * force_scale;
            if !settled {
                if solves == p.max_iterations {
                    return Err(failed);
                }
                solves += 1;
                let ws = &self.ws;
                for i in free.clone() {
                    self.diag[i] = ws.masses[i].matrix() * ((1.0 - co.am) * da_dx)
                        - (ws.stiffness.diag[i] + ws.damping.diag[i] * dv_dx) * (1.0 - co.af);
                    if i < last {
                        self.upper[i] = -(ws.stiffness.upper[i] + ws.damping.upper[i] * dv_dx) * (1.0 - co.af);
                        self.lower[i] = -(ws.stiffness.lower[i] + ws.damping.lower[i] * dv_dx) * (1.0 - co.af);
                    }
                }
                if solve_in_place(&mut self.diag, &self.upper, &self.lower, &mut self.rhs, first, last).is_err() {
                    return Err(failed);
                }
                let update = free.clone().map(|i| self.rhs[i].amax()).fold(0.0, f64::max);
                if !update.is_finite() {
                    return Err(failed);
                }
                for i in free.clone() {
                    x1[i] += self.rhs[i];
                    self.step[i] = self.rhs[i];
                }
                merit_before = merit;
                lambda = 1.0;
                if update >= p.tolerance {
                    continue;
                }
            }
            // Converged on the full Newton update (or settled, above).
            // The local error estimate (module docs of super::adaptive): |β − 1/6| h² |Δa|.
            let mut error: f64 = 0.0;
            for i in free.clone() {
                self.a_new[i] = (x1[i] - self.x_tilde[i]) * da_dx;
                v1[i] = self.v_tilde[i] + self.a_new[i] * (co.gamma * h);
                // Normal to the cable only: the axial modes are stiff and unresolved at
                // these steps (the method damps them); their algorithmic acceleration
                // would otherwise drive the estimate.
                let q = self.ws.tangents[i];
                let da = self.a_new[i] - acc[i];
                error = error.max((da - q * q.dot(&da)).norm());
                acc[i] = self.a_new[i];
            }
            state.positions.copy_from_slice(x1);
            state.velocities.copy_from_slice(v1);
            state.time = t1;
            let error = (co.beta - 1.0 / 6.0).abs() * h * h * error;
            self.at_end = co.af == 0.0;
            return Ok(Attempt { info: StepInfo { dt: h, iterations: solves, residual, next: h, ..Default::default() }, error });
        }
    }

    fn initialise(&mut self, system: &CableSystem, state: &CableState) {
        let mut a = vec![Vec3::zeros(); state.nodes()];
        system.accelerations(state.time, &state.positions, &state.velocities, &mut self.ws, &mut a);
        self.acc = Some(a);
    }

    fn save(&mut self, state: &CableState) {
        self.saved.copy_from(state);
        self.saved_acc.clone_from(self.acc.as_ref().expect("initialised"));
    }

    fn restore(&mut self, state: &mut CableState) {
        state.copy_from(&self.saved);
        self.acc.as_mut().expect("initialised").clone_from(&self.saved_acc);
    }

    fn step_recursive(&mut self, system: &CableSystem, state: &mut CableState, h: f64, depth: usize) -> Result<StepInfo, TowlineError> {
        self.save(state);
        match self.attempt(system, state, h) {
            Ok(a) => Ok(a.info),
            Err(Failed { iterations, residual, node }) => {
                self.restore(state);
                if depth >= self.parameters.max_halvings {
                    return Err(TowlineError::NewtonDiverged { time: state.time, iterations, residual, node, step: h });
                }
                let a = self.step_recursive(system, state, 0.5 * h, depth + 1)?;
                let b = self.step_recursive(system, state, 0.5 * h, depth + 1)?;
                Ok(StepInfo {
                    dt: h,
                    iterations: a.iterations + b.iterations,
                    residual: a.residual.max(b.residual),
                    halvings: 1 + a.halvings.max(b.halvings),
                    rejected: 0,
                    next: h,
                })
            }
        }
    }
}

/// A successful attempt: what it did and its local error estimate, m.
struct Attempt {
    info: StepInfo,
    error: f64,
}

/// A failed Newton iteration: how far it got, its residual (N) and the worst node.
struct Failed {
    iterations: usize,
    residual: f64,
    node: usize,
}

impl Integrator for GeneralizedAlpha {
    fn step_adaptive(
        &mut self,
        system: &CableSystem,
        state: &mut CableState,
        h: f64,
        control: &AdaptiveParameters,
    ) -> Result<StepInfo, TowlineError> {
        if self.acc.is_none() {
            self.initialise(system, state);
        }
        let tol = control.tolerance * system.cable.properties.length;
        let (mut h, mut iterations, mut rejected, mut cuts) = (h, 0, 0, 0);
        loop {
            self.save(state);
            match self.attempt(system, state, h) {
                Ok(a) => {
                    iterations += a.info.iterations;
                    let ratio = a.error / tol;
                    if ratio <= 1.0 || h <= control.min_step {
                        let next = control.next_step(h, ratio);
                        return Ok(StepInfo { iterations, rejected, halvings: cuts, next, ..a.info });
                    }
                    self.restore(state);
                    rejected += 1;
                    h = control.next_step(h, ratio);
                }
                Err(Failed { iterations: it, residual, node }) => {
                    iterations += it;
                    self.restore(state);
                    if h <= control.min_step {
                        return Err(TowlineError::NewtonDiverged { time: state.time, iterations: it, residual, node, step: h });
                    }
                    cuts += 1;
                    h = (0.25 * h).max(control.min_step);
                }
            }
        }
    }

    fn step(&mut self, system: &CableSystem, state: &mut CableState, dt: f64) -> Result<StepInfo, TowlineError> {
        if self.acc.is_none() {
            self.initialise(system, state);
        }
        self.step_recursive(system, state, dt, 0)
    }

    fn reset(&mut self) {
        self.acc = None;
        self.at_end = false;
    }

    fn evaluated(&self) -> Option<&Workspace> {
        self.at_end.then_some(&self.ws)
    }
}
