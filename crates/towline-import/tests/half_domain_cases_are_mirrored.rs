//! A half-domain case (the half y ≥ 0 of a flow symmetric about y = 0, as towline writes for
//! straight running: docs/openfoam.md) is read with `ImportOptions::mirror_y`: a point at y < 0
//! gets the value at its mirror image with the lateral velocity reversed, and the pressure of
//! the image; points at y ≥ 0 are untouched, and the mirror's image of a point outside the half
//! mesh is outside too.

mod common;
use common::*;
use towline_core::Vec3;
use towline_flow::body_frame::BodyField;
use towline_import::{ImportOptions, ImportedField, TimeSelection};

#[test]
fn points_across_the_centreplane_take_the_mirrored_values() {
    let m = block([6, 4, 3], Vec3::new(-1.0, 0.0, -0.3), Vec3::new(1.0, 0.4, 0.3), 0.0);
    let cs = centres(&m);
    let u: Vec<Vec3> = cs.iter().map(linear).collect();
    let dir = TempDir::new("foam-half");
    write_case(dir.path(), &m, &u, false, "100");
    write_scalar_field(&dir.path().join("100/p"), false, "p", &cs.iter().map(|c| 1.0 + c.x + 2.0 * c.y).collect::<Vec<_>>());
    let whole = ImportedField::from_openfoam(dir.path(), TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
    let options = ImportOptions { mirror_y: true, ..ImportOptions::default() };
    let half = ImportedField::from_openfoam(dir.path(), TimeSelection::Latest, &options, onset()).unwrap();
    assert!(half.info().layout.contains("mirrored"), "{}", half.info().layout);
    for k in 0..50 {
        let t = k as f64 / 50.0;
        let p = Vec3::new(-0.9 + 1.8 * t, 0.02 + 0.35 * t, 0.25 * (5.0 * t).sin());
        let image = Vec3::new(p.x, -p.y, p.z);
        let a = half.sample(&p).unwrap();
        let b = half.sample(&image).unwrap();
        assert_eq!(a, whole.sample(&p).unwrap(), "y ≥ 0 is read as it is");
        assert_eq!(b, Vec3::new(a.x, -a.y, a.z), "{p:?}");
        assert_eq!(half.relative_velocity(&image), b);
        assert_eq!(half.pressure(&image), half.pressure(&p));
        assert!(whole.sample(&image).is_none(), "the file itself holds no y < 0");
    }
    assert!(half.sample(&Vec3::new(0.0, -0.5, 0.0)).is_none() && !half.contains(&Vec3::new(0.0, -0.5, 0.0)));
}
