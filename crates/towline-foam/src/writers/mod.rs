//! One writer per OpenFOAM file (or file family). Each returns the file's text; [`crate::case`]
//! puts them in place.

pub mod block_mesh;
pub mod control;
pub mod decompose;
pub mod features;
pub mod fields;
pub mod functions;
pub mod fv_options;
pub mod properties;
pub mod schemes;
pub mod scripts;
pub mod snappy;
pub mod solution;
pub mod topo_set;
