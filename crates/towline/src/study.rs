//! `towline study`: a tow-point study (docs/study.md). The plan, the runs and the files are the
//! application library's (`towline_app::study`); this front end parses, shows progress and
//! prints where the time went.

use crate::cli::StudyArgs;
use crate::outputs::{failure, flow_cache, say_notes};
use crate::progress::Progress;
use crate::Failure;
use std::path::PathBuf;
use std::time::Instant;
use towline_app::study::{
    commit, finished_in_shards, finished_runs, paper_study, plan, read_study, run_study, with_earlier_behind_sail, Shard, Source,
    StudyDone, STUDY_ENTRIES,
};
use towline_app::AppError;
use towline_io::output::ResultsDir;

/// `--vary KEY=a,b,c` as a key and its values.
fn parse_vary(v: &str) -> Result<(String, Vec<String>), Failure> {
    let bad = |rule: &str| Failure::BadInput(format!("--vary {v}: {rule}"));
    let (key, values) = v.split_once('=').ok_or_else(|| bad("expected KEY=a,b,c"))?;
    let values: Vec<String> = values.split(',').map(|s| s.trim().to_string()).collect();
    if key.trim().is_empty() || values.iter().any(String::is_empty) {
        return Err(bad("expected KEY=a,b,c with a key and no empty value (values with commas go in a study file's [vary])"));
    }
    Ok((key.trim().to_string(), values))
}

/// Runs the `study` command.
pub fn run(args: &StudyArgs) -> Result<(), Failure> {
    let started = Instant::now();
    let spec = match &args.study {
        Some(p) => read_study(p).map_err(failure)?,
        None => paper_study(),
    };
    let vary = args.vary.iter().map(|v| parse_vary(v)).collect::<Result<Vec<_>, _>>()?;
    if args.jobs == Some(0) {
        return Err(Failure::BadInput("-j 0: at least one run at a time".into()));
    }
    // Every run's scenario is read, and checked, before anything runs or is written.
    let runs = plan(&spec, &args.set, &vary).map_err(failure)?;
    let runs = match &args.shard {
        Some(s) => Shard::parse(s).map_err(failure)?.select(runs),
        None => runs,
    };
    let from_shards = finished_in_shards(&args.collect).map_err(failure)?;
    if let Some(first) = runs.first() {
        say_notes(&towline_app::scenario_notes(&first.scenario));
    }
    let staged = ResultsDir::prepare(&args.out, "study", STUDY_ENTRIES, args.force).map_err(|e| failure(e.into()))?;
    say_notes(staged.notes());
    let mut earlier = finished_runs(&args.out);
    earlier.extend(from_shards);
    let planned = Instant::now();
    let cache = flow_cache();
    let total = runs.len();
    let bar = Progress::count(total as u64, "runs", args.quiet);
    let threads = args.jobs.unwrap_or(0);
    let StudyDone { runs: done, behind_sail, fields_s, runs_s } =
        run_study(runs, &cache, threads, spec.scenario.as_deref(), &earlier, &|_, _| bar.advance(1)).map_err(failure)?;
    let earlier_dirs: Vec<PathBuf> = std::iter::once(args.out.clone()).chain(args.collect.iter().cloned()).collect();
    let behind_sail = with_earlier_behind_sail(behind_sail, &earlier_dirs);
    bar.finish();
    let ran = planned.elapsed().as_secs_f64();
    let writing = Instant::now();
    let committed = commit(&spec, &done, &behind_sail, staged).map_err(failure)?;
    let wrote = writing.elapsed().as_secs_f64();
    let failed: Vec<String> = done.iter().filter_map(|d| d.row.error.as_ref().map(|e| format!("{}: {e}", d.run.id))).collect();
    let taken = done.iter().filter(|d| matches!(d.source, Source::Earlier(_))).count();
    let count = |r: &str| done.iter().filter(|d| d.row.error.is_none() && d.row.regime == r).count();
    let run_time: f64 = done.iter().filter(|d| matches!(d.source, Source::Ran(_))).map(|d| d.row.wall_time_s).sum();
    if !args.quiet {
        eprintln!(
            "towline study: {total} runs ({taken} taken over from the earlier study); {} flow fields built, {} loaded; {:.1} s planning, {:.1} s running: {fields_s:.1} s the flow fields, {runs_s:.1} s the runs ({run_time:.1} s of computing on {} threads); {wrote:.1} s writing",
            cache.builds(),
            cache.loads(),
            planned.duration_since(started).as_secs_f64(),
            ran,
            if threads == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { threads },
        );
    }
    println!(
        "{}: {total} runs: {} free, {} transition, {} attached, {} failed; table in {}",
        spec.name,
        count("free"),
        count("transition"),
        count("attached"),
        failed.len(),
        committed.dir.join("study.csv").display()
    );
    if failed.is_empty() {
        Ok(())
    } else {
        Err(failure(AppError::Failed(format!("{} of the runs stopped early (their rows say why): {}", failed.len(), failed.join("; ")))))
    }
}
