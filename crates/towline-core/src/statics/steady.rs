//! Newton's method with line search for the steady cable (module docs of [`super`]).

use crate::blocktri::solve_in_place;
use crate::cable::CableState;
use crate::error::TowlineError;
use crate::system::{CableSystem, Workspace};
use crate::{Mat3, Vec3};

/// Parameters of the static solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyParameters {
    /// Converged when the largest nodal force imbalance is below `tolerance` times the largest
    /// segment force (or 1 N if that is smaller). Default 1e-9.
    pub tolerance: f64,
    /// Iteration limit. Default 400; a solve stops earlier when its residual has not halved in
    /// 40 iterations after the first 40 (stalled).
    pub max_iterations: usize,
    /// Largest imbalance, as a fraction of the largest segment force, accepted from a solve
    /// that stalls (see [`SteadyReport::converged`]). Default 1e-3.
    pub acceptable: f64,
    /// Largest node displacement of one Newton update, as a fraction of the cable length: a
    /// trust region that keeps trial shapes near the current one. Default 0.1.
    pub max_step: f64,
}

impl Default for SteadyParameters {
    fn default() -> Self {
        Self { tolerance: 1e-9, max_iterations: 400, acceptable: 1e-3, max_step: 0.1 }
    }
}

/// How the static solve went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyReport {
    /// Newton iterations used.
    pub iterations: usize,
    /// Largest nodal force imbalance left, N.
    pub residual: f64,
    /// Whether the tolerance was met. A solve that stalls within
    /// [`SteadyParameters::acceptable`] of equilibrium (as on a flow field that is only
    /// continuous, like a trilinear grid, whose kinks stop Newton's quadratic convergence) is
    /// returned with `converged = false`; a time integration then finishes the job.
    pub converged: bool,
}

/// Node velocities and accelerations of a state at rest in the vehicle frame.
fn rigid_motion(system: &CableSystem, t: f64, x: &[Vec3], v: &mut [Vec3], a: &mut [Vec3]) {
    let pose = system.motion.pose(t);
    for i in 0..x.len() {
        v[i] = pose.velocity + pose.angular_velocity.cross(&(x[i] - pose.position));
        a[i] = pose.angular_velocity.cross(&v[i]);
    }
}

/// Adds the flow's gradient to the stiffness: the drag depends on position through the fluid
/// velocity there, `∂F_i/∂x_i += (∂F/∂v_r)_i ∂u/∂x(x_i)`, with ∂u/∂x by central differences of
/// the field over `h` = 1e-4 of the cable length (at least 0.1 mm, at most 1 cm): on a gridded
/// field this is the gradient across the cell, which keeps Newton converging there.
fn add_flow_gradient(system: &CableSystem, t: f64, x: &[Vec3], ws: &mut Workspace) {
    let h = (1e-4 * system.cable.properties.length).clamp(1e-4, 1e-2);
    let n = x.len();
    let mut plus = vec![Vec3::zeros(); n];
    let mut minus = vec![Vec3::zeros(); n];
    let mut up = vec![Vec3::zeros(); n];
    let mut um = vec![Vec3::zeros(); n];
    let mut grad = vec![Mat3::zeros(); n];
    for k in 0..3 {
        let mut e = Vec3::zeros();
        e[k] = h;
        for i in 0..n {
            plus[i] = x[i] + e;
            minus[i] = x[i] - e;
        }
        system.flow.velocities(t, &plus, &mut up);
        system.flow.velocities(t, &minus, &mut um);
        for i in 0..n {
            grad[i].set_column(k, &((up[i] - um[i]) / (2.0 * h)));
        }
    }
    for i in system.free_nodes() {
        ws.stiffness.diag[i] += ws.drag_jacobian[i] * grad[i];
    }
}

/// Residual (force imbalance) of the free nodes; returns (2-norm, max-norm).
fn residual(
    system: &CableSystem,
    t: f64,
    state: &mut CableState,
    acc: &mut [Vec3],
    ws: &mut Workspace,
    jacobian: bool,
    out: &mut [Vec3],
) -> (f64, f64) {
    rigid_motion(system, t, &state.positions, &mut state.velocities, acc);
    system.apply_boundary(t, &mut state.positions, &mut state.velocities);
    system.evaluate(t, &state.positions, &state.velocities, ws, jacobian);
    if jacobian && !system.flow.is_uniform() {
        add_flow_gradient(system, t, &state.positions, ws);
    }
    let (mut sum, mut max) = (0.0, 0.0f64);
    for i in system.free_nodes() {
        let r = ws.forces[i] - ws.masses[i].apply(&acc[i]);
        out[i] = r;
        sum += r.norm_squared();
        max = max.max(r.amax());
    }
    (sum.sqrt(), max)
}

/// Moves the nodes by `step · delta`. For a free-ended cable the update is geometric: each
/// segment turns toward `d + step·δ` but changes its length only by the linearised amount
/// `step · e·δ`, and the nodes are rebuilt from the tow point. To first order this is the
/// plain Newton update, but it does not stretch segments by `l θ²/2` when they rotate through
/// θ, which otherwise produces huge spurious tensions (EA θ²/2) and stalls the line search on
/// stiff cables. An anchored cable, whose end must stay put, takes the plain update.
fn apply_update(system: &CableSystem, x: &[Vec3], delta: &[Vec3], step: f64, out: &mut [Vec3]) {
    out.copy_from_slice(x);
    let free = system.free_nodes();
    if system.cable.has_end_body() {
        for j in 0..x.len() - 1 {
            let d = x[j + 1] - x[j];
            let length = d.norm();
            let dj = if free.contains(&(j + 1)) { delta[j + 1] } else { Vec3::zeros() };
            let di = if free.contains(&j) { delta[j] } else { Vec3::zeros() };
            let dd = (dj - di) * step;
            let turned = d + dd;
            let new_length = if length > 0.0 { (length + dd.dot(&(d / length))).max(0.5 * length) } else { dd.norm() };
            let seg = if turned.norm() > 0.0 { turned * (new_length / turned.norm()) } else { turned };
            out[j + 1] = out[j] + seg;
        }
    } else {
        for i in free {
            out[i] += delta[i] * step;
        }
    }
}

/// Solves for the steady shape at time `t`, starting from `state` (a seed), in place.
pub fn solve_steady(system: &CableSystem, state: &mut CableState, params: SteadyParameters) -> Result<SteadyReport, TowlineError> {
    let t = state.time;
    let n = state.nodes();
    let free = system.free_nodes();
    let (first, last) = (*free.start(), *free.end());
    let mut ws = system.workspace();
    let mut acc = vec![Vec3::zeros(); n];
    let mut r = vec![Vec3::zeros(); n];
    let mut rhs = vec![Vec3::zeros(); n];
    let mut r_trial = vec![Vec3::zeros(); n];
    let mut diag = vec![Mat3::zeros(); n];
    let mut upper = vec![Mat3::zeros(); n - 1];
    let mut lower = vec![Mat3::zeros(); n - 1];
    let mut trial = state.clone();
    let omega = system.motion.pose(t).angular_velocity;
    let w_cross = omega.cross_matrix();

    // Scale of the pseudo-transient term: a thousandth of the segment stiffness per node mass.
    let m_ref = system.cable.node_mass[1].max(1e-12);
    let sigma_start = 1e-3 * system.cable.segment_stiffness() / m_ref;
    // Pure Newton first; the regularisation only comes in when a step fails.
    let mut sigma = 0.0;

    let (mut norm, mut max) = residual(system, t, state, &mut acc, &mut ws, true, &mut r);
    // A solve that has not halved its residual in STALL iterations has stalled: the caller's
    // other strategies (seeds, continuation, relaxation) are cheaper than going on (a Newton
    // iterate wandering off the gridded field costs direct evaluations of the flow). The
    // first window is a grace period (the elastic catenary from its inextensible seed needs
    // it); from then on, every window must halve the residual.
    const STALL: usize = 40;
    let mut checkpoint = norm;
    let mut iterations = params.max_iterations;
    for iteration in 1..=params.max_iterations {
        if iteration % STALL == 0 {
            if iteration > STALL && norm > 0.5 * checkpoint {
                iterations = iteration;
                break;
            }
            checkpoint = norm;
        }
        let force_scale = ws.segments.iter().map(|s| s.force.abs()).fold(1.0, f64::max);
        if max < params.tolerance * force_scale {
            return Ok(SteadyReport { iterations: iteration - 1, residual: max, converged: true });
        }
        // (σ M − dF/dx) Δ = F, with dF/dx = K + C ∂v/∂x − M [ω]×[ω]× (v = V + ω × r).
        for i in first..=last {
            let m = ws.masses[i].matrix();
            diag[i] = m * sigma - ws.stiffness.diag[i] - ws.damping.diag[i] * w_cross + m * w_cross * w_cross;
            rhs[i] = r[i];
        }
        for i in 0..n - 1 {
            upper[i] = -(ws.stiffness.upper[i] + ws.damping.upper[i] * w_cross);
            lower[i] = -(ws.stiffness.lower[i] + ws.damping.lower[i] * w_cross);
        }
        if solve_in_place(&mut diag, &upper, &lower, &mut rhs, first, last).is_err() {
            sigma = if sigma == 0.0 { sigma_start } else { sigma * 10.0 };
            continue;
        }
        // Trust region: no node moves more than max_step · L in one update.
        let biggest = (first..=last).map(|i| rhs[i].norm()).fold(0.0, f64::max);
        if !biggest.is_finite() {
            // A nearly singular system: regularise more and try again.
            sigma = if sigma == 0.0 { sigma_start } else { sigma * 10.0 };
            continue;
        }
        let cap = params.max_step * system.cable.properties.length;
        if biggest > cap {
            for i in first..=last {
                rhs[i] *= cap / biggest;
            }
        }
        // Backtracking line search on the 2-norm of the residual.
        let mut step = 1.0;
        let mut accepted = false;
        for _ in 0..12 {
            apply_update(system, &state.positions, &rhs, step, &mut trial.positions);
            let (tn, _) = residual(system, t, &mut trial, &mut acc, &mut ws, false, &mut r_trial);
            if tn.is_finite() && tn < (1.0 - 1e-4 * step) * norm {
                accepted = true;
                break;
            }
            step *= 0.5;
        }
        if accepted {
            state.positions.copy_from_slice(&trial.positions);
            sigma = if step == 1.0 { sigma * 0.1 } else { sigma };
            if sigma < 1e-6 * sigma_start {
                sigma = 0.0;
            }
        } else {
            sigma = if sigma == 0.0 { sigma_start } else { sigma * 10.0 };
        }
        (norm, max) = residual(system, t, state, &mut acc, &mut ws, true, &mut r);
        if !norm.is_finite() {
            return Err(TowlineError::StaticNotConverged { iterations: iteration, residual: max });
        }
    }
    let force_scale = ws.segments.iter().map(|s| s.force.abs()).fold(1.0, f64::max);
    if max.is_finite() && max <= params.acceptable * force_scale {
        return Ok(SteadyReport { iterations, residual: max, converged: false });
    }
    Err(TowlineError::StaticNotConverged { iterations, residual: max })
}
