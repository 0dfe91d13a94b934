//! An OpenFOAM case written with `writeCompression on` (every file gzipped, `points.gz`,
//! `U.gz`, …) reads as the same case written plainly.

mod common;

use common::{block, centres, linear, onset, write_case, TempDir};
use std::io::Write;
use towline_core::Vec3;
use towline_import::{ImportOptions, ImportedField, TimeSelection};

/// Replaces every file under `dir` by its gzipped twin `name.gz`.
fn gzip_all(dir: &std::path::Path) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let p = entry.path();
        if p.is_dir() {
            gzip_all(&p);
        } else {
            let bytes = std::fs::read(&p).unwrap();
            let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
            e.write_all(&bytes).unwrap();
            std::fs::write(format!("{}.gz", p.display()), e.finish().unwrap()).unwrap();
            std::fs::remove_file(&p).unwrap();
        }
    }
}

#[test]
fn a_gzipped_case_gives_the_same_field_as_the_plain_one() {
    let mesh = block([5, 4, 3], Vec3::new(-2.0, -0.5, -0.4), Vec3::new(0.0, 0.5, 0.4), 0.2);
    let values: Vec<Vec3> = centres(&mesh).iter().map(linear).collect();
    for binary in [false, true] {
        let (plain, packed) = (TempDir::new(&format!("plain-{binary}")), TempDir::new(&format!("gz-{binary}")));
        write_case(plain.path(), &mesh, &values, binary, "1");
        write_case(packed.path(), &mesh, &values, binary, "1");
        for sub in ["constant", "1"] {
            gzip_all(&packed.path().join(sub));
        }
        assert!(packed.path().join("1/U.gz").is_file() && !packed.path().join("1/U").exists());
        let read =
            |d: &std::path::Path| ImportedField::from_openfoam(d, TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
        let (a, b) = (read(plain.path()), read(packed.path()));
        for k in 0..50 {
            let f = k as f64 / 50.0;
            let p = Vec3::new(-1.9 + 1.8 * f, -0.45 + 0.9 * ((k * 7) % 50) as f64 / 50.0, -0.35 + 0.7 * ((k * 13) % 50) as f64 / 50.0);
            let (ua, ub) = (a.sample(&p).expect("inside"), b.sample(&p).expect("inside"));
            assert_eq!(ua, ub, "binary {binary}: {p:?}");
        }
    }
}
