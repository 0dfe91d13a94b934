//! Classical explicit RK4 on `ẋ = v, M(x) v̇ = F(x, v, t)` (the paper's scheme, §2.3).
//! The prescribed nodes take their exact motion at every stage time. The last evaluation of a
//! step is at the state it ends on ("first same as last"): it serves as the next step's first
//! stage and as [`Integrator::evaluated`], so an observer of every step (the energy budget)
//! costs no extra evaluation, and a step still costs four.

use super::{Integrator, StepInfo};
use crate::cable::CableState;
use crate::error::TowlineError;
use crate::system::{CableSystem, Workspace};
use crate::Vec3;

/// RK4 with its stage buffers, sized once.
#[derive(Debug, Clone)]
pub struct Rk4 {
    ws: Workspace,
    xs: Vec<Vec3>,
    vs: Vec<Vec3>,
    kx: [Vec<Vec3>; 4],
    kv: [Vec<Vec3>; 4],
    /// The evaluation at the end of the last step: its workspace, accelerations and state.
    end: Workspace,
    end_acc: Vec<Vec3>,
    end_marks: [Vec3; 4],
    end_time: Option<f64>,
}

impl Rk4 {
    /// Buffers for `system`.
    pub fn new(system: &CableSystem) -> Self {
        let n = system.cable.nodes();
        let z = vec![Vec3::zeros(); n];
        Self {
            ws: system.workspace(),
            xs: z.clone(),
            vs: z.clone(),
            kx: [z.clone(), z.clone(), z.clone(), z.clone()],
            kv: [z.clone(), z.clone(), z.clone(), z],
            end: system.workspace(),
            end_acc: vec![Vec3::zeros(); n],
            end_marks: [Vec3::zeros(); 4],
            end_time: None,
        }
    }
}

/// Positions and velocities of the first free and the last node: what identifies the state a
/// step ended on, cheaply.
fn marks(state: &CableState) -> [Vec3; 4] {
    let last = state.nodes() - 1;
    [state.positions[1], state.positions[last], state.velocities[1], state.velocities[last]]
}

impl Integrator for Rk4 {
    fn step(&mut self, system: &CableSystem, state: &mut CableState, dt: f64) -> Result<StepInfo, TowlineError> {
        let t0 = state.time;
        let free = system.free_nodes();
        const C: [f64; 4] = [0.0, 0.5, 0.5, 1.0];
        for stage in 0..4 {
            let c = C[stage] * dt;
            if stage == 0 {
                self.xs.copy_from_slice(&state.positions);
                self.vs.copy_from_slice(&state.velocities);
            } else {
                let (kx, kv) = (&self.kx[stage - 1], &self.kv[stage - 1]);
                for i in free.clone() {
                    self.xs[i] = state.positions[i] + kx[i] * c;
                    self.vs[i] = state.velocities[i] + kv[i] * c;
                }
            }
            let ts = t0 + c;
            system.apply_boundary(ts, &mut self.xs, &mut self.vs);
            let kv = &mut self.kv[stage];
            // The state is the one the last step ended on unless changed from outside (then
            // `reset` is due; the time and the end nodes are checked as well).
            let reuse = stage == 0 && self.end_time == Some(t0) && self.end_marks == marks(state);
            if reuse {
                kv.copy_from_slice(&self.end_acc);
            } else {
                system.accelerations(ts, &self.xs, &self.vs, &mut self.ws, kv);
            }
            self.kx[stage].copy_from_slice(&self.vs);
        }
        let w = dt / 6.0;
        for i in free {
            state.positions[i] += (self.kx[0][i] + self.kx[1][i] * 2.0 + self.kx[2][i] * 2.0 + self.kx[3][i]) * w;
            state.velocities[i] += (self.kv[0][i] + self.kv[1][i] * 2.0 + self.kv[2][i] * 2.0 + self.kv[3][i]) * w;
        }
        state.time = t0 + dt;
        system.apply_boundary(state.time, &mut state.positions, &mut state.velocities);
        system.accelerations(state.time, &state.positions, &state.velocities, &mut self.end, &mut self.end_acc);
        self.end_marks = marks(state);
        self.end_time = Some(state.time);
        Ok(StepInfo { dt, ..Default::default() })
    }

    fn reset(&mut self) {
        self.end_time = None;
    }

    fn evaluated(&self) -> Option<&Workspace> {
        self.end_time.map(|_| &self.end)
    }
}
