//! Typed errors of the cable engine. Each variant carries the context a user needs to act.

use thiserror::Error;

/// Errors raised by the cable model, integrators and static solver.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum TowlineError {
    /// A parameter is outside its physical range (checked when a [`crate::cable::Cable`] or
    /// solver is built).
    #[error("parameter `{name}` = {value}: {rule}")]
    InvalidParameter {
        /// Parameter name as in the scenario file.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The rule it breaks.
        rule: &'static str,
    },
    /// A state quantity became NaN or infinite.
    #[error("{quantity} at node {node} became non-finite at t = {time:.6} s")]
    NonFinite {
        /// Simulated time of the bad value (s).
        time: f64,
        /// Node index (0 is the tow point).
        node: usize,
        /// Which quantity went bad (`position`, `velocity`, ...).
        quantity: &'static str,
    },
    /// A state quantity grew past a physical bound: the integration is unstable.
    #[error("{quantity} at node {node} ran away at t = {time:.6} s ({value:.4e} exceeds the limit {limit:.4e})")]
    Runaway {
        /// Simulated time (s).
        time: f64,
        /// Node or segment index.
        node: usize,
        /// Which quantity (`segment strain`, `speed relative to the tow point`).
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// The bound it passed.
        limit: f64,
    },
    /// Newton's method in the implicit integrator failed even after cutting the step.
    #[error("Newton iteration did not converge at t = {time:.6} s with steps down to {step:.3e} s: {iterations} iterations left a residual of {residual:.3e} N at node {node}")]
    NewtonDiverged {
        /// Simulated time (s).
        time: f64,
        /// Iterations used in the last attempt.
        iterations: usize,
        /// Final residual norm (N).
        residual: f64,
        /// The node with the largest residual.
        node: usize,
        /// The smallest step tried, s.
        step: f64,
    },
    /// The static solver did not reach equilibrium.
    #[error("static solver did not converge after {iterations} iterations (force residual {residual:.3e} N); start from a straight shape and integrate in time instead (initial.shape = \"straight\")")]
    StaticNotConverged {
        /// Iterations used.
        iterations: usize,
        /// Largest nodal force imbalance left (N).
        residual: f64,
    },
}
