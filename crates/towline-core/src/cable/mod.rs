//! What the cable is ([`CableProperties`], [`EndBody`], the discretised [`Cable`]) and where it
//! is ([`CableState`]).

mod discretised;
mod end_body;
mod properties;
mod state;

pub use discretised::{Cable, EndCondition, DEFAULT_SEGMENTS};
pub use end_body::{DragLaw, EndBody};
pub use properties::{CableProperties, InternalDamping};
pub use state::CableState;
