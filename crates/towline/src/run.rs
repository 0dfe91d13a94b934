//! `towline run`: simulate a scenario and write its results (SPEC §5, §6).

use crate::case;
use crate::cli::RunArgs;
use crate::outputs::{load_scenario, output_failure, say_notes};
use crate::progress::Progress;
use crate::Failure;
use std::path::{Path, PathBuf};
use std::time::Instant;
use towline_core::cable::{CableState, EndCondition};
use towline_core::energy::energies;
use towline_core::integrate::{step_size, GeneralizedAlpha, GeneralizedAlphaParameters, Integrator, IntegratorKind, Rk4};
use towline_core::simulation::{self, RunParameters, RunReport};
use towline_core::statics::{seed, solve_steady, SteadyParameters};
use towline_core::system::{CableSystem, Workspace};
use towline_core::{TowlineError, Vec3};
use towline_io::output::{self, Frame, ResultState, ResultsDir, RunError, Summary, TimeseriesRow};
use towline_io::scenario::{InitialShape, Scenario, TimeStep};

/// The top-level entries a run writes into its results folder.
pub const RUN_ENTRIES: &[&str] = &["summary.json", "final_shape.csv", "timeseries.csv", "final_shape.svg", "cable.pvd", "cable"];

/// Runs the `run` command.
pub fn run(args: &RunArgs) -> Result<(), Failure> {
    let scenario = load_scenario(args.scenario.as_deref(), &args.set)?;
    let out_dir = args.out.clone().unwrap_or_else(|| PathBuf::from("out").join(&scenario.name));
    // The destination is checked, and its staging folder made, before any work.
    let results = ResultsDir::prepare(&out_dir, "run", RUN_ENTRIES, args.force).map_err(output_failure)?;
    say_notes(results.notes());
    let case = case::build(&scenario)?;
    let done = simulate(&scenario, &case, args.quiet)?;
    write_outputs(results.staging(), &scenario, &done).map_err(Failure::RunFailed)?;
    let state = if done.error.is_some() { ResultState::Partial } else { ResultState::Complete };
    let committed = results.commit(state).map_err(output_failure)?;
    let dir = committed.dir.display();
    let summary = &done.summary;
    match done.error {
        None => {
            println!(
                "{}: tow tension {:.3} N, end at [{:.3}, {:.3}, {:.3}] m (body frame), cable angle {:.2}°, steady: {}; {} steps of {:.3e} s in {:.2} s; results in {}",
                scenario.name,
                summary.tow_tension,
                summary.end_position_body[0],
                summary.end_position_body[1],
                summary.end_position_body[2],
                summary.cable_angle_deg,
                summary.steady,
                summary.steps,
                done.time_step,
                summary.wall_time_s,
                dir
            );
            Ok(())
        }
        Some(e) => {
            let kept = committed.kept.map_or(String::new(), |k| format!("; the complete results in {} were kept", k.display()));
            Err(Failure::RunFailed(format!(
                "{e}; {}. Partial results (summary.json has \"partial\": true) in {dir}{kept}",
                advice(&scenario, &case, done.time_step)
            )))
        }
    }
}

/// What to try after a divergence, for this run's integrator and step.
pub fn advice(s: &Scenario, case: &case::Case, dt: f64) -> String {
    let contact = case.contact.as_ref();
    let rk4 = step_size::rk4_auto(&case.cable, &s.environment, contact);
    match (s.simulation.integrator, s.simulation.time_step) {
        (IntegratorKind::Rk4, TimeStep::Fixed(_)) if dt > rk4 * 1.0001 => format!(
            "the fixed time_step {dt:.3e} s is above RK4's stability limit for this cable (about {rk4:.3e} s): use simulation.time_step = \"auto\" or simulation.integrator = \"implicit\""
        ),
        (IntegratorKind::Rk4, TimeStep::Fixed(_)) => format!(
            "the fixed time_step {dt:.3e} s is within RK4's axial stability limit ({rk4:.3e} s), so the flow or contact forcing is stiffer: try a smaller step such as {:.1e} s or simulation.integrator = \"implicit\"",
            dt / 4.0
        ),
        (IntegratorKind::Rk4, TimeStep::Auto) => format!(
            "RK4 diverged at its automatic step {dt:.3e} s, so the flow or contact forcing is stiffer than the axial rule covers: try simulation.integrator = \"implicit\" or a fixed simulation.time_step such as {:.1e} s",
            dt / 4.0
        ),
        (IntegratorKind::Implicit, TimeStep::Fixed(_)) => format!(
            "try a smaller fixed simulation.time_step than {dt:.3e} s, such as {:.1e} s, or simulation.integrator = \"rk4\" (explicit, at its automatic step {rk4:.2e} s)",
            dt / 10.0
        ),
        (IntegratorKind::Implicit, TimeStep::Auto) => format!(
            "the implicit integrator failed at its automatic step {dt:.3e} s: try a fixed simulation.time_step such as {:.1e} s, or simulation.integrator = \"rk4\" (at its automatic step {rk4:.2e} s); check the cable and end-body parameters too",
            dt / 10.0
        ),
    }
}

/// A finished simulation, in memory: its summary, records, and the error that stopped it.
pub struct Simulated {
    /// The run's summary (also in summary.json).
    pub summary: Summary,
    /// The recorded frames and time-series rows.
    recorder: Recorder,
    /// Unstretched segment length, m.
    segment_length: f64,
    /// The time step, s.
    pub time_step: f64,
    /// The error that stopped the run early, if any (the results are then partial).
    pub error: Option<TowlineError>,
    /// The final cable shape (node positions, body frame), m.
    pub shape_body: Vec<Vec3>,
}

/// Simulates `scenario` on its assembled `case`; nothing is written.
pub fn simulate(scenario: &Scenario, case: &case::Case, quiet: bool) -> Result<Simulated, Failure> {
    let system = CableSystem {
        cable: &case.cable,
        env: scenario.environment,
        flow: case.flow.as_ref(),
        motion: case.motion.as_ref(),
        tow_point: case.tow_point,
        contact: case.contact(),
    };
    let sim = &scenario.simulation;
    let dt = scenario.time_step(&case.cable);
    let started = Instant::now();
    let mut state = initial_state(&system, scenario)?;
    let static_iterations = match scenario.initial {
        InitialShape::Steady if system.flow.is_uniform() => {
            solve_steady(&system, &mut state, SteadyParameters::default()).map_err(|e| Failure::RunFailed(e.to_string()))?.iterations
        }
        InitialShape::Steady => {
            // On a gridded vehicle flow (continuous but with kinks, and without its gradient in
            // the Jacobian) Newton may stall short of equilibrium; the time integration then
            // starts from the best shape it reached.
            let params = SteadyParameters { max_iterations: 100, ..SteadyParameters::default() };
            match solve_steady(&system, &mut state, params) {
                Ok(r) => r.iterations,
                Err(TowlineError::StaticNotConverged { iterations, residual }) => {
                    eprintln!(
                        "towline: note: the static solver stopped {residual:.2e} N from equilibrium after {iterations} iterations; the time integration continues from there"
                    );
                    iterations
                }
                Err(e) => return Err(Failure::RunFailed(e.to_string())),
            }
        }
        InitialShape::Straight => 0,
    };

    let mut integrator: Box<dyn Integrator> = match sim.integrator {
        IntegratorKind::Rk4 => Box::new(Rk4::new(&system)),
        IntegratorKind::Implicit => {
            Box::new(GeneralizedAlpha::new(&system, GeneralizedAlphaParameters { rho_infinity: sim.rho_infinity, ..Default::default() }))
        }
    };
    let params = RunParameters { duration: sim.duration, time_step: dt, output_interval: sim.output_interval, limits: Default::default() };
    let mut recorder = Recorder::new(&system);
    let progress = Progress::new(sim.duration, quiet);
    let t0 = state.time;
    let outcome = simulation::run(&system, &mut state, integrator.as_mut(), &params, &mut |s: &CableState, _: &RunReport| {
        recorder.record(&system, s);
        progress.update(s.time - t0);
        true
    });
    progress.finish();
    let wall = started.elapsed().as_secs_f64();

    let (report, error) = match outcome {
        Ok(r) => (r, None),
        Err(e) => (RunReport { steps: ((state.time - t0) / dt).round() as usize, ..Default::default() }, Some(e)),
    };
    if error.is_some() {
        // The state is the last good step; make sure it is the last frame.
        if recorder.frames.last().map(|f| f.time) != Some(state.time) {
            recorder.record(&system, &state);
        }
    }
    let mut summary = summarise(&system, scenario, &state, &recorder, &report, static_iterations, wall, dt, error.as_ref());
    if let Some(surface) = &case.surface {
        let (clearance, attached) = clearance(&system, surface.as_ref(), &state);
        summary.min_clearance = Some(clearance);
        summary.attached_length = Some(attached);
    }
    if let Some(f) = &case.imported {
        summary.flow_outside_samples = Some(f.outside_count());
        summary.flow_source = Some(case::describe_import(f));
        // The share of the cable outside the field's data, over the recorded frames.
        let (outside, all) = recorder
            .frames
            .iter()
            .flat_map(|fr| &fr.body_positions)
            .fold((0usize, 0usize), |(o, a), p| (o + usize::from(!f.contains(p)), a + 1));
        let share = outside as f64 / all.max(1) as f64;
        summary.flow_outside_fraction = Some(share);
        if share > 0.01 {
            eprintln!(
                "towline: warning: {:.1}% of the cable's node positions (over the recorded frames) lie outside the imported field's data and got the undisturbed stream instead: {}",
                100.0 * share,
                case::describe_import(f)
            );
        }
    }
    let pose = system.motion.pose(state.time);
    let shape_body = state.positions.iter().map(|x| pose.to_body(x)).collect();
    Ok(Simulated { summary, recorder, segment_length: case.cable.segment_length, time_step: dt, error, shape_body })
}

fn initial_state(system: &CableSystem, scenario: &Scenario) -> Result<CableState, Failure> {
    let state = match (system.cable.end, scenario.initial) {
        (EndCondition::Anchored(a), _) => seed::catenary(system, 0.0, &a),
        (EndCondition::Free, InitialShape::Steady) => seed::straight(system, 0.0),
        (EndCondition::Free, InitialShape::Straight) => {
            let dir = seed::stream_direction(system, 0.0);
            seed::straight_line(system, 0.0, &dir, 0.0)
        }
    };
    Ok(state)
}

/// Collects output frames and time-series rows.
struct Recorder {
    ws: Workspace,
    frames: Vec<Frame>,
    rows: Vec<TimeseriesRow>,
}

impl Recorder {
    fn new(system: &CableSystem) -> Self {
        Self { ws: system.workspace(), frames: Vec::new(), rows: Vec::new() }
    }

    fn record(&mut self, system: &CableSystem, s: &CableState) {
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

fn summarise(
    system: &CableSystem,
    scenario: &Scenario,
    state: &CableState,
    recorder: &Recorder,
    report: &RunReport,
    static_iterations: usize,
    wall: f64,
    dt: f64,
    error: Option<&TowlineError>,
) -> Summary {
    let last = recorder.frames.last().expect("the initial frame is always recorded");
    let row = recorder.rows.last().expect("the initial row is always recorded");
    let n = system.cable.segments;
    let b = &last.body_positions;
    let k = ((n as f64 / 10.0).round() as usize).clamp(1, n);
    let chord = b[k] - b[0];
    let aft = Vec3::new(-1.0, 0.0, 0.0);
    let cable_angle_deg = (chord.dot(&aft) / chord.norm()).clamp(-1.0, 1.0).acos().to_degrees();
    let whole = b[n] - b[0];
    let lateral_deviation_deg = whole.y.atan2((whole.x * whole.x + whole.z * whole.z).sqrt()).to_degrees();
    let arr = |v: Vec3| [v.x, v.y, v.z];
    Summary {
        name: scenario.name.clone(),
        scenario: scenario.source.clone(),
        tow_point_body: arr(system.tow_point),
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
        steady: error.is_none() && simulation::is_steady(system, state, scenario.simulation.steady_tolerance),
        partial: error.is_some(),
        error: error.map(run_error),
        steps: report.steps,
        newton_iterations: report.newton_iterations,
        static_iterations,
        wall_time_s: wall,
        integrator: scenario.simulation.integrator.name().to_string(),
        time_step: dt,
        final_time: state.time,
        segments: n,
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
        TowlineError::NewtonDiverged { time, .. } => (Some(*time), None, Some("Newton residual".to_string())),
        _ => (None, None, None),
    };
    RunError { message: e.to_string(), time, node, quantity }
}

/// Writes a simulation's result files into folder `dir` (a staging folder, or a sweep's
/// per-tow-point folder inside one) and marks it as towline's.
pub fn write_outputs(dir: &Path, scenario: &Scenario, done: &Simulated) -> Result<(), String> {
    let io = |name: &str| {
        let path = dir.join(name);
        move |e: std::io::Error| format!("cannot write {}: {e}", path.display())
    };
    let put = |name: &str, contents: &[u8]| -> Result<(), String> {
        let path = dir.join(name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(io(name))?;
        }
        std::fs::write(&path, contents).map_err(io(name))
    };
    let (rec, summary, l0) = (&done.recorder, &done.summary, done.segment_length);
    let last = rec.frames.last().expect("the initial frame is always recorded");
    put("final_shape.csv", output::write_final_shape(last, l0).as_bytes())?;
    put("timeseries.csv", output::write_timeseries(&rec.rows).as_bytes())?;
    if scenario.simulation.vtk {
        for (name, contents) in output::write_pvd_series(&rec.frames) {
            put(&name, contents.as_bytes())?;
        }
    }
    let title = format!("{} at t = {:.2} s{}", scenario.name, last.time, if summary.partial { " (partial)" } else { "" });
    let outlines = scenario.vehicle.model.outlines();
    let svg = output::final_shape_svg(last, l0, &title, outlines.as_ref()).map_err(|e| format!("cannot draw final_shape.svg: {e}"))?;
    put("final_shape.svg", svg.as_bytes())?;
    let json = serde_json::to_string_pretty(summary).map_err(|e| e.to_string())?;
    put("summary.json", json.as_bytes())?;
    let state = if summary.partial { ResultState::Partial } else { ResultState::Complete };
    output::mark_folder(dir, "run", state).map_err(io(output::MARKER))
}
