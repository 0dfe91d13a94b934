//! OpenFOAM cases: the file format ([`lexer`]), `polyMesh` directories ([`polymesh`], their files
//! checked against each other in [`topology`]),
//! `volVectorField` files ([`field`]) and their boundary conditions ([`boundary`]), decomposed
//! cases ([`decomposed`]) and the case layout with its time directories ([`case`]).

pub mod boundary;
pub mod case;
pub mod decomposed;
pub mod field;
pub mod lexer;
pub mod polymesh;
pub mod topology;
