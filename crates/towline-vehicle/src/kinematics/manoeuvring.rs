//! A linear sway–yaw manoeuvring model of SUBOFF: from a rudder angle to a steady turn
//! (docs/kinematics.md). The derivation, its sources and its limits are in the repository's
//! `docs/manoeuvring.md`.
//!
//! **Equations.** About the centre of buoyancy (= centre of gravity, neutral buoyancy), at
//! forward speed U, the steady linear sway and yaw equations (SNAME form, Gertler & Hagen) are
//!
//! [Y'_v, Y'_r − m'; N'_v, N'_r] · [v'; r'] = −[Y'_δ; N'_δ] δ,
//!
//! with v' = v/U, r' = r L/U, forces on ½ρL²U², moments on ½ρL³U², m' = m/(½ρL³), the rate
//! derivatives Y'_r, N'_v on ½ρL³U and ½ρL³U, N'_r on ½ρL⁴U, Y'_v on ½ρL²U, and δ in radians.
//! The turn is stable when the stability index C = Y'_v N'_r − N'_v (Y'_r − m') > 0. In a steady
//! turn the yaw rate is r = r' U/L, the radius of the centre of buoyancy's path is L/r', and its
//! drift is β = atan(−v') (docs/theory.md).
//!
//! **Signs** (the frame of docs/theory.md: y to port, z up; r > 0 turns to port). Derivatives in v and
//! r are the same numbers as in the SNAME frame (y to starboard, z down), since both the force or
//! moment and the velocity change sign. A positive rudder angle deflects the trailing edges of the
//! vertical stern fins (the rudders) to port, as in SNAME, and turns the vehicle to port; Y'_δ and
//! N'_δ therefore have the opposite signs to their SNAME values.
//!
//! **Derivatives of SUBOFF AFF-8** ([`SwayYawDerivatives::suboff_aff8`]). Published captive-model
//! derivatives (Roddy 1990, DTRC/SHD-1298-08) could not be read with the tools available to this
//! project, so they are estimated from the geometry of Groves, Huang & Chang (1989,
//! DTRC/SHD-1298-01): the hull by slender-body theory with the viscous cut-off of Jones/Hopkins
//! (lift develops only ahead of the station x₀ of steepest area decrease); the sail and the
//! rudder pair as lifting surfaces, with lift slopes from lifting-line theory (Helmbold's
//! low-aspect-ratio form) and the slender-body wing–body interference factor (1 + τ)² at body
//! incidence (Pitts, Nielsen & Kaattari 1957, NACA Report 1307); the rudder force of the two
//! deflected panels on their own. Expect ±30–50 % on the turning rate.

use super::error::{finite, MotionError};
use super::turn::Turn;
use towline_core::Vec3;

/// Non-dimensional linear sway–yaw derivatives (SNAME normalisation, see the module docs) and
/// the vehicle data they refer to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwayYawDerivatives {
    /// Y'_v = Y_v/(½ρL²U).
    pub y_v: f64,
    /// Y'_r = Y_r/(½ρL³U).
    pub y_r: f64,
    /// N'_v = N_v/(½ρL³U).
    pub n_v: f64,
    /// N'_r = N_r/(½ρL⁴U).
    pub n_r: f64,
    /// Y'_δ = Y_δ/(½ρL²U²), per radian of rudder (positive rudder turns to port).
    pub y_delta: f64,
    /// N'_δ = N_δ/(½ρL³U²), per radian of rudder.
    pub n_delta: f64,
    /// Mass m' = m/(½ρL³).
    pub mass: f64,
    /// Reference length L, m.
    pub length: f64,
    /// The point the moments refer to (centre of buoyancy and gravity), body frame, m.
    pub reference_point: Vec3,
}

/// The steady turn that a rudder angle gives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RudderResponse {
    /// Rudder angle, deg (positive turns to port).
    pub rudder_deg: f64,
    /// Non-dimensional sway velocity v' = v/U of the reference point.
    pub v_prime: f64,
    /// Non-dimensional yaw rate r' = r L/U.
    pub r_prime: f64,
    /// Yaw rate r, rad/s (positive to port).
    pub yaw_rate: f64,
    /// Signed turning radius of the reference point's path, m (positive to port).
    pub radius: f64,
    /// Drift angle β = atan(−v') of the reference point, deg.
    pub drift_deg: f64,
}

/// Largest rudder angle the linear model accepts, deg.
pub const MAX_RUDDER_DEG: f64 = 35.0;

impl SwayYawDerivatives {
    /// The estimate for SUBOFF AFF-8 described in the module docs and `docs/manoeuvring.md`.
    pub fn suboff_aff8() -> Self {
        suboff::derivatives()
    }

    /// The stability index C = Y'_v N'_r − N'_v (Y'_r − m'); the steady turn is stable when
    /// C > 0.
    pub fn stability_index(&self) -> f64 {
        self.y_v * self.n_r - self.n_v * (self.y_r - self.mass)
    }

    /// The steady (v', r') for a rudder angle `rudder` in radians, by Cramer's rule; an error if
    /// the model is directionally unstable (C ≤ 0), where no steady turn is reached.
    pub fn steady_state(&self, rudder: f64) -> Result<(f64, f64), MotionError> {
        let c = self.stability_index();
        if c.is_nan() || c <= 0.0 {
            return Err(MotionError::DirectionallyUnstable { index: c });
        }
        let (b1, b2) = (-self.y_delta * rudder, -self.n_delta * rudder);
        let a12 = self.y_r - self.mass;
        Ok(((b1 * self.n_r - a12 * b2) / c, (self.y_v * b2 - self.n_v * b1) / c))
    }

    /// The steady turn at approach speed `speed` (m/s) for `rudder_deg` (deg, |δ| ≤
    /// [`MAX_RUDDER_DEG`]).
    pub fn rudder_response(&self, speed: f64, rudder_deg: f64) -> Result<RudderResponse, MotionError> {
        let speed = finite("speed (m/s)", speed)?;
        let rudder_deg = finite("rudder angle (deg)", rudder_deg)?;
        if rudder_deg.abs() > MAX_RUDDER_DEG {
            return Err(MotionError::OutOfRange {
                parameter: "rudder angle (deg)",
                value: rudder_deg,
                rule: "the linear manoeuvring model holds for |rudder| <= 35 degrees",
            });
        }
        let (v_prime, r_prime) = self.steady_state(rudder_deg.to_radians())?;
        Ok(RudderResponse {
            rudder_deg,
            v_prime,
            r_prime,
            yaw_rate: r_prime * speed / self.length,
            radius: if r_prime == 0.0 { f64::INFINITY } else { self.length / r_prime },
            drift_deg: (-v_prime).atan().to_degrees(),
        })
    }
}

impl Turn {
    /// The steady turn of SUBOFF AFF-8 at approach speed `speed` (m/s) with rudder `rudder_deg`
    /// (deg, positive to port), from [`SwayYawDerivatives::suboff_aff8`]: speed and drift refer
    /// to the centre of buoyancy.
    pub fn from_rudder(speed: f64, rudder_deg: f64) -> Result<Turn, MotionError> {
        Self::from_rudder_with(&SwayYawDerivatives::suboff_aff8(), speed, rudder_deg)
    }

    /// The steady turn that `model` gives at `speed` (m/s) with rudder `rudder_deg` (deg).
    pub fn from_rudder_with(model: &SwayYawDerivatives, speed: f64, rudder_deg: f64) -> Result<Turn, MotionError> {
        let response = model.rudder_response(speed, rudder_deg)?;
        Turn::at_point(speed, response.yaw_rate, response.drift_deg, model.reference_point)
    }
}

/// The SUBOFF AFF-8 estimate. Lengths in m, measured aft of the nose unless stated; geometry
/// from Groves, Huang & Chang (1989), integrals computed from its Table 1–3 equations.
mod suboff {
    use super::SwayYawDerivatives;
    use towline_core::Vec3;

    /// Reference length L (overall length), m.
    const LENGTH: f64 = 4.356;
    /// Centre of buoyancy of the hull, m aft of the nose (0.4611 L; the appendages move it by
    /// 1.5 mm).
    const X_B: f64 = 2.0086;
    /// Displaced volume of AFF-8: hull 0.69921, sail 0.00400, four fins 0.00251 m³.
    const VOLUME: f64 = 0.70572;
    /// Station of steepest decrease of the hull's section area, m (0.8474 L), and the radius
    /// there, m.
    const X0: f64 = 3.6913;
    const R0: f64 = 0.18951;
    /// ∫₀^{x₀} π r² dx (hull volume ahead of x₀), m³, and ∫₀^{x₀} π r² (x_B − x) dx, m⁴.
    const VOLUME_AHEAD: f64 = 0.67740;
    const MOMENT_AHEAD: f64 = 0.039986;
    /// Stern fin (rudder) panel: root radius (hull radius at mid-chord), tip radius, root and tip
    /// chords (c = 0.88859 ft − 0.466308 r, Groves Table 3), m; quarter chord of the mean
    /// aerodynamic chord, m aft of the nose (0.8879 L).
    const FIN_ROOT: f64 = 0.11912;
    const FIN_TIP: f64 = 0.254;
    const FIN_ROOT_CHORD: f64 = 0.21529;
    const FIN_TIP_CHORD: f64 = 0.15240;
    const FIN_X: f64 = 3.8678;
    /// Sail: chord, height above the hull top (to the cap), hull radius at its root, m; quarter
    /// chord, m aft of the nose.
    const SAIL_CHORD: f64 = 0.3683;
    const SAIL_HEIGHT: f64 = 0.20558;
    const SAIL_ROOT: f64 = 0.254;
    const SAIL_X: f64 = 1.0165;

    /// Lift slope of a wing of aspect ratio `a`, per radian: Helmbold's form of lifting-line
    /// theory, 2πA / (2 + √(A² + 4)) (→ Prandtl's 2πA/(A + 2) at large A, → πA/2 at small A).
    pub(super) fn lift_slope(a: f64) -> f64 {
        2.0 * std::f64::consts::PI * a / (2.0 + (a * a + 4.0).sqrt())
    }

    /// Slender-body wing–body interference at body incidence, K_W(B) + K_B(W) = (1 + τ)², with
    /// τ the body radius over the fin-tip radius (Pitts, Nielsen & Kaattari 1957).
    fn interference(tau: f64) -> f64 {
        (1.0 + tau) * (1.0 + tau)
    }

    /// Adds a lifting surface of non-dimensional lift k = gain S C_Lα / L² at ξ = (x − x_B)/L
    /// (body x, positive forward): Y'_v = −k, N'_v = Y'_r = −k ξ, N'_r = −k ξ².
    fn add_surface(d: &mut SwayYawDerivatives, k: f64, xi: f64) {
        d.y_v -= k;
        d.n_v -= k * xi;
        d.y_r -= k * xi;
        d.n_r -= k * xi * xi;
    }

    pub(super) fn derivatives() -> SwayYawDerivatives {
        let l = LENGTH;
        // Hull, slender-body theory up to x₀ (body x positive forward, ξ₀ = x₀ − x_B < 0):
        // Y_v = −U a₀, N_v = −U (a₀ ξ₀ + ∇₀), Y_r = −U a₀ ξ₀, N_r = −U (a₀ ξ₀² + ∫ a ξ), a = ρπr².
        let a0 = std::f64::consts::PI * R0 * R0;
        let xi0 = -(X0 - X_B);
        let mut d = SwayYawDerivatives {
            y_v: -2.0 * a0 / (l * l),
            y_r: -2.0 * a0 * xi0 / l.powi(3),
            n_v: -2.0 * (a0 * xi0 + VOLUME_AHEAD) / l.powi(3),
            n_r: -2.0 * (a0 * xi0 * xi0 + MOMENT_AHEAD) / l.powi(4),
            y_delta: 0.0,
            n_delta: 0.0,
            mass: 2.0 * VOLUME / l.powi(3),
            length: l,
            reference_point: Vec3::new(-X_B, 0.0, 0.0),
        };
        // Upper and lower rudder panels: joined they form a wing of span 2s and area 2S_f.
        let span = FIN_TIP - FIN_ROOT;
        let fin_area = 0.5 * (FIN_ROOT_CHORD + FIN_TIP_CHORD) * span;
        let fin_slope = lift_slope((2.0 * span).powi(2) / (2.0 * fin_area));
        let fin_k = 2.0 * fin_area * fin_slope / (l * l);
        let fin_xi = -(FIN_X - X_B) / l;
        add_surface(&mut d, interference(FIN_ROOT / FIN_TIP) * fin_k, fin_xi);
        // Sail: one panel on the hull, aspect ratio 2h²/S with the hull as reflection plane.
        let sail_area = SAIL_CHORD * SAIL_HEIGHT;
        let sail_slope = lift_slope(2.0 * SAIL_HEIGHT * SAIL_HEIGHT / sail_area);
        let sail_k = sail_area * sail_slope / (l * l);
        add_surface(&mut d, interference(SAIL_ROOT / (SAIL_ROOT + SAIL_HEIGHT)) * sail_k, -(SAIL_X - X_B) / l);
        // Rudder deflection: the two panels' lift, −k per radian, at the fins' quarter chord.
        d.y_delta = -fin_k;
        d.n_delta = -fin_k * fin_xi;
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lifting_line_limits() {
        let pi = std::f64::consts::PI;
        assert!((suboff::lift_slope(1e-6) / 1e-6 - pi / 2.0).abs() < 1e-6);
        let a = 1e4;
        assert!((suboff::lift_slope(a) - 2.0 * pi * a / (a + 2.0)).abs() < 1e-3);
    }

    #[test]
    fn suboff_derivatives_have_the_expected_signs_and_stability() {
        let d = SwayYawDerivatives::suboff_aff8();
        assert!(d.y_v < 0.0 && d.n_v < 0.0 && d.y_r > 0.0 && d.n_r < 0.0);
        assert!(d.y_delta < 0.0 && d.n_delta > 0.0);
        assert!(d.stability_index() > 0.0);
        assert!((d.mass - 0.01707).abs() < 1e-4);
    }

    /// A positive rudder turns to port with the centre of buoyancy sliding outward (to
    /// starboard), so the drift is positive; the response is odd and linear in the rudder.
    #[test]
    fn rudder_turns_to_port() {
        let d = SwayYawDerivatives::suboff_aff8();
        let r8 = d.rudder_response(4.0, 8.0).unwrap();
        assert!(r8.yaw_rate > 0.0 && r8.radius > 0.0 && r8.drift_deg > 0.0);
        let m8 = d.rudder_response(4.0, -8.0).unwrap();
        assert!((m8.yaw_rate + r8.yaw_rate).abs() < 1e-15);
        let r4 = d.rudder_response(4.0, 4.0).unwrap();
        assert!((2.0 * r4.r_prime - r8.r_prime).abs() < 1e-12);
        // The nondimensional turn does not depend on speed.
        assert!((d.rudder_response(2.0, 8.0).unwrap().radius - r8.radius).abs() < 1e-9);
        assert!(d.rudder_response(4.0, 40.0).is_err());
        assert_eq!(d.rudder_response(4.0, 0.0).unwrap().radius, f64::INFINITY);
    }

    #[test]
    fn turn_from_rudder_refers_to_the_centre_of_buoyancy() {
        let d = SwayYawDerivatives::suboff_aff8();
        let turn = Turn::from_rudder(4.0, 8.0).unwrap();
        let r = d.rudder_response(4.0, 8.0).unwrap();
        assert!((turn.radius_of(&d.reference_point) - r.radius).abs() < 1e-9);
        assert!((turn.drift_deg() - r.drift_deg).abs() < 1e-12);
    }

    #[test]
    fn an_unstable_model_has_no_steady_turn() {
        let mut d = SwayYawDerivatives::suboff_aff8();
        d.n_v = -0.05;
        assert!(matches!(d.steady_state(0.1), Err(MotionError::DirectionallyUnstable { .. })));
    }

    /// Prints the rudder table of docs/manoeuvring.md (`cargo test -- --nocapture rudder_table`).
    #[test]
    fn rudder_table() {
        let d = SwayYawDerivatives::suboff_aff8();
        println!("{d:#?}\nC = {:.4e}", d.stability_index());
        for delta in [2.0, 5.0, 8.0, 12.0] {
            let r = d.rudder_response(4.0, delta).unwrap();
            println!(
                "{delta:>4} deg: r' = {:.4}, v' = {:.4}, r = {:.4} rad/s ({:.2} deg/s), R = {:.1} m ({:.2} L), drift = {:.2} deg",
                r.r_prime,
                r.v_prime,
                r.yaw_rate,
                r.yaw_rate.to_degrees(),
                r.radius,
                r.radius / d.length,
                r.drift_deg
            );
        }
    }
}
