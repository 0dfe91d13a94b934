//! `flow.model = "csv" | "vtk"` end to end: an imported field feeds the cable exactly like the
//! built-in flows. Checked against physics that does not depend on the importer: a field that
//! is the free stream reproduces the uniform-stream run, and a field carrying a cross-current
//! turns the cable to that current's direction.

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn towline(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_towline")).args(args).output().expect("towline runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-import-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// The paper's 6 m cable behind a bare tow point at 4 m/s, in the flow `flow` (TOML lines).
fn scenario(dir: &Path, flow: &str) -> PathBuf {
    let text = format!(
        "name = \"imported\"\n[vehicle]\nmodel = \"none\"\nspeed = 4.0\n[vehicle.motion]\ntype = \"straight\"\n[flow]\n{flow}\n[initial]\nshape = \"steady\"\n[simulation]\nduration = 5.0\nvtk = false\n"
    );
    let p = dir.join("scenario.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// A CSV point cloud of the relative velocity `u` on a lattice over the box, spacing h.
fn cloud(path: &Path, lo: [f64; 3], hi: [f64; 3], h: f64, u: [f64; 3]) {
    let mut s = String::from("x,y,z,u,v,w\n");
    let n = |k: usize| ((hi[k] - lo[k]) / h).round() as usize;
    for i in 0..=n(0) {
        for j in 0..=n(1) {
            for k in 0..=n(2) {
                let _ =
                    writeln!(s, "{},{},{},{},{},{}", lo[0] + h * i as f64, lo[1] + h * j as f64, lo[2] + h * k as f64, u[0], u[1], u[2]);
            }
        }
    }
    std::fs::write(path, s).unwrap();
}

#[test]
fn a_csv_field_of_the_free_stream_reproduces_the_uniform_run() {
    let dir = scratch("csv-free-stream");
    cloud(&dir.join("field.csv"), [-8.0, -1.0, -1.0], [1.0, 1.0, 1.0], 0.25, [-4.0, 0.0, 0.0]);
    let sc = scenario(&dir, "model = \"csv\"\npath = \"field.csv\"");
    let out = dir.join("run");
    let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&out);
    let uniform_out = dir.join("uniform");
    let su = scenario(&dir, "model = \"uniform\"");
    let o = towline(&["run", su.to_str().unwrap(), "--quiet", "--out", uniform_out.to_str().unwrap()]);
    assert!(o.status.success());
    let u = summary(&uniform_out);
    let (t, tu) = (s["tow_tension"].as_f64().unwrap(), u["tow_tension"].as_f64().unwrap());
    assert!((t / tu - 1.0).abs() < 1e-6, "{t} vs {tu}");
    assert_eq!(s["flow_outside_samples"], 0, "the cable stays inside the data");
    assert!(s["flow_source"].as_str().unwrap().contains("field.csv"));
}

#[test]
fn a_vtk_cross_current_turns_the_cable_and_samples_outside_are_counted() {
    let dir = scratch("vtk-cross");
    // Structured points, relative velocity (−4, 0.4, 0): a 0.4 m/s current to port.
    let (nx, ny, nz, h) = (13usize, 9usize, 9usize, 0.5);
    let mut s = format!(
        "# vtk DataFile Version 3.0\ncross current\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS {nx} {ny} {nz}\nORIGIN -5.0 -2.0 -2.0\nSPACING {h} {h} {h}\nPOINT_DATA {}\nVECTORS U double\n",
        nx * ny * nz
    );
    for _ in 0..nx * ny * nz {
        s.push_str("-4 0.4 0\n");
    }
    std::fs::write(dir.join("field.vtk"), s).unwrap();
    // The data end at x = −5 m: the last metre of the 6 m cable samples the free stream there.
    let sc = scenario(&dir, "model = \"vtk\"\npath = \"field.vtk\"");
    let out = dir.join("run");
    let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m = summary(&out);
    assert!(m["flow_outside_samples"].as_u64().unwrap() > 0);
    // Same experiment with data everywhere the cable goes: the same cable in the built-in
    // uniform flow with a 0.4 m/s current to port must come out the same.
    let mut s = format!(
        "# vtk DataFile Version 3.0\ncross current\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 25 9 9\nORIGIN -11.0 -2.0 -2.0\nSPACING {h} {h} {h}\nPOINT_DATA {}\nVECTORS U double\n",
        25 * 9 * 9
    );
    for _ in 0..25 * 9 * 9 {
        s.push_str("-4 0.4 0\n");
    }
    std::fs::write(dir.join("field.vtk"), s).unwrap();
    let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m = summary(&out);
    assert_eq!(m["flow_outside_samples"], 0);
    let su = scenario(&dir, "model = \"uniform\"");
    let text = std::fs::read_to_string(&su).unwrap().replace("[vehicle]", "[environment]\ncurrent = [0.0, 0.4, 0.0]\n[vehicle]");
    std::fs::write(&su, text).unwrap();
    let uniform_out = dir.join("uniform");
    let o = towline(&["run", su.to_str().unwrap(), "--quiet", "--out", uniform_out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let u = summary(&uniform_out);
    let (lateral, expected) = (m["lateral_deviation_deg"].as_f64().unwrap(), u["lateral_deviation_deg"].as_f64().unwrap());
    assert!(expected > 1.0, "the current turns the cable to port: {expected}");
    assert!((lateral - expected).abs() < 1e-6, "{lateral} vs {expected}");
    let (t, tu) = (m["tow_tension"].as_f64().unwrap(), u["tow_tension"].as_f64().unwrap());
    assert!((t / tu - 1.0).abs() < 1e-6, "{t} vs {tu}");
}

#[test]
fn a_missing_field_file_is_bad_input_naming_the_key() {
    let dir = scratch("missing");
    let sc = scenario(&dir, "model = \"vtk\"\npath = \"nowhere.vtk\"");
    let out = dir.join("run");
    let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("flow.path") && err.contains("nowhere.vtk") && err.contains("scenario.toml"), "{err}");
    assert!(!out.exists());
    let sc = scenario(&dir, "model = \"openfoam\"");
    let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("flow.case"));
}

#[test]
fn lagrange_coupling_along_the_cable_approximates_the_field_at_every_node() {
    let dir = scratch("lagrange");
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let mut args =
            vec!["run", "--quiet", "--out", out.to_str().unwrap(), "--set", "simulation.duration=10", "--set", "simulation.vtk=false"];
        args.extend_from_slice(extra);
        let o = towline(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        summary(&out)
    };
    // The default scenario: the paper's cable behind AFF-8 in the built-in flow.
    let every = run("every-node", &[]);
    let stations = run("stations", &["--set", "flow.lagrange_stations=16", "--set", "flow.lagrange_order=3"]);
    let (t, te) = (stations["tow_tension"].as_f64().unwrap(), every["tow_tension"].as_f64().unwrap());
    let (a, ae) = (stations["cable_angle_deg"].as_f64().unwrap(), every["cable_angle_deg"].as_f64().unwrap());
    println!("every node: {te:.3} N, {ae:.3}°; 16 stations, cubic: {t:.3} N, {a:.3}°");
    // The first metre of the cable lies in the hull's boundary layer, whose profile the 16
    // stations' cubic resolves to about 1% of the tension.
    assert!((t / te - 1.0).abs() < 0.02, "{t} vs {te}");
    assert!((a - ae).abs() < 0.1, "{a} vs {ae}");
    // Bad settings are bad input.
    let o = towline(&[
        "run",
        "--quiet",
        "--out",
        dir.join("bad").to_str().unwrap(),
        "--set",
        "flow.lagrange_stations=3",
        "--set",
        "flow.lagrange_order=3",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("flow.lagrange_order"));
}

#[test]
fn a_field_whose_data_cannot_cover_the_cable_is_bad_input() {
    // One point, or fifty copies of it: every sample would fall outside (a uniform stream).
    let dir = scratch("csv-degenerate");
    std::fs::write(dir.join("one.csv"), "x,y,z,u,v,w\n-1,0,0,-4,0,0\n").unwrap();
    let same: String = std::iter::once("x,y,z,u,v,w\n".to_string()).chain((0..50).map(|_| "-1,0,0,-4,0,0\n".to_string())).collect();
    std::fs::write(dir.join("same.csv"), same).unwrap();
    for (file, expect) in [("one.csv", "1 distinct point"), ("same.csv", "all 50 points are the same")] {
        let sc = scenario(&dir, &format!("model = \"csv\"\npath = \"{file}\""));
        let out = dir.join("run");
        let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(file) && err.contains(expect) && err.contains("flow.path"), "{err}");
        assert!(!out.exists());
    }
}

#[test]
fn a_run_mostly_outside_the_imported_data_warns_with_the_share() {
    // The field covers the first metre behind the tow point; the 6 m cable lies mostly beyond.
    let dir = scratch("csv-outside");
    cloud(&dir.join("field.csv"), [-1.0, -0.5, -0.5], [0.5, 0.5, 0.5], 0.25, [-4.0, 0.0, 0.0]);
    let sc = scenario(&dir, "model = \"csv\"\npath = \"field.csv\"");
    let out = dir.join("run");
    let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let share = summary(&out)["flow_outside_fraction"].as_f64().unwrap();
    // Nodes at s > 1 m (50 of 61) lie outside; the end node drifts little.
    assert!((share - 50.0 / 61.0).abs() < 0.02, "{share}");
    assert!(err.contains("warning") && err.contains(&format!("{:.1}%", 100.0 * share)) && err.contains("field.csv"), "{err}");
    // A field covering the whole cable gives no warning.
    cloud(&dir.join("field.csv"), [-8.0, -1.0, -1.0], [1.0, 1.0, 1.0], 0.25, [-4.0, 0.0, 0.0]);
    let o = towline(&["run", sc.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && !err.contains("warning"), "{err}");
    assert_eq!(summary(&out)["flow_outside_fraction"].as_f64(), Some(0.0));
}
