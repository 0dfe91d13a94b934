//! `towline study`: a tow-point study (docs/study.md). The request, plan, runs and files are
//! the application library's (`towline_app::study_request`); this front end parses, shows
//! progress and prints where the time went.

use crate::cli::StudyArgs;
use crate::outputs::{failure, flow_cache, say_notes};
use crate::progress::Progress;
use crate::Failure;
use towline_app::study_request::StudyRequest;

/// Runs the `study` command.
pub fn run(args: &StudyArgs) -> Result<(), Failure> {
    if args.jobs == Some(0) {
        return Err(Failure::BadInput("-j 0: at least one run at a time".into()));
    }
    let request = StudyRequest {
        study: args.study.clone(),
        set: args.set.clone(),
        vary: args.vary.clone(),
        shard: args.shard.clone(),
        collect: args.collect.clone(),
        out: Some(args.out.clone()),
        force: args.force,
        jobs: args.jobs.unwrap_or(0),
    };
    // Every run's scenario is read, and checked, before anything runs or is written.
    let prepared = request.prepare().map_err(failure)?;
    say_notes(prepared.notes());
    let cache = flow_cache();
    let total = prepared.runs.len();
    let bar = Progress::count(total as u64, "runs", args.quiet);
    let report = prepared.execute(&cache, &|_, _| bar.advance(1)).map_err(failure)?;
    bar.finish();
    if !args.quiet {
        eprintln!(
            "towline study: {total} runs ({} taken over from the earlier study); {} flow fields built, {} loaded; {:.1} s planning, {:.1} s the flow fields, {:.1} s the runs ({:.1} s of computing on {} threads); {:.1} s writing",
            report.taken_over(),
            cache.builds(),
            cache.loads(),
            report.planning_s,
            report.fields_s,
            report.runs_s,
            report.computing_s(),
            report.threads,
            report.writing_s,
        );
    }
    let dir = report.committed.as_ref().map_or(args.out.clone(), |c| c.dir.clone());
    println!(
        "{}: {total} runs: {} free, {} transition, {} attached, {} failed; table in {}",
        report.name,
        report.count("free"),
        report.count("transition"),
        report.count("attached"),
        report.failed().len(),
        dir.join("study.csv").display()
    );
    report.check().map_err(failure)
}
