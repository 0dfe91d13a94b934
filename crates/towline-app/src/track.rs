//! The vehicle's disturbance over a manoeuvre: which flow fields, for which states, and how the
//! run passes from one to the next (docs/theory.md, "The flow follows the vehicle's state").
//!
//! - **Built-in model.** The state relative to the water is sampled along each stretch of the
//!   manoeuvre (one phase, or the whole of a steady motion or table). Where it does not change
//!   (straight runs, steady turns in still water, a phase once blended in) one field serves;
//!   where it changes continuously (a turn in a current, a table) the samples are reduced to the
//!   fewest states such that every sample lies within [`STATE_TOLERANCE`] × U of the
//!   piecewise-linear path between them, and a field is built at each: the run interpolates by
//!   projecting its present state on that path. Between phases the fields blend with the
//!   kinematics' smoothstep over the blend time.
//! - **Imported fields.** One per stretch — a phase's own `flow = { case | path }`, or the
//!   `[flow]` one — blended between phases the same way; or, with `flow.time = "all"`, one per
//!   OpenFOAM time folder, linear in time between them.
//!
//! Every field enters as its disturbance (the field minus the onset of the state it holds), so
//! the far water is at rest in E, plus the current, at every time.

use crate::error::{AppError, Result};
use crate::flow_cache::FlowCache;
use crate::manoeuvre::{Manoeuvre, Stretch};
use crate::state::VehicleState;
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;
use towline_core::onset::Onset;
use towline_core::Vec3;
use towline_flow::body_frame::BodyField;
use towline_flow::boundary_layer::Water;
use towline_flow::suboff_model::{PropellerOptions, SuboffFlow, SuboffFlowOptions, ThrustOption};
use towline_flow::vehicle_flow::{Anchor, Blend, DisturbanceTrack, StateField};
use towline_import::{FrameConvention, ImportOptions, ImportSource, ImportedField, TimeSelection, VelocityReference};
use towline_io::scenario::{FlowModel, FoamTime, FrameName, ImportSpec, Scenario, VehicleModel, VelocityKind};

/// Two states closer than this fraction of the speed share a field, and a varying state is
/// followed by fields at most this far (relative to the speed) from every state it passes.
pub const STATE_TOLERANCE: f64 = 0.02;

/// The most built-in fields one run builds for a continuously varying state; beyond it the
/// tolerance is widened (and a note says so).
pub const MAX_FIELDS: usize = 24;

/// The fields of a case, and what they are for the summary and notes.
#[derive(Clone)]
pub struct Track {
    /// The disturbance over the manoeuvre.
    pub track: DisturbanceTrack,
    /// The built-in fields, one per distinct state.
    pub suboff: Vec<Arc<SuboffFlow>>,
    /// The imported fields.
    pub imported: Vec<Arc<ImportedField>>,
    /// Notes for the user (states that share a field, widened tolerances, mismatched states).
    pub notes: Vec<String>,
}

/// The built-in model's options for scenario `s` at rudder angle `rudder` (rad).
pub fn suboff_options(s: &Scenario, rudder: f64) -> Result<SuboffFlowOptions> {
    let appended = match s.vehicle.model {
        VehicleModel::SuboffAff8 => true,
        VehicleModel::SuboffAff1 => false,
        VehicleModel::None => {
            return Err(s.invalid("flow.model", "\"suboff\"", "needs vehicle.model = \"suboff-aff1\" or \"suboff-aff8\"").into())
        }
    };
    let propeller = s.flow.propeller.then_some(PropellerOptions {
        diameter: s.flow.propeller_diameter,
        thrust: match s.flow.propeller_rps_kt {
            Some((rps, kt)) => ThrustOption::Coefficient { rps, kt },
            None => ThrustOption::SelfPropulsion { thrust_deduction: s.flow.thrust_deduction },
        },
    });
    Ok(SuboffFlowOptions {
        appended,
        propeller,
        water: Water { density: s.environment.density, kinematic_viscosity: s.environment.kinematic_viscosity },
        grid_spacing: s.flow.grid_spacing,
        rudder,
        ..Default::default()
    })
}

/// The state of the manoeuvre at time `t` with rudder `rudder`.
fn state_at(m: &Manoeuvre, current: &Vec3, t: f64, rudder: f64) -> VehicleState {
    VehicleState::of_pose(&m.motion.pose(t), current, rudder).quantized()
}

/// The samples of a stretch's held part, `[hold_from, end]`.
fn samples(m: &Manoeuvre, current: &Vec3, st: &Stretch) -> Vec<(f64, VehicleState)> {
    let span = (st.end - st.hold_from).max(0.0);
    let n = ((span / 0.1).ceil() as usize).clamp(1, 2000);
    (0..=n).map(|i| st.hold_from + span * i as f64 / n as f64).map(|t| (t, state_at(m, current, t, st.rudder))).collect()
}

/// The distance of `s` from the segment `a`–`b` in the state metric (the interpolation's error
/// for a disturbance linear in the state).
fn off_path(s: &VehicleState, a: &VehicleState, b: &VehicleState) -> f64 {
    let (x, p, q) = (s.vector(), a.vector(), b.vector());
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..6 {
        num += (x[i] - p[i]) * (q[i] - p[i]);
        den += (q[i] - p[i]) * (q[i] - p[i]);
    }
    let l = if den > 0.0 { (num / den).clamp(0.0, 1.0) } else { 0.0 };
    (0..6).map(|i| (x[i] - p[i] - l * (q[i] - p[i])).powi(2)).sum::<f64>().sqrt()
}

/// The fewest samples (indices, first and last kept) whose path keeps every sample within
/// `tol` (Douglas–Peucker).
fn simplify(samples: &[(f64, VehicleState)], tol: f64) -> Vec<usize> {
    let mut keep = vec![0, samples.len() - 1];
    let mut stack = vec![(0, samples.len() - 1)];
    while let Some((i, j)) = stack.pop() {
        let (a, b) = (&samples[i].1, &samples[j].1);
        let worst = (i + 1..j).map(|k| (k, off_path(&samples[k].1, a, b))).max_by(|x, y| x.1.total_cmp(&y.1));
        if let Some((k, d)) = worst {
            if d > tol {
                keep.push(k);
                stack.push((i, k));
                stack.push((k, j));
            }
        }
    }
    keep.sort_unstable();
    keep.dedup();
    keep
}

/// Anchors being laid down, with their fields deduplicated by state.
struct Builder {
    fields: Vec<StateField>,
    keys: HashMap<String, usize>,
    anchors: Vec<Anchor>,
    blends: Vec<Blend>,
}

impl Builder {
    fn new() -> Self {
        Self { fields: Vec::new(), keys: HashMap::new(), anchors: Vec::new(), blends: Vec::new() }
    }

    /// Adds an anchor at `time` with the field of `key` (made by `make` the first time), reached
    /// from the previous anchor by `blend`. An anchor at the previous one's time replaces it.
    fn push(
        &mut self,
        time: f64,
        state: &VehicleState,
        key: String,
        blend: Blend,
        make: impl FnOnce() -> Result<StateField>,
    ) -> Result<()> {
        let field = match self.keys.get(&key) {
            Some(&f) => f,
            None => {
                self.fields.push(make()?);
                self.keys.insert(key, self.fields.len() - 1);
                self.fields.len() - 1
            }
        };
        let anchor = Anchor { time, state: state.vector(), field };
        match self.anchors.last() {
            Some(last) if time <= last.time => {
                let n = self.anchors.len();
                self.anchors[n - 1] = anchor;
            }
            Some(last) => {
                let blend = if last.field == field { Blend::Hold } else { blend };
                self.anchors.push(anchor);
                self.blends.push(blend);
            }
            None => self.anchors.push(anchor),
        }
        Ok(())
    }

    fn finish(self) -> Result<DisturbanceTrack> {
        DisturbanceTrack::new(self.fields, self.anchors, self.blends, crate::state::STATE_LENGTH)
            .map_err(|e| AppError::Failed(format!("internal: the flow's disturbance track: {e}")))
    }
}

/// The disturbance fields of scenario `s` over manoeuvre `m`, from `cache`; None for a uniform
/// stream.
pub fn build(s: &Scenario, m: &Manoeuvre, cache: &FlowCache) -> Result<Option<Track>> {
    match s.flow.model {
        FlowModel::Uniform => Ok(None),
        FlowModel::Suboff => suboff_track(s, m, cache).map(Some),
        FlowModel::OpenFoam | FlowModel::Vtk | FlowModel::Csv => imported_track(s, m, cache).map(Some),
    }
}

fn describe(st: &VehicleState) -> String {
    let v = st.velocity;
    let mut d = format!("{:.2} m/s", v.norm());
    let r = st.rates;
    if r.norm() > 1e-9 {
        d += &format!(", turning at [{:.2}, {:.2}, {:.2}] deg/s", r.x.to_degrees(), r.y.to_degrees(), r.z.to_degrees());
    }
    if v.norm() > 0.0 && (v.y.abs() > 1e-9 || v.z.abs() > 1e-9) {
        d += &format!(", drift {:.1}°, incidence {:.1}°", (-v.y).atan2(v.x).to_degrees(), v.z.atan2(v.x).to_degrees());
    }
    if st.rudder != 0.0 {
        d += &format!(", rudder {:.1}°", st.rudder.to_degrees());
    }
    d
}

fn suboff_track(s: &Scenario, m: &Manoeuvre, cache: &FlowCache) -> Result<Track> {
    let current = s.current;
    let sampled: Vec<Vec<(f64, VehicleState)>> = m.stretches.iter().map(|st| samples(m, &current, st)).collect();
    let speed = sampled.iter().flatten().map(|(_, x)| x.velocity.norm()).fold(0.1, f64::max);
    let mut tol = STATE_TOLERANCE * speed;
    let mut notes = Vec::new();
    let kept = loop {
        let kept: Vec<Vec<usize>> = sampled.iter().map(|smp| simplify(smp, tol)).collect();
        let mut distinct: Vec<String> = kept.iter().zip(&sampled).flat_map(|(k, smp)| k.iter().map(|&i| smp[i].1.key())).collect();
        distinct.sort();
        distinct.dedup();
        if distinct.len() <= MAX_FIELDS {
            break kept;
        }
        tol *= 1.5;
        notes.push(format!(
            "the vehicle's state varies so much over the run that following it within {:.1}% of the speed would take more than {MAX_FIELDS} flow fields; following it within {:.1}%",
            100.0 * tol / 1.5 / speed,
            100.0 * tol / speed
        ));
    };
    let mut b = Builder::new();
    let mut built: Vec<Arc<SuboffFlow>> = Vec::new();
    for (k, (st, smp)) in m.stretches.iter().zip(&sampled).enumerate() {
        let options = suboff_options(s, st.rudder)?;
        for (n, &i) in kept[k].iter().enumerate() {
            let (t, state) = smp[i];
            // Into a stretch: the kinematics' smoothstep; within one: follow the state.
            let blend = if n == 0 { Blend::Smoothstep } else { Blend::Projection };
            b.push(t, &state, state.key(), blend, || {
                let field = cache.suboff(state.velocity, state.rates, &options, &describe(&state)).map_err(|e| match e {
                    AppError::Input(msg) => AppError::from(s.invalid("vehicle.speed", s.vehicle.speed, msg)),
                    other => other,
                })?;
                built.push(field.clone());
                Ok(StateField { field: field as Arc<dyn BodyField>, onset: state.onset() })
            })?;
        }
    }
    if built.len() > 1 {
        notes.push(format!("the flow follows the vehicle through {} states, one flow field each", built.len()));
    }
    Ok(Track { track: b.finish()?, suboff: built, imported: Vec::new(), notes })
}

/// How the file's frame maps to the body frame.
fn frame_of(spec: &ImportSpec) -> Result<FrameConvention> {
    let mut frame = match spec.frame {
        FrameName::Body => FrameConvention::body(),
        FrameName::SuboffReport => FrameConvention::suboff_report(),
    };
    frame.length_scale = spec.length_scale;
    frame.velocity = match spec.velocity {
        VelocityKind::Relative => VelocityReference::Relative,
        VelocityKind::Absolute => VelocityReference::Absolute,
    };
    Ok(frame)
}

/// The state a case towline wrote was computed for (its manifest), if `dir` is one: the onset,
/// the velocity field's name, and whether the case is the half domain of a symmetric state.
fn case_state(dir: &Path) -> Option<(Onset, String, bool)> {
    let m = towline_foam::Manifest::read(dir).ok()?;
    let v = Vec3::from(m.spec.velocity);
    let w = Vec3::from(m.spec.angular_velocity);
    Some((Onset::new(v, w), m.velocity_field, m.half))
}

fn imported_track(s: &Scenario, m: &Manoeuvre, cache: &FlowCache) -> Result<Track> {
    let Some(spec) = &s.flow.import else {
        return Err(s.invalid("flow.model", s.flow.model.name(), "an imported field needs flow.case or flow.path").into());
    };
    let key = if s.flow.model == FlowModel::OpenFoam { "flow.case" } else { "flow.path" };
    let frame = frame_of(spec)?;
    let notes = std::cell::RefCell::new(Vec::new());
    let imported: std::cell::RefCell<Vec<Arc<ImportedField>>> = std::cell::RefCell::new(Vec::new());
    // One field: `path` at `time`, taken to hold `state` unless it is a towline case that says.
    let load = |path: &Path, time: &FoamTime, state: &VehicleState, blame_key: &str| -> Result<StateField> {
        let blame = |e: &dyn std::fmt::Display| AppError::from(s.invalid(blame_key, format!("\"{}\"", path.display()), e));
        let (onset, velocity_field, half) = match (s.flow.model, case_state(path)) {
            (FlowModel::OpenFoam, Some((onset, field, half))) => {
                if (onset.velocity - state.velocity).norm() > STATE_TOLERANCE * state.velocity.norm().max(0.1)
                    || (onset.angular_velocity - state.rates).norm() * crate::state::STATE_LENGTH
                        > STATE_TOLERANCE * state.velocity.norm().max(0.1)
                {
                    notes.borrow_mut().push(format!(
                        "{} was computed for the vehicle at {}, not at the run's {}; its disturbance is used as it is",
                        path.display(),
                        describe(&VehicleState { velocity: onset.velocity, rates: onset.angular_velocity, rudder: 0.0 }),
                        describe(state)
                    ));
                }
                (onset, field, half)
            }
            _ => (state.onset(), spec.field.clone(), false),
        };
        // A turning case towline wrote solves the body-relative velocity as `Urel` (SRFSimpleFoam).
        let field = if spec.field == "U" { velocity_field } else { spec.field.clone() };
        let source = match s.flow.model {
            FlowModel::OpenFoam => ImportSource::OpenFoam {
                case: path.to_path_buf(),
                time: match time {
                    FoamTime::Latest | FoamTime::All => TimeSelection::Latest,
                    FoamTime::Named(t) => TimeSelection::Named(t.clone()),
                },
            },
            FlowModel::Vtk => ImportSource::Vtk { path: path.to_path_buf() },
            _ => ImportSource::Csv { path: path.to_path_buf() },
        };
        let options = ImportOptions { frame, field, mirror_y: half, ..ImportOptions::default() };
        let f = cache.imported(&source, &options, onset, &blame)?;
        imported.borrow_mut().push(f.clone());
        Ok(StateField { field: f as Arc<dyn BodyField>, onset })
    };
    let mut b = Builder::new();
    if spec.time == FoamTime::All {
        if m.stretches.iter().any(|st| st.flow.is_some()) {
            return Err(s
                .invalid("flow.time", "\"all\"", "a time series of one case cannot be combined with phases' own flow fields")
                .into());
        }
        let times = towline_import::foam::case::time_directories(&spec.path)
            .or_else(|_| towline_import::foam::case::time_directories(&spec.path.join("processor0")))
            .map_err(|e| AppError::from(s.invalid("flow.case", format!("\"{}\"", spec.path.display()), e)))?;
        let mut times: Vec<(f64, String)> = times;
        if times.len() > 1 {
            times.retain(|(t, _)| *t != 0.0);
        }
        if times.is_empty() {
            return Err(s.invalid("flow.case", format!("\"{}\"", spec.path.display()), "has no time folders").into());
        }
        for (t, name) in &times {
            let state = state_at(m, &s.current, *t, 0.0);
            b.push(*t, &state, name.clone(), Blend::Linear, || load(&spec.path, &FoamTime::Named(name.clone()), &state, "flow.case"))?;
        }
        notes.borrow_mut().push(format!(
            "{}: {} time folders from {} s to {} s, linear in time between them",
            spec.path.display(),
            times.len(),
            times[0].0,
            times[times.len() - 1].0
        ));
    } else {
        for (k, st) in m.stretches.iter().enumerate() {
            let state = state_at(m, &s.current, st.hold_from, st.rudder);
            let (path, time, blame_key) = match &st.flow {
                Some(pf) => (pf.path.clone(), pf.time.clone(), format!("vehicle.motion.phases[{k}].flow.{}", pf.key)),
                None => (spec.path.clone(), spec.time.clone(), key.to_string()),
            };
            let id = format!("{}|{time}", path.display());
            b.push(st.hold_from, &state, id.clone(), Blend::Smoothstep, || load(&path, &time, &state, &blame_key))?;
            if st.end > st.hold_from {
                b.push(st.end, &state, id, Blend::Hold, unreachable_field)?;
            }
        }
        let states: Vec<VehicleState> = m.stretches.iter().map(|st| state_at(m, &s.current, st.hold_from, st.rudder)).collect();
        if m.stretches.iter().any(|st| st.flow.is_none())
            && states.windows(2).any(|w| w[0].distance(&w[1]) > STATE_TOLERANCE * w[0].velocity.norm().max(0.1))
        {
            notes.borrow_mut().push(format!(
                "the vehicle's state changes during the run, but {} holds one state: phases without their own `flow` use its disturbance as it is",
                spec.path.display()
            ));
        }
    }
    Ok(Track { track: b.finish()?, suboff: Vec::new(), imported: imported.into_inner(), notes: notes.into_inner() })
}

/// The field of an anchor whose key was seen before is never made again.
fn unreachable_field() -> Result<StateField> {
    Err(AppError::Failed("internal: a disturbance field was asked for twice".into()))
}
