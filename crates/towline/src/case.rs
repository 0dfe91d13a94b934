//! Builds the physical problem of a scenario: the discretised cable, the flow field, the
//! vehicle motion and the vehicle surface for contact.

use crate::Failure;
use std::sync::Arc;
use towline_core::cable::Cable;
use towline_core::flow::{FlowField, UniformFlow};
use towline_core::forces::contact::{Contact, ContactParameters};
use towline_core::kinematics::{FixedMotion, Motion, StraightMotion};
use towline_core::surface::Surface;
use towline_core::Vec3;
use towline_flow::body_frame::{BodyField, BodyFrameFlow, Onset};
use towline_flow::boundary_layer::Water;
use towline_flow::suboff_model::{PropellerOptions, SuboffFlow, SuboffFlowError, SuboffFlowOptions, ThrustOption};
use towline_import::{FrameConvention, ImportOptions, ImportSource, ImportedField, VelocityReference};
use towline_io::scenario::{FlowModel, MotionKind, Scenario, TurnSpec, VehicleModel};
use towline_vehicle::kinematics::{MotionError, Phase, PhaseOptions, PhasedMotion, SteadyMotion, TableMotion, Turn};

/// The pieces a [`towline_core::system::CableSystem`] borrows.
pub struct Case {
    /// The discretised cable.
    pub cable: Cable,
    /// The flow field.
    pub flow: Box<dyn FlowField>,
    /// The vehicle motion.
    pub motion: Arc<dyn Motion>,
    /// The built-in SUBOFF flow model, when `flow.model = "suboff"`.
    pub suboff: Option<Arc<SuboffFlow>>,
    /// The imported CFD field, when `flow.model` is `"openfoam"`, `"vtk"` or `"csv"`.
    pub imported: Option<Arc<ImportedField>>,
    /// The vehicle surface (body frame), if the vehicle has one.
    pub surface: Option<Box<dyn Surface>>,
    /// The contact law, when contact is on.
    pub contact: Option<ContactParameters>,
    /// The tow point in the body frame, m (a paper preset inside the sail is lifted onto it).
    pub tow_point: Vec3,
}

impl Case {
    /// The contact model the cable system uses.
    pub fn contact(&self) -> Option<Contact<'_>> {
        match (&self.surface, self.contact) {
            (Some(s), Some(parameters)) => Some(Contact { surface: s.as_ref(), parameters }),
            _ => None,
        }
    }
}

fn turn(speed: f64, spec: &TurnSpec) -> Result<Turn, MotionError> {
    match *spec {
        TurnSpec::YawRate { yaw_rate_deg_s, drift_deg } => Turn::new(speed, yaw_rate_deg_s.to_radians(), drift_deg),
        TurnSpec::Radius { radius, drift_deg } => Turn::from_radius(speed, radius, drift_deg),
        TurnSpec::Rudder { rudder_deg } => Turn::from_rudder(speed, rudder_deg),
    }
}

/// The vehicle's prescribed motion (for commands that need no cable).
pub fn build_motion_for(s: &Scenario) -> Result<Arc<dyn Motion>, Failure> {
    Ok(build_motion(s)?.into())
}

/// The vehicle's prescribed motion; parameter errors are bad input naming `vehicle.motion`.
fn build_motion(s: &Scenario) -> Result<Box<dyn Motion>, Failure> {
    let speed = s.vehicle.speed;
    let bad = |e: &dyn std::fmt::Display| {
        Failure::BadInput(s.invalid("vehicle.motion", format!("type = \"{}\"", s.vehicle.motion.name()), e).to_string())
    };
    Ok(match &s.vehicle.motion {
        MotionKind::Fixed => Box::new(FixedMotion),
        MotionKind::Straight => Box::new(StraightMotion { speed }),
        MotionKind::AngleOfAttack { alpha_deg, drift_deg } => {
            Box::new(SteadyMotion::angle_of_attack(speed, *alpha_deg, *drift_deg).map_err(|e| bad(&e))?)
        }
        MotionKind::Turn(spec) => Box::new(turn(speed, spec).map_err(|e| bad(&e))?),
        MotionKind::Phases { blend_time, phases } => {
            let mut list = Vec::with_capacity(phases.len());
            for p in phases {
                list.push(match &p.turn {
                    None => Phase::straight(p.duration, speed),
                    Some(t) => Phase::turn(p.duration, &turn(speed, t).map_err(|e| bad(&e))?),
                });
            }
            let options = PhaseOptions { blend_time: *blend_time, ..PhaseOptions::default() };
            Box::new(PhasedMotion::with_options(list, s.simulation.duration + 1.0, options).map_err(|e| bad(&e))?)
        }
        MotionKind::Table { path } => Box::new(
            TableMotion::from_path(path)
                .map_err(|e| Failure::BadInput(s.invalid("vehicle.motion.path", format!("\"{}\"", path.display()), e).to_string()))?,
        ),
    })
}

/// The vehicle's velocity and angular velocity relative to the water at t = 0, body frame.
pub fn body_state(s: &Scenario, motion: &dyn Motion) -> (Vec3, Vec3) {
    let pose = motion.pose(0.0);
    let inv = pose.rotation.inverse();
    (inv * (pose.velocity - s.current), inv * pose.angular_velocity)
}

/// The built-in SUBOFF flow model for the scenario's vehicle in its state at t = 0.
pub fn suboff_flow(s: &Scenario, motion: &dyn Motion) -> Result<SuboffFlow, Failure> {
    let appended = match s.vehicle.model {
        VehicleModel::SuboffAff8 => true,
        VehicleModel::SuboffAff1 => false,
        VehicleModel::None => {
            return Err(Failure::BadInput(
                s.invalid("flow.model", "\"suboff\"", "needs vehicle.model = \"suboff-aff1\" or \"suboff-aff8\"").to_string(),
            ))
        }
    };
    let (velocity, angular_velocity) = body_state(s, motion);
    let propeller = s.flow.propeller.then_some(PropellerOptions {
        diameter: s.flow.propeller_diameter,
        thrust: match s.flow.propeller_rps_kt {
            Some((rps, kt)) => ThrustOption::Coefficient { rps, kt },
            None => ThrustOption::SelfPropulsion { thrust_deduction: s.flow.thrust_deduction },
        },
    });
    let options = SuboffFlowOptions {
        appended,
        propeller,
        water: Water { density: s.environment.density, kinematic_viscosity: s.environment.kinematic_viscosity },
        grid_spacing: s.flow.grid_spacing,
        rudder: match &s.vehicle.motion {
            MotionKind::Turn(TurnSpec::Rudder { rudder_deg }) => rudder_deg.to_radians(),
            _ => 0.0,
        },
        ..Default::default()
    };
    eprintln!("towline: computing the SUBOFF flow field (potential flow, boundary layer, wakes, propeller; a few seconds)");
    SuboffFlow::new(velocity, angular_velocity, &options).map_err(|e| match e {
        SuboffFlowError::State(m) => Failure::BadInput(s.invalid("vehicle.speed", s.vehicle.speed, m).to_string()),
        other => Failure::RunFailed(format!("the SUBOFF flow model failed: {other}")),
    })
}

/// The imported CFD field of the scenario (`flow.model` = `"openfoam"`, `"vtk"` or `"csv"`),
/// taken to be the flow about the vehicle in its state at t = 0; points outside its data get
/// that state's undisturbed onset.
pub fn imported_flow(s: &Scenario, motion: &dyn Motion) -> Result<ImportedField, Failure> {
    let Some(spec) = &s.flow.import else {
        return Err(Failure::BadInput(
            s.invalid("flow.model", s.flow.model.name(), "an imported field needs flow.case or flow.path").to_string(),
        ));
    };
    let key = if s.flow.model == FlowModel::OpenFoam { "case" } else { "path" };
    let bad = |e: &dyn std::fmt::Display| {
        Failure::BadInput(s.invalid(&format!("flow.{key}"), format!("\"{}\"", spec.path.display()), e).to_string())
    };
    let source = match s.flow.model {
        FlowModel::OpenFoam => ImportSource::OpenFoam {
            case: spec.path.clone(),
            time: spec.time.parse().map_err(|e| Failure::BadInput(s.invalid("flow.time", format!("\"{}\"", spec.time), e).to_string()))?,
        },
        FlowModel::Vtk => ImportSource::Vtk { path: spec.path.clone() },
        _ => ImportSource::Csv { path: spec.path.clone() },
    };
    let mut frame = FrameConvention::preset(&spec.frame).map_err(|e| bad(&e))?;
    frame.length_scale = spec.length_scale;
    frame.velocity = if spec.velocity == "absolute" { VelocityReference::Absolute } else { VelocityReference::Relative };
    // A turning case towline wrote solves the body-relative velocity as `Urel` (SRFSimpleFoam).
    let mut field = spec.field.clone();
    if s.flow.model == FlowModel::OpenFoam && field == "U" {
        if let Ok(m) = towline_foam::Manifest::read(&spec.path) {
            field = m.velocity_field;
        }
    }
    let options = ImportOptions { frame, field, ..ImportOptions::default() };
    let (velocity, angular_velocity) = body_state(s, motion);
    eprintln!("towline: reading the flow field {}", spec.path.display());
    ImportedField::load(&source, &options, Arc::new(Onset { velocity, angular_velocity })).map_err(|e| bad(&e))
}

/// One line naming an imported field's source.
pub fn describe_import(f: &ImportedField) -> String {
    let i = f.info();
    let time = i.source.time.as_ref().map_or(String::new(), |t| format!(", time {t}"));
    format!("{}: {} `{}`{time}; {}, {}", i.source.path.display(), i.source.format, i.source.field, i.layout, i.scheme)
}

/// Assembles a scenario's problem; parameter errors are bad input.
pub fn build(s: &Scenario) -> Result<Case, Failure> {
    build_with(s, None)
}

/// Assembles a scenario's problem with an already computed SUBOFF flow (a sweep over tow points
/// shares one vehicle state's field), or computes it when `shared` is None.
pub fn build_with(s: &Scenario, shared: Option<Arc<SuboffFlow>>) -> Result<Case, Failure> {
    let cable = s.cable().map_err(|e| Failure::BadInput(e.to_string()))?;
    let motion: Arc<dyn Motion> = build_motion(s)?.into();
    let suboff = match s.flow.model {
        FlowModel::Suboff => match shared {
            Some(m) => Some(m),
            None => Some(Arc::new(suboff_flow(s, motion.as_ref())?)),
        },
        _ => None,
    };
    let imported = match s.flow.model {
        FlowModel::OpenFoam | FlowModel::Vtk | FlowModel::Csv => Some(Arc::new(imported_flow(s, motion.as_ref())?)),
        _ => None,
    };
    let body_field: Option<Arc<dyn BodyField>> = match (&suboff, &imported) {
        (Some(m), _) => Some(m.clone()),
        (_, Some(f)) => Some(f.clone()),
        _ => None,
    };
    let mut flow: Box<dyn FlowField> = match body_field {
        None => Box::new(UniformFlow::new(s.current)),
        Some(field) => Box::new(BodyFrameFlow { field, motion: motion.clone(), ambient: s.current }),
    };
    if let Some((stations, order)) = s.flow.lagrange {
        // The paper's §3 coupling: the flow at `stations` points along the cable, Lagrange-
        // interpolated to the nodes (checked by the reader: 2 ≤ stations, order < stations).
        flow = match towline_import::AlongCable::new(flow, stations, order) {
            Some(f) => Box::new(f),
            None => {
                return Err(Failure::BadInput(
                    s.invalid("flow.lagrange_stations", stations, "needs at least 2 stations and flow.lagrange_order below it").to_string(),
                ))
            }
        };
    }
    let surface = s.vehicle.model.surface();
    let tow_point = s.vehicle.tow_point;
    let contact = (surface.is_some() && s.contact.enabled).then_some(s.contact.parameters);
    Ok(Case { cable, flow, motion, suboff, imported, surface, contact, tow_point })
}
