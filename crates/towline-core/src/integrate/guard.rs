//! Divergence detection: a run stops at the first non-finite or runaway value (docs/theory.md "no
//! silent NaN"). Instability of an explicit step does not always produce NaN first (MoorDyn
//! pitfall 8), so physical bounds are checked too.

use crate::cable::CableState;
use crate::error::TowlineError;

/// Bounds beyond which a state counts as diverged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DivergenceLimits {
    /// Largest segment strain, dimensionless. Default 0.5 (no real cable stretches by half).
    pub max_strain: f64,
    /// Largest node speed relative to the tow point, m/s. Default 200.
    pub max_relative_speed: f64,
}

impl Default for DivergenceLimits {
    fn default() -> Self {
        Self { max_strain: 0.5, max_relative_speed: 200.0 }
    }
}

impl DivergenceLimits {
    /// Checks every node of `state` for unstretched segment length `l0`.
    pub fn check(&self, state: &CableState, l0: f64) -> Result<(), TowlineError> {
        let v0 = state.velocities[0];
        let max_speed_sq = self.max_relative_speed * self.max_relative_speed;
        let max_length_sq = (l0 * (1.0 + self.max_strain)).powi(2);
        // One cheap pass on squares; the exact diagnosis only when something is off (a NaN
        // fails every comparison, so it lands in the slow path too).
        let mut fine = true;
        for (i, (x, v)) in state.positions.iter().zip(&state.velocities).enumerate() {
            let speed_ok = (v - v0).norm_squared() <= max_speed_sq;
            let length_ok = i == 0 || (x - state.positions[i - 1]).norm_squared() <= max_length_sq;
            fine &= speed_ok && length_ok && x.x.is_finite() && x.y.is_finite() && x.z.is_finite();
        }
        if fine {
            return Ok(());
        }
        self.diagnose(state, l0)
    }

    fn diagnose(&self, state: &CableState, l0: f64) -> Result<(), TowlineError> {
        let time = state.time;
        for (node, (x, v)) in state.positions.iter().zip(&state.velocities).enumerate() {
            if !x.iter().all(|c| c.is_finite()) {
                return Err(TowlineError::NonFinite { time, node, quantity: "position" });
            }
            if !v.iter().all(|c| c.is_finite()) {
                return Err(TowlineError::NonFinite { time, node, quantity: "velocity" });
            }
        }
        let v0 = state.velocities[0];
        for (node, v) in state.velocities.iter().enumerate() {
            let s = (v - v0).norm();
            if s > self.max_relative_speed {
                return Err(TowlineError::Runaway {
                    time,
                    node,
                    quantity: "speed relative to the tow point (m/s)",
                    value: s,
                    limit: self.max_relative_speed,
                });
            }
        }
        for (j, w) in state.positions.windows(2).enumerate() {
            let strain = (w[1] - w[0]).norm() / l0 - 1.0;
            if strain > self.max_strain {
                return Err(TowlineError::Runaway {
                    time,
                    node: j + 1,
                    quantity: "strain of the segment ending at this node",
                    value: strain,
                    limit: self.max_strain,
                });
            }
        }
        Ok(())
    }
}
