//! OpenFOAM end to end (issue 5 item 5), as a user runs it: `towline foam case` writes a small
//! AFF-8 case for the default scenario (4 m/s, propeller on), `towline foam run` meshes and
//! solves it, the importer reads it back, and `towline run` tows the paper's cable in it.
//!
//! Checked against references outside the importer: the cell values and centres OpenFOAM itself
//! wrote (`U`, `writeCellCentres`' `C`, parsed here independently), OpenFOAM's own `probes`
//! (cellPoint interpolation), the free stream far away, the velocity deficits behind the sail
//! and the hull, and the same cable in the built-in flow model.
//!
//! Needs Debian's `openfoam` (`.ci/run` installs it). Without it the test is compiled as ignored
//! (build/tools.rs); TOWLINE_REQUIRE_OPENFOAM=1 (set by CI) makes a missing one a build error.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Arc;
use towline_core::Vec3;
use towline_flow::body_frame::{BodyField, Onset};
use towline_import::{ImportOptions, ImportSource, ImportedField, TimeSelection};

fn towline(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_towline")).env("WM_PROJECT_DIR", "/usr/share/openfoam").args(args).output().expect("towline runs")
}

/// `internalField nonuniform List<vector> N ( (x y z) … )` of an ASCII OpenFOAM field file.
fn vectors(path: &Path) -> Vec<Vec3> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let start = text.find("internalField").expect("internalField");
    let body = &text[start..];
    let open = body.find("\n(").expect("list start") + 2;
    let close = body[open..].find("\n)").expect("list end") + open;
    body[open..close]
        .lines()
        .filter(|l| l.trim_start().starts_with('('))
        .map(|l| {
            let v: Vec<f64> = l.trim().trim_matches(|c| c == '(' || c == ')').split_whitespace().map(|x| x.parse().unwrap()).collect();
            Vec3::new(v[0], v[1], v[2])
        })
        .collect()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
#[cfg_attr(not(has_openfoam), ignore = "needs Debian's openfoam (apt-get install openfoam)")]
fn openfoam_case_is_generated_solved_imported_and_towed_in() {
    let root = std::env::temp_dir().join(format!("towline-foam-e2e-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    let case: PathBuf = root.join("case");
    let c = case.to_str().unwrap();
    let o = towline(&["foam", "case", "--out", c, "--cells", "20000", "--iterations", "100"]);
    assert!(o.status.success(), "foam case: {}", String::from_utf8_lossy(&o.stderr));
    let o = towline(&["foam", "run", c, "--quiet"]);
    assert!(o.status.success(), "foam run: {}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    // A second run resumes: every step is already done.
    let o = towline(&["foam", "run", c]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).matches("done earlier, skipped").count() >= 8, "{}", String::from_utf8_lossy(&o.stderr));

    let u_inf = 4.0;
    let onset: Arc<dyn BodyField> = Arc::new(Onset { velocity: Vec3::new(u_inf, 0.0, 0.0), angular_velocity: Vec3::zeros() });
    // Straight running is solved on the half domain y ≥ 0 (docs/openfoam.md), which the
    // manifest says and the importer mirrors.
    let manifest: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(case.join("towline-case.json")).unwrap()).unwrap();
    assert_eq!(manifest["half"], serde_json::Value::Bool(true));
    let options = ImportOptions { mirror_y: true, ..ImportOptions::default() };
    let field = ImportedField::load(&ImportSource::OpenFoam { case: case.clone(), time: TimeSelection::Latest }, &options, onset)
        .expect("the importer reads the case");
    let time = field.info().source.time.clone().expect("a time folder");

    // 1. The stored cell values at OpenFOAM's own cell centres, to 1e-6 relative.
    let centres = vectors(&case.join(&time).join("C"));
    let values = vectors(&case.join(&time).join("U"));
    assert_eq!(centres.len(), values.len());
    assert!(centres.len() > 9_000, "{} cells (the half of a 20 000-cell case)", centres.len());
    let mut worst: f64 = 0.0;
    for (x, u) in centres.iter().zip(&values).step_by(7) {
        let got = field.sample(x).unwrap_or_else(|| panic!("cell centre {x:?} not found"));
        worst = worst.max((got - u).norm() / u.norm().max(1e-3 * u_inf));
    }
    println!("importer at {} cell centres: worst relative difference {worst:.2e}", centres.len() / 7);
    assert!(worst < 1e-6, "{worst}");
    // The half's mirror image: the same flow with the lateral velocity reversed.
    for p in [Vec3::new(-2.0, 0.3, 0.3), Vec3::new(-1.4, 0.05, 0.35)] {
        let (a, b) = (field.sample(&p).unwrap(), field.sample(&Vec3::new(p.x, -p.y, p.z)).unwrap());
        assert_eq!(b, Vec3::new(a.x, -a.y, a.z), "{p:?}");
    }

    // 2. OpenFOAM's probes (cellPoint) against the importer's reconstruction: 2% of U∞.
    let probes = towline_foam::read_probes(&case).expect("probes");
    let mut compared = 0;
    let mut largest: f64 = 0.0;
    for ((name, p), u) in probes.names.iter().zip(&probes.locations).zip(&probes.velocity) {
        if !u.x.is_finite() {
            continue;
        }
        let Some(got) = field.sample(p) else { continue };
        let d = (got - u).norm() / u_inf;
        println!("probe {name} at {p:?}: OpenFOAM {u:?}, importer {got:?} ({:.2}% of U)", 100.0 * d);
        largest = largest.max(d);
        compared += 1;
    }
    assert!(largest < 0.02, "importer against OpenFOAM's probes: {largest}");
    assert!(compared >= 8, "{compared} probes compared");

    // 3. Physics: the free stream far away, deficits behind the sail and the hull.
    let far = field.sample(&Vec3::new(-2.0, 2.5, 2.5)).expect("far field inside the domain");
    assert!((far - Vec3::new(-u_inf, 0.0, 0.0)).norm() < 0.02 * u_inf, "far field {far:?}");
    let behind_sail = field.sample(&Vec3::new(-1.35, 0.0, 0.36)).unwrap();
    let beside_sail = field.sample(&Vec3::new(-1.35, 0.0, 0.75)).unwrap();
    println!("behind the sail {behind_sail:?}, above it {beside_sail:?}");
    assert!(-behind_sail.x < -beside_sail.x - 0.05 * u_inf, "sail wake deficit");
    // The hull's wake 0.6 m behind the tail, outside the propeller's jet (which fills the axis):
    // its slowest point between 0.15 and 0.35 m from the axis.
    let stern_wake =
        (0..=10).map(|k| -field.sample(&Vec3::new(-4.356 - 0.6, 0.0, 0.15 + 0.02 * k as f64)).unwrap().x).fold(f64::MAX, f64::min);
    println!("stern wake, slowest {stern_wake:.3} m/s");
    assert!(stern_wake < 0.97 * u_inf, "hull wake deficit");
    // The case's kinematic pressure, read beside U: free-stream pressure (0, the case's
    // reference) far away, and a stagnation pressure rising towards ½U∞² ahead of the nose.
    assert!(field.has_pressure(), "p was not read");
    let cp = |x: Vec3| field.pressure(&x).expect("inside the domain") / (0.5 * u_inf * u_inf);
    let cp_far = cp(Vec3::new(-2.0, 2.5, 2.5));
    let cp_nose = (1..=5).map(|k| cp(Vec3::new(0.01 * k as f64, 0.0, 0.0))).fold(f64::MIN, f64::max);
    println!("cp far away {cp_far:.3}, ahead of the nose up to {cp_nose:.3}");
    assert!(cp_far.abs() < 0.05, "far-field cp {cp_far}");
    // The half domain of a 20 000-cell case (11 700 cells) and 100 iterations overshoot the
    // stagnation value by up to a quarter (the interpolation's exactness is checked on linear
    // fields in towline-import's tests).
    assert!(cp_nose > 0.5 && cp_nose < 1.3, "stagnation cp {cp_nose}");

    // 4. The paper's cable in the OpenFOAM flow, against the same cable in the built-in model.
    let run = root.join("run");
    let o =
        towline(&["run", "--quiet", "--out", run.to_str().unwrap(), "--set", "flow.model=openfoam", "--set", &format!("flow.case={c}")]);
    assert!(o.status.success(), "run: {}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&run);
    assert_eq!(s["steady"], true);
    assert!(s["flow_source"].as_str().unwrap().contains("OpenFOAM"));
    assert!(s["flow_outside_samples"].as_u64().is_some());
    let builtin = root.join("builtin");
    let o = towline(&["run", "--quiet", "--out", builtin.to_str().unwrap()]);
    assert!(o.status.success());
    let b = summary(&builtin);
    let (t, tb) = (s["tow_tension"].as_f64().unwrap(), b["tow_tension"].as_f64().unwrap());
    println!("tow tension: OpenFOAM flow {t:.2} N, built-in flow {tb:.2} N");
    assert!((t / tb - 1.0).abs() < 0.2, "{t} vs {tb}");
    // `towline flow forces` reads the case's forces function object.
    let sc = root.join("s.toml");
    std::fs::write(&sc, format!("[vehicle]\nmodel = \"suboff-aff8\"\nspeed = 4.0\n[flow]\nmodel = \"openfoam\"\ncase = \"{c}\"\n"))
        .unwrap();
    let o = towline(&["flow", "forces", sc.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let f: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let r = f["resistance"].as_f64().unwrap();
    assert!(r > 100.0 && r < 600.0, "resistance {r}");
    assert!((f["friction"].as_f64().unwrap() + f["pressure"].as_f64().unwrap() - r).abs() < 1e-6 * r);
    // `towline flow sample` gives the case's pressure as cp, not Bernoulli of the velocity.
    let points = root.join("p.csv");
    let at = [Vec3::new(0.02, 0.0, 0.0), Vec3::new(-2.0, 2.5, 2.5), Vec3::new(-1.35, 0.0, 0.36)];
    std::fs::write(&points, at.iter().fold(String::from("x,y,z\n"), |t, p| t + &format!("{},{},{}\n", p.x, p.y, p.z))).unwrap();
    let sampled = root.join("v.csv");
    let o = towline(&["flow", "sample", sc.to_str().unwrap(), "--points", points.to_str().unwrap(), "--out", sampled.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&sampled).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let k = header.iter().position(|h| *h == "cp").unwrap();
    for (line, p) in text.lines().skip(1).zip(&at) {
        let got: f64 = line.split(',').nth(k).unwrap().parse().unwrap();
        assert!((got - cp(*p)).abs() < 1e-8, "{p:?}: flow sample cp {got}, the case's p gives {}", cp(*p));
    }
    std::fs::remove_dir_all(&root).unwrap();
}
