//! Time integrators sharing one force model ([`crate::system::CableSystem`]).
//!
//! - [`Rk4`]: classical explicit fourth-order Runge–Kutta, the paper's scheme; its step is
//!   bounded by the axial stiffness (see [`step_size`]).
//! - [`GeneralizedAlpha`]: the implicit generalised-α method of Chung & Hulbert (1993), second
//!   order, with controllable high-frequency dissipation, solved each step by Newton's method
//!   on the block-tridiagonal Jacobian (O(N) per iteration). Stable at steps far above the
//!   explicit limit.
//!
//! Both advance a caller-owned [`CableState`] and return a [`StepInfo`].

pub mod adaptive;
pub mod generalized_alpha;
pub mod guard;
pub mod rk4;
pub mod step_size;

pub use adaptive::{AdaptiveParameters, StepControl};
pub use generalized_alpha::{GeneralizedAlpha, GeneralizedAlphaParameters};
pub use guard::DivergenceLimits;
pub use rk4::Rk4;

use crate::cable::CableState;
use crate::error::TowlineError;
use crate::system::{CableSystem, Workspace};

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInfo {
    /// The step taken, s.
    pub dt: f64,
    /// Newton iterations used (0 for explicit steps).
    pub iterations: usize,
    /// Largest nodal force residual left by Newton, N (0 for explicit steps).
    pub residual: f64,
    /// How many times the step was halved (fixed steps) or cut (adaptive steps) to make Newton
    /// converge.
    pub halvings: usize,
    /// Attempts rejected by the error control (adaptive steps).
    pub rejected: usize,
    /// The step the error control proposes next, s (adaptive steps; else `dt`).
    pub next: f64,
}

/// A time integrator.
pub trait Integrator {
    /// Advances `state` by `dt` seconds.
    fn step(&mut self, system: &CableSystem, state: &mut CableState, dt: f64) -> Result<StepInfo, TowlineError>;

    /// Forgets any history (call after changing the state from outside).
    fn reset(&mut self) {}

    /// A workspace evaluated (forces, drag, fluid, contact, masses; no Jacobians) at the state
    /// the last step ended on, if the integrator has one at no cost; `None` otherwise. Lets an
    /// observer of every step (the energy budget) skip evaluating the forces again.
    fn evaluated(&self) -> Option<&Workspace> {
        None
    }

    /// Advances `state` by at most `h` seconds under the error control `control`, returning
    /// what was taken (`dt`) and the step proposed next (`next`). Integrators without an error
    /// estimate take `h` as a fixed step.
    fn step_adaptive(
        &mut self,
        system: &CableSystem,
        state: &mut CableState,
        h: f64,
        _control: &AdaptiveParameters,
    ) -> Result<StepInfo, TowlineError> {
        let info = self.step(system, state, h)?;
        Ok(StepInfo { next: h, ..info })
    }
}

/// The integrators available from a scenario (`simulation.integrator`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IntegratorKind {
    /// `"rk4"`.
    Rk4,
    /// `"implicit"`: generalised-α.
    Implicit,
}

impl IntegratorKind {
    /// The scenario name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Rk4 => "rk4",
            Self::Implicit => "implicit",
        }
    }

    /// A fresh integrator of this kind for `system`.
    pub fn build(&self, system: &CableSystem) -> Box<dyn Integrator> {
        match self {
            Self::Rk4 => Box::new(Rk4::new(system)),
            Self::Implicit => Box::new(GeneralizedAlpha::new(system, GeneralizedAlphaParameters::default())),
        }
    }
}
