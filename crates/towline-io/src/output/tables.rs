//! CSV tables: `final_shape.csv` and `timeseries.csv` (docs/outputs.md).

use super::Frame;
use std::fmt::Write;
use towline_core::energy_budget::EnergyBudget;
use towline_core::Vec3;

/// One row of `timeseries.csv`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeseriesRow {
    /// Time, s.
    pub t: f64,
    /// Tow point, frame E, m.
    pub tow: Vec3,
    /// Free end, frame E, m.
    pub end: Vec3,
    /// Tension at the tow point, N.
    pub tow_tension: f64,
    /// Kinetic energy with added mass, J.
    pub kinetic_energy: f64,
    /// Elastic energy, J.
    pub elastic_energy: f64,
    /// Potential energy of weight minus buoyancy, J.
    pub potential_energy: f64,
    /// Force of the tow point on the cable, N.
    pub tow_force: Vec3,
    /// Power delivered at the tow point, W.
    pub tow_power: f64,
    /// The energy budget from the start to this time (docs/theory.md "Energy budget").
    pub budget: EnergyBudget,
}

/// `final_shape.csv`: `node,s,x,y,z,xb,yb,zb,tension`.
pub fn write_final_shape(frame: &Frame, segment_length: f64) -> String {
    let mut out = String::from("node,s,x,y,z,xb,yb,zb,tension\n");
    for i in 0..frame.positions.len() {
        let (x, b) = (frame.positions[i], frame.body_positions[i]);
        let _ = writeln!(out, "{i},{},{},{},{},{},{},{},{}", i as f64 * segment_length, x.x, x.y, x.z, b.x, b.y, b.z, frame.tensions[i]);
    }
    out
}

/// `timeseries.csv`.
pub fn write_timeseries(rows: &[TimeseriesRow]) -> String {
    let mut out = String::from(
        "t,tow_x,tow_y,tow_z,end_x,end_y,end_z,tow_tension,kinetic_energy,elastic_energy,potential_energy,tow_force_x,tow_force_y,tow_force_z,tow_power,tow_work,hull_work,drag_work,drag_work_stream,drag_work_wake,drag_work_propeller,damping_loss,contact_loss,energy_residual\n",
    );
    for r in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.t,
            r.tow.x,
            r.tow.y,
            r.tow.z,
            r.end.x,
            r.end.y,
            r.end.z,
            r.tow_tension,
            r.kinetic_energy,
            r.elastic_energy,
            r.potential_energy,
            r.tow_force.x,
            r.tow_force.y,
            r.tow_force.z,
            r.tow_power,
            r.budget.tow_work,
            r.budget.hull_work,
            r.budget.drag_work,
            r.budget.drag_work_stream,
            r.budget.drag_work_wake,
            r.budget.drag_work_propeller,
            r.budget.damping_loss,
            r.budget.contact_loss,
            r.budget.residual
        );
    }
    out
}
