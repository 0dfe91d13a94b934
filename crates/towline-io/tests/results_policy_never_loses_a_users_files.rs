//! The results policy (docs/outputs.md): towline never deletes or hides anything it did not
//! write, a failed run never replaces a complete result, temporaries are unique and cleaned up.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use towline_io::output::{towline_flow_sample, Marker, OutputFile, ResultState, ResultsDir, FLOW_SAMPLE_HEADER, MARKER};
use towline_io::OutputError;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-policy-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

/// Every file under `dir` with its contents (folders end in `/`).
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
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
    walk(dir, dir, &mut out);
    out
}

fn run_into(target: &Path, files: &[(&str, &str)], force: bool, state: ResultState) -> Result<PathBuf, OutputError> {
    let expected: Vec<&str> = files.iter().map(|(n, _)| n.split('/').next().unwrap()).collect();
    let r = ResultsDir::prepare(target, "run", &expected, force)?;
    for (name, text) in files {
        r.write(name, text.as_bytes())?;
    }
    Ok(r.commit(state)?.dir)
}

fn refused(e: OutputError) -> String {
    assert!(e.is_bad_input(), "{e}");
    e.to_string()
}

/// A process id that is certainly not running any more.
fn dead_pid() -> u32 {
    let mut child = std::process::Command::new("true").spawn().unwrap();
    let pid = child.id();
    child.wait().unwrap();
    pid
}

#[test]
fn a_new_folder_gets_the_results_and_a_marker() {
    let base = scratch("new");
    let out = base.join("a/b/res");
    run_into(&out, &[("summary.json", "{}"), ("cable/frame_0.vtp", "x")], false, ResultState::Complete).unwrap();
    let m = Marker::read(&out).unwrap();
    assert_eq!(m.state, ResultState::Complete);
    assert_eq!(m.entries.iter().map(String::as_str).collect::<Vec<_>>(), ["cable", "summary.json"]);
    assert_eq!(fs::read_dir(base.join("a/b")).unwrap().count(), 1, "nothing but the results beside them");
}

#[test]
fn a_folder_of_someone_elses_files_is_refused_and_untouched() {
    let base = scratch("foreign");
    let proj = base.join("proj");
    fs::create_dir_all(&proj).unwrap();
    fs::write(proj.join("scen.toml"), "name = \"x\"").unwrap();
    fs::write(proj.join("flow.csv"), "x,y,z,u,v,w\n").unwrap();
    let before = snapshot(&base);
    let msg = refused(run_into(&proj, &[("summary.json", "{}")], false, ResultState::Complete).unwrap_err());
    assert!(msg.contains("did not write") && msg.contains("scen.toml") && msg.contains("--force"), "{msg}");
    assert_eq!(snapshot(&base), before, "nothing written, nothing left behind");
    // The same folder given as an absolute path and as `.`-relative paths.
    let msg = refused(run_into(&proj.join("."), &[("summary.json", "{}")], false, ResultState::Complete).unwrap_err());
    assert!(msg.contains("did not write"), "{msg}");
    assert_eq!(snapshot(&base), before);
}

#[test]
fn force_writes_beside_foreign_files_and_replaces_only_towlines_own() {
    let base = scratch("force");
    let proj = base.join("proj");
    fs::create_dir_all(proj.join("data")).unwrap();
    fs::write(proj.join("scen.toml"), "mine").unwrap();
    fs::write(proj.join("data/flow.csv"), "mine too").unwrap();
    run_into(&proj, &[("summary.json", "1"), ("cable.pvd", "p")], true, ResultState::Complete).unwrap();
    assert_eq!(fs::read_to_string(proj.join("scen.toml")).unwrap(), "mine");
    assert_eq!(fs::read_to_string(proj.join("data/flow.csv")).unwrap(), "mine too");
    // Now a towline result: a second run needs no --force, replaces its own files, removes its
    // own entries it no longer writes, and keeps the user's.
    run_into(&proj, &[("summary.json", "2")], false, ResultState::Complete).unwrap();
    assert_eq!(fs::read_to_string(proj.join("summary.json")).unwrap(), "2");
    assert!(!proj.join("cable.pvd").exists());
    assert_eq!(fs::read_to_string(proj.join("scen.toml")).unwrap(), "mine");
    assert_eq!(fs::read_to_string(proj.join("data/flow.csv")).unwrap(), "mine too");
    // A run that would write over a user's file is refused even with --force.
    let msg = refused(run_into(&proj, &[("scen.toml", "results")], true, ResultState::Complete).unwrap_err());
    assert!(msg.contains("scen.toml"), "{msg}");
    assert_eq!(fs::read_to_string(proj.join("scen.toml")).unwrap(), "mine");
}

#[test]
fn files_a_user_added_to_an_earlier_result_survive_the_next_run() {
    let base = scratch("added");
    let res = base.join("res");
    run_into(&res, &[("summary.json", "1"), ("cable/frame_0.vtp", "a")], false, ResultState::Complete).unwrap();
    fs::write(res.join("notes.txt"), "my notes").unwrap();
    run_into(&res, &[("summary.json", "2"), ("cable/frame_0.vtp", "b")], false, ResultState::Complete).unwrap();
    assert_eq!(fs::read_to_string(res.join("notes.txt")).unwrap(), "my notes");
    assert_eq!(fs::read_to_string(res.join("cable/frame_0.vtp")).unwrap(), "b");
    let entries: Vec<String> = fs::read_dir(&res).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert_eq!(entries.len(), 4, "summary.json, cable, notes.txt and the marker: {entries:?}");
}

#[test]
fn a_file_where_a_folder_is_wanted_is_refused_even_with_force() {
    let base = scratch("file");
    let f = base.join("results.txt");
    fs::write(&f, "precious").unwrap();
    for force in [false, true] {
        let msg = refused(run_into(&f, &[("summary.json", "{}")], force, ResultState::Complete).unwrap_err());
        assert!(msg.contains("is a file"), "{msg}");
    }
    assert_eq!(snapshot(&base).len(), 1, "no folder made and no hidden copy: {:?}", snapshot(&base).keys());
    assert_eq!(fs::read_to_string(&f).unwrap(), "precious");
}

#[test]
fn folders_with_names_like_old_temporaries_are_the_users() {
    let base = scratch("lookalike");
    for name in [".res.old", ".res.partial-1", ".res.tmp", "res.tmp"] {
        fs::create_dir_all(base.join(name)).unwrap();
        fs::write(base.join(name).join("keep"), name).unwrap();
    }
    let before = snapshot(&base);
    run_into(&base.join("res"), &[("summary.json", "1")], false, ResultState::Complete).unwrap();
    run_into(&base.join("res"), &[("summary.json", "2")], false, ResultState::Complete).unwrap();
    let after = snapshot(&base);
    for (k, v) in &before {
        assert_eq!(after.get(k), Some(v), "{k} changed");
    }
}

#[test]
fn a_failed_run_never_replaces_complete_results() {
    let base = scratch("partial");
    let res = base.join("res");
    run_into(&res, &[("summary.json", "complete")], false, ResultState::Complete).unwrap();
    let r = ResultsDir::prepare(&res, "run", &["summary.json"], false).unwrap();
    r.write("summary.json", b"partial").unwrap();
    let done = r.commit(ResultState::Partial).unwrap();
    assert_eq!(done.dir, base.join("res.partial"));
    assert_eq!(done.kept.as_deref(), Some(res.as_path()));
    assert_eq!(fs::read_to_string(res.join("summary.json")).unwrap(), "complete");
    assert_eq!(fs::read_to_string(base.join("res.partial/summary.json")).unwrap(), "partial");
    assert_eq!(Marker::read(&base.join("res.partial")).unwrap().state, ResultState::Partial);
    // A second failure reuses towline's own res.partial; a foreign res.partial is skipped.
    assert_eq!(run_into(&res, &[("summary.json", "p2")], false, ResultState::Partial).unwrap(), base.join("res.partial"));
    fs::remove_dir_all(base.join("res.partial")).unwrap();
    fs::create_dir_all(base.join("res.partial")).unwrap();
    fs::write(base.join("res.partial/mine"), "x").unwrap();
    assert_eq!(run_into(&res, &[("summary.json", "p3")], false, ResultState::Partial).unwrap(), base.join("res.partial-2"));
    assert_eq!(fs::read_to_string(base.join("res.partial/mine")).unwrap(), "x");
    // Partial results may replace partial ones, and a success replaces them.
    let fresh = base.join("fresh");
    run_into(&fresh, &[("summary.json", "p")], false, ResultState::Partial).unwrap();
    run_into(&fresh, &[("summary.json", "p again")], false, ResultState::Partial).unwrap();
    assert_eq!(fs::read_to_string(fresh.join("summary.json")).unwrap(), "p again");
    run_into(&fresh, &[("summary.json", "ok")], false, ResultState::Complete).unwrap();
    assert_eq!(fs::read_to_string(fresh.join("summary.json")).unwrap(), "ok");
}

#[test]
fn temporaries_of_dead_processes_are_cleaned_up_and_reported() {
    let base = scratch("stale");
    let pid = dead_pid();
    run_into(&base.join("res"), &[("summary.json", "1"), ("cable/f.vtp", "a")], false, ResultState::Complete).unwrap();
    // A killed run's staging folder, and an earlier result's entry moved aside by a killed
    // commit whose replacement never arrived.
    let staging = base.join(format!(".res.towline-{pid}-0badc0de.staging"));
    fs::create_dir_all(staging.join("cable")).unwrap();
    fs::write(staging.join("summary.json"), "half").unwrap();
    fs::rename(base.join("res/cable"), base.join(format!("res/.cable.towline-{pid}-0000abcd.old"))).unwrap();
    let other = base.join(format!(".other.towline-{pid}-12345678.staging"));
    fs::create_dir_all(&other).unwrap();
    let r = ResultsDir::prepare(&base.join("res"), "run", &["summary.json"], false).unwrap();
    let notes = r.notes().join("\n");
    assert!(notes.contains(&format!("pid {pid}")) && notes.contains("removed") && notes.contains("restored"), "{notes}");
    assert!(!staging.exists());
    assert_eq!(fs::read_to_string(base.join("res/cable/f.vtp")).unwrap(), "a", "restored");
    assert!(other.exists(), "a temporary for another target is not this run's business");
    drop(r);
    let left: Vec<String> = fs::read_dir(&base).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert!(left.iter().all(|n| n == "res" || n.starts_with(".other")), "{left:?}");
}

#[test]
fn a_live_writer_of_the_same_folder_makes_a_second_one_refuse() {
    let base = scratch("busy");
    let first = ResultsDir::prepare(&base.join("res"), "run", &[], false).unwrap();
    // The same process stands in for another live one: its temporaries are never stale.
    let staged = first.staging().to_path_buf();
    assert!(staged.exists());
    let mut sleeper = std::process::Command::new("sleep").arg("30").spawn().unwrap();
    let theirs = base.join(format!(".res.towline-{}-0000beef.staging", sleeper.id()));
    fs::create_dir_all(&theirs).unwrap();
    let msg = refused(ResultsDir::prepare(&base.join("res"), "run", &[], false).unwrap_err());
    assert!(msg.contains(&format!("pid {}", sleeper.id())), "{msg}");
    sleeper.kill().unwrap();
    sleeper.wait().unwrap();
    drop(first);
    assert!(!staged.exists(), "an uncommitted stage is removed when dropped");
}

#[test]
fn an_output_file_replaces_only_towlines_own_files_and_never_its_input() {
    let base = scratch("file-out");
    let notes = base.join("notes.csv");
    fs::write(&notes, "my,own\n").unwrap();
    fs::write(base.join("notes.tmp"), "keep me").unwrap();
    let msg = refused(OutputFile::prepare(&notes, false, towline_flow_sample, &[]).unwrap_err());
    assert!(msg.contains("not written by towline") && msg.contains("--force"), "{msg}");
    // --force replaces it; the lookalike temporary is never touched.
    OutputFile::prepare(&notes, true, towline_flow_sample, &[]).unwrap().write_and_commit(FLOW_SAMPLE_HEADER.as_bytes()).unwrap();
    assert_eq!(fs::read_to_string(base.join("notes.tmp")).unwrap(), "keep me");
    // Now it is towline's: replaced without --force.
    OutputFile::prepare(&notes, false, towline_flow_sample, &[]).unwrap().write_and_commit(b"x,y,z,u,v,w,cp,inside,outside\n1\n").unwrap();
    // The input is never the output, whatever the flags; a folder is never a file.
    let pts = base.join("pts.tmp");
    fs::write(&pts, "x,y,z\n0,0,0\n").unwrap();
    for force in [false, true] {
        let msg = refused(OutputFile::prepare(&pts, force, towline_flow_sample, &[("--points", &pts)]).unwrap_err());
        assert!(msg.contains("input --points"), "{msg}");
        let msg = refused(OutputFile::prepare(&base, force, towline_flow_sample, &[]).unwrap_err());
        assert!(msg.contains("is a folder"), "{msg}");
    }
    assert_eq!(fs::read_to_string(&pts).unwrap(), "x,y,z\n0,0,0\n");
    // A failed write leaves no temporary.
    let out = base.join("new.csv");
    drop(OutputFile::prepare(&out, false, towline_flow_sample, &[]).unwrap());
    let mut names: Vec<String> = fs::read_dir(&base).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["notes.csv", "notes.tmp", "pts.tmp"]);
    assert!(!base.join(MARKER).exists());
}
