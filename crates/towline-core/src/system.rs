//! The assembled equations of motion of the lumped-mass cable (docs/theory.md):
//! `M_i(x) ẍ_i = F_i(x, ẋ, t)` for the free nodes, with node 0 following the tow point and,
//! for an anchored cable, node N held still.
//!
//! `F_i` sums axial tension and damping, bending, weight and buoyancy, cable drag and the end
//! body's drag; `M_i` includes added mass. The fluid velocity comes from a [`FlowField`]
//! queried at all node positions once per evaluation.

use crate::blocktri::BlockTridiagonal;
use crate::cable::{Cable, EndCondition};
use crate::environment::Environment;
use crate::flow::FlowField;
use crate::forces::added_mass::{self, NodeMass};
use crate::forces::axial::{self, Segment};
use crate::forces::contact::{Contact, NodeContact};
use crate::forces::drag::{self, DragCoefficients};
use crate::forces::{bending, end_body, node_tangent, tangent_derivatives, weight};
use crate::kinematics::{Motion, Pose};
use crate::{Mat3, Vec3};

/// A cable, its surroundings and the prescribed motion of its ends: the problem to integrate.
#[derive(Clone, Copy)]
pub struct CableSystem<'a> {
    /// The discretised cable.
    pub cable: &'a Cable,
    /// Water and gravity.
    pub env: Environment,
    /// The fluid velocity field.
    pub flow: &'a dyn FlowField,
    /// The vehicle's prescribed motion.
    pub motion: &'a dyn Motion,
    /// The tow point in the body frame S, m.
    pub tow_point: Vec3,
    /// Contact with the vehicle's surface, if there is a vehicle.
    pub contact: Option<Contact<'a>>,
}

/// Scratch space for force evaluations, sized once per cable; evaluations allocate nothing.
#[derive(Debug, Clone)]
pub struct Workspace {
    /// Segment geometry and axial forces.
    pub segments: Vec<Segment>,
    /// Node tangents.
    pub tangents: Vec<Vec3>,
    /// Fluid velocity at each node, m/s (frame E).
    pub fluid: Vec<Vec3>,
    /// Weight and buoyancy per node, N (constant).
    pub weight: Vec<Vec3>,
    /// Drag per node (cable and end body), N.
    pub drag: Vec<Vec3>,
    /// ∂(drag)/∂(relative velocity) per node, kg/s (with the Jacobians).
    pub drag_jacobian: Vec<Mat3>,
    /// Total force per node, N.
    pub forces: Vec<Vec3>,
    /// Node mass matrices.
    pub masses: Vec<NodeMass>,
    /// Contact force, derivatives and penetration per node (zero where not touching).
    pub contact: Vec<NodeContact>,
    /// ∂F/∂x, N/m.
    pub stiffness: BlockTridiagonal,
    /// ∂F/∂v, N·s/m.
    pub damping: BlockTridiagonal,
    /// The vehicle's pose at the last evaluation.
    pub pose: Pose,
}

impl<'a> CableSystem<'a> {
    /// `cable` in `flow`, towed by `motion` from the body origin, in the default water
    /// ([`Environment::default`]), without contact.
    pub fn new(cable: &'a Cable, flow: &'a dyn FlowField, motion: &'a dyn Motion) -> Self {
        Self { cable, env: Environment::default(), flow, motion, tow_point: Vec3::zeros(), contact: None }
    }

    /// The same system in water and gravity `env`.
    pub fn with_env(self, env: Environment) -> Self {
        Self { env, ..self }
    }

    /// The same system towed from `tow_point` (body frame, m).
    pub fn with_tow_point(self, tow_point: Vec3) -> Self {
        Self { tow_point, ..self }
    }

    /// The same system with contact against a vehicle surface.
    pub fn with_contact(self, contact: Contact<'a>) -> Self {
        Self { contact: Some(contact), ..self }
    }

    /// Scratch space for this system.
    pub fn workspace(&self) -> Workspace {
        let n = self.cable.nodes();
        let mut w = vec![Vec3::zeros(); n];
        weight::nodal_forces(self.cable, &self.env, &mut w);
        Workspace {
            segments: vec![Segment::default(); n - 1],
            tangents: vec![Vec3::zeros(); n],
            fluid: vec![Vec3::zeros(); n],
            weight: w,
            drag: vec![Vec3::zeros(); n],
            drag_jacobian: vec![Mat3::zeros(); n],
            forces: vec![Vec3::zeros(); n],
            masses: vec![NodeMass::default(); n],
            contact: vec![NodeContact::default(); n],
            stiffness: BlockTridiagonal::zeros(n),
            damping: BlockTridiagonal::zeros(n),
            pose: Pose::identity(),
        }
    }

    /// Position and velocity of the tow point (node 0) at time `t`, frame E.
    pub fn tow_kinematics(&self, t: f64) -> (Vec3, Vec3) {
        let pose = self.motion.pose(t);
        (pose.to_inertial(&self.tow_point), pose.point_velocity(&self.tow_point))
    }

    /// Overwrites the prescribed nodes (node 0, and node N when anchored) with their motion at
    /// time `t`.
    pub fn apply_boundary(&self, t: f64, x: &mut [Vec3], v: &mut [Vec3]) {
        let (p, u) = self.tow_kinematics(t);
        x[0] = p;
        v[0] = u;
        if let EndCondition::Anchored(a) = self.cable.end {
            let n = self.cable.segments;
            x[n] = a;
            v[n] = Vec3::zeros();
        }
    }

    /// Range of integrated nodes: `1..=last_free_node`.
    pub fn free_nodes(&self) -> std::ops::RangeInclusive<usize> {
        1..=self.cable.last_free_node()
    }

    /// Evaluates forces and mass matrices at `(t, x, v)`, and the Jacobians when `jacobian`.
    pub fn evaluate(&self, t: f64, x: &[Vec3], v: &[Vec3], ws: &mut Workspace, jacobian: bool) {
        let cable = self.cable;
        let rho = self.env.density;
        ws.pose = self.motion.pose(t);
        axial::update_segments(cable, x, v, &mut ws.segments);
        self.flow.velocities(t, x, &mut ws.fluid);

        // Two passes over the nodes: tangents and mass matrices, then drag and the force sum.
        // (Fusing them chains three square roots per node and runs slower.)
        let coef = DragCoefficients::new(cable, rho);
        let n = cable.segments;
        for i in 0..=n {
            let q = node_tangent(&ws.segments, i);
            ws.tangents[i] = q;
            ws.masses[i] = added_mass::node_mass(cable, rho, q, i);
        }
        for i in 0..=n {
            let vr = ws.fluid[i] - v[i];
            let d = drag::node_drag(coef, cable.node_length[i], &ws.tangents[i], &vr);
            ws.drag[i] = d;
            let mut f = ws.weight[i] + d;
            if i < n {
                f += ws.segments[i].unit * ws.segments[i].force;
            }
            if i > 0 {
                f -= ws.segments[i - 1].unit * ws.segments[i - 1].force;
            }
            ws.forces[i] = f;
        }
        let rot = ws.pose.matrix();
        if cable.has_end_body() {
            let d = end_body::drag(&cable.end_body, rho, &rot, &(ws.fluid[n] - v[n]));
            ws.drag[n] += d;
            ws.forces[n] += d;
        }
        bending::add_forces(cable.properties.bending_stiffness, cable.segment_length, &ws.segments, &mut ws.forces);
        if let Some(contact) = &self.contact {
            // Node 0 is fixed to the vehicle, so it takes no contact force.
            let radius = 0.5 * cable.properties.diameter;
            for i in 1..=n {
                let c = contact.node(&ws.pose, &x[i], &v[i], radius, cable.node_length[i], ws.masses[i].a).unwrap_or_default();
                ws.forces[i] += c.force;
                ws.contact[i] = c;
            }
        }

        if jacobian {
            ws.stiffness.clear();
            ws.damping.clear();
            axial::add_jacobian(cable, v, &ws.segments, &mut ws.stiffness, &mut ws.damping);
            if self.contact.is_some() {
                for i in 1..=n {
                    ws.stiffness.diag[i] += ws.contact[i].stiffness;
                    ws.damping.diag[i] += ws.contact[i].damping;
                }
            }
            for i in 0..=n {
                let vr = ws.fluid[i] - v[i];
                let mut dd = drag::node_drag_derivative(coef, cable.node_length[i], &ws.tangents[i], &vr);
                if i == n && cable.has_end_body() {
                    dd += end_body::drag_derivative(&cable.end_body, rho, &rot, &vr);
                }
                ws.damping.diag[i] -= dd;
                ws.drag_jacobian[i] = dd;
                // Drag depends on positions through the tangent q_i(x_{i−1}, x_i, x_{i+1}).
                let dq = drag::node_drag_tangent_derivative(coef, cable.node_length[i], &ws.tangents[i], &vr);
                let [prev, own, next] = tangent_derivatives(&ws.segments, &ws.tangents, i);
                if let Some(b) = prev {
                    ws.stiffness.lower[i - 1] += dq * b;
                }
                if let Some(b) = own {
                    ws.stiffness.diag[i] += dq * b;
                }
                if let Some(b) = next {
                    ws.stiffness.upper[i] += dq * b;
                }
            }
        }
    }

    /// Accelerations of the free nodes, m/s², at `(t, x, v)`; the prescribed nodes get zero.
    pub fn accelerations(&self, t: f64, x: &[Vec3], v: &[Vec3], ws: &mut Workspace, a: &mut [Vec3]) {
        self.evaluate(t, x, v, ws, false);
        a.fill(Vec3::zeros());
        for i in self.free_nodes() {
            a[i] = ws.masses[i].solve(&ws.forces[i]);
        }
    }

    /// The force the tow point exerts on the cable, N: what node 0 needs beyond the other
    /// forces on it to follow its prescribed motion (`M_0 a_0 − F_0`, with `a_0` the tow
    /// point's acceleration, zero for steady motions). Call after [`Self::evaluate`].
    pub fn tow_force(&self, ws: &Workspace, tow_acceleration: &Vec3) -> Vec3 {
        ws.masses[0].apply(tow_acceleration) - ws.forces[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{CableProperties, EndBody, InternalDamping};
    use crate::flow::UniformFlow;
    use crate::kinematics::StraightMotion;

    /// The assembled ∂F/∂x and ∂F/∂v against central differences of the assembled forces.
    #[test]
    fn assembled_jacobians_match_finite_differences() {
        let props = CableProperties { length: 1.0, internal_damping: InternalDamping::Ratio(0.5), ..Default::default() };
        let body = EndBody { drag_coefficients: [1.0, 0.3, 0.6], ..Default::default() };
        let cable = Cable::new(props, body, 4, EndCondition::Free).unwrap();
        let flow = UniformFlow::new(Vec3::new(0.7, 0.2, -0.1));
        let motion = StraightMotion { speed: 1.3 };
        let sys = CableSystem {
            cable: &cable,
            env: Environment::default(),
            flow: &flow,
            motion: &motion,
            tow_point: Vec3::zeros(),
            contact: None,
        };
        let x: Vec<Vec3> = (0..5).map(|i| Vec3::new(-0.252 * i as f64, 0.03 * (i * i) as f64, 0.05 * i as f64)).collect();
        let v: Vec<Vec3> = (0..5).map(|i| Vec3::new(1.3 - 0.1 * i as f64, 0.05 * i as f64, -0.02 * i as f64)).collect();
        let mut ws = sys.workspace();
        sys.evaluate(0.0, &x, &v, &mut ws, true);
        let (k, c) = (ws.stiffness.clone(), ws.damping.clone());
        let h = 1e-6;
        let forces = |x: &[Vec3], v: &[Vec3], ws: &mut Workspace| {
            sys.evaluate(0.0, x, v, ws, false);
            ws.forces.clone()
        };
        for node in 0..5 {
            for dim in 0..3 {
                let (mut xp, mut xm, mut vp, mut vm) = (x.clone(), x.clone(), v.clone(), v.clone());
                xp[node][dim] += h;
                xm[node][dim] -= h;
                vp[node][dim] += h;
                vm[node][dim] -= h;
                let (fxp, fxm) = (forces(&xp, &v, &mut ws), forces(&xm, &v, &mut ws));
                let (fvp, fvm) = (forces(&x, &vp, &mut ws), forces(&x, &vm, &mut ws));
                for row in 0..5 {
                    let pick = |m: &BlockTridiagonal| match row as i64 - node as i64 {
                        0 => Some(m.diag[row]),
                        -1 => Some(m.upper[row]),
                        1 => Some(m.lower[node]),
                        _ => None,
                    };
                    let dfx = (fxp[row] - fxm[row]) / (2.0 * h);
                    let dfv = (fvp[row] - fvm[row]) / (2.0 * h);
                    match (pick(&k), pick(&c)) {
                        (Some(kb), Some(cb)) => {
                            for r in 0..3 {
                                let tol = 1e-4 * (1.0 + dfx[r].abs());
                                assert!((kb[(r, dim)] - dfx[r]).abs() < tol, "K[{row},{node}]({r},{dim}): {} vs {}", kb[(r, dim)], dfx[r]);
                                assert!((cb[(r, dim)] - dfv[r]).abs() < 1e-5 * (1.0 + dfv[r].abs()), "C[{row},{node}]");
                            }
                        }
                        _ => assert!(dfx.norm() < 1e-6 && dfv.norm() < 1e-6),
                    }
                }
            }
        }
    }
}
