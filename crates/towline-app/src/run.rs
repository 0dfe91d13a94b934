//! Running a case: the starting shape (the static solution or a straight line), the time
//! integration with output frames, and the run's summary — all in memory; writing the files is
//! [`crate::outcome`]'s.

use crate::advice::advice;
use crate::case::{describe_import, Case};
use crate::outcome::Outcome;
use std::cell::RefCell;
use std::time::Instant;
use towline_core::cable::{CableState, EndCondition};
use towline_core::energy::energies;
use towline_core::energy_budget::{EnergyBudget, EnergyLedger};
use towline_core::integrate::{GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, IntegratorKind, Rk4, StepControl};
use towline_core::simulation::{self, RunParameters, RunReport};
use towline_core::statics::{find_equilibrium, seed, EquilibriumParameters, Method};
use towline_core::system::{CableSystem, Workspace};
use towline_core::{TowlineError, Vec3};
use towline_io::output::{Frame, RunError, Summary, TimeseriesRow};
use towline_io::scenario::InitialShape;

/// What a run reports while it goes: progress for a display, notes for the user.
pub trait Observer {
    /// Called at t = 0, at every output time and at the end with the simulated time since the
    /// start and the duration (s); returning false stops the run there.
    fn progress(&mut self, _elapsed: f64, _duration: f64) -> bool {
        true
    }

    /// A note for the user (a static solve that stopped short, a share of the cable outside an
    /// imported field).
    fn note(&mut self, _message: &str) {}
}

/// Forwards to an observer and keeps the notes (they go into the outcome too).
struct Collecting<'a> {
    inner: &'a mut dyn Observer,
    notes: Vec<String>,
}

impl Observer for Collecting<'_> {
    fn progress(&mut self, elapsed: f64, duration: f64) -> bool {
        self.inner.progress(elapsed, duration)
    }

    fn note(&mut self, message: &str) {
        self.notes.push(message.to_string());
        self.inner.note(message);
    }
}

/// An observer that shows nothing and never stops a run.
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl Observer for Silent {}

/// Frames and time-series rows recorded at the output times.
pub(crate) struct Recorder {
    ws: Workspace,
    pub(crate) frames: Vec<Frame>,
    pub(crate) rows: Vec<TimeseriesRow>,
}

impl Recorder {
    fn new(system: &CableSystem) -> Self {
        Self { ws: system.workspace(), frames: Vec::new(), rows: Vec::new() }
    }

    fn record(&mut self, system: &CableSystem, s: &CableState, budget: EnergyBudget) {
        let e = energies(system, s, &mut self.ws);
        let pose = self.ws.pose;
        let n = s.nodes();
        let segs = &self.ws.segments;
        let tensions: Vec<f64> = (0..n)
            .map(|i| match i {
                0 => segs[0].force,
                _ if i == n - 1 => segs[n - 2].force,
                _ => 0.5 * (segs[i - 1].force + segs[i].force),
            })
            .collect();
        let tow_acc = tow_acceleration(system, s.time);
        let tow_force = system.tow_force(&self.ws, &tow_acc);
        self.rows.push(TimeseriesRow {
            t: s.time,
            tow: s.positions[0],
            end: s.positions[n - 1],
            tow_tension: segs[0].force,
            kinetic_energy: e.kinetic,
            elastic_energy: e.elastic + e.bending,
            potential_energy: e.potential,
            tow_force,
            tow_power: tow_force.dot(&s.velocities[0]),
            budget,
        });
        self.frames.push(Frame {
            time: s.time,
            positions: s.positions.clone(),
            body_positions: s.positions.iter().map(|x| pose.to_body(x)).collect(),
            velocities: s.velocities.clone(),
            tensions,
        });
    }
}

/// The tow point's acceleration by central differences of its prescribed velocity, m/s².
fn tow_acceleration(system: &CableSystem, t: f64) -> Vec3 {
    let h = 1e-6;
    (system.tow_kinematics(t + h).1 - system.tow_kinematics(t - h).1) / (2.0 * h)
}

/// The starting shape: the anchored cable's catenary, the static solution's seed, or the
/// straight, unstretched line along the stream relative to the tow point.
fn initial_state(system: &CableSystem, initial: InitialShape) -> CableState {
    match (system.cable.end, initial) {
        (EndCondition::Anchored(a), _) => seed::catenary(system, 0.0, &a),
        (EndCondition::Free, InitialShape::Steady) => seed::straight(system, 0.0),
        (EndCondition::Free, InitialShape::Straight) => {
            let dir = seed::stream_direction(system, 0.0);
            seed::straight_line(system, 0.0, &dir, 0.0)
        }
    }
}

/// The static solve for `initial.shape = "steady"`; its Newton iteration count. Never fatal:
/// the strategies of `towline_core::statics::find_equilibrium` in turn, and if none finds an
/// equilibrium (a motion that is not steady relative to the water has none, e.g. a turn in a
/// current), the time integration starts from the best shape reached, with a note.
fn static_solve(system: &CableSystem, state: &mut CableState, observer: &mut dyn Observer) -> usize {
    // On a gridded vehicle flow (continuous, with kinks) Newton may stall short of the
    // tolerance but within 1e-3 of the force scale: accepted, and the run finishes the job.
    match find_equilibrium(system, state, EquilibriumParameters::default()) {
        Ok(r) => {
            match r.method {
                Method::Newton => {}
                Method::Seed(seed) => observer.note(&format!("the static solver found the equilibrium from the {seed} seed")),
                Method::Continuation { stages } => {
                    observer.note(&format!("the static solver found the equilibrium by ramping the weight up in {stages} stages"))
                }
                Method::Relaxation { time, steps } => observer.note(&format!(
                    "Newton found no equilibrium from the physical seeds; pseudo-time relaxation brought the cable to rest ({time:.1} s of damped motion, {steps} steps) and Newton finished there"
                )),
            }
            if !r.newton.converged {
                observer.note(&format!(
                    "the static solver stopped {:.2e} N from equilibrium; the time integration continues from there",
                    r.newton.residual
                ));
            }
            r.iterations
        }
        Err(e) => {
            observer.note(&format!("{e}; the time integration starts from the best shape the static solver reached"));
            0
        }
    }
}

/// The totals of a run that go into its summary.
struct Totals {
    report: RunReport,
    static_iterations: usize,
    wall: f64,
    time_step: f64,
    step_control: &'static str,
}

/// Runs `case`, reporting to `observer`; the outcome holds the results in memory and, for a
/// run that stopped early, the error with the step and Newton counts up to it.
pub fn run(case: &Case, observer: &mut dyn Observer) -> Outcome {
    let mut collecting = Collecting { inner: observer, notes: case.notes().to_vec() };
    let observer = &mut collecting;
    let scenario = &case.scenario;
    let system = case.system();
    let sim = &scenario.simulation;
    let control = scenario.step_control(&case.cable);
    let dt = match control {
        StepControl::Adaptive(a) => a.initial_step,
        StepControl::Fixed(h) => h,
    };
    let started = Instant::now();
    let mut state = initial_state(&system, scenario.initial);
    let mut report = RunReport::default();
    let static_iterations = match scenario.initial {
        InitialShape::Steady => static_solve(&system, &mut state, observer),
        InitialShape::Straight => 0,
    };
    let mut recorder = Recorder::new(&system);
    let ledger = RefCell::new(EnergyLedger::new(&system, &state));
    let error: Option<TowlineError> = {
        let mut integrator: Box<dyn Integrator> = match sim.integrator {
            IntegratorKind::Rk4 => Box::new(Rk4::new(&system)),
            IntegratorKind::Implicit => Box::new(GeneralizedAlpha::new(
                &system,
                GeneralizedAlphaParameters { rho_infinity: sim.rho_infinity, ..Default::default() },
            )),
        };
        let params =
            RunParameters { duration: sim.duration, time_step: dt, output_interval: sim.output_interval, limits: Default::default() };
        let t0 = state.time;
        let result = simulation::run_stepping(
            &system,
            &mut state,
            integrator.as_mut(),
            &params,
            &control,
            &mut |s: &CableState, evaluated: Option<&Workspace>| ledger.borrow_mut().step(&system, s, evaluated),
            &mut |s: &CableState, _: &RunReport| {
                let budget = {
                    let mut l = ledger.borrow_mut();
                    l.catch_up(&system, s);
                    l.budget()
                };
                recorder.record(&system, s, budget);
                observer.progress(s.time - t0, sim.duration)
            },
            &mut report,
        );
        result.err()
    };
    // The state is the last good one; make sure it is the last frame.
    let budget = {
        let mut l = ledger.into_inner();
        l.catch_up(&system, &state);
        l.budget()
    };
    if recorder.frames.last().map(|f| f.time) != Some(state.time) {
        recorder.record(&system, &state, budget);
    }
    let step_control = match (control, sim.integrator) {
        (StepControl::Adaptive(_), _) => "adaptive",
        (StepControl::Fixed(_), IntegratorKind::Rk4) if matches!(sim.time_step, towline_io::scenario::TimeStep::Auto) => "rk4-rule",
        _ => "fixed",
    };
    let totals = Totals { report, static_iterations, wall: started.elapsed().as_secs_f64(), time_step: dt, step_control };
    let mut summary = summarise(case, &state, &recorder, &totals, error.as_ref());
    if let Some(surface) = &case.surface {
        let (clearance, attached) = clearance(&system, surface.as_ref(), &state);
        summary.min_clearance = Some(clearance);
        summary.attached_length = Some(attached);
    }
    let wake_drag = if budget.drag_work != 0.0 { (budget.drag_work_wake / budget.drag_work).abs() } else { 0.0 };
    if let Some(e) = crate::regime::evidence(case, &state, &recorder.frames, wake_drag) {
        let (regime, why) = crate::regime::classify(&e, &crate::regime::RegimeCriteria::default());
        summary.regime = Some(regime.name().to_string());
        summary.regime_reason = Some(why);
        summary.regime_evidence = Some(e.into());
    }
    if let Some(f) = case.imported().first() {
        // The share of the cable outside the fields' data, over the recorded frames.
        let fields = case.imported();
        let (outside, all) = recorder
            .frames
            .iter()
            .flat_map(|fr| &fr.body_positions)
            .fold((0u64, 0u64), |(o, a), p| (o + u64::from(!fields.iter().any(|f| f.contains(p))), a + 1));
        let share = outside as f64 / all.max(1) as f64;
        summary.flow_outside_samples = Some(outside);
        summary.flow_outside_fraction = Some(share);
        summary.flow_source = Some(fields.iter().map(|f| describe_import(f)).collect::<Vec<_>>().join("; "));
        if share > 0.01 {
            let m = format!(
                "warning: {:.1}% of the cable's node positions (over the recorded frames) lie outside the imported field's data and got the undisturbed stream instead: {}",
                100.0 * share,
                describe_import(f)
            );
            observer.note(&m);
        }
    }
    let pose = system.motion.pose(state.time);
    let shape_body = state.positions.iter().map(|x| pose.to_body(x)).collect();
    let advice = error.as_ref().and_then(|e| advice(case, e, dt));
    Outcome {
        summary,
        frames: recorder.frames,
        rows: recorder.rows,
        error,
        advice,
        time_step: dt,
        segment_length: case.cable.segment_length,
        shape_body,
        notes: collecting.notes,
    }
}

fn summarise(case: &Case, state: &CableState, recorder: &Recorder, totals: &Totals, error: Option<&TowlineError>) -> Summary {
    let scenario = &case.scenario;
    let last = recorder.frames.last().expect("the final frame is always recorded");
    let row = recorder.rows.last().expect("the final row is always recorded");
    let n = case.cable.segments;
    let b = &last.body_positions;
    let k = ((n as f64 / 10.0).round() as usize).clamp(1, n);
    let chord = b[k] - b[0];
    let aft = Vec3::new(-1.0, 0.0, 0.0);
    let cable_angle_deg = (chord.dot(&aft) / chord.norm()).clamp(-1.0, 1.0).acos().to_degrees();
    let whole = b[n] - b[0];
    let lateral_deviation_deg = whole.y.atan2((whole.x * whole.x + whole.z * whole.z).sqrt()).to_degrees();
    let arr = |v: Vec3| [v.x, v.y, v.z];
    Summary {
        towline_version: crate::version::VERSION.to_string(),
        git_hash: crate::version::GIT_HASH.map(str::to_string),
        overrides: scenario.overrides.iter().map(|o| o.argument.clone()).collect(),
        name: scenario.name.clone(),
        scenario: scenario.source.clone(),
        tow_point_body: arr(case.tow_point),
        tow_tension: row.tow_tension,
        tow_force: arr(row.tow_force),
        end_position: arr(last.positions[n]),
        end_position_body: arr(b[n]),
        cable_angle_deg,
        lateral_deviation_deg,
        min_clearance: None,
        attached_length: None,
        flow_outside_samples: None,
        flow_outside_fraction: None,
        flow_source: None,
        stretched_length: state.stretched_length(),
        steady: error.is_none() && simulation::is_steady(&case.system(), state, scenario.simulation.steady_tolerance),
        partial: error.is_some(),
        error: error.map(run_error),
        steps: totals.report.steps,
        rejected_steps: totals.report.rejected_steps,
        smallest_step: totals.report.smallest_step,
        largest_step: totals.report.largest_step,
        newton_iterations: totals.report.newton_iterations,
        static_iterations: totals.static_iterations,
        wall_time_s: totals.wall,
        integrator: scenario.simulation.integrator.name().to_string(),
        time_step: totals.time_step,
        step_control: totals.step_control.to_string(),
        final_time: state.time,
        segments: n,
        energy: row.budget.into(),
        regime: None,
        regime_reason: None,
        regime_evidence: None,
        tension: towline_io::output::TensionStats::of(&recorder.frames, case.cable.segment_length),
    }
}

/// Least gap between the cable's surface and the vehicle's over the nodes after the tow point
/// (0 when touching), and the length of cable in contact, m.
fn clearance(system: &CableSystem, surface: &dyn towline_core::surface::Surface, state: &CableState) -> (f64, f64) {
    let pose = system.motion.pose(state.time);
    let radius = 0.5 * system.cable.properties.diameter;
    let mut least = f64::INFINITY;
    let mut attached = 0.0;
    for (i, x) in state.positions.iter().enumerate().skip(1) {
        let gap = surface.query(&pose.to_body(x)).distance - radius;
        least = least.min(gap.max(0.0));
        if gap <= 1e-4 {
            attached += system.cable.node_length[i];
        }
    }
    (least, attached)
}

fn run_error(e: &TowlineError) -> RunError {
    let (time, node, quantity) = match e {
        TowlineError::NonFinite { time, node, quantity, .. } => (Some(*time), Some(*node), Some(quantity.to_string())),
        TowlineError::Runaway { time, node, quantity, .. } => (Some(*time), Some(*node), Some(quantity.to_string())),
        TowlineError::NewtonDiverged { time, node, .. } => (Some(*time), Some(*node), Some("Newton residual".to_string())),
        _ => (None, None, None),
    };
    RunError { message: e.to_string(), time, node, quantity }
}
