//! OpenFOAM as the high-fidelity engine (docs/openfoam.md): the case description of a
//! scenario's vehicle state, and towline-foam's errors sorted by who can fix them.

use crate::error::{AppError, Result};
use crate::flow_cache::FlowCache;
use crate::flow_query::suboff_model_forces;
use crate::manoeuvre::Manoeuvre;
use crate::state::VehicleState;
use towline_foam::{CaseSpec, FoamError, Propeller, SolverControls};
use towline_io::scenario::{Scenario, VehicleModel};

/// towline-foam's errors: a refused folder or a bad specification is bad input.
pub fn foam_error(e: FoamError) -> AppError {
    match e {
        FoamError::InvalidSpec { .. }
        | FoamError::DirectoryNotEmpty { .. }
        | FoamError::NotAFolder { .. }
        | FoamError::WouldReplace { .. }
        | FoamError::NotACase { .. } => AppError::Input(e.to_string()),
        other => AppError::Failed(other.to_string()),
    }
}

/// The case description of scenario `s`: the vehicle's body-frame state at t = 0, the water,
/// and the propeller's thrust set as in the built-in model (T = R/(1 − t) with the built-in
/// model's own resistance R, or ρ n² D⁴ K_T); `cells` target cells on `np` ranks.
pub fn case_spec(
    s: &Scenario,
    cells: usize,
    np: usize,
    iterations: Option<usize>,
    mpirun: Option<&str>,
    cache: &FlowCache,
) -> Result<CaseSpec> {
    let vehicle = match s.vehicle.model {
        VehicleModel::SuboffAff1 | VehicleModel::SuboffAff8 => s.vehicle.model,
        VehicleModel::None => {
            return Err(s
                .invalid("vehicle.model", "\"none\"", "an OpenFOAM case needs a vehicle (\"suboff-aff1\" or \"suboff-aff8\")")
                .into())
        }
    };
    let m = Manoeuvre::of(s)?;
    let state = VehicleState::of_pose(&m.motion.pose(0.0), &s.current, m.stretches[0].rudder);
    let propeller = if s.flow.propeller {
        let thrust = match s.flow.propeller_rps_kt {
            Some((rps, kt)) => s.environment.density * rps * rps * s.flow.propeller_diameter.powi(4) * kt,
            // Self-propulsion: the built-in model's thrust T = R/(1 − t).
            None => suboff_model_forces(s, &state, cache)?.thrust,
        };
        Some(Propeller { diameter: s.flow.propeller_diameter, ..Propeller::with_thrust(thrust) })
    } else {
        None
    };
    let mut controls = SolverControls::for_vehicle(vehicle);
    if let Some(n) = iterations {
        controls.iterations = n;
    }
    let spec = CaseSpec {
        name: s.name.clone(),
        vehicle,
        velocity: state.velocity,
        angular_velocity: state.rates,
        density: s.environment.density,
        kinematic_viscosity: s.environment.kinematic_viscosity,
        propeller,
        cells,
        ranks: np.max(1),
        controls,
        mpirun: mpirun.map(str::to_string),
        ..CaseSpec::default()
    };
    spec.validate().map_err(|e| AppError::Input(format!("{}: {e}", s.origin("vehicle"))))?;
    Ok(spec)
}
