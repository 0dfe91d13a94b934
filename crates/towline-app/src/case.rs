//! A case: a scenario assembled into the problem the engine integrates — the discretised cable,
//! the manoeuvre, the flow that follows it, the vehicle's surface for contact.

use crate::error::Result;
use crate::flow_cache::FlowCache;
use crate::manoeuvre::Manoeuvre;
use crate::track::{self, Track};
use std::sync::Arc;
use towline_core::cable::Cable;
use towline_core::flow::{FlowField, UniformFlow};
use towline_core::forces::contact::{Contact, ContactParameters};
use towline_core::kinematics::Motion;
use towline_core::surface::Surface;
use towline_core::system::CableSystem;
use towline_core::Vec3;
use towline_flow::vehicle_flow::VehicleFlow;
use towline_import::ImportedField;
use towline_io::Scenario;

/// A scenario ready to run.
pub struct Case {
    /// The scenario (as read, with every default and override applied).
    pub scenario: Scenario,
    /// The discretised cable.
    pub cable: Cable,
    /// The vehicle's prescribed motion.
    pub motion: Arc<dyn Motion>,
    /// The fluid velocity in frame E over the run.
    pub flow: Box<dyn FlowField>,
    /// The vehicle's flow fields over the manoeuvre (None for a uniform stream).
    pub track: Option<Track>,
    /// The vehicle surface (body frame), if the vehicle has one.
    pub surface: Option<std::sync::Arc<dyn Surface>>,
    /// The contact law, when contact is on.
    pub contact: Option<ContactParameters>,
    /// The tow point in the body frame, m.
    pub tow_point: Vec3,
}

impl Case {
    /// Assembles scenario `s`, taking its flow fields from `cache` (built or read there on
    /// first use, shared by every case of a sweep or study).
    pub fn build(s: &Scenario, cache: &FlowCache) -> Result<Self> {
        let cable = s.cable()?;
        let manoeuvre = Manoeuvre::of(s)?;
        let track = track::build(s, &manoeuvre, cache)?;
        let mut flow: Box<dyn FlowField> = match &track {
            None => Box::new(UniformFlow::new(s.current)),
            Some(t) => Box::new(VehicleFlow { motion: manoeuvre.motion.clone(), current: s.current, track: t.track.clone() }),
        };
        if let Some((stations, order)) = s.flow.lagrange {
            // The paper's §3 coupling: the flow at `stations` points along the cable, Lagrange-
            // interpolated to the nodes (checked by the reader: 2 ≤ stations, order < stations).
            flow = match towline_import::AlongCable::new(flow, stations, order) {
                Some(f) => Box::new(f),
                None => {
                    return Err(s
                        .invalid("flow.lagrange_stations", stations, "needs at least 2 stations and flow.lagrange_order below it")
                        .into())
                }
            };
        }
        let surface = s.vehicle.model.surface();
        let contact = (surface.is_some() && s.contact.enabled).then_some(s.contact.parameters);
        Ok(Self { scenario: s.clone(), cable, motion: manoeuvre.motion, flow, track, surface, contact, tow_point: s.vehicle.tow_point })
    }

    /// The contact model the cable system uses.
    pub fn contact(&self) -> Option<Contact<'_>> {
        match (&self.surface, self.contact) {
            (Some(s), Some(parameters)) => Some(Contact { surface: s.as_ref(), parameters }),
            _ => None,
        }
    }

    /// The cable system the engine integrates.
    pub fn system(&self) -> CableSystem<'_> {
        CableSystem {
            cable: &self.cable,
            env: self.scenario.environment,
            flow: self.flow.as_ref(),
            motion: self.motion.as_ref(),
            tow_point: self.tow_point,
            contact: self.contact(),
        }
    }

    /// The imported CFD fields the case uses.
    pub fn imported(&self) -> &[Arc<ImportedField>] {
        self.track.as_ref().map_or(&[], |t| &t.imported)
    }

    /// Notes on the flow (states, shared fields, mismatches) for the user.
    pub fn notes(&self) -> &[String] {
        self.track.as_ref().map_or(&[], |t| &t.notes)
    }
}

/// One line naming an imported field's source.
pub fn describe_import(f: &ImportedField) -> String {
    let i = f.info();
    let time = i.source.time.as_ref().map_or(String::new(), |t| format!(", time {t}"));
    format!("{}: {} `{}`{time}; {}, {}", i.source.path.display(), i.source.format, i.source.field, i.layout, i.scheme)
}
