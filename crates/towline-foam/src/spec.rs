//! What a case is for: [`CaseSpec`], the vehicle's state and the case's size and controls.
//!
//! All vectors are in the body frame of docs/theory.md (x forward toward the bow, y to port, z up,
//! origin at the nose), SI units. The case's fluid velocity is the velocity relative to the body:
//! the onset at a point x is `−V − Ω × x` (see [`towline_core::onset::Onset`]), so angle of attack and
//! drift are simply the direction of `V`, and a steady turn is `Ω ≠ 0`.

use crate::error::{FoamError, Result};
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::hull;
use towline_vehicle::vehicle::VehicleModel;

/// Largest angle (degrees) between the onset at the nose or tail and the body's −x axis that the
/// domain and refinement layout are designed for.
pub const MAX_ONSET_ANGLE_DEG: f64 = 30.0;

pub use crate::disk::Propeller;

/// Free-stream turbulence at the far field, for the k-ω SST model.
///
/// `k = 1.5 (I |U∞|)²` and `ω = k / (ν · r)` with `r = νt/ν` the viscosity ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InflowTurbulence {
    /// Turbulence intensity I = u'/|U∞|, dimensionless. Default 0.005 (0.5 %, a quiet tow tank).
    pub intensity: f64,
    /// Eddy-to-molecular viscosity ratio νt/ν at the far field, dimensionless. Default 10.
    pub viscosity_ratio: f64,
}

impl Default for InflowTurbulence {
    fn default() -> Self {
        Self { intensity: 0.005, viscosity_ratio: 10.0 }
    }
}

impl InflowTurbulence {
    /// Turbulent kinetic energy k, m²/s², at free-stream speed `speed` (m/s).
    pub fn k(&self, speed: f64) -> f64 {
        1.5 * (self.intensity * speed).powi(2)
    }

    /// Specific dissipation rate ω, 1/s, at free-stream speed `speed` (m/s) and kinematic
    /// viscosity `nu` (m²/s).
    pub fn omega(&self, speed: f64, nu: f64) -> f64 {
        self.k(speed) / (nu * self.viscosity_ratio)
    }
}

/// Iteration count, convergence and relaxation of the steady SIMPLEC solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverControls {
    /// Maximum number of SIMPLE iterations (`endTime`, with `deltaT 1`). Default 500.
    pub iterations: usize,
    /// Initial-residual target for p (`residualControl`); the solve stops when every field is
    /// below its target. Default 1e-5.
    pub residual_p: f64,
    /// Initial-residual target for the velocity components. Default 1e-6.
    pub residual_u: f64,
    /// Initial-residual target for k and ω. Default 1e-6.
    pub residual_turbulence: f64,
    /// Write the fields every this many iterations (also at the end and on convergence).
    /// `None` (default): only at the end.
    pub write_interval: Option<usize>,
    /// Under-relaxation of the momentum equation. Default 0.9 (SIMPLEC).
    pub relax_u: f64,
    /// Under-relaxation of the k and ω equations. Default 0.7.
    pub relax_turbulence: f64,
}

impl Default for SolverControls {
    fn default() -> Self {
        Self {
            iterations: 500,
            residual_p: 1e-5,
            residual_u: 1e-6,
            residual_turbulence: 1e-6,
            write_interval: None,
            relax_u: 0.9,
            relax_turbulence: 0.7,
        }
    }
}

impl SolverControls {
    /// The defaults for `vehicle`: on AFF-8 the sail and fin junctions leave snapped cells up to
    /// ~63° non-orthogonal, where SIMPLEC at U 0.9 diverged on a 450k-cell mesh (iteration 37);
    /// U 0.7 and k/ω 0.5 are robust there.
    pub fn for_vehicle(vehicle: VehicleModel) -> Self {
        let d = Self::default();
        match vehicle {
            VehicleModel::SuboffAff8 => Self { relax_u: 0.7, relax_turbulence: 0.5, ..d },
            _ => d,
        }
    }
}

/// Everything [`crate::write_case`] needs to write a SUBOFF case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSpec {
    /// Case name (used in file headers and the manifest). Default `"suboff"`.
    pub name: String,
    /// The vehicle: `SuboffAff1` (bare hull) or `SuboffAff8` (hull, sail, stern fins; default).
    pub vehicle: VehicleModel,
    /// Velocity of the body in the body frame V, m/s. Default (4, 0, 0): straight running at
    /// 4 m/s. Angle of attack α and drift β are its direction (see [`CaseSpec::oblique`]); the
    /// onset at nose and tail must lie within [`MAX_ONSET_ANGLE_DEG`] of the −x axis.
    pub velocity: Vec3,
    /// Angular velocity of the body in the body frame Ω, rad/s. Default 0. A steady turn with
    /// yaw rate r is (0, 0, r) (positive r turns to port); the case then runs in a rotating
    /// frame (`SRFSimpleFoam`).
    pub angular_velocity: Vec3,
    /// Fluid density ρ, kg/m³ (scales the forces; the solve is kinematic). Default 1024.
    pub density: f64,
    /// Kinematic viscosity ν, m²/s. Default 1.05e-6 (water at about 18 °C).
    pub kinematic_viscosity: f64,
    /// The propeller as an actuator disk; `None` (default) for the towed, unpropelled vehicle.
    pub propeller: Option<Propeller>,
    /// Target number of cells (the background mesh and the refinement levels are scaled to
    /// it; the result is usually within ±30 %). About 20 000 is a CI smoke case, 100 000–300 000
    /// a quick study, 1 000 000 a production run. Default 250 000.
    pub cells: usize,
    /// Free-stream turbulence.
    pub turbulence: InflowTurbulence,
    /// Solver iterations and convergence.
    pub controls: SolverControls,
    /// Number of MPI ranks written to `decomposeParDict` (the runner rewrites it when run with
    /// another count). Default 1.
    pub ranks: usize,
    /// Number of prism layers on the vehicle. Default 3.
    pub layers: usize,
    /// The MPI launcher `Allrun` starts the solver with on `ranks` > 1 (`--mpirun CMD`;
    /// [`crate::launcher`]); `None`: `TOWLINE_MPIRUN`, else `mpirun`.
    pub mpirun: Option<String>,
    /// Solve a mirror-symmetric state (no drift, roll or yaw rate: straight running, angle of
    /// attack, pitching) on the half y ≥ 0 with the centreplane a symmetry plane: the
    /// time-mean flow of such a state is symmetric, while a steady solution on the whole domain
    /// leaves it, through the sail's separated trailing edge, for a lopsided one with a side
    /// force of a fifth to a third of the resistance (docs/openfoam.md "Symmetric states on the
    /// half domain"). `cells` is then the whole domain's resolution, of which the half holds
    /// about half. Default true; ignored for a state that is not symmetric.
    pub half_domain: bool,
}

impl Default for CaseSpec {
    fn default() -> Self {
        Self {
            name: "suboff".to_string(),
            vehicle: VehicleModel::SuboffAff8,
            velocity: Vec3::new(4.0, 0.0, 0.0),
            angular_velocity: Vec3::zeros(),
            density: 1024.0,
            kinematic_viscosity: 1.05e-6,
            propeller: None,
            cells: 250_000,
            turbulence: InflowTurbulence::default(),
            controls: SolverControls::default(),
            ranks: 1,
            layers: 3,
            mpirun: None,
            half_domain: true,
        }
    }
}

impl CaseSpec {
    /// Straight running of `vehicle` at `speed` m/s, other fields at their defaults.
    pub fn straight(vehicle: VehicleModel, speed: f64) -> Self {
        Self { vehicle, velocity: Vec3::new(speed, 0.0, 0.0), ..Self::default() }
    }

    /// Steady angle of attack α and drift β (degrees) at speed U (m/s):
    /// V = U (cos α cos β, −cos α sin β, −sin α). Positive α is bow up (the flow comes from
    /// below), positive β the drift angle β = atan2(−v, u).
    pub fn oblique(vehicle: VehicleModel, speed: f64, alpha_deg: f64, beta_deg: f64) -> Self {
        let (a, b) = (alpha_deg.to_radians(), beta_deg.to_radians());
        let v = Vec3::new(a.cos() * b.cos(), -a.cos() * b.sin(), -a.sin()) * speed;
        Self { vehicle, velocity: v, ..Self::default() }
    }

    /// Checks ranges and consistency; every error names the field and the rule.
    pub fn validate(&self) -> Result<()> {
        if !matches!(self.vehicle, VehicleModel::SuboffAff1 | VehicleModel::SuboffAff8) {
            return Err(FoamError::spec("vehicle", self.vehicle.name(), "an OpenFOAM case needs a surface: suboff-aff1 or suboff-aff8"));
        }
        if self.name.is_empty() || !self.name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)) {
            return Err(FoamError::spec("name", &self.name, "non-empty, letters, digits, '-', '_' and '.' only"));
        }
        let finite = |v: &Vec3| v.iter().all(|c| c.is_finite());
        if !finite(&self.velocity) || !finite(&self.angular_velocity) {
            return Err(FoamError::spec("velocity", format!("{:?}", self.velocity), "finite components"));
        }
        let speed = self.velocity.norm();
        if speed < 0.01 {
            return Err(FoamError::spec("velocity", format!("{speed} m/s"), "the body must move (|V| ≥ 0.01 m/s)"));
        }
        let onset = towline_core::onset::Onset::new(self.velocity, self.angular_velocity);
        for (where_, x) in [("nose", 0.0), ("tail", -hull::LENGTH)] {
            let u = onset.at(&Vec3::new(x, 0.0, 0.0));
            let angle = (-u.x / u.norm().max(1e-12)).clamp(-1.0, 1.0).acos().to_degrees();
            if u.norm() < 0.01 || angle > MAX_ONSET_ANGLE_DEG {
                return Err(FoamError::spec(
                    "velocity",
                    format!("V = {:?}, Ω = {:?}: onset at the {where_} {angle:.1}° off the −x axis", self.velocity, self.angular_velocity),
                    format!("forward motion with the onset within {MAX_ONSET_ANGLE_DEG}° of −x at nose and tail"),
                ));
            }
        }
        if !(self.density > 0.0 && self.density.is_finite()) {
            return Err(FoamError::spec("density", self.density, "positive, kg/m³"));
        }
        if !(self.kinematic_viscosity > 0.0 && self.kinematic_viscosity < 1.0) {
            return Err(FoamError::spec("kinematic_viscosity", self.kinematic_viscosity, "positive, m²/s"));
        }
        if !(5_000..=50_000_000).contains(&self.cells) {
            return Err(FoamError::spec("cells", self.cells, "between 5000 and 50000000"));
        }
        if self.ranks == 0 || self.ranks > 4096 {
            return Err(FoamError::spec("ranks", self.ranks, "1 to 4096"));
        }
        if self.layers > 10 {
            return Err(FoamError::spec("layers", self.layers, "0 to 10 prism layers"));
        }
        let t = &self.turbulence;
        if !(t.intensity > 0.0 && t.intensity < 1.0) {
            return Err(FoamError::spec("turbulence.intensity", t.intensity, "between 0 and 1 (fraction, not %)"));
        }
        if !(t.viscosity_ratio > 0.0 && t.viscosity_ratio.is_finite()) {
            return Err(FoamError::spec("turbulence.viscosity_ratio", t.viscosity_ratio, "positive"));
        }
        let c = &self.controls;
        if c.iterations == 0 {
            return Err(FoamError::spec("controls.iterations", c.iterations, "at least 1"));
        }
        for (f, v) in [
            ("controls.residual_p", c.residual_p),
            ("controls.residual_u", c.residual_u),
            ("controls.residual_turbulence", c.residual_turbulence),
        ] {
            if !(v > 0.0 && v < 1.0) {
                return Err(FoamError::spec(f, v, "between 0 and 1"));
            }
        }
        for (f, v) in [("controls.relax_u", c.relax_u), ("controls.relax_turbulence", c.relax_turbulence)] {
            if !(v > 0.0 && v <= 1.0) {
                return Err(FoamError::spec(f, v, "in (0, 1]"));
            }
        }
        if c.write_interval == Some(0) {
            return Err(FoamError::spec("controls.write_interval", 0, "at least 1, or None"));
        }
        if let Some(p) = &self.propeller {
            if !(p.diameter > 0.0 && p.diameter <= 2.0 * hull::R_MAX) {
                return Err(FoamError::spec("propeller.diameter", p.diameter, format!("in (0, {}] m", 2.0 * hull::R_MAX)));
            }
            let l = hull::LENGTH;
            if !(p.centre_x >= -l - 0.5 * p.diameter && p.centre_x <= -0.85 * l) {
                return Err(FoamError::spec(
                    "propeller.centre_x",
                    p.centre_x,
                    format!("behind the stern appendages: in [{:.3}, {:.3}] m", -l - 0.5 * p.diameter, -0.85 * l),
                ));
            }
            if !(p.thrust >= 0.0 && p.thrust.is_finite()) {
                return Err(FoamError::spec("propeller.thrust", p.thrust, "non-negative, N"));
            }
            crate::disk::ActuatorDisk::design(p, &onset, self.density)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_documented_values() {
        let s = CaseSpec::default();
        s.validate().unwrap();
        assert_eq!(s.velocity, Vec3::new(4.0, 0.0, 0.0));
        let p = Propeller::with_thrust(100.0);
        assert!((p.centre_x + 0.978 * 4.356).abs() < 2e-3);
        assert!((p.area() - 0.05391).abs() < 1e-4);
    }

    #[test]
    fn inflow_turbulence_matches_the_note() {
        let t = InflowTurbulence::default();
        assert!((t.k(4.0) - 6e-4).abs() < 1e-12);
        assert!((t.omega(4.0, 1.05e-6) - 57.142857).abs() < 1e-4);
    }

    #[test]
    fn oblique_velocity_signs() {
        let s = CaseSpec::oblique(VehicleModel::SuboffAff8, 4.0, 10.0, 0.0);
        assert!(s.velocity.z < 0.0 && s.velocity.x > 0.0, "bow up: body moves down relative to its axis");
        let s = CaseSpec::oblique(VehicleModel::SuboffAff8, 4.0, 0.0, 10.0);
        assert!((s.velocity.y.atan2(s.velocity.x).to_degrees() + 10.0).abs() < 1e-9);
        assert!((s.velocity.norm() - 4.0).abs() < 1e-12);
        s.validate().unwrap();
    }

    #[test]
    fn rejects_bad_input_with_the_field_named() {
        let bad = |f: &dyn Fn(&mut CaseSpec), field: &str| {
            let mut s = CaseSpec::default();
            f(&mut s);
            match s.validate() {
                Err(FoamError::InvalidSpec { field: got, .. }) => assert_eq!(got, field),
                other => panic!("{field}: {other:?}"),
            }
        };
        bad(&|s| s.vehicle = VehicleModel::None, "vehicle");
        bad(&|s| s.velocity = Vec3::new(-4.0, 0.0, 0.0), "velocity");
        bad(&|s| s.velocity = Vec3::new(0.0, 0.0, 0.0), "velocity");
        bad(&|s| s.velocity = Vec3::new(4.0, 4.0, 0.0), "velocity");
        bad(&|s| s.angular_velocity = Vec3::new(0.0, 0.0, 2.0), "velocity");
        bad(&|s| s.cells = 10, "cells");
        bad(&|s| s.ranks = 0, "ranks");
        bad(&|s| s.name = "a b".into(), "name");
        bad(&|s| s.turbulence.intensity = 5.0, "turbulence.intensity");
        bad(&|s| s.propeller = Some(Propeller { diameter: 2.0, ..Propeller::with_thrust(10.0) }), "propeller.diameter");
        bad(&|s| s.propeller = Some(Propeller { centre_x: -1.0, ..Propeller::with_thrust(10.0) }), "propeller.centre_x");
        bad(&|s| s.propeller = Some(Propeller::with_thrust(1e5)), "propeller.thrust");
    }
}
