//! The function objects in `controlDict`:
//!
//! * `forces` on the vehicle patch, every iteration, ρ = the spec's density, moments about the
//!   body origin (the nose): `postProcessing/forces/<t0>/force.dat`, `moment.dat`;
//! * `probes` at [`crate::probes`]'s points, every iteration, `interpolationScheme cellPoint`:
//!   `postProcessing/probes/<t0>/<field>`;
//! * `wakeLines` (`sets`, raw format) at every write: the stern wake along the tail
//!   streamline from 2 cm behind the tail to 0.02 L before the outlet (200 points), a vertical profile 0.5 m behind the sail (100 points,
//!   from the hull top to 0.8 m above it) and one over the hull top at x/L = 0.75;
//! * `yPlus` at every write.

use crate::design::{patches, Design};
use crate::dict::format::{scalar, vector};
use crate::dict::{Dict, Value};
use crate::domain::streamline;
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::{hull, sail};

/// Function object names (and `postProcessing/` folder names).
pub mod names {
    /// Forces and moments on the vehicle.
    pub const FORCES: &str = "forces";
    /// Point probes.
    pub const PROBES: &str = "probes";
    /// Line samples.
    pub const LINES: &str = "wakeLines";
    /// y⁺ on the vehicle.
    pub const YPLUS: &str = "yPlus";
}

/// The fields the probes and lines sample.
pub fn sampled_fields(d: &Design) -> Vec<String> {
    vec![d.solver.velocity_field().to_string(), "p".into(), "k".into(), "nut".into()]
}

fn forces(d: &Design) -> Dict {
    Dict::new()
        .with("type", "forces")
        .with("libs", "(\"libforces.so\")")
        .with("writeControl", "timeStep")
        .with("writeInterval", 1usize)
        .with("log", "true")
        .with("patches", format!("({})", patches::VEHICLE))
        .with("rho", "rhoInf")
        .with("rhoInf", scalar(d.spec.density))
        .with("CofR", "(0 0 0)")
        .with("U", d.solver.velocity_field())
        .with("p", "p")
}

fn probes(d: &Design) -> Dict {
    Dict::new()
        .with("type", "probes")
        .with("libs", "(\"libsampling.so\")")
        .with("writeControl", "timeStep")
        .with("writeInterval", 1usize)
        .with("interpolationScheme", "cellPoint")
        .with("fields", Value::List(sampled_fields(d).into_iter().map(Value::Raw).collect()))
        .with("probeLocations", Value::List(d.probes.iter().map(|p| Value::Raw(vector(&p.point))).collect()))
}

/// The sample lines: (name, start, end, points).
pub fn lines(d: &Design) -> Vec<(String, Vec3, Vec3, usize)> {
    let l = hull::LENGTH;
    let tail = Vec3::new(-l, 0.0, 0.0);
    // Both ends strictly inside the mesh: a v1912 `uniform` set whose end lies on the domain
    // boundary writes nothing at all.
    let x_end = (tail.x - 2.0 * l).max(d.domain.min.x + 0.02 * l);
    let wake = streamline(&d.onset, tail, x_end, 0.05 * l);
    let end = wake.last().copied().unwrap_or(tail);
    let start = tail + 0.02 * d.onset.direction_at(&tail);
    let xs = -sail::TRAILING_EDGE - 0.5;
    let x75 = -0.75 * l;
    let c = |p: Vec3| crate::design::off_centreplane(d.half, p);
    let (start, end) = (c(start), c(end));
    vec![
        ("sternWake".to_string(), start, end, 200),
        ("sailWakeProfile".to_string(), c(Vec3::new(xs, 0.0, hull::R_MAX + 0.002)), c(Vec3::new(xs, 0.0, hull::R_MAX + 0.8)), 100),
        (
            "hullTopProfile".to_string(),
            c(Vec3::new(x75, 0.0, hull::radius(0.75 * l) + 0.002)),
            c(Vec3::new(x75, 0.0, hull::radius(0.75 * l) + 0.5)),
            100,
        ),
    ]
}

fn wake_lines(d: &Design) -> Dict {
    let mut sets = Dict::new();
    for (name, a, b, n) in lines(d) {
        sets.push(
            name,
            Dict::new()
                .with("type", "uniform")
                .with("axis", "distance")
                .with("start", vector(&a))
                .with("end", vector(&b))
                .with("nPoints", n),
        );
    }
    Dict::new()
        .with("type", "sets")
        .with("libs", "(\"libsampling.so\")")
        .with("writeControl", "writeTime")
        .with("interpolationScheme", "cellPoint")
        .with("setFormat", "raw")
        .with("fields", Value::List(sampled_fields(d).into_iter().map(Value::Raw).collect()))
        .with("sets", Value::NamedList(sets))
}

fn y_plus() -> Dict {
    Dict::new().with("type", "yPlus").with("libs", "(\"libfieldFunctionObjects.so\")").with("writeControl", "writeTime")
}

/// The `functions` sub-dictionary of controlDict.
pub fn functions(d: &Design) -> Dict {
    Dict::new().with(names::FORCES, forces(d)).with(names::PROBES, probes(d)).with(names::LINES, wake_lines(d)).with(names::YPLUS, y_plus())
}
