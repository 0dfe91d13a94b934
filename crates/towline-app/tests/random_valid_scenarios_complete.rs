//! Robustness: seeded random valid scenarios — cables of 0.5–500 m, light and heavy, with and
//! without end bodies, currents from any direction, straight and steady starts, with and
//! without the vehicle (and its contact), straight runs, turns (no tighter than the cable is
//! long) and phases — all complete with
//! the defaults, and each agrees with an independent reference to 0.5% of the cable length:
//! steady motions, the static solution against a long time integration from a straight start;
//! unsteady ones and those on the hull, the implicit integrator against RK4 from the same start
//! (on the curved hull with Coulomb friction where the cable stops depends on how it got there,
//! and several equilibria may exist, so a static solve is no reference there). Every free end
//! carries a body (a buoy, a
//! heavy body or at least a small drogue): a bare free end in a stream can flutter like a flag. `TOWLINE_RANDOM_SCENARIOS` sets the count
//! (default 200), `TOWLINE_RANDOM_SEED` the seed.

use towline_app::{run, Case, FlowCache, Outcome, Scenario, Silent};
use towline_core::Vec3;

/// A small deterministic generator (64-bit LCG, high bits).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    fn log_range(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.next()).exp()
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[((self.next() * items.len() as f64) as usize).min(items.len() - 1)]
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Fixed,
    Straight,
    Turn,
    Phases,
}

struct Generated {
    text: String,
    kind: Kind,
    length: f64,
    /// Whether the motion relative to the water is steady (a static solution exists).
    steady: bool,
    /// A time long enough to settle, s.
    settle: f64,
    /// The first phase's duration, s.
    first: f64,
    /// Whether the cable can touch the vehicle (contact: several equilibria may exist on the
    /// curved hull, so the reference is RK4 from the same start).
    vehicle: bool,
}

fn generate(k: usize, rng: &mut Rng) -> Generated {
    let rho = 1024.0;
    let length = rng.log_range(0.5, 500.0);
    // Segments of at most 10 m (a 484 m cable in 22 m segments chattered at its buoy for
    // minutes of computing).
    let segments = ((rng.range(8.0, 40.0)) as usize).max((length / 10.0).ceil() as usize).min(60);
    let d = rng.range(0.005, 0.04);
    let area = std::f64::consts::PI * d * d / 4.0;
    let heavy = rng.next() < 0.5;
    let m = rho * area * if heavy { rng.range(1.5, 8.0) } else { rng.range(0.3, 0.9) };
    // Stiff enough to be a cable, soft enough that RK4's step stays above ~2e-5 s (an RK4
    // reference over seconds must stay affordable): EA ≤ 1e9 l0² m'.
    let l0 = length / segments as f64;
    let ea = (rng.log_range(2e4, 2e7) * (d / 0.01).powi(2)).min(1e9 * l0 * l0 * m);
    let (cn, ct) = (rng.range(1.0, 2.0), rng.range(0.005, 0.03));
    let body = match rng.pick(&[0, 1, 2]) {
        // A drogue: a free end needs some drag to stay taut (a bare free end in a stream can
        // flutter like a flag and never settles, in towline as in any lumped-mass model).
        0 => format!(
            "mass = {}\nvolume = {}\ndrag_areas = [{a}, {a}, {a}]",
            0.01 * m * length,
            0.005 * area * length,
            a = 2.0 * d * d.max(0.02)
        ),
        1 => {
            let v = rng.range(1e-4, 5e-3);
            format!("mass = {}\nvolume = {v}\ndrag_areas = [{a}, {a}, {a}]", 0.2 * rho * v, a = (v.powf(2.0 / 3.0) * 1.2))
        }
        _ => {
            let mass = rng.range(0.5, 3.0) * m * length;
            format!("mass = {mass}\nvolume = {}\ndrag_areas = [{a}, {a}, {a}]", 0.2 * mass / rho, a = rng.range(0.002, 0.1))
        }
    };
    let with_vehicle = rng.next() < 0.3 && length < 50.0;
    let kind = *rng.pick(&[Kind::Fixed, Kind::Straight, Kind::Turn, Kind::Phases]);
    let speed = match kind {
        Kind::Fixed => 0.0,
        _ => rng.range(0.5, 4.0),
    };
    let az = rng.range(0.0, std::f64::consts::TAU);
    let c = if kind == Kind::Fixed { rng.range(0.2, 1.5) } else { rng.range(0.0, 1.0) * f64::from(u8::from(rng.next() < 0.6)) };
    let current = Vec3::new(c * az.cos(), c * az.sin(), rng.range(-0.05, 0.05) * c);
    // Turns no tighter than the cable is long (a 480 m cable in a 106 m circle hangs hundreds of
    // metres deep and its slack upper part snaps for minutes of computing).
    let yaw_limit = (speed.max(0.5) / length).to_degrees();
    let yaw = rng.range(1.0, 6.0).min(yaw_limit) * if rng.next() < 0.5 { 1.0 } else { -1.0 };
    let first = rng.range(3.0, 8.0);
    let motion = match kind {
        Kind::Fixed => "type = \"fixed\"".to_string(),
        Kind::Straight => "type = \"straight\"".to_string(),
        Kind::Turn => format!("type = \"turn\"\nyaw_rate_deg_s = {yaw}"),
        Kind::Phases => format!(
            "type = \"phases\"\n[[vehicle.motion.phases]]\nduration = {first}\ntype = \"straight\"\n[[vehicle.motion.phases]]\nduration = 1000.0\ntype = \"turn\"\nyaw_rate_deg_s = {yaw}"
        ),
    };
    let vehicle = if with_vehicle {
        format!(
            "model = \"suboff-aff1\"\nspeed = {speed}\ntow_point = {{ station = {}, angle_deg = {} }}",
            rng.range(0.3, 0.9),
            rng.range(-90.0, 90.0)
        )
    } else {
        format!("model = \"none\"\nspeed = {speed}")
    };
    let shape = *rng.pick(&["straight", "steady"]);
    // A turn in a current is not steady relative to the water.
    let steady = matches!(kind, Kind::Fixed | Kind::Straight) || (kind == Kind::Turn && c == 0.0);
    let u_rel = (speed + c).max(0.2);
    let settle = (40.0 * length / u_rel + 30.0).min(4000.0);
    let text = format!(
        "name = \"random-{k}\"\n[environment]\ncurrent = [{}, {}, {}]\n[cable]\nlength = {length}\ndiameter = {d}\nmass_per_length = {m}\naxial_stiffness = {ea}\nnormal_drag = {cn}\ntangential_drag = {ct}\nsegments = {segments}\n[end_body]\n{body}\n[vehicle]\n{vehicle}\n[vehicle.motion]\n{motion}\n[initial]\nshape = \"{shape}\"\n[simulation]\nvtk = false\n",
        current.x, current.y, current.z
    );
    Generated { text, kind, length, steady, settle, first, vehicle: with_vehicle }
}

fn run_with(g: &Generated, set: &[String], cache: &FlowCache) -> Outcome {
    let s = Scenario::from_str_with(&g.text, "random.toml", set).unwrap_or_else(|e| panic!("{e}\n{}", g.text));
    let case = Case::build(&s, cache).unwrap_or_else(|e| panic!("{e}\n{}", g.text));
    run(&case, &mut Silent)
}

fn distance(a: &Outcome, b: &Outcome) -> f64 {
    a.shape_body.iter().zip(&b.shape_body).map(|(p, q)| (p - q).norm()).fold(0.0, f64::max)
}

#[test]
fn random_valid_scenarios_complete_with_the_defaults_and_match_their_references() {
    let count: usize = std::env::var("TOWLINE_RANDOM_SCENARIOS").ok().and_then(|c| c.parse().ok()).unwrap_or(200);
    let seed: u64 = std::env::var("TOWLINE_RANDOM_SEED").ok().and_then(|c| c.parse().ok()).unwrap_or(20261217);
    let mut rng = Rng(seed);
    let cache = FlowCache::new();
    let mut failures = Vec::new();
    let mut kinds = [0usize; 4];
    let only: Option<usize> = std::env::var("TOWLINE_RANDOM_ONLY").ok().and_then(|c| c.parse().ok());
    for k in 0..count {
        let g = generate(k, &mut rng);
        if only.is_some_and(|o| o != k) {
            continue;
        }
        let started = std::time::Instant::now();
        if only.is_some() {
            eprintln!("{}", g.text);
        }
        kinds[g.kind as usize] += 1;
        let d = |x: f64| format!("simulation.duration={x}");
        let oi = |x: f64| format!("simulation.output_interval={}", (x / 100.0).max(0.05));
        // The defaults must complete.
        let a = run_with(&g, &[d(g.settle.min(60.0)), oi(g.settle.min(60.0))], &cache);
        if let Some(e) = a.failure() {
            failures.push(format!("#{k} ({:?}, L = {:.2} m) failed with the defaults: {e}\n{}", g.kind, g.length, g.text));
            continue;
        }
        let (reference, what) = if g.steady && !g.vehicle {
            // The static solution (a run of one output interval from it) against a long run from
            // a straight start.
            let st = run_with(&g, &["initial.shape=steady".into(), d(0.05), oi(0.05)], &cache);
            let long = run_with(&g, &["initial.shape=straight".into(), d(g.settle), oi(g.settle)], &cache);
            // (A deep heavy cable in a tight turn swings like a long pendulum with little damping
            // and may still be moving slowly here; its swing must then be within the bound.)
            (distance(&st, &long), "static vs long implicit run")
        } else {
            // Over the turn's start (phases) or 6 s of it.
            let t = if g.kind == Kind::Phases { g.first + 6.0 } else { 6.0 };
            let im = run_with(&g, &["initial.shape=steady".into(), d(t), oi(t)], &cache);
            let rk = run_with(&g, &["initial.shape=steady".into(), d(t), oi(t), "simulation.integrator=rk4".into()], &cache);
            if let Some(e) = rk.failure() {
                failures.push(format!("#{k}: the RK4 reference failed: {e}\n{}", g.text));
                continue;
            }
            (distance(&im, &rk), "implicit vs RK4 over 4 s")
        };
        if std::env::var("TOWLINE_RANDOM_VERBOSE").is_ok() {
            eprintln!("#{k} {:?} L = {:.2} m: {:.2} s, reference {reference:.2e} m", g.kind, g.length, started.elapsed().as_secs_f64());
        }
        if reference > 0.005 * g.length {
            failures.push(format!(
                "#{k} ({:?}, L = {:.2} m): {what} differ by {reference:.4} m ({:.3}% of L)\n{}",
                g.kind,
                g.length,
                100.0 * reference / g.length,
                g.text
            ));
        }
    }
    eprintln!("{count} scenarios: {kinds:?} (fixed, straight, turn, phases); {} failures", failures.len());
    assert!(failures.is_empty(), "{} of {count} failed:\n{}", failures.len(), failures.join("\n"));
}
