//! `towline flow export` writes zlib-compressed binary VTK by default and ASCII with `--ascii`
//! (docs/flow.md); both, as image data and as an unstructured grid, read back through the VTK
//! importer as the same field (to the Float32 the files hold), and the binary files are smaller.

use std::process::Command;
use std::sync::Arc;
use towline_core::Vec3;
use towline_flow::body_frame::{BodyField, Onset};
use towline_import::{ImportOptions, ImportedField};

fn export(out: &std::path::Path, extra: &[&str]) {
    let scenario = format!("{}/../../scenarios/default.toml", env!("CARGO_MANIFEST_DIR"));
    let mut args = vec!["flow", "export", scenario.as_str(), "--out", out.to_str().unwrap(), "--spacing", "0.25"];
    args.extend_from_slice(extra);
    let o = Command::new(env!("CARGO_BIN_EXE_towline")).args(&args).output().expect("towline runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn binary_and_ascii_exports_read_back_as_the_same_field() {
    let dir = std::env::temp_dir().join(format!("towline-export-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let files = [("zlib.vti", false), ("ascii.vti", true), ("zlib.vtu", false), ("ascii.vtu", true)];
    for (name, ascii) in files {
        export(&dir.join(name), if ascii { &["--ascii"] } else { &[] });
    }
    for ext in ["vti", "vtu"] {
        let (z, a) = (dir.join(format!("zlib.{ext}")), dir.join(format!("ascii.{ext}")));
        let text = std::fs::read_to_string(&z).unwrap();
        assert!(
            text.contains("compressor=\"vtkZLibDataCompressor\"")
                && text.contains("format=\"binary\"")
                && !text.contains("format=\"ascii\"")
        );
        let (zs, as_) = (std::fs::metadata(&z).unwrap().len(), std::fs::metadata(&a).unwrap().len());
        assert!(zs * 2 < as_, "{ext}: binary {zs} bytes against ASCII {as_}");
        let fallback: Arc<dyn BodyField> = Arc::new(Onset::new(Vec3::new(4.0, 0.0, 0.0), Vec3::zeros()));
        let opts = ImportOptions { field: "velocity".into(), ..ImportOptions::default() };
        let read =
            |p: &std::path::Path| ImportedField::from_vtk(p, &opts, fallback.clone()).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        let (fz, fa) = (read(&z), read(&a));
        assert_eq!(fz.info().bounds, fa.info().bounds, "{ext}");
        let mut compared = 0;
        let (lo, hi) = fz.info().bounds;
        for k in 0..200 {
            let f = Vec3::new((k as f64 + 0.5) / 200.0, ((k * 37) % 200) as f64 / 200.0 + 0.001, ((k * 91) % 200) as f64 / 200.0 + 0.001);
            let p = lo + (hi - lo).component_mul(&f);
            if let (Some(u), Some(v)) = (fz.sample(&p), fa.sample(&p)) {
                assert!((u - v).norm() <= 1e-5 * (1.0 + u.norm()), "{ext} at {p:?}: {u:?} against {v:?}");
                compared += 1;
            }
        }
        assert!(compared > 150, "{ext}: only {compared} points inside");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
