//! Vehicle kinematics (the paper's §2.1–2.2, docs/theory.md and docs/kinematics.md): attitude, rates and prescribed
//! manoeuvres. Every motion implements [`towline_core::kinematics::Motion`]: the pose of the body
//! origin (the nose) in frame E, its attitude R_ES, velocity and angular velocity at any time,
//! with the body at the origin of E heading along +X at t = 0 unless the motion says otherwise.
//!
//! - [`euler`]: R_ES from roll, pitch and yaw, the inverse, and the Euler-rate relation T_ES;
//! - [`SteadyMotion`]: straight run, steady angle of attack and drift;
//! - [`Turn`]: steady turn from yaw rate or radius and drift, or from a rudder angle through the
//!   linear manoeuvring model of [`SwayYawDerivatives`];
//! - [`PhasedMotion`]: a sequence of [`Phase`]s with smooth transitions;
//! - [`TableMotion`]: a CSV table of body velocities or of poses.
//!
//! ```
//! use towline_vehicle::kinematics::{Motion, Phase, PhasedMotion, Turn};
//!
//! // 10 s straight at 4 m/s, then the steady turn of an 8° rudder, computed up to 60 s.
//! let turn = Turn::from_rudder(4.0, 8.0)?;
//! let manoeuvre = PhasedMotion::new(vec![Phase::straight(10.0, 4.0), Phase::turn(50.0, &turn)], 60.0)?;
//! let pose = manoeuvre.pose(5.0);
//! assert!((pose.position.x - 20.0).abs() < 1e-9);
//! # Ok::<(), towline_vehicle::kinematics::MotionError>(())
//! ```
//!
//! [`Pose::identity`](towline_core::kinematics::Pose::identity) and the core's `FixedMotion`
//! and `StraightMotion` remain available from `towline_core::kinematics`.

mod error;
pub mod euler;
mod hermite;
mod integrate;
mod manoeuvring;
mod phases;
mod screw;
mod steady;
mod table;
mod turn;

pub use error::MotionError;
pub use integrate::{DEFAULT_GRID_STEP, MAX_KNOTS};
pub use manoeuvring::{RudderResponse, SwayYawDerivatives, MAX_RUDDER_DEG};
pub use phases::{smoothstep, Phase, PhaseOptions, PhasedMotion, DEFAULT_BLEND_TIME};
pub use steady::SteadyMotion;
pub use table::{TableError, TableForm, TableMotion};
pub use towline_core::kinematics::{Motion, Pose};
pub use turn::Turn;
