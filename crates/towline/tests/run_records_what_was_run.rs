//! A run records what was run (docs/outputs.md): scenario.resolved.toml with every key, defaults
//! and overrides applied, which `towline run` turns into the same run again; summary.json's
//! `towline_version`, `git_hash` and `overrides`; `towline --version`.

use std::process::Command;

fn towline(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_towline")).args(args).output().expect("towline runs")
}

#[test]
fn the_resolved_scenario_reproduces_the_run_and_the_summary_names_its_version_and_overrides() {
    let dir = std::env::temp_dir().join(format!("towline-records-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (first, again) = (dir.join("first"), dir.join("again"));
    let scenario = format!("{}/../../scenarios/paper-table1-6m-uniform.toml", env!("CARGO_MANIFEST_DIR"));
    let sets = ["cable.length=4.5", "simulation.duration=6", "initial.shape=\"straight\"", "environment.current=[0.2, 0.1, 0]"];
    let mut args = vec!["run", scenario.as_str(), "--quiet", "--out", first.to_str().unwrap()];
    for s in &sets {
        args.extend(["--set", s]);
    }
    let o = towline(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let resolved = std::fs::read_to_string(first.join("scenario.resolved.toml")).unwrap();
    for key in
        ["length = 4.5", "duration = 6.0", "shape = \"straight\"", "current = [0.2, 0.1, 0.0]", "segments = ", "integrator = ", "[contact]"]
    {
        assert!(resolved.contains(key), "scenario.resolved.toml lacks {key:?}:\n{resolved}");
    }
    let o = towline(&["run", first.join("scenario.resolved.toml").to_str().unwrap(), "--quiet", "--out", again.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = |d: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap()
    };
    let (a, b) = (read(&first), read(&again));
    for (k, v) in a.as_object().unwrap() {
        if ["wall_time_s", "scenario", "overrides"].contains(&k.as_str()) {
            continue;
        }
        assert_eq!(&b[k], v, "summary.json `{k}` differs on the rerun");
    }
    assert_eq!(a["overrides"], serde_json::json!(sets));
    assert_eq!(b["overrides"], serde_json::json!([]));
    assert_eq!(a["towline_version"], env!("CARGO_PKG_VERSION"));
    // Both tables are written from the run's rows and frames: the same numbers again.
    assert_eq!(
        std::fs::read_to_string(first.join("timeseries.csv")).unwrap(),
        std::fs::read_to_string(again.join("timeseries.csv")).unwrap()
    );
    let v = towline(&["--version"]);
    let text = String::from_utf8_lossy(&v.stdout);
    assert!(v.status.success() && text.starts_with(&format!("towline {}", env!("CARGO_PKG_VERSION"))), "{text}");
    if let Some(h) = a["git_hash"].as_str() {
        assert!(text.contains(h), "--version {text} lacks the commit {h}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
