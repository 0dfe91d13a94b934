//! An OpenFOAM case's kinematic pressure `p` is read beside `U` (reconstructed or decomposed,
//! ASCII or binary, in the body frame or another) and interpolated at body-frame points: a
//! linear pressure on a skewed hex mesh is reproduced to round-off inside the mesh (the
//! least-squares cell scheme is exact for linear fields), cell centres give the stored values,
//! a scalar is the same number in any frame, and a case without `p` has none. A `p` that does
//! not fit the mesh is an error naming the file.

mod common;
use common::*;
use towline_core::Vec3;
use towline_import::{FrameConvention, ImportOptions, ImportedField, TimeSelection, VelocityReference};

/// A linear kinematic pressure, m²/s².
fn pressure(x: &Vec3) -> f64 {
    3.0 + 2.0 * x.x - 0.5 * x.y + 0.25 * x.z
}

fn mesh() -> towline_import::mesh::PolyMesh {
    block([6, 4, 3], Vec3::new(-1.0, -0.4, -0.3), Vec3::new(1.0, 0.4, 0.3), 0.3)
}

fn probes() -> Vec<Vec3> {
    (0..300)
        .map(|k| {
            let t = k as f64 / 300.0;
            Vec3::new(-0.99 + 1.98 * t, 0.39 * (13.0 * t).sin(), 0.29 * (7.0 * t).cos())
        })
        .collect()
}

fn check(field: &ImportedField, m: &towline_import::mesh::PolyMesh, what: &str) {
    assert!(field.has_pressure(), "{what}: no pressure read");
    for p in probes() {
        let got = field.pressure(&p).unwrap_or_else(|| panic!("{what}: {p:?} outside"));
        assert!((got - pressure(&p)).abs() < 1e-10, "{what} {p:?}: {got} vs {}", pressure(&p));
    }
    for c in centres(m) {
        assert!((field.pressure(&c).unwrap() - pressure(&c)).abs() < 1e-12, "{what}: cell centre {c:?}");
    }
    assert_eq!(field.pressure(&Vec3::new(1.5, 0.0, 0.0)), None, "{what}: outside the mesh");
}

#[test]
fn a_reconstructed_cases_pressure_is_interpolated_at_body_points() {
    let m = mesh();
    let cs = centres(&m);
    let u: Vec<Vec3> = cs.iter().map(linear).collect();
    for binary in [false, true] {
        let dir = TempDir::new(&format!("foam-pressure-{binary}"));
        write_case(dir.path(), &m, &u, binary, "100");
        write_scalar_field(&dir.path().join("100/p"), binary, "p", &cs.iter().map(pressure).collect::<Vec<_>>());
        let field = ImportedField::from_openfoam(dir.path(), TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
        check(&field, &m, if binary { "binary" } else { "ascii" });
    }
}

#[test]
fn a_decomposed_cases_pressure_follows_its_cells() {
    let m = mesh();
    let cs = centres(&m);
    let u: Vec<Vec3> = cs.iter().map(linear).collect();
    let nproc = 3;
    let proc_of: Vec<usize> =
        cs.iter().map(|c| ((((c.x + 1.0) / 2.0 + 0.1 * c.y) * nproc as f64).floor() as usize).min(nproc - 1)).collect();
    let dir = TempDir::new("foam-pressure-decomposed");
    write_decomposed(dir.path(), &m, &u, &proc_of, true, "100");
    for p in 0..nproc {
        // Each processor's cells in their global order, as the test writer numbers them.
        let local: Vec<f64> = cs.iter().zip(&proc_of).filter(|(_, &q)| q == p).map(|(c, _)| pressure(c)).collect();
        write_scalar_field(&dir.path().join(format!("processor{p}/100/p")), true, "p", &local);
    }
    let field = ImportedField::from_openfoam(dir.path(), TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
    assert!(field.info().source.format.contains("3 processors"));
    check(&field, &m, "decomposed");
}

#[test]
fn pressure_is_the_same_number_in_any_frame() {
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let frame = FrameConvention::new(
        Vec3::new(-1.0, 0.2, -0.1),
        [Vec3::new(c, s, 0.0), Vec3::new(-s, c, 0.0), Vec3::z()],
        0.001,
        VelocityReference::Relative,
    )
    .unwrap();
    let body = mesh();
    let cs = centres(&body);
    let mut file_mesh = body.clone();
    file_mesh.map_points(|p| frame.position_to_file(p));
    let u: Vec<Vec3> = cs.iter().map(|x| frame.rotation().transpose() * linear(x)).collect();
    let dir = TempDir::new("foam-pressure-frame");
    write_case(dir.path(), &file_mesh, &u, false, "1");
    write_scalar_field(&dir.path().join("1/p"), false, "p", &cs.iter().map(pressure).collect::<Vec<_>>());
    let opts = ImportOptions { frame, ..ImportOptions::default() };
    let field = ImportedField::from_openfoam(dir.path(), TimeSelection::Latest, &opts, onset()).unwrap();
    check(&field, &body, "rotated, offset, in mm");
}

#[test]
fn a_case_without_p_has_no_pressure_and_a_p_that_does_not_fit_is_an_error() {
    let m = mesh();
    let cs = centres(&m);
    let u: Vec<Vec3> = cs.iter().map(linear).collect();
    let dir = TempDir::new("foam-no-pressure");
    write_case(dir.path(), &m, &u, false, "100");
    let field = ImportedField::from_openfoam(dir.path(), TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
    assert!(!field.has_pressure());
    assert_eq!(field.pressure(&Vec3::zeros()), None);
    write_scalar_field(&dir.path().join("100/p"), false, "p", &[1.0, 2.0, 3.0]);
    let e = ImportedField::from_openfoam(dir.path(), TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap_err().to_string();
    assert!(e.contains("100/p") && e.contains("3 values but the mesh has 72 cells"), "{e}");
}
