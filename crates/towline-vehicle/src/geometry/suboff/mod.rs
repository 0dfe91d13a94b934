//! The DARPA SUBOFF model of Groves, Huang & Chang (1989), DTRC/SHD-1298-01: the axisymmetric
//! hull (Table 1), the sail (fairwater, Table 2) and the four stern appendages (Table 3,
//! Appendix C), at model scale (L = 4.356 m).
//!
//! The report's equations are in feet with x aft from the nose; here `s` (m) is the distance aft
//! from the nose, so a body-frame point has x = −s (docs/theory.md). 1 ft = 0.3048 m exactly.

pub mod fin;
pub mod hull;
pub mod sail;
pub mod surface;
pub mod triangulate;

/// Metres per foot.
pub const FT: f64 = 0.3048;
