//! `towline run` end to end, as a user runs it: the files of docs/outputs.md, exit codes 0/1/2,
//! `--set` overrides, nothing written on bad input, partial results on divergence.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn towline(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_towline")).args(args).output().expect("towline runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn scenario(name: &str) -> String {
    format!("{}/../../scenarios/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn uniform_stream_tow_force_matches_the_hand_check() {
    let out = scratch("uniform-hand-check");
    let o = towline(&["run", &scenario("paper-table1-6m-uniform.toml"), "--quiet", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&out);
    assert_eq!(s["steady"], true);
    // The buoyant paper cable at 4 m/s streams aft and a little up: the hand check of the tow
    // force is buoy drag ½ρ CdA U² = 27.85 N plus tangential drag ½ρ Ct π d L U² = 38.60 N.
    let fx = s["tow_force"][0].as_f64().unwrap();
    assert!((fx - (27.85 + 38.60)).abs() < 0.3, "tow force {fx}");
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn default_run_is_the_spec_example_and_writes_every_result_file() {
    let out = scratch("default");
    let o = towline(&["run", "--quiet", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&out);
    for key in [
        "tow_tension",
        "end_position",
        "end_position_body",
        "cable_angle_deg",
        "min_clearance",
        "steady",
        "steps",
        "wall_time_s",
        "integrator",
        "time_step",
    ] {
        assert!(s.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(s["steady"], true);
    assert_eq!(s["partial"], false);
    // docs/scenario.md's example: AFF-8 at 4 m/s, tow point 6 (the sail trailing edge on the hull top).
    let tp = s["tow_point_body"].as_array().unwrap();
    assert!((tp[0].as_f64().unwrap() + 1.293).abs() < 1e-9 && (tp[2].as_f64().unwrap() - 0.254).abs() < 1e-9, "{tp:?}");
    assert!(s["min_clearance"].as_f64().unwrap() >= 0.0);
    let shape = std::fs::read_to_string(out.join("final_shape.csv")).unwrap();
    let mut lines = shape.lines();
    assert_eq!(lines.next(), Some("node,s,x,y,z,xb,yb,zb,tension"));
    assert_eq!(lines.count(), 61);
    let ts = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    assert!(ts.starts_with("t,tow_x,tow_y,tow_z,end_x,end_y,end_z,tow_tension,kinetic_energy"));
    assert_eq!(ts.lines().count(), 1 + 601, "frames at 0, 0.05, …, 30 s");
    let pvd = std::fs::read_to_string(out.join("cable.pvd")).unwrap();
    let files: Vec<&str> = pvd.lines().filter_map(|l| l.split("file=\"").nth(1)).map(|r| r.trim_end_matches("\"/>")).collect();
    assert_eq!(files.len(), 601);
    for f in [files[0], files[600]] {
        let bytes = std::fs::read(out.join(f)).unwrap();
        let vtp = String::from_utf8_lossy(&bytes);
        assert!(vtp.contains("NumberOfPoints=\"61\"") && vtp.contains("Name=\"tension\""));
    }
    let leftovers: Vec<_> = std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".partial-"))
        .collect();
    assert!(leftovers.is_empty(), "staging folders left behind");
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn set_overrides_reach_the_run() {
    let out = scratch("set");
    let o = towline(&[
        "run",
        &scenario("paper-table1-6m.toml"),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "simulation.integrator=rk4",
        "--set",
        "cable.segments=20",
        "--set",
        "simulation.duration=0.5",
        "--set",
        "simulation.vtk=false",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&out);
    assert_eq!(s["integrator"], "rk4");
    assert_eq!(s["segments"], 20);
    assert!(!out.join("cable.pvd").exists());
    std::fs::remove_dir_all(&out).unwrap();
}

fn assert_bad_input(file_contents: &str, sets: &[&str], expect: &[&str]) {
    let out = scratch("bad");
    let file = std::env::temp_dir().join(format!("towline-bad-{}.toml", std::process::id()));
    std::fs::write(&file, file_contents).unwrap();
    let mut args = vec!["run", file.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()];
    for s in sets {
        args.push("--set");
        args.push(s);
    }
    let o = towline(&args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for e in expect {
        assert!(err.contains(e), "message lacks {e:?}: {err}");
    }
    assert!(!out.exists(), "bad input must write nothing");
    std::fs::remove_file(&file).unwrap();
}

#[test]
fn bad_input_exits_2_names_file_key_value_rule_and_writes_nothing() {
    let f = "towline-bad-";
    assert_bad_input("[cable]\nlength = -6.0\n", &[], &[f, "cable.length", "-6.0", "> 0"]);
    assert_bad_input("[cable]\nlenght = 6.0\n", &[], &[f, "cable.lenght", "unknown key", "length"]);
    assert_bad_input("[cable]\ndiameter = nan\n", &[], &["cable.diameter", "nan", "finite"]);
    assert_bad_input("[cable]\naxial_stiffness = inf\n", &[], &["cable.axial_stiffness", "inf", "finite"]);
    assert_bad_input("[cable]\nsegments = 0\n", &[], &["cable.segments", "0"]);
    assert_bad_input("[simulation]\nduration = 0.0\n", &[], &["simulation.duration", "> 0"]);
    assert_bad_input("[simulation]\ntime_step = -1e-3\n", &[], &["simulation.time_step"]);
    assert_bad_input("[simulation]\nintegrator = \"euler\"\n", &[], &["simulation.integrator", "\"euler\"", "\"rk4\""]);
    assert_bad_input("[end_body]\ndrag_areas = [0.1, -0.1, 0.1]\n", &[], &["end_body.drag_areas", ">= 0"]);
    assert_bad_input("[flow]\nmodel = \"potential\"\n", &[], &["flow.model", "\"potential\""]);
    assert_bad_input("[cable]\nlength = \"six\"\n", &[], &["cable.length", "\"six\"", "number"]);
    assert_bad_input("[cable\n", &[], &[f, "TOML"]);
    assert_bad_input("", &["cable.diameter=-0.01"], &["--set", "cable.diameter", "-0.01"]);
    assert_bad_input("", &["nonsense"], &["--set", "KEY=VALUE"]);
}

#[test]
fn missing_scenario_file_is_bad_input() {
    let o = towline(&["run", "/nonexistent/towline.toml", "--quiet"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/towline.toml"));
}

#[test]
fn diverging_run_exits_1_and_marks_results_partial() {
    let out = scratch("diverge");
    // Five times the RK4 stability limit.
    let o = towline(&[
        "run",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "simulation.integrator=rk4",
        "--set",
        "simulation.time_step=5e-4",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("t = ") && err.contains("node") && err.contains("time_step"), "{err}");
    let s = summary(&out);
    assert_eq!(s["partial"], true);
    assert_eq!(s["steady"], false);
    assert!(s["error"]["time"].as_f64().unwrap() > 0.0);
    assert!(s["error"]["node"].as_u64().is_some());
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn geometry_writes_a_closed_stl() {
    let out = scratch("stl");
    std::fs::create_dir_all(&out).unwrap();
    let stl = out.join("aff1.stl");
    let o = towline(&["geometry", "suboff-aff1", "--stl", stl.to_str().unwrap(), "--resolution", "64"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&stl).unwrap();
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(bytes.len(), 84 + 50 * n);
    assert!(String::from_utf8_lossy(&o.stdout).contains("closed"));
    let o = towline(&["geometry", "boat", "--stl", stl.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn suboff_run_reports_clearance_and_rejects_a_tow_point_inside() {
    let out = scratch("aff8");
    let o = towline(&[
        "run",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "vehicle.model=suboff-aff8",
        "--set",
        "vehicle.tow_point=paper-6",
        "--set",
        "flow.model=uniform",
        "--set",
        "simulation.duration=2.0",
        "--set",
        "simulation.vtk=false",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&out);
    assert!(s["min_clearance"].as_f64().is_some());
    // In a uniform stream (no boundary layer) the buoyant cable streams free of the hull top.
    assert!(s["attached_length"].as_f64().unwrap() <= 0.1 + 1e-9);
    std::fs::remove_dir_all(&out).unwrap();
    let o = towline(&[
        "run",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "vehicle.model=suboff-aff1",
        "--set",
        "vehicle.tow_point=[-2.0, 0.0, 0.1]",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("vehicle.tow_point") && err.contains("inside"), "{err}");
    assert!(!out.exists());
}

#[test]
fn steady_turn_tow_point_traces_the_set_circle() {
    let out = scratch("turn");
    let o = towline(&[
        "run",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "vehicle.model=suboff-aff8",
        "--set",
        "vehicle.tow_point=paper-6",
        "--set",
        "vehicle.speed=4.0",
        "--set",
        "vehicle.motion.type=turn",
        "--set",
        "vehicle.motion.yaw_rate_deg_s=10.0",
        "--set",
        "simulation.duration=12.0",
        "--set",
        "simulation.vtk=false",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The body origin turns on a circle of R = U/r about (0, R); the tow point 1.293 m aft of it.
    let r = 4.0 / 10f64.to_radians();
    let expected = (r * r + 1.293f64.powi(2)).sqrt();
    let ts = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut n = 0;
    for line in ts.lines().skip(1) {
        let c: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let d = (c[1].powi(2) + (c[2] - r).powi(2)).sqrt();
        assert!((d - expected).abs() < 1e-6, "tow point at distance {d} from the centre, expected {expected}");
        assert!((c[3] - 0.254).abs() < 1e-9, "level turn");
        n += 1;
    }
    assert!(n > 200);
    let s = summary(&out);
    assert_eq!(s["steady"], true);
    assert!(
        s["lateral_deviation_deg"].as_f64().unwrap() > 0.0,
        "in a turn to port the cable trails along the past path, which lies to port"
    );
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn flow_sample_gives_zero_inside_and_no_nan() {
    let dir = scratch("sample");
    std::fs::create_dir_all(&dir).unwrap();
    let sc = dir.join("aff8.toml");
    std::fs::write(&sc, "[vehicle]\nmodel = \"suboff-aff8\"\nspeed = 4.0\n").unwrap();
    let pts = dir.join("p.csv");
    std::fs::write(&pts, "x,y,z\n0.5,0,0\n-2.0,0,0\n-1.1,0,0.35\n-2.0,0.0,0.3\n").unwrap();
    let out = dir.join("v.csv");
    let o = towline(&["flow", "sample", sc.to_str().unwrap(), "--points", pts.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("x,y,z,u,v,w,cp"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 4);
    assert!(rows.iter().flatten().all(|x| x.is_finite()));
    // Inside the hull and inside the sail: zero velocity relative to the body.
    for r in [&rows[1], &rows[2]] {
        assert_eq!((r[3], r[4], r[5], r[7]), (0.0, 0.0, 0.0, 1.0));
    }
    // Outside: the relative stream comes from ahead at the vehicle's speed.
    assert!((rows[0][3] + 4.0).abs() < 1e-9 && rows[0][7] == 0.0);
    std::fs::write(&pts, "x,y,z\n1,2,nan\n").unwrap();
    let o = towline(&["flow", "sample", sc.to_str().unwrap(), "--points", pts.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("line 2"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sweep_runs_every_tow_point_and_tabulates_them() {
    let out = scratch("sweep");
    let o = towline(&[
        "sweep",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--tow-point",
        "paper-4",
        "--tow-point",
        "[-3.0, 0.0, 0.4]",
        "--set",
        "flow.model=uniform",
        "--set",
        "simulation.duration=3.0",
        "--set",
        "simulation.vtk=false",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(table.as_bytes());
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 2);
    assert_eq!(&rows[0][0], "paper-4");
    assert_eq!(&rows[1][0], "[-3.0, 0.0, 0.4]");
    assert_eq!(&rows[1][1], "-3.0000");
    // Each row is its run's summary.
    for (row, dir) in rows.iter().zip(["paper-4", "point-2"]) {
        let s = summary(&out.join(dir));
        let angle: f64 = row[4].parse().unwrap();
        assert!((angle - s["cable_angle_deg"].as_f64().unwrap()).abs() < 1e-3);
    }
    assert!(std::fs::read_to_string(out.join("sweep.svg")).unwrap().contains("<svg"));
    std::fs::remove_dir_all(&out).unwrap();
    // A bad tow point anywhere is bad input before anything runs or is written.
    let o = towline(&["sweep", "--out", out.to_str().unwrap(), "--tow-point", "paper-4", "--tow-point", "paper-13"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("vehicle.tow_point"));
    assert!(!out.exists());
}
