//! The automatic time step (`simulation.time_step = "auto"`), docs/theory.md, "Integrators".
//!
//! **RK4 rule.** The fastest mode of a lumped-mass chain is axial. For node i with axial mass
//! `m_i` (structural mass plus tangential added mass, plus the end body's mass and added mass
//! at node N), Gershgorin's theorem bounds the rows of `M⁻¹K` and `M⁻¹C` by
//!
//! `κ_i = 2 (k_{i−1} + k_i)/m_i + 16 EI/(l0³ m_i)`,   `c_i = 2 (c_{i−1} + c_i)/m_i`,
//!
//! with `k = EA/l0` and `c = BA/l0` of each adjacent segment (a missing segment counts zero).
//! The fastest eigenvalue λ of `λ² + c_i λ + κ_i = 0` then has magnitude
//! `|λ|_i = c_i/2 + √(c_i²/4 − κ_i)` when the mode is overdamped and `√κ_i` otherwise. RK4 is
//! stable for `|λ| dt` up to about 2.6–2.8 in the left half-plane (2.785 on the real axis, 2.828
//! on the imaginary one), so
//!
//! `dt_auto = 0.9 · 2.5 / max_i |λ|_i`.
//!
//! For the paper's Table 1 cable (N = 60, ζ = 1) this gives 8.5e-5 s; the axial chord period is
//! `2π l0/√(EA/m')` = 4.7e-4 s, so the step is 0.18 of the stiffest segment's period (MoorDyn's
//! RK4 runs up to a CFL of about 0.20–0.21 on the same cable). Drag adds `ρ Cn d l |v| / m` to
//! the damping rate, about 2% of the axial rate for the paper's cable at 4 m/s, and is left out.
//!
//! The end body's drag adds the rate `max_w ∂F/∂v_r / m_N ≤ 2 · ½ρ max(Cd A) U / m_N` to the end
//! node's damping, U the speed of the stream relative to the vehicle (both drag laws: the
//! isotropic law's derivative is `|w| + |w|` along w, the per-axis law's `2|w_k|`); for the
//! paper's buoy at 4 m/s it is 350 1/s, negligible, but a light body of large drag area in a
//! fast stream can set the step.
//!
//! With contact, each node's penalty spring `k = k' l_i` with damping ratio ζ adds the rate
//! `√(k/m_i) (ζ + √(ζ² − 1))` (`√(k/m_i)` when underdamped), m_i the node's normal mass; the
//! step takes the worse of the two. For the default contact law on the paper's cable this rate is
//! 3.7e3 1/s, far below the axial 2.6e4 1/s.
//!
//! **Implicit rule.** Generalised-α is unconditionally stable; the step is set by accuracy of
//! the transverse motion: `dt_auto = min(0.01 s, output_interval)`.

use crate::cable::Cable;
use crate::environment::Environment;
use crate::forces::contact::ContactParameters;

/// Magnitude of the fastest eigenvalue of the linearised axial dynamics, 1/s (module docs).
pub fn fastest_rate(cable: &Cable, env: &Environment, contact: Option<&ContactParameters>) -> f64 {
    fastest_rate_in_stream(cable, env, contact, 0.0)
}

/// [`fastest_rate`] with the end body's drag at relative stream speed `speed` (m/s) added to
/// the end node's damping (module docs).
pub fn fastest_rate_in_stream(cable: &Cable, env: &Environment, contact: Option<&ContactParameters>, speed: f64) -> f64 {
    let p = &cable.properties;
    let l0 = cable.segment_length;
    let k = cable.segment_stiffness();
    let c = cable.damping_coefficient / l0;
    let bend = 16.0 * p.bending_stiffness / l0.powi(3);
    let rho_a = env.density * p.area();
    let n = cable.segments;
    let mut worst: f64 = 0.0;
    for i in 1..=cable.last_free_node() {
        let mut m = cable.node_mass[i] + rho_a * cable.node_length[i] * p.tangential_added_mass;
        if i == n && cable.has_end_body() {
            m += env.density * cable.end_body.volume * cable.end_body.added_mass;
        }
        let segs = if i == n { 1.0 } else { 2.0 };
        let kappa = (2.0 * segs * k + bend) / m;
        let mut damp = 2.0 * segs * c / m;
        if i == n && cable.has_end_body() {
            damp += crate::forces::end_body::drag_rate(&cable.end_body, env.density, speed) / m;
        }
        let disc = damp * damp / 4.0 - kappa;
        let rate = if disc > 0.0 { damp / 2.0 + disc.sqrt() } else { kappa.sqrt() };
        worst = worst.max(rate);
        if let Some(c) = contact {
            let mut m_normal = cable.node_mass[i] + rho_a * cable.node_length[i] * p.normal_added_mass;
            if i == n && cable.has_end_body() {
                m_normal += env.density * cable.end_body.volume * cable.end_body.added_mass;
            }
            let omega = (c.stiffness * cable.node_length[i] / m_normal).sqrt();
            let z = c.damping_ratio;
            worst = worst.max(if z > 1.0 { omega * (z + (z * z - 1.0).sqrt()) } else { omega });
        }
    }
    worst
}

/// The RK4 automatic step, s: `0.9 · 2.5 / |λ|max`.
pub fn rk4_auto(cable: &Cable, env: &Environment, contact: Option<&ContactParameters>) -> f64 {
    rk4_auto_in_stream(cable, env, contact, 0.0)
}

/// The RK4 automatic step with the end body's drag at relative stream speed `speed` (m/s).
pub fn rk4_auto_in_stream(cable: &Cable, env: &Environment, contact: Option<&ContactParameters>, speed: f64) -> f64 {
    0.9 * 2.5 / fastest_rate_in_stream(cable, env, contact, speed)
}

/// The implicit automatic step, s: `min(0.01, output_interval)`.
pub fn implicit_auto(output_interval: f64) -> f64 {
    0.01f64.min(output_interval)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{CableProperties, EndBody, EndCondition};

    #[test]
    fn paper_cable_step_matches_the_hand_formula() {
        let cable = Cable::new(CableProperties::default(), EndBody::default(), 60, EndCondition::Free).unwrap();
        let env = Environment::default();
        // Interior node: m = m' l0, κ = 4k/m, c = 4 BA/(l0 m) with BA = l0 √(EA m').
        let m = 0.0628 * 0.1;
        let kappa = 4.0 * 110e3 / 0.1 / m;
        let c = 4.0 * (110e3f64 * 0.0628).sqrt() / m;
        let disc: f64 = c * c / 4.0 - kappa;
        let rate = if disc > 0.0 { c / 2.0 + disc.sqrt() } else { kappa.sqrt() };
        assert!((fastest_rate(&cable, &env, None) - rate).abs() / rate < 1e-12);
        let dt = rk4_auto(&cable, &env, None);
        // The default contact law does not limit the step.
        assert_eq!(rk4_auto(&cable, &env, Some(&ContactParameters::default())), dt);
        assert!((dt - 2.25 / rate).abs() < 1e-15);
        assert!(dt > 8.0e-5 && dt < 9.0e-5, "dt = {dt}");
    }
}
