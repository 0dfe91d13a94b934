//! Steady solutions (`initial.shape = "steady"`), docs/theory.md, "Integrators".
//!
//! For a steady motion (fixed, straight at constant speed, or a steady turn), every node is at
//! rest in the frame moving with the vehicle. Its velocity is then `v_i = V + ω × (x_i − P_SE)`,
//! its acceleration `ω × v_i`, and equilibrium reads `F_i(x, v(x)) − M_i ω × v_i = 0` for the
//! free nodes. [`solve_steady`] finds x by Newton's method with a backtracking line search,
//! regularised by a pseudo-transient mass term `σ M` that is relaxed toward pure Newton as the
//! residual falls (needed at the start, where a slack or straight cable has a singular
//! stiffness). Seeds: [`seed::straight`] along the estimated line of pull, or
//! [`seed::catenary`] between two held ends.

//!
//! [`find_equilibrium`] wraps it in a sequence of strategies for the hard cases (other seeds,
//! continuation in the weight, pseudo-time relaxation), and reports which one found it.

mod equilibrium;
pub mod seed;
mod steady;

pub use equilibrium::{find_equilibrium, EquilibriumParameters, EquilibriumReport, Method};
pub use steady::{solve_steady, SteadyParameters, SteadyReport};
