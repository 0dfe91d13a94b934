//! The results policy from the command line, as a hostile but ordinary user tries it
//! (docs/outputs.md): no command deletes or hides a file towline did not write, a failed run
//! never replaces complete results, killed runs leave nothing that outlives the next run, and
//! input is checked before any expensive work, with messages that blame the right thing.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn towline_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_towline")).current_dir(dir).args(args).output().expect("towline runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-policy-cli-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

fn scenario(name: &str) -> String {
    format!("{}/../../scenarios/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Every file under `dir` with its contents (folders end in `/`).
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            let rel = p.strip_prefix(base).unwrap().to_string_lossy().into_owned();
            if p.is_dir() {
                out.insert(format!("{rel}/"), Vec::new());
                walk(base, &p, out);
            } else {
                out.insert(rel, fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn exit2(o: &Output, expect: &[&str]) -> String {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for e in expect {
        assert!(err.contains(e), "message lacks {e:?}: {err}");
    }
    err
}

/// A short uniform-stream run (no flow field to build).
const QUICK: &[&str] = &["--quiet", "--set", "simulation.duration=0.2", "--set", "simulation.vtk=false"];

fn run_args<'a>(scen: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec!["run", scen, "--out", out];
    a.extend_from_slice(QUICK);
    a.extend_from_slice(extra);
    a
}

/// A user's project folder: a scenario, its flow data and notes.
fn project(base: &Path) -> PathBuf {
    let proj = base.join("proj");
    fs::create_dir_all(proj.join("data")).unwrap();
    fs::copy(scenario("paper-table1-6m.toml"), proj.join("scen.toml")).unwrap();
    fs::write(proj.join("data/flow.csv"), "x,y,z,u,v,w\n0,0,0,1,0,0\n").unwrap();
    fs::write(proj.join("notes.txt"), "mine").unwrap();
    fs::write(proj.join("data/mine.vti"), "<VTKFile/>").unwrap();
    fs::write(proj.join("data/hull.stl"), "solid mine").unwrap();
    proj
}

#[test]
fn a_folder_with_foreign_files_survives_every_command() {
    let base = scratch("foreign");
    let proj = project(&base);
    let before = snapshot(&base);
    let p = proj.to_str().unwrap();
    let scen = proj.join("scen.toml");
    let s = scen.to_str().unwrap();
    let pts = base.join("pts.csv");
    fs::write(&pts, "x,y,z\n-5,0,0\n").unwrap();
    let pts_s = pts.to_str().unwrap();
    // D1: run into the folder that holds the scenario, as a relative, an absolute and a `.` path.
    exit2(&towline_in(&base, &run_args(s, "proj", &[])), &["proj", "did not write", "scen.toml", "--force"]);
    exit2(&towline_in(&base, &run_args(s, p, &[])), &["did not write"]);
    exit2(&towline_in(&proj, &run_args(s, ".", &[])), &["did not write"]);
    exit2(&towline_in(&base, &["sweep", s, "--out", p, "--tow-point", "[0, 0, 0]", "--quiet"]), &["did not write"]);
    let notes = proj.join("notes.txt");
    let n = notes.to_str().unwrap();
    exit2(&towline_in(&base, &["flow", "sample", s, "--points", pts_s, "--out", p]), &["is a folder"]);
    exit2(&towline_in(&base, &["flow", "sample", s, "--points", pts_s, "--out", n]), &["not written by towline", "--force"]);
    exit2(&towline_in(&base, &["flow", "export", s, "--out", "proj/data/mine.vti", "--spacing", "0.5"]), &["not written by towline"]);
    exit2(
        &towline_in(&base, &["geometry", "suboff-aff1", "--stl", "proj/data/hull.stl", "--resolution", "16"]),
        &["not written by towline"],
    );
    exit2(&towline_in(&base, &["geometry", "suboff-aff1", "--stl", p, "--resolution", "16"]), &["is a folder"]);
    let foam = ["foam", "case", s, "--out", p, "--set", "vehicle.model=suboff-aff1", "--set", "flow.propeller=false", "--cells", "20000"];
    exit2(&towline_in(&base, &foam), &["did not write", "--force"]);
    assert_eq!(snapshot(&base).into_iter().filter(|(k, _)| k != "pts.csv").collect::<BTreeMap<_, _>>(), before);
    // With --force the results go beside the user's files, which are untouched; the second
    // run into the now-marked folder needs no --force and still keeps them.
    let o = towline_in(&base, &run_args(s, "proj", &["--force"]));
    assert!(o.status.success(), "{}", stderr(&o));
    let o = towline_in(&base, &run_args(s, "proj", &[]));
    assert!(o.status.success(), "{}", stderr(&o));
    let after = snapshot(&base);
    for (k, v) in &before {
        assert_eq!(after.get(k), Some(v), "{k} changed");
    }
    assert!(proj.join("summary.json").is_file());
    fs::remove_dir_all(&base).unwrap();
}

#[test]
fn a_file_given_as_the_results_folder_is_refused_and_kept() {
    // D2: `--out results.txt` where results.txt is a file.
    let base = scratch("file");
    fs::write(base.join("results.txt"), "precious").unwrap();
    let before = snapshot(&base);
    let scen = scenario("paper-table1-6m.toml");
    for extra in [&[][..], &["--force"][..]] {
        exit2(&towline_in(&base, &run_args(&scen, "results.txt", extra)), &["results.txt", "is a file"]);
    }
    assert_eq!(snapshot(&base), before, "no folder, no hidden copy");
    fs::remove_dir_all(&base).unwrap();
}

#[test]
fn lookalike_temporaries_of_the_user_are_never_touched() {
    // D3, D4: `.res.old` beside res; notes.tmp beside notes.csv; an input named pts.tmp.
    let base = scratch("lookalike");
    fs::create_dir_all(base.join(".res.old")).unwrap();
    fs::write(base.join(".res.old/keep"), "k").unwrap();
    fs::write(base.join("notes.tmp"), "keep me").unwrap();
    fs::write(base.join("pts.tmp"), "x,y,z\n-1,0,0.3\n-2,0,0.3\n").unwrap();
    let scen = scenario("paper-table1-6m.toml");
    for _ in 0..2 {
        let o = towline_in(&base, &run_args(&scen, "res", &[]));
        assert!(o.status.success(), "{}", stderr(&o));
    }
    for out in ["notes.csv", "pts.csv"] {
        let o = towline_in(&base, &["flow", "sample", &scen, "--points", "pts.tmp", "--out", out]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    assert_eq!(fs::read_to_string(base.join(".res.old/keep")).unwrap(), "k");
    assert_eq!(fs::read_to_string(base.join("notes.tmp")).unwrap(), "keep me");
    assert!(fs::read_to_string(base.join("pts.tmp")).unwrap().starts_with("x,y,z"));
    // The input is never the output.
    exit2(&towline_in(&base, &["flow", "sample", &scen, "--points", "pts.tmp", "--out", "pts.tmp", "--force"]), &["input --points"]);
    let names: Vec<String> = fs::read_dir(&base).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert!(names.iter().all(|n| !n.contains(".towline-")), "temporaries left: {names:?}");
    fs::remove_dir_all(&base).unwrap();
}

#[test]
fn a_diverging_run_keeps_the_complete_results_and_says_where_the_partial_ones_are() {
    // D5, U6.
    let base = scratch("diverge");
    let scen = scenario("paper-table1-6m.toml");
    let o = towline_in(&base, &run_args(&scen, "res", &[]));
    assert!(o.status.success(), "{}", stderr(&o));
    let complete = fs::read(base.join("res/summary.json")).unwrap();
    let o = towline_in(&base, &run_args(&scen, "res", &["--set", "simulation.integrator=rk4", "--set", "simulation.time_step=5e-4"]));
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(fs::read(base.join("res/summary.json")).unwrap(), complete, "complete results kept");
    assert!(err.contains("res.partial") && err.contains("were kept"), "{err}");
    assert!(err.contains("above RK4's stability limit") && err.contains("\"auto\""), "advice fits a fixed RK4 step: {err}");
    let partial: serde_json::Value = serde_json::from_str(&fs::read_to_string(base.join("res.partial/summary.json")).unwrap()).unwrap();
    assert_eq!(partial["partial"], true);
    fs::remove_dir_all(&base).unwrap();
}

fn staging_folders(dir: &Path) -> Vec<String> {
    fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".towline-") && n.ends_with(".staging"))
        .collect()
}

/// Starts a long run into `base/res` and waits until its staging folder exists.
fn start_long_run(base: &Path) -> std::process::Child {
    let child = Command::new(env!("CARGO_BIN_EXE_towline"))
        .current_dir(base)
        .args(["run", &scenario("paper-table1-6m.toml"), "--out", "res", "--quiet", "--set", "simulation.duration=3000"])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while staging_folders(base).is_empty() {
        assert!(start.elapsed() < Duration::from_secs(30), "no staging folder appeared");
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    child
}

#[test]
fn a_run_killed_with_sigkill_is_cleaned_up_by_the_next_run_into_the_same_place() {
    // L1: kill -9 leaves the staging folder; the next run removes it and says so.
    let base = scratch("kill9");
    let mut child = start_long_run(&base);
    child.kill().unwrap();
    child.wait().unwrap();
    let left = staging_folders(&base);
    assert_eq!(left.len(), 1, "{left:?}");
    assert!(!base.join("res").exists());
    let o = towline_in(&base, &run_args(&scenario("paper-table1-6m.toml"), "res", &[]));
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("removed") && err.contains(&left[0]) && err.contains("killed"), "{err}");
    assert!(staging_folders(&base).is_empty());
    fs::remove_dir_all(&base).unwrap();
}

#[test]
fn a_run_stopped_by_sigint_or_sigterm_leaves_nothing_behind() {
    for signal in ["INT", "TERM"] {
        let base = scratch(&format!("sig{signal}"));
        let mut child = start_long_run(&base);
        let k = Command::new("kill").args([&format!("-{signal}"), &child.id().to_string()]).status().unwrap();
        assert!(k.success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(130), "SIG{signal}");
        assert_eq!(fs::read_dir(&base).unwrap().count(), 0, "SIG{signal}: {:?}", snapshot(&base).keys());
        fs::remove_dir_all(&base).unwrap();
    }
}

#[test]
fn failed_file_outputs_leave_no_temporaries() {
    // L2: a flow sample whose flow cannot be built, an STL into a folder that cannot be made.
    let base = scratch("l2");
    fs::write(base.join("pts.csv"), "x,y,z\n0,0,0\n").unwrap();
    fs::write(base.join("blocker"), "a file").unwrap();
    let scen = scenario("paper-table1-6m.toml");
    let o = towline_in(&base, &["flow", "sample", &scen, "--points", "pts.csv", "--out", "v.csv", "--set", "flow.model=suboff"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = towline_in(&base, &["geometry", "suboff-aff1", "--stl", "blocker/x.stl", "--resolution", "16"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let mut names: Vec<String> = fs::read_dir(&base).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["blocker", "pts.csv"]);
    fs::remove_dir_all(&base).unwrap();
}

#[test]
fn work_that_would_never_end_or_overflow_is_refused_before_it_starts() {
    // H1, H2, S3, M1: each refused at once, nothing written.
    let base = scratch("limits");
    let scen = scenario("paper-table1-6m.toml");
    exit2(
        &towline_in(&base, &run_args(&scen, "res", &["--set", "simulation.duration=1e12"])),
        &["--set simulation.duration=1e12", "steps", "auto", "the limit is 1e9"],
    );
    exit2(
        &towline_in(&base, &run_args(&scen, "res", &["--set", "simulation.duration=100", "--set", "simulation.output_interval=1e-6"])),
        &["--set simulation.output_interval=1e-6", "frames"],
    );
    exit2(&towline_in(&base, &["geometry", "suboff-aff8", "--stl", "x.stl", "--resolution", "4096"]), &["--resolution 4096", "1024"]);
    exit2(&towline_in(&base, &["geometry", "suboff-aff8", "--stl", "x.stl", "--resolution", "17"]), &["--resolution 17", "multiple of 4"]);
    let long = format!("name={}", "n".repeat(300));
    exit2(&towline_in(&base, &run_args(&scen, "res", &["--set", &long])), &["name", "not 300", "at most 100"]);
    exit2(&towline_in(&base, &["flow", "export", &scen, "--out", "f.vti", "--spacing", "0.005"]), &["--spacing 0.005", "points"]);
    // A tow point inside the hull is refused before the flow field is built.
    let o = towline_in(&base, &["run", "--quiet", "--out", "res", "--set", "vehicle.tow_point=[-2.0, 0.0, 0.1]"]);
    let err = exit2(&o, &["--set vehicle.tow_point=[-2.0, 0.0, 0.1]", "inside"]);
    assert!(!err.contains("computing the SUBOFF flow"), "{err}");
    assert_eq!(fs::read_dir(&base).unwrap().count(), 0);
    fs::remove_dir_all(&base).unwrap();
}

#[test]
fn values_given_with_set_are_blamed_on_set() {
    // U1: a value the flow model rejects after reading is still blamed on the --set argument.
    let base = scratch("blame");
    let o = towline_in(&base, &["run", "--quiet", "--out", "res", "--set", "vehicle.speed=0"]);
    let err = exit2(&o, &["--set vehicle.speed=0"]);
    assert!(!err.contains("default"), "{err}");
    fs::remove_dir_all(&base).unwrap();
}
