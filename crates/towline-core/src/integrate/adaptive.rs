//! Step-size control for the implicit integrator (`simulation.time_step = "auto"` with
//! `simulation.integrator = "implicit"`; docs/theory.md "Adaptive implicit steps").
//!
//! **Error estimate.** For the Newmark family the local error of the positions over a step h is
//! `(β − 1/6) h³ ȧ + O(h⁴)` (Zienkiewicz & Xie 1991); with the algorithmic accelerations of the
//! generalised-α method, `e_i = |β − 1/6| h² |(I − q_i q_iᵀ)(a_{n+1} − a_n)|` per node estimates
//! it, normal to the cable (tangent q_i): the axial modes are stiff, unresolved at these steps and
//! damped by the method, and their algorithmic acceleration would otherwise set the step. The step is
//! accepted when `max_i e_i ≤ tol`, `tol = tolerance · L` (L the cable length), and the next
//! step is `h · min(2, max(0.2, 0.9 (tol/e)^{1/3}))`; a rejected step is retried at that size
//! (at most half).
//!
//! **Newton failures.** A step whose Newton iteration fails is cut to a quarter and retried,
//! down to `min_step`; below it the run stops with the time, the smallest step tried, the node
//! with the largest residual and the residual.

/// How the time step is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepControl {
    /// A fixed step, s (the last step of a run is shortened to end on time).
    Fixed(f64),
    /// Steps chosen by the integrator's error control.
    Adaptive(AdaptiveParameters),
}

/// Parameters of the adaptive step control.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveParameters {
    /// Local position error allowed per step, as a fraction of the cable length
    /// (`simulation.tolerance`). Default [`DEFAULT_TOLERANCE`].
    pub tolerance: f64,
    /// The first step tried, s. Default 1e-3.
    pub initial_step: f64,
    /// The smallest step before the run gives up, s. Default [`MIN_STEP`].
    pub min_step: f64,
    /// The largest step, s (the run also ends each step on its output times). Default 0.05.
    pub max_step: f64,
}

/// Default `simulation.tolerance`: 1e-5 of the cable length per step.
pub const DEFAULT_TOLERANCE: f64 = 1e-5;

/// The smallest adaptive step, s.
pub const MIN_STEP: f64 = 1e-7;

impl Default for AdaptiveParameters {
    fn default() -> Self {
        Self { tolerance: DEFAULT_TOLERANCE, initial_step: 1e-3, min_step: MIN_STEP, max_step: 0.05 }
    }
}

impl AdaptiveParameters {
    /// The next step after one with error ratio `ratio` = error/tolerance at step `h`.
    pub fn next_step(&self, h: f64, ratio: f64) -> f64 {
        let factor = if ratio > 0.0 { 0.9 * ratio.powf(-1.0 / 3.0) } else { 2.0 };
        let limit = if ratio > 1.0 { 0.5 } else { 2.0 };
        (h * factor.clamp(0.2, limit)).clamp(self.min_step, self.max_step)
    }
}
