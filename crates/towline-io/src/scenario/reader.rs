//! Reads a raw TOML table into a validated [`Scenario`], one section at a time. Every error
//! names the file (or `--set`), the dotted key, the value as written and the rule it breaks.

use super::model::*;
use super::{Override, MAX_NAME_CHARS};
use crate::error::ScenarioError;
use std::cell::RefCell;
use towline_core::cable::{CableProperties, DragLaw, EndBody, InternalDamping, DEFAULT_SEGMENTS};
use towline_core::environment::Environment;
use towline_core::integrate::IntegratorKind;
use towline_core::Vec3;
use towline_flow::propeller;
use towline_flow::suboff_model::DEFAULT_GRID_SPACING;
use towline_vehicle::kinematics::DEFAULT_BLEND_TIME;

/// Range rules for numbers.
#[derive(Clone, Copy)]
enum Rule {
    Finite,
    Positive,
    NonNegative,
    UnitInterval,
}

impl Rule {
    fn check(self, x: f64) -> Result<(), &'static str> {
        if !x.is_finite() {
            return Err("must be a finite number (not NaN or infinite)");
        }
        match self {
            Rule::Finite => Ok(()),
            Rule::Positive if x > 0.0 => Ok(()),
            Rule::Positive => Err("must be > 0"),
            Rule::NonNegative if x >= 0.0 => Ok(()),
            Rule::NonNegative => Err("must be >= 0"),
            Rule::UnitInterval if (0.0..=1.0).contains(&x) => Ok(()),
            Rule::UnitInterval => Err("must lie in [0, 1]"),
        }
    }
}

/// One table of the scenario and the keys read from it so far.
struct Section<'a> {
    file: &'a str,
    overridden: &'a [Override],
    path: String,
    table: Option<&'a toml::Table>,
    known: Vec<&'static str>,
    /// The scenario as resolved: every key read, with its value or its default (shared by all
    /// sections; written as scenario.resolved.toml).
    resolved: &'a RefCell<toml::Table>,
}

/// The table at dotted `path` (with `name[k]` for an array's entry) inside `root`, made where
/// missing; None where the path runs into something else.
fn table_at<'t>(root: &'t mut toml::Table, path: &str) -> Option<&'t mut toml::Table> {
    let mut t = root;
    for seg in path.split('.').filter(|s| !s.is_empty()) {
        let (name, index) = match seg.find('[') {
            Some(i) => (&seg[..i], seg[i + 1..].trim_end_matches(']').parse::<usize>().ok()),
            None => (seg, None),
        };
        let entry = t.entry(name).or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = match (entry, index) {
            (toml::Value::Table(inner), None) => inner,
            (toml::Value::Array(a), Some(i)) => match a.get_mut(i) {
                Some(toml::Value::Table(inner)) => inner,
                _ => return None,
            },
            _ => return None,
        };
    }
    Some(t)
}

impl<'a> Section<'a> {
    /// Records `key = value` in the resolved scenario.
    fn record(&self, key: &str, value: toml::Value) {
        if let Some(t) = table_at(&mut self.resolved.borrow_mut(), &self.path) {
            t.insert(key.to_string(), value);
        }
    }

    fn key(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        }
    }

    fn error(&self, key: &str, value: impl ToString, rule: impl ToString) -> ScenarioError {
        let full = self.key(key);
        ScenarioError::Invalid {
            file: origin(self.file, self.overridden, &full),
            key: full,
            value: value.to_string(),
            rule: rule.to_string(),
        }
    }

    fn raw(&mut self, key: &'static str) -> Option<&'a toml::Value> {
        self.known.push(key);
        self.table.and_then(|t| t.get(key))
    }

    fn number(&mut self, key: &'static str, default: f64, rule: Rule) -> Result<f64, ScenarioError> {
        let x = match self.raw(key) {
            None => default,
            Some(v) => {
                let x = as_number(v).ok_or_else(|| self.error(key, v, "must be a number"))?;
                rule.check(x).map_err(|r| self.error(key, v, r))?;
                x
            }
        };
        self.record(key, toml::Value::Float(x));
        Ok(x)
    }

    fn optional_number(&mut self, key: &'static str, rule: Rule) -> Result<Option<f64>, ScenarioError> {
        if self.table.is_some_and(|t| t.contains_key(key)) {
            self.number(key, 0.0, rule).map(Some)
        } else {
            self.known.push(key);
            Ok(None)
        }
    }

    fn integer(&mut self, key: &'static str, default: i64, min: i64, max: i64) -> Result<i64, ScenarioError> {
        let n = match self.raw(key) {
            None => default,
            Some(v) => {
                let n = v.as_integer().ok_or_else(|| self.error(key, v, "must be a whole number"))?;
                if n < min || n > max {
                    return Err(self.error(key, v, format!("must be a whole number from {min} to {max}")));
                }
                n
            }
        };
        self.record(key, toml::Value::Integer(n));
        Ok(n)
    }

    fn boolean(&mut self, key: &'static str, default: bool) -> Result<bool, ScenarioError> {
        let b = match self.raw(key) {
            None => default,
            Some(v) => v.as_bool().ok_or_else(|| self.error(key, v, "must be true or false"))?,
        };
        self.record(key, toml::Value::Boolean(b));
        Ok(b)
    }

    /// A string; an absent key with an empty default (an optional path) is not recorded.
    fn string(&mut self, key: &'static str, default: &str) -> Result<(String, Option<&'a toml::Value>), ScenarioError> {
        let out = match self.raw(key) {
            None => (default.to_string(), None),
            Some(v) => v.as_str().map(|s| (s.to_string(), Some(v))).ok_or_else(|| self.error(key, v, "must be a string"))?,
        };
        if out.1.is_some() || !default.is_empty() {
            self.record(key, toml::Value::String(out.0.clone()));
        }
        Ok(out)
    }

    fn vec3(&mut self, key: &'static str, default: [f64; 3], rule: Rule) -> Result<[f64; 3], ScenarioError> {
        let v = match self.raw(key) {
            None => default,
            Some(v) => self.parse_vec3(key, v, rule)?,
        };
        self.record(key, floats(&v));
        Ok(v)
    }

    /// Records a path as the absolute path it was resolved to, so that the resolved scenario
    /// works from wherever it is written.
    fn record_path(&self, key: &str, resolved: &std::path::Path) {
        let absolute = std::path::absolute(resolved).unwrap_or_else(|_| resolved.to_path_buf());
        self.record(key, toml::Value::String(absolute.display().to_string()));
    }

    fn parse_vec3(&self, key: &str, v: &toml::Value, rule: Rule) -> Result<[f64; 3], ScenarioError> {
        let arr = v.as_array().filter(|a| a.len() == 3).ok_or_else(|| self.error(key, v, "must be an array of three numbers [x, y, z]"))?;
        let mut out = [0.0; 3];
        for (k, item) in arr.iter().enumerate() {
            let x = as_number(item).ok_or_else(|| self.error(key, v, "must be an array of three numbers [x, y, z]"))?;
            rule.check(x).map_err(|r| self.error(key, v, format!("every component {r}")))?;
            out[k] = x;
        }
        Ok(out)
    }

    fn sub(&mut self, key: &'static str) -> Result<Section<'a>, ScenarioError> {
        let path = self.key(key);
        let table = match self.raw(key) {
            None => None,
            Some(toml::Value::Table(t)) => Some(t),
            Some(v) => return Err(self.error(key, v, "must be a table")),
        };
        // Made even when absent, so that its defaults have a table to go to.
        let _ = table_at(&mut self.resolved.borrow_mut(), &path);
        Ok(Section { file: self.file, overridden: self.overridden, path, table, known: Vec::new(), resolved: self.resolved })
    }

    /// Unknown keys are errors.
    fn finish(self) -> Result<(), ScenarioError> {
        if let Some(t) = self.table {
            for (k, v) in t {
                if !self.known.contains(&k.as_str()) {
                    let mut known = self.known.clone();
                    known.sort_unstable();
                    known.dedup();
                    let place = if self.path.is_empty() { "at the top level".to_string() } else { format!("in [{}]", self.path) };
                    let shown = if v.is_table() { "{…}".to_string() } else { v.to_string() };
                    return Err(self.error(k, shown, format!("unknown key; the keys {place} are: {}", known.join(", "))));
                }
            }
        }
        Ok(())
    }
}

/// `[x, y, …]` as a TOML array of floats, for the resolved scenario.
fn floats(v: &[f64]) -> toml::Value {
    toml::Value::Array(v.iter().map(|x| toml::Value::Float(*x)).collect())
}

fn as_number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn one_of(section: &Section, key: &str, value: &str, raw: Option<&toml::Value>, allowed: &[&str]) -> Result<(), ScenarioError> {
    if allowed.contains(&value) {
        Ok(())
    } else {
        let shown = raw.map(|v| v.to_string()).unwrap_or_else(|| format!("\"{value}\""));
        Err(section.error(
            key,
            shown,
            format!("must be one of {}", allowed.iter().map(|a| format!("\"{a}\"")).collect::<Vec<_>>().join(", ")),
        ))
    }
}

/// Who gave `key`: the last `--set` that set it or a table above it (`--set KEY=VALUE`), else
/// the scenario file.
pub(super) fn origin(file: &str, overridden: &[Override], key: &str) -> String {
    overridden
        .iter()
        .rev()
        .find(|o| o.key == key || key.starts_with(&format!("{}.", o.key)) || o.key.starts_with(&format!("{key}.")))
        .map_or_else(|| file.to_string(), |o| format!("--set {}", o.argument))
}

pub(super) fn read(table: &toml::Table, file: &str, overridden: &[Override]) -> Result<Scenario, ScenarioError> {
    let resolved = RefCell::new(toml::Table::new());
    let mut root = Section { file, overridden, path: String::new(), table: Some(table), known: Vec::new(), resolved: &resolved };
    let (name, name_raw) = root.string("name", "towline-run")?;
    if name.is_empty() || name.contains(['/', '\\']) || name.chars().any(char::is_control) || name == "." || name == ".." {
        return Err(root.error(
            "name",
            name_raw.map(|v| v.to_string()).unwrap_or_default(),
            "must be a non-empty folder name without path separators or control characters",
        ));
    }
    if name.chars().count() > MAX_NAME_CHARS {
        return Err(root.error(
            "name",
            format!("\"{}…\" ({} characters)", name.chars().take(24).collect::<String>(), name.chars().count()),
            format!("must be at most {MAX_NAME_CHARS} characters, not {} (it names the output folder out/<name>)", name.chars().count()),
        ));
    }

    let mut env = root.sub("environment")?;
    let d = Environment::default();
    let environment = Environment {
        density: env.number("density", d.density, Rule::Positive)?,
        gravity: env.number("gravity", d.gravity, Rule::NonNegative)?,
        kinematic_viscosity: env.number("kinematic_viscosity", d.kinematic_viscosity, Rule::Positive)?,
    };
    let current = Vec3::from(env.vec3("current", [0.0; 3], Rule::Finite)?);
    env.finish()?;

    let mut c = root.sub("cable")?;
    let d = CableProperties::default();
    let mut cable = CableProperties {
        length: c.number("length", d.length, Rule::Positive)?,
        diameter: c.number("diameter", d.diameter, Rule::Positive)?,
        mass_per_length: c.number("mass_per_length", d.mass_per_length, Rule::Positive)?,
        axial_stiffness: c.number("axial_stiffness", d.axial_stiffness, Rule::Positive)?,
        bending_stiffness: c.number("bending_stiffness", d.bending_stiffness, Rule::NonNegative)?,
        normal_drag: c.number("normal_drag", d.normal_drag, Rule::NonNegative)?,
        tangential_drag: c.number("tangential_drag", d.tangential_drag, Rule::NonNegative)?,
        normal_added_mass: c.number("normal_added_mass", d.normal_added_mass, Rule::NonNegative)?,
        tangential_added_mass: c.number("tangential_added_mass", d.tangential_added_mass, Rule::NonNegative)?,
        internal_damping: d.internal_damping,
    };
    let segments = c.integer("segments", DEFAULT_SEGMENTS as i64, 1, 100_000)? as usize;
    let ratio = c.optional_number("damping_ratio", Rule::NonNegative)?;
    let coefficient = c.optional_number("internal_damping", Rule::NonNegative)?;
    cable.internal_damping = match (ratio, coefficient) {
        (Some(_), Some(x)) => {
            return Err(c.error("internal_damping", x, "give either cable.damping_ratio or cable.internal_damping (N·s), not both"))
        }
        (Some(z), None) => InternalDamping::Ratio(z),
        (None, Some(x)) => InternalDamping::Coefficient(x),
        (None, None) => d.internal_damping,
    };
    c.finish()?;

    let mut b = root.sub("end_body")?;
    let d = EndBody::default();
    let end_body = EndBody {
        mass: b.number("mass", d.mass, Rule::NonNegative)?,
        volume: b.number("volume", d.volume, Rule::NonNegative)?,
        added_mass: b.number("added_mass", d.added_mass, Rule::NonNegative)?,
        drag_coefficients: b.vec3("drag_coefficients", d.drag_coefficients, Rule::NonNegative)?,
        drag_areas: b.vec3("drag_areas", d.drag_areas, Rule::NonNegative)?,
        drag_law: {
            let (law, raw) = b.string("drag_law", d.drag_law.name())?;
            one_of(&b, "drag_law", &law, raw, &[DragLaw::Isotropic.name(), DragLaw::PerAxis.name()])?;
            if law == DragLaw::PerAxis.name() {
                DragLaw::PerAxis
            } else {
                DragLaw::Isotropic
            }
        },
    };
    let anchor = match b.raw("anchor") {
        None => None,
        Some(v) => {
            let a = b.parse_vec3("anchor", v, Rule::Finite)?;
            b.record("anchor", floats(&a));
            Some(Vec3::from(a))
        }
    };
    b.finish()?;

    let vehicle = read_vehicle(&mut root)?;
    let flow = read_flow(&mut root)?;
    check_phase_flows(&root, &vehicle, &flow)?;

    let mut i = root.sub("initial")?;
    let (shape, raw) = i.string("shape", "steady")?;
    one_of(&i, "shape", &shape, raw, &["straight", "steady"])?;
    let initial = if shape == "straight" { InitialShape::Straight } else { InitialShape::Steady };
    i.finish()?;

    let simulation = read_simulation(&mut root)?;
    let mut c = root.sub("contact")?;
    let d = towline_core::forces::contact::ContactParameters::default();
    let contact = ContactSpec {
        enabled: c.boolean("enabled", true)?,
        parameters: towline_core::forces::contact::ContactParameters {
            stiffness: c.number("stiffness", d.stiffness, Rule::Positive)?,
            damping_ratio: c.number("damping_ratio", d.damping_ratio, Rule::NonNegative)?,
            friction: c.number("friction", d.friction, Rule::NonNegative)?,
            slip_velocity: c.number("slip_velocity", d.slip_velocity, Rule::Positive)?,
        },
    };
    c.finish()?;
    root.finish()?;
    Ok(Scenario {
        resolved: resolved.take(),
        name,
        source: file.to_string(),
        overrides: overridden.to_vec(),
        environment,
        current,
        cable,
        segments,
        end_body,
        anchor,
        vehicle,
        flow,
        initial,
        simulation,
        contact,
    })
}

fn read_vehicle(root: &mut Section) -> Result<VehicleSpec, ScenarioError> {
    let mut v = root.sub("vehicle")?;
    let (model, raw) = v.string("model", "none")?;
    one_of(&v, "model", &model, raw, &VehicleModel::NAMES)?;
    let model = VehicleModel::parse(&model).expect("checked by one_of");
    let speed = v.number("speed", 0.0, Rule::NonNegative)?;
    let (tow_point, tow_point_label) = match v.raw("tow_point") {
        None => {
            v.record("tow_point", floats(&[0.0; 3]));
            (Vec3::zeros(), "[0, 0, 0]".to_string())
        }
        Some(toml::Value::String(s)) => match towline_vehicle::tow_points::preset(s) {
            Some(p) => {
                v.record("tow_point", toml::Value::String(s.clone()));
                (p, s.clone())
            }
            None => {
                return Err(v.error(
                    "tow_point",
                    format!("\"{s}\""),
                    "must be a preset \"paper-1\" … \"paper-12\" or [x, y, z] in the body frame (m)",
                ))
            }
        },
        Some(toml::Value::Table(t)) => {
            let mut tp = v.sub("tow_point")?;
            let station = tp.number("station", 0.0, Rule::UnitInterval)?;
            let angle = tp.number("angle_deg", 0.0, Rule::Finite)?;
            if !t.contains_key("station") {
                return Err(v.error(
                    "tow_point",
                    toml::Value::Table(t.clone()),
                    "a surface point needs `station` (x/L from the nose, 0 … 1) and `angle_deg` (from top dead centre, positive to port)",
                ));
            }
            tp.finish()?;
            (towline_vehicle::vehicle::hull_point(station, angle), format!("{{ station = {station}, angle_deg = {angle} }}"))
        }
        Some(val) => {
            let p = v.parse_vec3("tow_point", val, Rule::Finite)?;
            v.record("tow_point", floats(&p));
            (Vec3::from(p), val.to_string())
        }
    };
    // Checked here, before any flow field is built: a paper preset inside the sail is lifted
    // onto it (towline_vehicle::tow_points::place), any other point inside is refused.
    let (tow_point, tow_point_lift) = match model.surface() {
        Some(surface) => match towline_vehicle::tow_points::place(surface.as_ref(), &tow_point_label, tow_point) {
            Ok(p) => (p.point, p.lifted),
            Err(e) => return Err(v.error("tow_point", &tow_point_label, format!("{e} ({})", model.name()))),
        },
        None => (tow_point, 0.0),
    };
    let mut m = v.sub("motion")?;
    let (kind, raw) = m.string("type", "straight")?;
    one_of(&m, "type", &kind, raw, &["fixed", "straight", "angle-of-attack", "turn", "phases", "table"])?;
    let motion = match kind.as_str() {
        "fixed" => MotionKind::Fixed,
        "straight" => MotionKind::Straight,
        "angle-of-attack" => MotionKind::AngleOfAttack {
            alpha_deg: m.number("angle_of_attack_deg", 0.0, Rule::Finite)?,
            drift_deg: m.number("drift_deg", 0.0, Rule::Finite)?,
        },
        "turn" => MotionKind::Turn(read_turn(&mut m)?),
        "phases" => {
            let blend_time = m.number("blend_time", DEFAULT_BLEND_TIME, Rule::NonNegative)?;
            let list = match m.raw("phases") {
                Some(toml::Value::Array(a)) if !a.is_empty() => a,
                Some(v) => return Err(m.error("phases", v, "must be a non-empty array of tables [[vehicle.motion.phases]]")),
                None => {
                    return Err(m.error(
                        "phases",
                        "(missing)",
                        "type = \"phases\" needs [[vehicle.motion.phases]] entries with `duration` and `type`",
                    ))
                }
            };
            // The entries as written, which their sections then complete with their defaults.
            m.record("phases", toml::Value::Array(list.clone()));
            let mut phases = Vec::with_capacity(list.len());
            for (k, item) in list.iter().enumerate() {
                let toml::Value::Table(t) = item else {
                    return Err(m.error("phases", item, "each phase must be a table with `duration` and `type`"));
                };
                let mut ph = Section {
                    file: m.file,
                    overridden: m.overridden,
                    path: format!("{}.phases[{k}]", m.path),
                    table: Some(t),
                    known: Vec::new(),
                    resolved: m.resolved,
                };
                let duration = ph.number("duration", 0.0, Rule::Positive)?;
                if !t.contains_key("duration") {
                    return Err(ph.error("duration", "(missing)", "every phase needs a duration in s (> 0)"));
                }
                let (pk, praw) = ph.string("type", "straight")?;
                one_of(&ph, "type", &pk, praw, &["straight", "turn", "angle-of-attack"])?;
                let kind = match pk.as_str() {
                    "turn" => PhaseKind::Turn(read_turn(&mut ph)?),
                    "angle-of-attack" => PhaseKind::AngleOfAttack {
                        alpha_deg: ph.number("angle_of_attack_deg", 0.0, Rule::Finite)?,
                        drift_deg: ph.number("drift_deg", 0.0, Rule::Finite)?,
                    },
                    _ => PhaseKind::Straight,
                };
                let flow = read_phase_flow(&mut ph)?;
                ph.finish()?;
                phases.push(PhaseSpec { duration, kind, flow });
            }
            MotionKind::Phases { blend_time, phases }
        }
        _ => {
            let (path, praw) = m.string("path", "")?;
            if path.is_empty() {
                return Err(m.error(
                    "path",
                    praw.map(|r| r.to_string()).unwrap_or_else(|| "(missing)".into()),
                    "type = \"table\" needs `path`, a CSV file with columns t,u,v,w,p,q,r or t,x,y,z,roll_deg,pitch_deg,yaw_deg",
                ));
            }
            let resolved = resolve(m.file, &path);
            m.record_path("path", &resolved);
            MotionKind::Table { path: resolved }
        }
    };
    m.finish()?;
    v.finish()?;
    Ok(VehicleSpec { model, speed, tow_point, tow_point_label, tow_point_lift, motion })
}

/// A phase's own imported field, `flow = { case = "DIR", time = "…" }` or
/// `flow = { path = "FILE" }` (checked against `flow.model` by [`check_phase_flows`]).
fn read_phase_flow(ph: &mut Section) -> Result<Option<PhaseFlow>, ScenarioError> {
    match ph.table.and_then(|t| t.get("flow")) {
        None => {
            ph.known.push("flow");
            Ok(None)
        }
        Some(toml::Value::Table(_)) => {
            let mut fs = ph.sub("flow")?;
            let (case, case_raw) = fs.string("case", "")?;
            let (path, path_raw) = fs.string("path", "")?;
            let (time, time_raw) = fs.string("time", "latest")?;
            let (key, value) = match (case_raw.is_some(), path_raw.is_some()) {
                (true, false) => ("case", case),
                (false, true) => {
                    if let Some(t) = time_raw {
                        return Err(fs.error("time", t, "is only read with `case` (an OpenFOAM case)"));
                    }
                    ("path", path)
                }
                _ => {
                    return Err(fs.error(
                        "case",
                        "(both or neither)",
                        "give either `case = \"DIR\"` (OpenFOAM) or `path = \"FILE\"` (VTK, CSV)",
                    ))
                }
            };
            let resolved = resolve(fs.file, &value);
            let ok = if key == "case" { resolved.is_dir() } else { resolved.is_file() };
            if !ok {
                return Err(fs.error(
                    key,
                    format!("\"{value}\""),
                    format!("no such {}: {}", if key == "case" { "folder" } else { "file" }, resolved.display()),
                ));
            }
            fs.record_path(key, &resolved);
            fs.finish()?;
            Ok(Some(PhaseFlow { path: resolved, time: foam_time(&time), key }))
        }
        Some(v) => Err(ph.error("flow", v, "must be a table: flow = { case = \"DIR\" } or flow = { path = \"FILE\" }")),
    }
}

/// Phases' own fields need an imported `flow.model` of the same kind.
fn check_phase_flows(root: &Section, vehicle: &VehicleSpec, flow: &FlowSpec) -> Result<(), ScenarioError> {
    let MotionKind::Phases { phases, .. } = &vehicle.motion else { return Ok(()) };
    for (k, p) in phases.iter().enumerate() {
        let Some(pf) = &p.flow else { continue };
        let key = format!("vehicle.motion.phases[{k}].flow.{}", pf.key);
        let written = format!("\"{}\"", pf.path.display());
        let rule = match (flow.model, pf.key) {
            (FlowModel::OpenFoam, "case") | (FlowModel::Vtk | FlowModel::Csv, "path") => continue,
            (FlowModel::Uniform | FlowModel::Suboff, _) => {
                "a phase's own field needs an imported flow.model (\"openfoam\", \"vtk\" or \"csv\")"
            }
            (FlowModel::OpenFoam, _) => "flow.model = \"openfoam\" takes a case folder: flow = { case = \"DIR\" }",
            _ => "a VTK or CSV field is a file: flow = { path = \"FILE\" }",
        };
        return Err(ScenarioError::Invalid { file: origin(root.file, root.overridden, &key), key, value: written, rule: rule.to_string() });
    }
    Ok(())
}

fn read_turn(m: &mut Section) -> Result<TurnSpec, ScenarioError> {
    let given: Vec<&str> =
        ["yaw_rate_deg_s", "radius", "rudder_deg"].into_iter().filter(|k| m.table.is_some_and(|t| t.contains_key(*k))).collect();
    if given.len() != 1 {
        let key = given.get(1).copied().unwrap_or("rudder_deg");
        return Err(m.error(key, format!("{given:?}"), "a turn needs exactly one of yaw_rate_deg_s, radius, rudder_deg"));
    }
    Ok(match given[0] {
        "yaw_rate_deg_s" => TurnSpec::YawRate {
            yaw_rate_deg_s: m.number("yaw_rate_deg_s", 0.0, Rule::Finite)?,
            drift_deg: m.number("drift_deg", 0.0, Rule::Finite)?,
        },
        "radius" => {
            TurnSpec::Radius { radius: m.number("radius", 0.0, Rule::Finite)?, drift_deg: m.number("drift_deg", 0.0, Rule::Finite)? }
        }
        _ => TurnSpec::Rudder { rudder_deg: m.number("rudder_deg", 0.0, Rule::Finite)? },
    })
}

fn read_flow(root: &mut Section) -> Result<FlowSpec, ScenarioError> {
    let mut f = root.sub("flow")?;
    let (model, raw) = f.string("model", "uniform")?;
    one_of(&f, "model", &model, raw, &["uniform", "suboff", "openfoam", "vtk", "csv"])?;
    let model = match model.as_str() {
        "uniform" => FlowModel::Uniform,
        "suboff" => FlowModel::Suboff,
        "openfoam" => FlowModel::OpenFoam,
        "vtk" => FlowModel::Vtk,
        _ => FlowModel::Csv,
    };
    let propeller = f.boolean("propeller", true)?;
    let propeller_diameter = f.number("propeller_diameter", propeller::DEFAULT_DIAMETER, Rule::Positive)?;
    let thrust_deduction = f.number("thrust_deduction", propeller::DEFAULT_THRUST_DEDUCTION, Rule::UnitInterval)?;
    if thrust_deduction >= 1.0 {
        return Err(f.error("thrust_deduction", thrust_deduction, "must be below 1 (T = R/(1 − t))"));
    }
    let rps = f.optional_number("propeller_rps", Rule::Positive)?;
    let kt = f.optional_number("propeller_kt", Rule::Positive)?;
    let propeller_rps_kt = match (rps, kt) {
        (Some(n), Some(k)) => Some((n, k)),
        (None, None) => None,
        (Some(n), None) => {
            return Err(f.error("propeller_rps", n, "give propeller_kt too (T = ρ n² D⁴ K_T), or neither for self-propulsion"))
        }
        (None, Some(k)) => {
            return Err(f.error("propeller_kt", k, "give propeller_rps too (T = ρ n² D⁴ K_T), or neither for self-propulsion"))
        }
    };
    let grid_spacing = f.number("grid_spacing", DEFAULT_GRID_SPACING, Rule::Positive)?;
    if grid_spacing < 0.005 {
        return Err(f.error("grid_spacing", grid_spacing, "must be at least 0.005 m"));
    }
    let import = read_import(&mut f, model)?;
    let stations = f.integer("lagrange_stations", 0, 0, 100_000)? as usize;
    let order = f.integer("lagrange_order", 3, 0, 10)? as usize;
    let lagrange = match stations {
        0 => None,
        1 => return Err(f.error("lagrange_stations", stations, "must be 0 (every node) or at least 2")),
        k if order >= k => return Err(f.error("lagrange_order", order, format!("must be below flow.lagrange_stations = {k}"))),
        k => Some((k, order)),
    };
    let resolved = f.resolved;
    f.finish()?;
    // The import keys are read (to check them) for every model, but only an imported field's
    // own ones may be written back.
    let foreign: &[&str] = match model {
        FlowModel::Uniform | FlowModel::Suboff => &["time", "field", "frame", "length_scale", "velocity"],
        FlowModel::Vtk | FlowModel::Csv => &["time"],
        FlowModel::OpenFoam => &[],
    };
    if let Some(t) = table_at(&mut resolved.borrow_mut(), "flow") {
        for k in foreign {
            t.remove(*k);
        }
    }
    Ok(FlowSpec { model, propeller, propeller_diameter, thrust_deduction, propeller_rps_kt, grid_spacing, import, lagrange })
}

/// A path as written in scenario `file`: relative paths are taken from the scenario file's
/// folder (or the working folder for the bundled scenario and for --set values).
fn resolve(file: &str, p: &str) -> std::path::PathBuf {
    let p = std::path::PathBuf::from(p);
    let base = std::path::Path::new(file).parent().filter(|_| std::path::Path::new(file).is_file());
    match (base, p.is_absolute()) {
        (Some(b), false) => b.join(p),
        _ => p,
    }
}

fn foam_time(s: &str) -> FoamTime {
    match s.trim() {
        t if t.eq_ignore_ascii_case("latest") => FoamTime::Latest,
        t if t.eq_ignore_ascii_case("all") => FoamTime::All,
        t => FoamTime::Named(t.to_string()),
    }
}

/// `flow.case` / `flow.path` and the frame keys of an imported field.
fn read_import(f: &mut Section, model: FlowModel) -> Result<Option<ImportSpec>, ScenarioError> {
    let (case, case_raw) = f.string("case", "")?;
    let (path, path_raw) = f.string("path", "")?;
    let (time, time_raw) = f.string("time", "latest")?;
    let time = foam_time(&time);
    let (field, _) = f.string("field", "U")?;
    let (frame, frame_raw) = f.string("frame", FrameName::Body.name())?;
    one_of(f, "frame", &frame, frame_raw, &[FrameName::Body.name(), FrameName::SuboffReport.name()])?;
    let frame = if frame == FrameName::Body.name() { FrameName::Body } else { FrameName::SuboffReport };
    let length_scale = f.number("length_scale", 1.0, Rule::Positive)?;
    let (velocity, velocity_raw) = f.string("velocity", "relative")?;
    one_of(f, "velocity", &velocity, velocity_raw, &["relative", "absolute"])?;
    let velocity = if velocity == "absolute" { VelocityKind::Absolute } else { VelocityKind::Relative };
    let quoted = |raw: Option<&toml::Value>| raw.map(|r| r.to_string()).unwrap_or_default();
    let file = f.file;
    let resolve = |p: &str| resolve(file, p);
    let (key, value, raw) = match model {
        FlowModel::Uniform | FlowModel::Suboff => {
            for (key, given) in [("case", &case_raw), ("path", &path_raw), ("time", &time_raw)] {
                if given.is_some() {
                    return Err(f.error(key, quoted(*given), "is only read for flow.model = \"openfoam\", \"vtk\" or \"csv\""));
                }
            }
            return Ok(None);
        }
        FlowModel::OpenFoam => {
            if path_raw.is_some() {
                return Err(f.error("path", quoted(path_raw), "an OpenFOAM case is given as flow.case = \"DIR\", not flow.path"));
            }
            ("case", case, case_raw)
        }
        FlowModel::Vtk | FlowModel::Csv => {
            if case_raw.is_some() {
                return Err(f.error(
                    "case",
                    quoted(case_raw),
                    "a VTK or CSV field is given as flow.path = \"FILE\"; flow.case is for OpenFOAM",
                ));
            }
            if time_raw.is_some() {
                return Err(f.error("time", quoted(time_raw), "is only read for flow.model = \"openfoam\""));
            }
            ("path", path, path_raw)
        }
    };
    if value.is_empty() {
        return Err(f.error(key, quoted(raw), "is required for this flow.model"));
    }
    let resolved = resolve(&value);
    let ok = if model == FlowModel::OpenFoam { resolved.is_dir() } else { resolved.is_file() };
    if !ok {
        let what = if model == FlowModel::OpenFoam { "no such folder" } else { "no such file" };
        return Err(f.error(key, quoted(raw), format!("{what}: {}", resolved.display())));
    }
    f.record_path(key, &resolved);
    Ok(Some(ImportSpec { path: resolved, time, field, frame, length_scale, velocity }))
}

fn read_simulation(root: &mut Section) -> Result<SimulationSpec, ScenarioError> {
    let mut s = root.sub("simulation")?;
    let d = SimulationSpec::default();
    let duration = s.number("duration", d.duration, Rule::Positive)?;
    let time_step = match s.raw("time_step") {
        None => TimeStep::Auto,
        Some(toml::Value::String(x)) if x == "auto" => TimeStep::Auto,
        Some(v) => match as_number(v) {
            Some(x) => {
                Rule::Positive.check(x).map_err(|r| s.error("time_step", v, r))?;
                TimeStep::Fixed(x)
            }
            None => return Err(s.error("time_step", v, "must be \"auto\" or a number of seconds > 0")),
        },
    };
    s.record(
        "time_step",
        match time_step {
            TimeStep::Auto => toml::Value::String("auto".into()),
            TimeStep::Fixed(x) => toml::Value::Float(x),
        },
    );
    let (integrator, raw) = s.string("integrator", "implicit")?;
    one_of(&s, "integrator", &integrator, raw, &["rk4", "implicit"])?;
    let integrator = if integrator == "rk4" { IntegratorKind::Rk4 } else { IntegratorKind::Implicit };
    let output_interval = s.number("output_interval", d.output_interval, Rule::Positive)?;
    let rho_infinity = s.number("rho_infinity", d.rho_infinity, Rule::UnitInterval)?;
    let tolerance = s.number("tolerance", d.tolerance, Rule::Positive)?;
    if tolerance > 0.01 {
        return Err(s.error("tolerance", tolerance, "must be at most 0.01 (a fraction of the cable length per step)"));
    }
    let steady_tolerance = s.number("steady_tolerance", d.steady_tolerance, Rule::Positive)?;
    let vtk = s.boolean("vtk", d.vtk)?;
    s.finish()?;
    Ok(SimulationSpec { duration, time_step, integrator, output_interval, rho_infinity, tolerance, steady_tolerance, vtk })
}

#[cfg(test)]
mod tests {
    use crate::error::ScenarioError;
    use crate::Scenario;

    fn err(text: &str) -> ScenarioError {
        Scenario::from_str_with(text, "case.toml", &[]).unwrap_err()
    }

    fn invalid(text: &str) -> (String, String, String, String) {
        match err(text) {
            ScenarioError::Invalid { file, key, value, rule } => (file, key, value, rule),
            other => panic!("expected Invalid, got {other:?}"),
        }
    }

    /// The scenario read back from its resolved table, with what only the first reading has
    /// (where it came from, the overrides, the table itself, the tow point's label as first
    /// written) taken from the first.
    fn reread(s: &Scenario) -> Scenario {
        let text = s.resolved.to_string();
        let mut again = Scenario::from_str_with(&text, "resolved.toml", &[]).unwrap_or_else(|e| panic!("{e}\n{text}"));
        again.source = s.source.clone();
        again.overrides = s.overrides.clone();
        again.resolved = s.resolved.clone();
        again.vehicle.tow_point_label = s.vehicle.tow_point_label.clone();
        again
    }

    #[test]
    fn the_resolved_scenario_reads_back_as_the_same_scenario() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios");
        let mut files: Vec<_> =
            std::fs::read_dir(dir).unwrap().flatten().map(|e| e.path()).filter(|p| p.extension().is_some_and(|x| x == "toml")).collect();
        files.sort();
        assert!(files.len() >= 4);
        let sets: &[&[&str]] = &[
            &[],
            &["cable.length=4", "simulation.time_step=0.002", "end_body.anchor=[1, 0, -20]"],
            &["vehicle.motion.type=\"turn\"", "vehicle.motion.rudder_deg=8", "initial.shape=\"straight\""],
            &[
                "vehicle.motion.type=\"angle-of-attack\"",
                "vehicle.motion.angle_of_attack_deg=5",
                "vehicle.tow_point={ station = 0.5, angle_deg = 10 }",
            ],
            &["flow.propeller_rps=10", "flow.propeller_kt=0.2", "cable.drag_law=\"per-axis\""],
        ];
        for f in &files {
            let text = std::fs::read_to_string(f).unwrap();
            for set in sets {
                let overrides: Vec<String> = set.iter().map(|s| s.to_string()).collect();
                let Ok(s) = Scenario::from_str_with(&text, &f.display().to_string(), &overrides) else { continue };
                assert_eq!(reread(&s), s, "{} with {set:?}", f.display());
            }
        }
        let phases = "[vehicle]\nmodel = \"suboff-aff8\"\nspeed = 4.0\n[vehicle.motion]\ntype = \"phases\"\n[[vehicle.motion.phases]]\nduration = 5.0\n[[vehicle.motion.phases]]\nduration = 10.0\ntype = \"turn\"\nyaw_rate_deg_s = 5.0\n[flow]\nmodel = \"suboff\"\n";
        let s = Scenario::from_str_with(phases, "phases.toml", &[]).unwrap();
        assert_eq!(reread(&s), s);
    }

    #[test]
    fn empty_file_gives_documented_defaults() {
        let s = Scenario::from_str_with("", "x.toml", &[]).unwrap();
        assert_eq!(s.cable.length, 6.0);
        assert_eq!(s.segments, 60);
        assert_eq!(s.simulation.output_interval, 0.05);
    }

    #[test]
    fn errors_name_file_key_value_and_rule() {
        let (f, k, v, r) = invalid("[cable]\nlength = -2.0\n");
        assert_eq!((f.as_str(), k.as_str(), v.as_str()), ("case.toml", "cable.length", "-2.0"));
        assert!(r.contains("> 0"));
        let (_, k, _, r) = invalid("[cable]\nlenght = 2.0\n");
        assert_eq!(k, "cable.lenght");
        assert!(r.contains("unknown key") && r.contains("length"));
        let (_, k, v, r) = invalid("[cable]\ndiameter = nan\n");
        assert_eq!((k.as_str(), v.as_str()), ("cable.diameter", "nan"));
        assert!(r.contains("finite"));
        let (_, k, _, r) = invalid("[cable]\nsegments = 0\n");
        assert_eq!(k, "cable.segments");
        assert!(r.contains("from 1"));
        let (_, k, _, r) = invalid("[cable]\nsegments = 2.5\n");
        assert_eq!(k, "cable.segments");
        assert!(r.contains("whole"));
        let (_, k, _, _) = invalid("[cable]\naxial_stiffness = 0\n");
        assert_eq!(k, "cable.axial_stiffness");
        let (_, k, _, r) = invalid("[end_body]\ndrag_areas = [0.1, -0.1, 0.1]\n");
        assert_eq!(k, "end_body.drag_areas");
        assert!(r.contains(">= 0"));
        let (_, k, v, r) = invalid("[simulation]\nintegrator = \"euler\"\n");
        assert_eq!((k.as_str(), v.as_str()), ("simulation.integrator", "\"euler\""));
        assert!(r.contains("rk4"));
        let (_, k, _, _) = invalid("[simulation]\ntime_step = 0.0\n");
        assert_eq!(k, "simulation.time_step");
        let (_, k, _, _) = invalid("[simulation]\nduration = inf\n");
        assert_eq!(k, "simulation.duration");
        let (_, k, _, r) = invalid("[cable]\nlength = \"long\"\n");
        assert_eq!(k, "cable.length");
        assert!(r.contains("number"));
        let (_, k, _, _) = invalid("[flow]\nmodel = \"magic\"\n");
        let (_, k2, _, _) = invalid("[flow]\npropeller_rps = 10.0\n");
        assert_eq!(k2, "flow.propeller_rps");
        assert_eq!(k, "flow.model");
        let (_, k, _, _) = invalid("bogus = 1\n");
        assert_eq!(k, "bogus");
    }

    #[test]
    fn override_errors_blame_the_command_line() {
        let e = Scenario::from_str_with("[cable]\nlength = 2.0\n", "case.toml", &["cable.length=-1".into()]).unwrap_err();
        match e {
            ScenarioError::Invalid { file, key, .. } => {
                assert_eq!((file.as_str(), key.as_str()), ("--set cable.length=-1", "cable.length"))
            }
            other => panic!("{other:?}"),
        }
        let s = Scenario::from_str_with("", "case.toml", &["cable.segments=40".into(), "simulation.integrator=rk4".into()]).unwrap();
        assert_eq!(s.segments, 40);
        assert_eq!(s.simulation.integrator, towline_core::integrate::IntegratorKind::Rk4);
    }

    #[test]
    fn syntax_errors_name_the_file() {
        match err("[cable\nlength = 1") {
            ScenarioError::Syntax { file, .. } => assert_eq!(file, "case.toml"),
            other => panic!("{other:?}"),
        }
    }
}
