//! The energy budget of a run (docs/theory.md "Energy budget"): the work done on the cable by
//! the tow point, by the hull through contact and by the water through drag — the drag's work
//! split by the part of the water velocity it acts with — against the changes of the cable's
//! kinetic, elastic and potential energy and the losses in internal damping and contact.
//!
//! Summing `vᵢ · (Mᵢ aᵢ = Fᵢ)` over the nodes (node 0 with the tow force that holds it on its
//! path) gives, per unit time,
//!
//! `P_tow + P_hull + P_drag = dK/dt + dE/dt + dV/dt + L_damping + L_contact`,
//!
//! with `P_drag = Σ Dᵢ·vᵢ` written as `Σ Dᵢ·(c − wᵢ) + Σ Dᵢ·d_wake,ᵢ + Σ Dᵢ·u_jet,ᵢ` where the water
//! velocity at the node is `uᵢ = c + d_wake,ᵢ + u_jet,ᵢ` (undisturbed current, the vehicle's
//! wake and boundary layer, the propeller jet) and `wᵢ = uᵢ − vᵢ` the relative velocity. In the
//! wake, where the water moves with the vehicle, `Dᵢ·d_wake,ᵢ` is positive: the wake feeds
//! energy into the cable. The powers are evaluated at the end of every accepted step (sampling
//! less often aliases the axial oscillations of a lightly damped cable: every 1 ms instead of
//! every 0.1 ms step left 2.6% of a swing's energy unaccounted) and integrated by the
//! trapezoidal rule. Where the integrator has already evaluated the forces at the new state
//! (RK4's last stage, Newton's last iterate at ρ∞ = 0: `Integrator::evaluated`) that evaluation
//! is used; otherwise the ledger evaluates once more. The added-mass term is integrated by the
//! midpoint rule over each step from the change of the mass matrix, and the energies are
//! taken only when the budget is read (at the output times); the energies are exact differences of the states. The
//! residual measures the integrator's own energy error (its numerical damping included) and the
//! parts of the model the budget leaves out (the rate of the added-mass matrix as the cable
//! turns, `½ vᵀ Ṁ v`).

use crate::cable::CableState;
use crate::forces::{axial, bending, weight};
use crate::system::{CableSystem, Workspace};
use crate::Vec3;

/// Rates of work on the cable at one state, W.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Powers {
    tow: f64,
    hull: f64,
    added_mass: f64,
    drag: f64,
    drag_wake: f64,
    drag_propeller: f64,
    damping: f64,
    contact: f64,
}

impl Powers {
    fn add_scaled(&mut self, other: &Powers, k: f64) {
        self.tow += k * other.tow;
        self.hull += k * other.hull;
        self.added_mass += k * other.added_mass;
        self.drag += k * other.drag;
        self.drag_wake += k * other.drag_wake;
        self.drag_propeller += k * other.drag_propeller;
        self.damping += k * other.damping;
        self.contact += k * other.contact;
    }
}

/// The budget's terms over a run, J (docs/theory.md "Energy budget").
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EnergyBudget {
    /// Work done on the cable at the tow point, ∫ F_tow · v₀ dt.
    pub tow_work: f64,
    /// Work done on the cable by the moving hull through contact, ∫ Σ F_c · v_surface dt.
    pub hull_work: f64,
    /// Work of the added-mass reaction as the cable turns, ∫ Σ ½ vᵀ Ṁ v dt: with the mass
    /// matrix `M = a I + b q qᵀ` of docs/theory.md the equations of motion `M a = F` leave out
    /// this gyroscopic term, so the model exchanges this energy with the water.
    pub added_mass_work: f64,
    /// Work done by the drag, ∫ Σ D · v dt (the sum of the three parts below).
    pub drag_work: f64,
    /// The part exchanged with the undisturbed water (the current) and dissipated relative to
    /// it, ∫ Σ D · (c − w) dt.
    pub drag_work_stream: f64,
    /// The part exchanged with the vehicle's wake and boundary layer, ∫ Σ D · d_wake dt.
    pub drag_work_wake: f64,
    /// The part exchanged with the propeller jet, ∫ Σ D · u_jet dt.
    pub drag_work_propeller: f64,
    /// Change of kinetic energy (with added mass), J.
    pub kinetic: f64,
    /// Change of elastic energy (axial and bending), J.
    pub elastic: f64,
    /// Change of potential energy (weight minus buoyancy), J.
    pub potential: f64,
    /// Energy dissipated by internal (axial) damping, ≥ 0.
    pub damping_loss: f64,
    /// Energy dissipated in contact (normal damping and friction; with the penalty spring's
    /// stored energy, which is small), −∫ Σ F_c · (v − v_surface) dt.
    pub contact_loss: f64,
    /// Work in minus energy gained and lost: `tow + hull + drag − (kinetic + elastic +
    /// potential + damping + contact)`.
    pub residual: f64,
    /// |residual| over the largest of |tow work|, |drag work| and the energies' changes
    /// (the tow work in a tow; in a fixed current the drag's).
    pub residual_fraction: f64,
}

/// Accumulates [`EnergyBudget`] over a run: call [`Self::new`] at the start, [`Self::step`]
/// after every accepted step, [`Self::budget`] at any time. Allocates only in `new`.
#[derive(Debug, Clone)]
pub struct EnergyLedger {
    ws: Workspace,
    jet: Vec<Vec3>,
    /// Tangents and velocities at the last sample (for the added-mass term).
    last_q: Vec<Vec3>,
    last_v: Vec<Vec3>,
    start: [f64; 3],
    last_time: f64,
    last: Powers,
    sums: Powers,
    energies: [f64; 3],
}

impl EnergyLedger {
    /// A ledger starting at `state`.
    pub fn new(system: &CableSystem, state: &CableState) -> Self {
        let mut l = Self {
            ws: system.workspace(),
            jet: vec![Vec3::zeros(); state.nodes()],
            last_q: vec![Vec3::zeros(); state.nodes()],
            last_v: state.velocities.clone(),
            start: [0.0; 3],
            last_time: state.time,
            last: Powers::default(),
            sums: Powers::default(),
            energies: [0.0; 3],
        };
        system.evaluate(state.time, &state.positions, &state.velocities, &mut l.ws, false);
        l.last = powers_from(system, state, &l.ws, &mut l.jet);
        l.last_q.copy_from_slice(&l.ws.tangents);
        l.start = energies_from(system, state, &l.ws);
        l.energies = l.start;
        l
    }

    /// Adds the step that ended at `state` (trapezoidal rule on the powers); `evaluated`, if
    /// given, is a workspace already evaluated at `state` (it saves an evaluation).
    pub fn step(&mut self, system: &CableSystem, state: &CableState, evaluated: Option<&Workspace>) {
        if state.time > self.last_time {
            let ws = match evaluated {
                Some(ws) => ws,
                None => {
                    system.evaluate(state.time, &state.positions, &state.velocities, &mut self.ws, false);
                    &self.ws
                }
            };
            let now = powers_from(system, state, ws, &mut self.jet);
            let added = added_mass_work(ws, &state.velocities, &mut self.last_q, &mut self.last_v);
            self.add(now, added, state.time);
        }
    }

    /// Brings the budget up to `state` and takes its energies (call at an output time, before
    /// [`Self::budget`]): the energies are only needed there, not at every step.
    pub fn catch_up(&mut self, system: &CableSystem, state: &CableState) {
        system.evaluate(state.time, &state.positions, &state.velocities, &mut self.ws, false);
        if state.time > self.last_time {
            let now = powers_from(system, state, &self.ws, &mut self.jet);
            let added = added_mass_work(&self.ws, &state.velocities, &mut self.last_q, &mut self.last_v);
            self.add(now, added, state.time);
        }
        self.energies = energies_from(system, state, &self.ws);
    }

    fn add(&mut self, now: Powers, added_mass: f64, time: f64) {
        let h = time - self.last_time;
        self.sums.add_scaled(&self.last, 0.5 * h);
        self.sums.add_scaled(&now, 0.5 * h);
        self.sums.added_mass += added_mass;
        self.last = now;
        self.last_time = time;
    }

    /// The budget from the start to the last [`Self::catch_up`].
    pub fn budget(&self) -> EnergyBudget {
        let s = &self.sums;
        let [k, e, v] = [0, 1, 2].map(|j| self.energies[j] - self.start[j]);
        let drag_stream = s.drag - s.drag_wake - s.drag_propeller;
        let residual = s.tow + s.hull + s.added_mass + s.drag - (k + e + v + s.damping + s.contact);
        let scale = [s.tow, s.drag, k, e, v].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        EnergyBudget {
            tow_work: s.tow,
            hull_work: s.hull,
            added_mass_work: s.added_mass,
            drag_work: s.drag,
            drag_work_stream: drag_stream,
            drag_work_wake: s.drag_wake,
            drag_work_propeller: s.drag_propeller,
            kinetic: k,
            elastic: e,
            potential: v,
            damping_loss: s.damping,
            contact_loss: s.contact,
            residual,
            residual_fraction: if scale > 0.0 { residual.abs() / scale } else { 0.0 },
        }
    }
}

/// Kinetic (with added mass), elastic (axial and bending) and potential energy at `state`
/// from `ws`, evaluated there, J.
fn energies_from(system: &CableSystem, state: &CableState, ws: &Workspace) -> [f64; 3] {
    let cable = system.cable;
    let v = &state.velocities;
    [
        v.iter().zip(&ws.masses).map(|(v, m)| 0.5 * v.dot(&m.apply(v))).sum(),
        axial::elastic_energy(cable, &ws.segments)
            + bending::energy(cable.properties.bending_stiffness, cable.segment_length, &ws.segments),
        weight::potential_energy(cable, &system.env, &state.positions),
    ]
}

/// The powers at `state` from `ws`, evaluated there; `jet` is scratch for the propeller's
/// velocities.
fn powers_from(system: &CableSystem, state: &CableState, ws: &Workspace, jet: &mut [Vec3]) -> Powers {
    let (t, x, v) = (state.time, &state.positions, &state.velocities);
    let h = 1e-6;
    let a0 = (system.tow_kinematics(t + h).1 - system.tow_kinematics(t - h).1) / (2.0 * h);
    let tow = system.tow_force(ws, &a0).dot(&v[0]);
    let current = system.flow.free_stream(t);
    let split = current.is_some() && !system.flow.is_uniform();
    if split {
        system.flow.propeller_velocities(t, x, jet);
    }
    let mut p = Powers { tow, ..Powers::default() };
    for i in 0..x.len() {
        let d = ws.drag[i];
        p.drag += d.dot(&v[i]);
        if let (true, Some(c)) = (split, current) {
            let jet = jet[i];
            p.drag_propeller += d.dot(&jet);
            p.drag_wake += d.dot(&(ws.fluid[i] - c - jet));
        }
    }
    if system.contact.is_some() {
        for (c, vi) in ws.contact.iter().zip(v) {
            if c.force != Vec3::zeros() {
                p.hull += c.force.dot(&c.surface_velocity);
                p.contact -= c.force.dot(&(vi - c.surface_velocity));
            }
        }
    }
    p.damping = ws.segments.iter().map(|s| (s.force - s.tension) * s.rate).sum();
    p
}

/// The added-mass term over one sample interval, J: `∫ ½ vᵀ Ṁ v dt` by the midpoint rule,
/// `Σ ½ b ((v̄·q₁)² − (v̄·q₀)²)` with `M = a I + b q qᵀ` and v̄ the mean velocity; updates
/// `last_q`, `last_v` to the new sample.
fn added_mass_work(ws: &Workspace, v: &[Vec3], last_q: &mut [Vec3], last_v: &mut [Vec3]) -> f64 {
    let mut w = 0.0;
    for i in 0..v.len() {
        let m = &ws.masses[i];
        if m.b != 0.0 {
            let mean = (v[i] + last_v[i]) * 0.5;
            let (a, b) = (mean.dot(&m.q), mean.dot(&last_q[i]));
            w += 0.5 * m.b * (a * a - b * b);
        }
        last_q[i] = m.q;
        last_v[i] = v[i];
    }
    w
}
