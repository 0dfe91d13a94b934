//! A study (docs/study.md) runs the cartesian product of its tow points, conditions, cables
//! and varied keys, each once, sharing one flow field per vehicle state; a failed run is
//! reported in its row while the others go on; a study into the folder of an earlier one runs
//! only what is new; bad study files are refused naming the file, key, value and rule.

use std::path::PathBuf;
use towline_app::study::{
    commit, finished_in_shards, finished_runs, plan, read_study, run_study, with_earlier_behind_sail, Shard, Source, StudySpec, Variant,
    STUDY_ENTRIES,
};
use towline_app::FlowCache;
use towline_io::output::ResultsDir;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-study-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn spec(points: &[&str]) -> StudySpec {
    StudySpec {
        name: "small".into(),
        scenario: None,
        set: vec!["simulation.vtk=false".into(), "simulation.duration=1".into()],
        tow_points: points.iter().map(|s| s.to_string()).collect(),
        conditions: vec![Variant { name: "straight".into(), set: vec![] }],
        cables: vec![
            Variant { name: "6m".into(), set: vec![] },
            Variant { name: "0.5m".into(), set: vec!["cable.length=0.5".into(), "cable.segments=20".into()] },
        ],
        vary: vec![],
    }
}

#[test]
fn the_product_is_planned_once_each_and_a_study_file_reads_into_it() {
    let vary = vec![("cable.diameter".to_string(), vec!["0.01".to_string(), "0.012".to_string()])];
    let runs = plan(&spec(&["paper-4", "paper-8", "[-2.0, 0.0, 0.3]"]), &[], &vary).unwrap();
    assert_eq!(runs.len(), 3 * 2 * 2);
    let mut ids: Vec<&str> = runs.iter().map(|r| r.id.as_str()).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), runs.len(), "ids are unique");
    assert!(runs.iter().any(|r| r.scenario.cable.length == 0.5 && r.scenario.cable.diameter == 0.012));

    let dir = scratch("file");
    let f = dir.join("s.toml");
    std::fs::write(
        &f,
        "name = \"grid\"\nset = [\"simulation.duration=1\"]\n[grid]\nstations = [0.5, 0.7]\nangles_deg = [0, 30]\n[[conditions]]\nname = \"aoa-3\"\nset = [\"vehicle.motion.type=angle-of-attack\", \"vehicle.motion.angle_of_attack_deg=3\"]\n[vary]\n\"cable.length\" = [3.0, 6.0]\n",
    )
    .unwrap();
    let s = read_study(&f).unwrap();
    assert_eq!(s.name, "grid");
    assert_eq!(s.tow_points.len(), 4);
    let runs = plan(&s, &[], &[]).unwrap();
    assert_eq!(runs.len(), 4 * 2);
    assert!(runs.iter().all(|r| r.condition == "aoa-3"));

    for (text, key) in [
        ("[[conditions]]\nname = \"x\"\nsett = []\n", "conditions[0].sett"),
        ("tow_points = []\n", "tow_points"),
        ("colour = 3\n", "colour"),
        ("[grid]\nstations = [0.5]\n", "grid.angles_deg"),
    ] {
        std::fs::write(&f, text).unwrap();
        let e = read_study(&f).unwrap_err().to_string();
        assert!(e.contains("s.toml") && e.contains(&format!("`{key}`")), "{e}");
    }
    // A bad scenario value is caught when planning, before anything runs.
    let e = plan(&spec(&["paper-4"]), &["cable.length=-1".into()], &[]).unwrap_err();
    assert!(e.is_bad_input() && e.to_string().contains("cable.length"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn runs_share_one_field_a_failure_stays_in_its_row_and_a_second_study_runs_only_what_is_new() {
    let dir = scratch("run");
    let out = dir.join("out");
    let cache = FlowCache::new();
    // paper-8 with RK4 at a 0.01 s step diverges; the others finish.
    let mut s = spec(&["paper-4", "paper-8"]);
    s.conditions
        .push(Variant { name: "rk4-too-coarse".into(), set: vec!["simulation.integrator=rk4".into(), "simulation.time_step=0.01".into()] });
    let runs = plan(&s, &[], &[]).unwrap();
    assert_eq!(runs.len(), 8);
    let studied = run_study(runs, &cache, 2, None, &finished_runs(&out), &|_, _| {}).unwrap();
    let (done, behind_sail) = (studied.runs, studied.behind_sail);
    assert_eq!(cache.builds(), 1, "one vehicle state, one field");
    // One plot of the flow behind the sail per condition (both share the state's field).
    assert_eq!(behind_sail.len(), 2, "{:?}", behind_sail.iter().map(|b| &b.0).collect::<Vec<_>>());
    let failed: Vec<&str> = done.iter().filter(|d| d.row.error.is_some()).map(|d| d.run.id.as_str()).collect();
    assert!(!failed.is_empty() && failed.iter().all(|id| id.contains("rk4-too-coarse")), "{failed:?}");
    assert!(done.iter().filter(|d| d.run.condition == "straight").all(|d| d.row.error.is_none() && !d.row.regime.is_empty()));
    let results = ResultsDir::prepare(&out, "study", STUDY_ENTRIES, false).unwrap();
    let committed = commit(&s, &done, &behind_sail, results).unwrap();
    assert!(committed.dir.join("plots/behind-sail-straight.svg").exists());
    // Partial (a run failed): the results go to out.partial, with the report.
    let table = std::fs::read_to_string(committed.dir.join("study.csv")).unwrap();
    assert_eq!(table.lines().count(), 9);
    assert!(committed.dir.join("report.html").exists() && committed.dir.join("region_map.svg").exists());

    // Again with one tow point more and without the failing condition: only the new tow
    // point's runs are computed; the finished ones are taken over from the earlier folder.
    s.conditions.pop();
    s.tow_points.push("paper-12".into());
    let runs = plan(&s, &[], &[]).unwrap();
    let earlier = finished_runs(&out);
    assert_eq!(earlier.len(), 4, "the four straight runs finished");
    let done = run_study(runs, &cache, 2, None, &earlier, &|_, _| {}).unwrap().runs;
    let ran: Vec<&str> = done.iter().filter(|d| matches!(d.source, Source::Ran(_))).map(|d| d.run.id.as_str()).collect();
    assert_eq!(ran.len(), 2, "{ran:?}");
    assert!(ran.iter().all(|id| id.ends_with("paper-12")));
    let results = ResultsDir::prepare(&out, "study", STUDY_ENTRIES, false).unwrap();
    let committed = commit(&s, &done, &[], results).unwrap();
    assert_eq!(committed.dir, out);
    let table = std::fs::read_to_string(out.join("study.csv")).unwrap();
    assert_eq!(table.lines().count(), 7);
    assert!(out.join("runs/6m-straight-paper-4/summary.json").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn shards_run_disjoint_shares_and_collecting_them_runs_nothing_again() {
    let dir = scratch("shards");
    let cache = FlowCache::new();
    let s = spec(&["paper-4", "paper-8", "paper-12"]);
    let all = plan(&s, &[], &[]).unwrap();
    assert_eq!(all.len(), 6);
    assert!(Shard::parse("0/2").is_err() && Shard::parse("3/2").is_err() && Shard::parse("1-2").is_err());
    let mut seen = Vec::new();
    let mut folders = Vec::new();
    for k in 1..=4 {
        let shard = Shard::parse(&format!("{k}/4")).unwrap();
        let runs = shard.select(plan(&s, &[], &[]).unwrap());
        seen.extend(runs.iter().map(|r| r.id.clone()));
        let out = dir.join(format!("shard-{k}"));
        let done = run_study(runs, &cache, 1, None, &finished_runs(&out), &|_, _| {}).unwrap();
        commit(&s, &done.runs, &done.behind_sail, ResultsDir::prepare(&out, "study", STUDY_ENTRIES, false).unwrap()).unwrap();
        folders.push(out);
    }
    // Every run in exactly one shard (the 4th of 4 has 1 of the 6).
    seen.sort();
    let mut ids: Vec<String> = all.iter().map(|r| r.id.clone()).collect();
    ids.sort();
    assert_eq!(seen, ids);
    // Collecting: everything is taken over, nothing runs again, and the table has every run.
    let earlier = finished_in_shards(&folders).unwrap();
    assert_eq!(earlier.len(), 6);
    let done = run_study(plan(&s, &[], &[]).unwrap(), &cache, 1, None, &earlier, &|_, _| {}).unwrap();
    assert!(done.runs.iter().all(|d| matches!(d.source, Source::Earlier(_))));
    // No field was built here, so the plot behind the sail comes from the shards.
    assert!(done.behind_sail.is_empty());
    let behind_sail = with_earlier_behind_sail(done.behind_sail, &folders);
    assert_eq!(behind_sail.iter().map(|b| b.0.as_str()).collect::<Vec<_>>(), ["straight"]);
    let out = dir.join("all");
    commit(&s, &done.runs, &behind_sail, ResultsDir::prepare(&out, "study", STUDY_ENTRIES, false).unwrap()).unwrap();
    assert!(out.join("plots/behind-sail-straight.svg").exists());
    let table = std::fs::read_to_string(out.join("study.csv")).unwrap();
    assert_eq!(table.lines().count(), 7);
    assert!(out.join("runs/6m-straight-paper-12/summary.json").exists());
    assert!(finished_in_shards(&[dir.join("nowhere")]).unwrap_err().to_string().contains("--collect"));
    let _ = std::fs::remove_dir_all(&dir);
}
