//! A tow-point study (docs/study.md): the cartesian product of tow points, conditions, cables
//! and any scenario keys, run in parallel with every vehicle state's field shared through the
//! flow cache, each run classified (free / transition / attached), with one table of them all.
//!
//! A study is data ([`StudySpec`]) planned into runs ([`plan`]), which [`run_study`] executes;
//! writing the files is [`commit`]'s. A study written into the folder of an earlier one reruns
//! only the runs that are new or did not finish there ([`finished_runs`]).

use crate::case::Case;
use crate::error::{AppError, Result};
use crate::flow_cache::FlowCache;
use crate::outcome::Outcome;
use crate::run::{run, Silent};
use crate::scenario::load_scenario;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use towline_io::output::{region_map_svg, sweep_shapes_svg, RegionPoint};
use towline_io::Scenario;

/// A named set of overrides: a condition (the vehicle's motion, the propeller) or a cable.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Variant {
    /// Its name in study.csv.
    pub name: String,
    /// The `--set` overrides it applies, `KEY=VALUE`.
    pub set: Vec<String>,
}

impl Variant {
    fn new(name: &str, set: &[&str]) -> Self {
        Self { name: name.to_string(), set: set.iter().map(|s| s.to_string()).collect() }
    }
}

/// What to run: every combination of tow point × condition × cable × varied keys.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudySpec {
    /// The study's name.
    pub name: String,
    /// The base scenario file (None: the bundled default).
    pub scenario: Option<PathBuf>,
    /// Overrides applied to every run, before the variants'.
    pub set: Vec<String>,
    /// Tow points, as `vehicle.tow_point` takes them (`paper-4`, `[x, y, z]`,
    /// `{ station = 0.3, angle_deg = 0 }`).
    pub tow_points: Vec<String>,
    /// Conditions.
    pub conditions: Vec<Variant>,
    /// Cables.
    pub cables: Vec<Variant>,
    /// Scenario keys varied over lists of values, in order.
    pub vary: Vec<(String, Vec<String>)>,
}

pub use crate::sweep::paper_points;

/// The paper's conditions (§4.2–4.4): straight with and without the propeller, angle of attack
/// 3°, 5°, 8°, steady turns from rudder 2°, 5°, 8°, 12°, and straight at 8° drift.
pub fn paper_conditions() -> Vec<Variant> {
    let aoa = |deg: u32| format!("vehicle.motion.angle_of_attack_deg={deg}");
    let rudder = |deg: u32| format!("vehicle.motion.rudder_deg={deg}");
    let mut c = vec![Variant::new("straight", &[]), Variant::new("straight-no-propeller", &["flow.propeller=false"])];
    for deg in [3, 5, 8] {
        c.push(Variant { name: format!("aoa-{deg}"), set: vec!["vehicle.motion.type=angle-of-attack".into(), aoa(deg)] });
    }
    for deg in [2, 5, 8, 12] {
        c.push(Variant { name: format!("rudder-{deg}"), set: vec!["vehicle.motion.type=turn".into(), rudder(deg)] });
    }
    c.push(Variant::new("drift-8", &["vehicle.motion.type=angle-of-attack", "vehicle.motion.drift_deg=8"]));
    c
}

/// The paper's two Table 1 cables: 6 m (60 segments) and 0.5 m (20 segments).
pub fn paper_cables() -> Vec<Variant> {
    vec![Variant::new("6m", &["cable.length=6.0", "cable.segments=60"]), Variant::new("0.5m", &["cable.length=0.5", "cable.segments=20"])]
}

/// The bundled paper study: 12 tow points × 10 conditions × 2 cables = 240 runs of the default
/// scenario (AFF-8 at 4 m/s in the built-in flow), each 30 s from the static shape.
pub fn paper_study() -> StudySpec {
    StudySpec {
        name: "paper-study".into(),
        scenario: None,
        set: vec!["simulation.vtk=false".into(), "name=paper-study".into()],
        tow_points: paper_points(),
        conditions: paper_conditions(),
        cables: paper_cables(),
        vary: Vec::new(),
    }
}

fn bad(file: &str, key: &str, value: &str, rule: &str) -> AppError {
    AppError::Input(format!("{file}: key `{key}` = {value}: {rule}"))
}

/// A TOML value as `vehicle.tow_point` or `--set` takes it.
fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Reads a study file (docs/study.md). Relative paths in it are relative to its folder.
pub fn read_study(path: &Path) -> Result<StudySpec> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| AppError::Input(format!("{file}: cannot read: {e}")))?;
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| AppError::Input(format!("{file}: {}", e.message())))?;
    let base = path.parent().unwrap_or(Path::new("."));
    let mut spec = StudySpec {
        name: path.file_stem().map_or("study".into(), |s| s.to_string_lossy().into_owned()),
        scenario: None,
        set: vec!["simulation.vtk=false".into()],
        tow_points: paper_points(),
        conditions: vec![Variant::new("as-given", &[])],
        cables: vec![Variant::new("as-given", &[])],
        vary: Vec::new(),
    };
    let strings = |key: &str, v: &toml::Value| -> Result<Vec<String>> {
        let arr = v.as_array().ok_or_else(|| bad(&file, key, &v.to_string(), "must be a list"))?;
        arr.iter()
            .map(|x| x.as_str().map(String::from).ok_or_else(|| bad(&file, key, &x.to_string(), "must be a list of strings")))
            .collect()
    };
    let variants = |key: &str, v: &toml::Value| -> Result<Vec<Variant>> {
        let arr =
            v.as_array().ok_or_else(|| bad(&file, key, &v.to_string(), "must be an array of tables [[...]] with `name` and `set`"))?;
        let mut out = Vec::new();
        for (k, item) in arr.iter().enumerate() {
            let key = format!("{key}[{k}]");
            let t = item.as_table().ok_or_else(|| bad(&file, &key, &item.to_string(), "must be a table with `name` and `set`"))?;
            for name in t.keys() {
                if name != "name" && name != "set" {
                    return Err(bad(&file, &format!("{key}.{name}"), &t[name].to_string(), "unknown key (allowed: name, set)"));
                }
            }
            let name = t
                .get("name")
                .and_then(|n| n.as_str())
                .ok_or_else(|| bad(&file, &format!("{key}.name"), "(missing)", "a name is required"))?;
            let set = match t.get("set") {
                Some(s) => strings(&format!("{key}.set"), s)?,
                None => Vec::new(),
            };
            out.push(Variant { name: name.to_string(), set });
        }
        if out.is_empty() {
            return Err(bad(&file, key, "[]", "must not be empty"));
        }
        Ok(out)
    };
    for (key, v) in &table {
        match key.as_str() {
            "name" => spec.name = v.as_str().ok_or_else(|| bad(&file, key, &v.to_string(), "must be a string"))?.to_string(),
            "scenario" => {
                let p = v.as_str().ok_or_else(|| bad(&file, key, &v.to_string(), "must be a path"))?;
                spec.scenario = Some(base.join(p));
            }
            "set" => spec.set.extend(strings(key, v)?),
            "tow_points" => {
                let list = match v {
                    toml::Value::String(s) if s == "paper" => paper_points(),
                    toml::Value::Array(a) if !a.is_empty() => a.iter().map(value_text).collect(),
                    _ => return Err(bad(&file, key, &v.to_string(), "must be \"paper\" or a non-empty list of tow points")),
                };
                spec.tow_points = list;
            }
            "grid" => spec.tow_points = grid_points(&file, v)?,
            "conditions" => spec.conditions = variants(key, v)?,
            "cables" => spec.cables = variants(key, v)?,
            "vary" => {
                let t = v.as_table().ok_or_else(|| bad(&file, key, &v.to_string(), "must be a table of KEY = [values]"))?;
                for (k, values) in t {
                    let arr = values.as_array().filter(|a| !a.is_empty());
                    let arr = arr.ok_or_else(|| bad(&file, &format!("vary.{k}"), &values.to_string(), "must be a non-empty list"))?;
                    spec.vary.push((k.clone(), arr.iter().map(value_text).collect()));
                }
            }
            _ => {
                return Err(bad(
                    &file,
                    key,
                    &v.to_string(),
                    "unknown key (allowed: name, scenario, set, tow_points, grid, conditions, cables, vary)",
                ))
            }
        }
    }
    Ok(spec)
}

/// `[grid]`: tow points on the hull's surface at `stations` (x/L from the nose) and
/// `angles_deg` around it (0 on top, positive to port).
fn grid_points(file: &str, v: &toml::Value) -> Result<Vec<String>> {
    let t = v.as_table().ok_or_else(|| bad(file, "grid", &v.to_string(), "must be a table with `stations` and `angles_deg`"))?;
    let numbers = |key: &str| -> Result<Vec<f64>> {
        let a = t.get(key).and_then(|x| x.as_array()).filter(|a| !a.is_empty());
        let a = a.ok_or_else(|| bad(file, &format!("grid.{key}"), "(missing)", "a non-empty list of numbers is required"))?;
        a.iter()
            .map(|x| {
                x.as_float()
                    .or_else(|| x.as_integer().map(|i| i as f64))
                    .ok_or_else(|| bad(file, &format!("grid.{key}"), &x.to_string(), "must be numbers"))
            })
            .collect()
    };
    for key in t.keys() {
        if key != "stations" && key != "angles_deg" {
            return Err(bad(file, &format!("grid.{key}"), &t[key].to_string(), "unknown key (allowed: stations, angles_deg)"));
        }
    }
    let (stations, angles) = (numbers("stations")?, numbers("angles_deg")?);
    Ok(stations.iter().flat_map(|s| angles.iter().map(move |a| format!("{{ station = {s}, angle_deg = {a} }}"))).collect())
}

/// One run of a study.
#[derive(Debug, Clone)]
pub struct StudyRun {
    /// Its folder under `runs/`, unique in the study.
    pub id: String,
    /// The tow point as given.
    pub tow_point: String,
    /// The condition's name.
    pub condition: String,
    /// The cable's name.
    pub cable: String,
    /// The varied keys' values, `KEY=VALUE`.
    pub varied: Vec<String>,
    /// Every override that made the run from the base scenario, in order.
    pub set: Vec<String>,
    /// Its scenario.
    pub scenario: Scenario,
}

fn slug(s: &str) -> String {
    let mut out: String = s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '.' { c } else { '_' }).collect();
    while out.contains("__") {
        out = out.replace("__", "_");
    }
    out.trim_matches('_').to_string()
}

/// Every run of `spec`, with `extra` overrides (`--set`) after the study's own and `vary`
/// lists (`--vary KEY=a,b,c`) after its own. Every scenario is read, and checked, before
/// anything runs.
pub fn plan(spec: &StudySpec, extra: &[String], vary: &[(String, Vec<String>)]) -> Result<Vec<StudyRun>> {
    let mut axes: Vec<(String, Vec<String>)> = spec.vary.clone();
    axes.extend(vary.iter().cloned());
    // The cartesian product of the varied keys.
    let mut combos: Vec<Vec<String>> = vec![Vec::new()];
    for (key, values) in &axes {
        combos = combos.iter().flat_map(|c| values.iter().map(move |v| [c.clone(), vec![format!("{key}={v}")]].concat())).collect();
    }
    let mut runs = Vec::new();
    for cable in &spec.cables {
        for condition in &spec.conditions {
            for (k, point) in spec.tow_points.iter().enumerate() {
                for combo in &combos {
                    let mut set = spec.set.clone();
                    set.extend(extra.iter().cloned());
                    set.extend(cable.set.iter().cloned());
                    set.extend(condition.set.iter().cloned());
                    set.push(format!("vehicle.tow_point={point}"));
                    set.extend(combo.iter().cloned());
                    let scenario = load_scenario(spec.scenario.as_deref(), &set)?;
                    let label = crate::sweep::folder_name(point, k);
                    let mut id = format!("{}-{}-{}", slug(&cable.name), slug(&condition.name), label);
                    for c in combo {
                        id.push('-');
                        id.push_str(&slug(c));
                    }
                    runs.push(StudyRun {
                        id,
                        tow_point: point.clone(),
                        condition: condition.name.clone(),
                        cable: cable.name.clone(),
                        varied: combo.clone(),
                        set,
                        scenario,
                    });
                }
            }
        }
    }
    Ok(runs)
}

/// The row of study.csv / study.json for one run.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct StudyRow {
    /// The run's folder under `runs/`.
    pub id: String,
    /// The tow point as given.
    pub tow_point: String,
    /// The tow point used, body frame, m.
    pub tow_point_body: [f64; 3],
    /// The condition.
    pub condition: String,
    /// The cable.
    pub cable: String,
    /// Cable length, m.
    pub cable_length: f64,
    /// The varied keys' values.
    pub varied: Vec<String>,
    /// `free`, `transition` or `attached` (empty for a run that failed or has no vehicle).
    pub regime: String,
    /// Why.
    pub regime_reason: String,
    /// Cable angle to the body axis, degrees.
    pub cable_angle_deg: f64,
    /// Lateral deviation of the end, degrees.
    pub lateral_deviation_deg: f64,
    /// Least clearance, m.
    pub min_clearance: Option<f64>,
    /// Length on the hull, m.
    pub attached_length: Option<f64>,
    /// Tow tension, N.
    pub tow_tension: f64,
    /// Whether it ended steady.
    pub steady: bool,
    /// The wake's share of the drag work.
    pub wake_drag_fraction: f64,
    /// The energy budget's residual over the tow work.
    pub energy_residual_fraction: f64,
    /// Computing time, s.
    pub wall_time_s: f64,
    /// Why the run stopped early, if it did.
    pub error: Option<String>,
    /// The final shape, body frame, m (for the plots; not in study.csv).
    #[serde(skip, default)]
    pub shape_body: Vec<[f64; 3]>,
}

impl StudyRow {
    fn not_built(r: &StudyRun, why: &str) -> Self {
        Self {
            id: r.id.clone(),
            tow_point: r.tow_point.clone(),
            tow_point_body: [r.scenario.vehicle.tow_point.x, r.scenario.vehicle.tow_point.y, r.scenario.vehicle.tow_point.z],
            condition: r.condition.clone(),
            cable: r.cable.clone(),
            cable_length: r.scenario.cable.length,
            varied: r.varied.clone(),
            regime: String::new(),
            regime_reason: String::new(),
            cable_angle_deg: f64::NAN,
            lateral_deviation_deg: f64::NAN,
            min_clearance: None,
            attached_length: None,
            tow_tension: f64::NAN,
            steady: false,
            wake_drag_fraction: f64::NAN,
            energy_residual_fraction: f64::NAN,
            wall_time_s: 0.0,
            error: Some(format!("the case could not be built: {why}")),
            shape_body: Vec::new(),
        }
    }

    /// The row of run `r` that produced `o`.
    pub fn of(r: &StudyRun, o: &Outcome) -> Self {
        let m = &o.summary;
        let wake_drag = if m.energy.drag_work != 0.0 { (m.energy.drag_work_wake / m.energy.drag_work).abs() } else { 0.0 };
        Self {
            id: r.id.clone(),
            tow_point: r.tow_point.clone(),
            tow_point_body: m.tow_point_body,
            condition: r.condition.clone(),
            cable: r.cable.clone(),
            cable_length: r.scenario.cable.length,
            varied: r.varied.clone(),
            regime: m.regime.clone().unwrap_or_default(),
            regime_reason: m.regime_reason.clone().unwrap_or_default(),
            cable_angle_deg: m.cable_angle_deg,
            lateral_deviation_deg: m.lateral_deviation_deg,
            min_clearance: m.min_clearance,
            attached_length: m.attached_length,
            tow_tension: m.tow_tension,
            steady: m.steady,
            wake_drag_fraction: wake_drag,
            energy_residual_fraction: m.energy.residual_fraction,
            wall_time_s: m.wall_time_s,
            error: o.failure().map(|e| e.to_string()),
            shape_body: o.shape_body.iter().map(|p| [p.x, p.y, p.z]).collect(),
        }
    }
}

/// Where a run's results come from.
pub enum Source {
    /// Computed now.
    Ran(Box<Outcome>),
    /// Its case could not be built (the row says why).
    NotBuilt,
    /// Taken over from an earlier study's folder for this run.
    Earlier(PathBuf),
}

/// What a study's run left: its row and where its results come from.
pub struct Done {
    /// The run.
    pub run: StudyRun,
    /// Its row.
    pub row: StudyRow,
    /// Where its results come from.
    pub source: Source,
}

/// The overrides of a finished run, as recorded in its folder (`study-run.json`).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
struct Record {
    set: Vec<String>,
    scenario: Option<String>,
    row: StudyRow,
}

/// A finished run of an earlier study: its overrides, base scenario, row and folder.
#[derive(Debug, Clone)]
pub struct EarlierRun {
    set: Vec<String>,
    scenario: Option<String>,
    row: StudyRow,
    folder: PathBuf,
}

/// Finished runs of earlier studies by id.
pub type Earlier = BTreeMap<String, EarlierRun>;

/// The share of a study one process runs, as one task of a job array (docs/study.md "On a
/// cluster"): every `count`-th run of the plan from the `index`-th (1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which share, 1 … `count`.
    pub index: usize,
    /// How many shares.
    pub count: usize,
}

impl Shard {
    /// Reads `K/N` (1 ≤ K ≤ N), as `--shard` takes it.
    pub fn parse(text: &str) -> Result<Self> {
        let bad = |rule: &str| AppError::Input(format!("--shard {text}: {rule}"));
        let (k, n) = text.split_once('/').ok_or_else(|| bad("must be K/N, e.g. 3/8 (the 3rd of 8 shares)"))?;
        let (index, count) = match (k.trim().parse::<usize>(), n.trim().parse::<usize>()) {
            (Ok(k), Ok(n)) => (k, n),
            _ => return Err(bad("K and N must be whole numbers, e.g. 3/8")),
        };
        if count == 0 || index == 0 || index > count {
            return Err(bad("needs 1 <= K <= N"));
        }
        Ok(Self { index, count })
    }

    /// This share's runs, in plan order.
    pub fn select(&self, runs: Vec<StudyRun>) -> Vec<StudyRun> {
        runs.into_iter().enumerate().filter(|(i, _)| i % self.count == self.index - 1).map(|(_, r)| r).collect()
    }
}

/// `behind_sail` (the plots of the conditions this process built) with the plots of earlier
/// studies in `dirs` (the folder resumed, the shards collected) for the conditions it did not
/// build, so that a resumed or collected study keeps them.
pub fn with_earlier_behind_sail(mut behind_sail: Vec<(String, String)>, dirs: &[PathBuf]) -> Vec<(String, String)> {
    for d in dirs {
        let Ok(entries) = std::fs::read_dir(d.join("plots")) else { continue };
        let mut found: Vec<(String, String)> = entries
            .flatten()
            .filter_map(|e| {
                let name = e.file_name().to_string_lossy().into_owned();
                let condition = name.strip_prefix("behind-sail-")?.strip_suffix(".svg")?.to_string();
                Some((condition, std::fs::read_to_string(e.path()).ok()?))
            })
            .collect();
        found.sort();
        for (condition, svg) in found {
            if !behind_sail.iter().any(|(n, _)| slug(n) == condition) {
                behind_sail.push((condition, svg));
            }
        }
    }
    behind_sail
}

/// The finished runs of the shards' folders `dirs` (`--collect`), to be taken over into one
/// study; a folder that does not exist is bad input.
pub fn finished_in_shards(dirs: &[PathBuf]) -> Result<Earlier> {
    let mut out = BTreeMap::new();
    for d in dirs {
        if !d.is_dir() {
            return Err(AppError::Input(format!("--collect {}: no such folder (give the --out folders of the shards)", d.display())));
        }
        out.extend(finished_runs(d));
    }
    Ok(out)
}

/// The runs of an earlier study in `dir`, and in its `.partial` sibling (a study with a failed
/// run), that finished (`runs/*/study-run.json` without an error), keyed by id; used to skip
/// them. The complete folder's win.
pub fn finished_runs(dir: &Path) -> Earlier {
    let mut out = BTreeMap::new();
    let mut partial = dir.as_os_str().to_owned();
    partial.push(".partial");
    for d in [PathBuf::from(partial), dir.to_path_buf()] {
        out.extend(finished_in(&d));
    }
    out
}

fn finished_in(dir: &Path) -> Earlier {
    let mut out = BTreeMap::new();
    let Ok(entries) = std::fs::read_dir(dir.join("runs")) else { return out };
    for e in entries.flatten() {
        let id = e.file_name().to_string_lossy().into_owned();
        let Ok(text) = std::fs::read_to_string(e.path().join("study-run.json")) else { continue };
        // A row that does not read back (a run whose case was never built has NaNs, written
        // as null) did not finish.
        let Ok(mut rec) = serde_json::from_str::<Record>(&text) else { continue };
        if rec.row.error.is_none() {
            rec.row.shape_body = shape_from(&e.path());
            out.insert(id, EarlierRun { set: rec.set, scenario: rec.scenario, row: rec.row, folder: e.path() });
        }
    }
    out
}

/// The final shape (xb, yb, zb) from a run folder's final_shape.csv.
fn shape_from(folder: &Path) -> Vec<[f64; 3]> {
    std::fs::read_to_string(folder.join("final_shape.csv"))
        .map(|t| {
            t.lines()
                .skip(1)
                .filter_map(|l| {
                    let c: Vec<f64> = l.split(',').filter_map(|x| x.parse().ok()).collect();
                    (c.len() >= 8).then(|| [c[5], c[6], c[7]])
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Runs `runs` on `threads` threads (0: one per core), sharing `cache`; a run whose id is in
/// `earlier` with the same overrides and base scenario is taken over instead of run again.
/// `each` is called after every run (in completion order) with the number done so far. A
/// failed run is reported in its row; the others go on.
pub fn run_study(
    runs: Vec<StudyRun>,
    cache: &FlowCache,
    threads: usize,
    base: Option<&Path>,
    earlier: &Earlier,
    each: &(dyn Fn(&Done, usize) + Sync),
) -> Result<StudyDone> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| AppError::Failed(format!("cannot start {threads} threads: {e}")))?;
    let base = base.map(|p| p.display().to_string());
    // The flow fields first, all at once: one case per condition and varied values builds each
    // vehicle state's field (the cables share them). Left to the runs, two threads that start
    // on the same condition would build its field on one and wait on the other.
    let mut seen = std::collections::BTreeSet::new();
    let firsts: Vec<&StudyRun> = runs
        .iter()
        .filter(|r| !earlier.get(&r.id).is_some_and(|e| e.set == r.set && e.scenario == base))
        .filter(|r| seen.insert((r.condition.clone(), r.varied.clone())))
        .collect();
    let fields_started = std::time::Instant::now();
    pool.install(|| {
        firsts.par_iter().with_max_len(1).for_each(|r| {
            // A failure here shows again, in its row, when the run itself builds its case.
            let _ = Case::build(&r.scenario, cache);
        })
    });
    // The flow behind the sail in each condition (the paper's Fig. 11), from the fields just built.
    let behind_sail: Vec<(String, String)> = firsts
        .iter()
        .filter(|r| r.scenario.vehicle.model == towline_vehicle::vehicle::VehicleModel::SuboffAff8)
        .filter_map(|r| {
            let flow = crate::flow_query::RelativeFlow::of(&r.scenario, cache).ok()?;
            let points = crate::flow_lines::sample_lines(&flow, &crate::flow_lines::LineSet::default()).ok()?;
            let name = if r.varied.is_empty() { r.condition.clone() } else { format!("{}, {}", r.condition, r.varied.join(", ")) };
            let svg = crate::flow_lines::lines_plot(&format!("{name}: behind the sail"), &points, flow.speed).ok()?;
            Some((name, svg))
        })
        .collect();
    let fields_s = fields_started.elapsed().as_secs_f64();
    let runs_started = std::time::Instant::now();
    let count = Mutex::new(0usize);
    let done: Vec<Done> = pool.install(|| {
        runs.into_par_iter()
            .map(|r| {
                let d = match earlier.get(&r.id) {
                    Some(e) if e.set == r.set && e.scenario == base => {
                        Done { row: e.row.clone(), run: r, source: Source::Earlier(e.folder.clone()) }
                    }
                    _ => match Case::build(&r.scenario, cache) {
                        Ok(case) => {
                            let outcome = run(&case, &mut Silent);
                            Done { row: StudyRow::of(&r, &outcome), run: r, source: Source::Ran(Box::new(outcome)) }
                        }
                        Err(e) => Done { row: StudyRow::not_built(&r, &e.to_string()), run: r, source: Source::NotBuilt },
                    },
                };
                let n = {
                    let mut c = count.lock().unwrap_or_else(|p| p.into_inner());
                    *c += 1;
                    *c
                };
                each(&d, n);
                d
            })
            .collect()
    });
    Ok(StudyDone { runs: done, behind_sail, fields_s, runs_s: runs_started.elapsed().as_secs_f64() })
}

/// The runs of a study, done, and where its wall time went.
pub struct StudyDone {
    /// Every run, in plan order.
    pub runs: Vec<Done>,
    /// Per condition (and varied values) of an AFF-8 study, its name and the plot of the
    /// vorticity and speed along lines behind the sail (docs/flow.md "Lines behind the sail").
    pub behind_sail: Vec<(String, String)>,
    /// Wall time building the flow fields (one per condition, before the runs), s.
    pub fields_s: f64,
    /// Wall time of the runs themselves, s.
    pub runs_s: f64,
}

/// `study.csv`: one row per run.
pub fn table(rows: &[StudyRow]) -> String {
    let mut t = String::from(
        "id,tow_point,condition,cable,cable_length,varied,regime,cable_angle_deg,lateral_deviation_deg,min_clearance,attached_length,tow_tension,steady,wake_drag_fraction,energy_residual_fraction,xb,yb,zb,wall_time_s,regime_reason,error\n",
    );
    let q = |s: &str| if s.contains([',', '"', '\n']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.to_string() };
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6}"));
    for r in rows {
        let _ = writeln!(
            t,
            "{},{},{},{},{},{},{},{:.4},{:.4},{},{},{:.4},{},{:.5},{:.2e},{:.4},{:.4},{:.4},{:.3},{},{}",
            q(&r.id),
            q(&r.tow_point),
            q(&r.condition),
            q(&r.cable),
            r.cable_length,
            q(&r.varied.join(";")),
            r.regime,
            r.cable_angle_deg,
            r.lateral_deviation_deg,
            opt(r.min_clearance),
            opt(r.attached_length),
            r.tow_tension,
            r.steady,
            r.wake_drag_fraction,
            r.energy_residual_fraction,
            r.tow_point_body[0],
            r.tow_point_body[1],
            r.tow_point_body[2],
            r.wall_time_s,
            q(&r.regime_reason),
            q(r.error.as_deref().unwrap_or(""))
        );
    }
    t
}

/// The top-level entries a study writes.
pub const STUDY_ENTRIES: &[&str] = &["study.csv", "study.json", "region_map.svg", "plots", "runs", "report.html"];

/// A row's panel in the plots: its condition, with the cable and varied keys where the study
/// has more than one.
fn panel_name(r: &StudyRow) -> String {
    let mut p = format!("{}, {}", r.condition, r.cable);
    for v in &r.varied {
        p.push_str(", ");
        p.push_str(v);
    }
    p
}

/// Writes the study into `results`: each run's folder under `runs/` (taken-over runs are
/// copied from their earlier folder), `study.csv`, `study.json`, `region_map.svg` and
/// `plots/shapes-<panel>.svg`; then, in place, `report.html`.
pub fn commit(
    spec: &StudySpec,
    done: &[Done],
    behind_sail: &[(String, String)],
    results: towline_io::output::ResultsDir,
) -> Result<towline_io::output::Committed> {
    let base = spec.scenario.as_ref().map(|p| p.display().to_string());
    // The run folders in parallel: each is its own files (plots, tables), independent of the rest.
    done.par_iter().try_for_each(|d| -> Result<()> {
        let folder = results.path(&format!("runs/{}", d.run.id));
        match &d.source {
            Source::Ran(o) => o.write_into(&folder, &d.run.scenario)?,
            Source::NotBuilt => {
                std::fs::create_dir_all(&folder).map_err(|e| AppError::Failed(format!("cannot write {}: {e}", folder.display())))?
            }
            Source::Earlier(from) => {
                copy_dir(from, &folder).map_err(|e| AppError::Failed(format!("cannot take over the earlier run {}: {e}", d.run.id)))?
            }
        }
        let rec = Record { set: d.run.set.clone(), scenario: base.clone(), row: d.row.clone() };
        let json = serde_json::to_string_pretty(&rec).map_err(|e| AppError::Failed(e.to_string()))?;
        std::fs::write(folder.join("study-run.json"), json).map_err(|e| AppError::Failed(format!("cannot write {}: {e}", folder.display())))
    })?;
    let rows: Vec<StudyRow> = done.iter().map(|d| d.row.clone()).collect();
    results.write("study.csv", table(&rows).as_bytes())?;
    #[derive(Serialize)]
    struct StudyJson<'a> {
        spec: &'a StudySpec,
        runs: &'a [StudyRow],
        counts: BTreeMap<String, usize>,
    }
    let mut counts = BTreeMap::new();
    for r in &rows {
        *counts.entry(if r.error.is_some() { "failed".to_string() } else { r.regime.clone() }).or_insert(0) += 1;
    }
    let json = serde_json::to_string_pretty(&StudyJson { spec, runs: &rows, counts }).map_err(|e| AppError::Failed(e.to_string()))?;
    results.write("study.json", json.as_bytes())?;
    let model = done.first().map(|d| d.run.scenario.vehicle.model);
    let outlines = model.and_then(|m| m.outlines());
    let points: Vec<RegionPoint> = rows
        .iter()
        .map(|r| RegionPoint {
            panel: panel_name(r),
            point: r.tow_point_body,
            regime: if r.error.is_some() { "failed".into() } else { r.regime.clone() },
        })
        .collect();
    let title = format!("{}: regimes of {} tow points", spec.name, spec.tow_points.len());
    if let Ok(svg) = region_map_svg(&title, &points, outlines.as_ref()) {
        results.write("region_map.svg", svg.as_bytes())?;
    }
    for (name, svg) in behind_sail {
        results.write(&format!("plots/behind-sail-{}.svg", slug(name)), svg.as_bytes())?;
    }
    // Final shapes over the hull, one plot per panel.
    let mut panels: Vec<String> = Vec::new();
    for r in &rows {
        let p = panel_name(r);
        if !panels.contains(&p) {
            panels.push(p);
        }
    }
    for p in &panels {
        let shapes: Vec<(String, Vec<[f64; 3]>)> = rows
            .iter()
            .filter(|r| panel_name(r) == *p && !r.shape_body.is_empty())
            .map(|r| (format!("{} ({})", r.tow_point, if r.regime.is_empty() { "failed" } else { &r.regime }), r.shape_body.clone()))
            .collect();
        if let Ok(svg) = sweep_shapes_svg(&shapes, &format!("{}: final shapes, {p}", spec.name), outlines.as_ref()) {
            results.write(&format!("plots/shapes-{}.svg", slug(p)), svg.as_bytes())?;
        }
    }
    let failed = rows.iter().any(|r| r.error.is_some());
    let state = if failed { towline_io::output::ResultState::Partial } else { towline_io::output::ResultState::Complete };
    let committed = results.commit(state)?;
    crate::report::write_report(&committed.dir)?;
    Ok(committed)
}

fn copy_dir(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)? {
        let e = e?;
        let target = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_dir(&e.path(), &target)?;
        } else {
            std::fs::copy(e.path(), target)?;
        }
    }
    Ok(())
}
