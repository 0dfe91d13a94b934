//! A study as a user asks for it (the command line's `towline study`, the Python package's
//! `towline.study`): which study, which overrides and varied keys, which share of it, where
//! the results go. [`StudyRequest::prepare`] checks everything and plans the runs before any
//! work; [`PreparedStudy::execute`] runs them and writes the files (docs/study.md).

use crate::error::{AppError, Result};
use crate::flow_cache::FlowCache;
use crate::study::{
    commit, finished_in_shards, finished_runs, paper_study, plan, read_study, run_study, with_earlier_behind_sail, Done, Earlier, Shard,
    Source, StudyDone, StudyRun, StudySpec, STUDY_ENTRIES,
};
use std::path::PathBuf;
use std::time::Instant;
use towline_io::output::{Committed, ResultsDir};

/// What a user asks of a study. The defaults are the bundled paper study, kept in memory,
/// on one thread per core.
#[derive(Debug, Clone, Default)]
pub struct StudyRequest {
    /// The study file (TOML, docs/study.md); `None`: the bundled paper study.
    pub study: Option<PathBuf>,
    /// `KEY=VALUE` overrides for every run, after the study's own.
    pub set: Vec<String>,
    /// `KEY=a,b,c`: a key varied over values, after the study's own `[vary]`.
    pub vary: Vec<String>,
    /// `K/N`: run only every N-th run of the plan from the K-th (one task of a job array).
    pub shard: Option<String>,
    /// Folders of earlier shards whose finished runs are taken over.
    pub collect: Vec<PathBuf>,
    /// The results folder; `None`: nothing is written (the rows are in memory).
    pub out: Option<PathBuf>,
    /// Write even where the destination holds files towline did not write.
    pub force: bool,
    /// Runs at a time; 0: one per core.
    pub jobs: usize,
}

/// A study checked and planned, its results folder (if any) staged: nothing has run yet.
pub struct PreparedStudy {
    /// The study.
    pub spec: StudySpec,
    /// Its runs (this shard's), in plan order.
    pub runs: Vec<StudyRun>,
    staged: Option<ResultsDir>,
    earlier: Earlier,
    collect: Vec<PathBuf>,
    out: Option<PathBuf>,
    jobs: usize,
    notes: Vec<String>,
    planning_s: f64,
}

/// A finished study: every run, the files written, and where the time went.
pub struct StudyReport {
    /// The study's name.
    pub name: String,
    /// Every run, in plan order.
    pub runs: Vec<Done>,
    /// The results folder, if the study was written.
    pub committed: Option<Committed>,
    /// Wall time reading and planning, s.
    pub planning_s: f64,
    /// Wall time building the flow fields, s.
    pub fields_s: f64,
    /// Wall time of the runs, s.
    pub runs_s: f64,
    /// Wall time writing the files, s.
    pub writing_s: f64,
    /// Threads the runs used.
    pub threads: usize,
}

/// `KEY=a,b,c` as a key and its values.
pub fn parse_vary(v: &str) -> Result<(String, Vec<String>)> {
    let bad = |rule: &str| AppError::Input(format!("--vary {v}: {rule}"));
    let (key, values) = v.split_once('=').ok_or_else(|| bad("expected KEY=a,b,c"))?;
    let values: Vec<String> = values.split(',').map(|s| s.trim().to_string()).collect();
    if key.trim().is_empty() || values.iter().any(String::is_empty) {
        return Err(bad("expected KEY=a,b,c with a key and no empty value (values with commas go in a study file's [vary])"));
    }
    Ok((key.trim().to_string(), values))
}

impl StudyRequest {
    /// Reads the study, checks every run's scenario and the destination, and plans the runs;
    /// bad input is reported here, before anything runs or is written.
    pub fn prepare(&self) -> Result<PreparedStudy> {
        let started = Instant::now();
        let spec = match &self.study {
            Some(p) => read_study(p)?,
            None => paper_study(),
        };
        let vary = self.vary.iter().map(|v| parse_vary(v)).collect::<Result<Vec<_>>>()?;
        let runs = plan(&spec, &self.set, &vary)?;
        let runs = match &self.shard {
            Some(s) => Shard::parse(s)?.select(runs),
            None => runs,
        };
        let from_shards = finished_in_shards(&self.collect)?;
        let mut notes = runs.first().map(|r| crate::scenario_notes(&r.scenario)).unwrap_or_default();
        let (staged, mut earlier) = match &self.out {
            Some(out) => {
                let staged = ResultsDir::prepare(out, "study", STUDY_ENTRIES, self.force)?;
                notes.extend(staged.notes().iter().cloned());
                (Some(staged), finished_runs(out))
            }
            None => (None, Earlier::new()),
        };
        earlier.extend(from_shards);
        Ok(PreparedStudy {
            spec,
            runs,
            staged,
            earlier,
            collect: self.collect.clone(),
            out: self.out.clone(),
            jobs: self.jobs,
            notes,
            planning_s: started.elapsed().as_secs_f64(),
        })
    }
}

impl PreparedStudy {
    /// Notes for the user about the study as planned and its destination.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// Runs the study on `cache`'s fields (`each` is called after every run with the number
    /// done) and, if it has a results folder, writes it.
    pub fn execute(self, cache: &FlowCache, each: &(dyn Fn(&Done, usize) + Sync)) -> Result<StudyReport> {
        let threads = if self.jobs == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { self.jobs };
        let StudyDone { runs, behind_sail, fields_s, runs_s } =
            run_study(self.runs, cache, self.jobs, self.spec.scenario.as_deref(), &self.earlier, each)?;
        let writing = Instant::now();
        let committed = match self.staged {
            Some(staged) => {
                let dirs: Vec<PathBuf> = self.out.iter().cloned().chain(self.collect.iter().cloned()).collect();
                let behind_sail = with_earlier_behind_sail(behind_sail, &dirs);
                Some(commit(&self.spec, &runs, &behind_sail, staged)?)
            }
            None => None,
        };
        Ok(StudyReport {
            name: self.spec.name.clone(),
            runs,
            committed,
            planning_s: self.planning_s,
            fields_s,
            runs_s,
            writing_s: writing.elapsed().as_secs_f64(),
            threads,
        })
    }
}

impl StudyReport {
    /// The runs that stopped early, as `id: why`.
    pub fn failed(&self) -> Vec<String> {
        self.runs.iter().filter_map(|d| d.row.error.as_ref().map(|e| format!("{}: {e}", d.run.id))).collect()
    }

    /// How many runs ended in `regime` (`free`, `transition`, `attached`).
    pub fn count(&self, regime: &str) -> usize {
        self.runs.iter().filter(|d| d.row.error.is_none() && d.row.regime == regime).count()
    }

    /// How many runs were taken over from earlier studies.
    pub fn taken_over(&self) -> usize {
        self.runs.iter().filter(|d| matches!(d.source, Source::Earlier(_))).count()
    }

    /// Computing time of the runs run now, summed over threads, s.
    pub fn computing_s(&self) -> f64 {
        self.runs.iter().filter(|d| matches!(d.source, Source::Ran(_))).map(|d| d.row.wall_time_s).sum::<f64>() + 0.0
    }

    /// The failure of the study as a whole when any run stopped early.
    pub fn check(&self) -> Result<()> {
        let failed = self.failed();
        if failed.is_empty() {
            Ok(())
        } else {
            Err(AppError::Failed(format!("{} of the runs stopped early (their rows say why): {}", failed.len(), failed.join("; "))))
        }
    }
}
