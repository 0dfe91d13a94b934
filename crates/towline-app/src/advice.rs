//! What to try after a run diverged, for the run's own integrator and step (docs/outputs.md,
//! "Messages").

use crate::case::Case;
use towline_core::integrate::{step_size, IntegratorKind};
use towline_core::TowlineError;
use towline_io::scenario::TimeStep;

/// Advice for `error` in `case` at time step `dt` (s); None where the error carries its own.
pub fn advice(case: &Case, error: &TowlineError, dt: f64) -> Option<String> {
    if !matches!(error, TowlineError::NonFinite { .. } | TowlineError::Runaway { .. } | TowlineError::NewtonDiverged { .. }) {
        return None;
    }
    let s = &case.scenario;
    let rk4 = step_size::rk4_auto_in_stream(&case.cable, &s.environment, case.contact.as_ref(), s.vehicle.speed + s.current.norm());
    Some(match (s.simulation.integrator, s.simulation.time_step) {
        (IntegratorKind::Rk4, TimeStep::Fixed(_)) if dt > rk4 * 1.0001 => format!(
            "the fixed time_step {dt:.3e} s is above RK4's stability limit for this cable (about {rk4:.3e} s): use simulation.time_step = \"auto\" or simulation.integrator = \"implicit\""
        ),
        (IntegratorKind::Rk4, TimeStep::Fixed(_)) => format!(
            "the fixed time_step {dt:.3e} s is within RK4's axial stability limit ({rk4:.3e} s), so the flow or contact forcing is stiffer: try a smaller step such as {:.1e} s or simulation.integrator = \"implicit\"",
            dt / 4.0
        ),
        (IntegratorKind::Rk4, TimeStep::Auto) => format!(
            "RK4 diverged at its automatic step {dt:.3e} s, so the flow or contact forcing is stiffer than the axial rule covers: try simulation.integrator = \"implicit\" or a fixed simulation.time_step such as {:.1e} s",
            dt / 4.0
        ),
        (IntegratorKind::Implicit, TimeStep::Fixed(_)) => format!(
            "try a smaller fixed simulation.time_step than {dt:.3e} s, such as {:.1e} s, or simulation.integrator = \"rk4\" (explicit, at its automatic step {rk4:.2e} s)",
            dt / 10.0
        ),
        (IntegratorKind::Implicit, TimeStep::Auto) => format!(
            "the implicit integrator failed at its automatic step {dt:.3e} s: try a fixed simulation.time_step such as {:.1e} s, or simulation.integrator = \"rk4\" (at its automatic step {rk4:.2e} s); check the cable and end-body parameters too",
            dt / 10.0
        ),
    })
}
