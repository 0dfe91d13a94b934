//! The energy budget (docs/theory.md "Energy budget") closes: work in equals energy gained plus
//! losses, to the integrator's accuracy, with and without drag, added mass and contact; in a
//! steady tow the tow point's power equals the tow force times the speed and the drag's power
//! balances it (the momentum balance, computed independently of the budget); and the jet's
//! share of the drag work appears only with the propeller.

use towline_app::{run, Case, FlowCache, Outcome, Scenario, Silent};

fn outcome(text: Option<&str>, set: &[&str], cache: &FlowCache) -> Outcome {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    let s = match text {
        Some(t) => Scenario::from_str_with(t, "case.toml", &set).unwrap(),
        None => Scenario::default_with(&set).unwrap(),
    };
    let o = run(&Case::build(&s, cache).unwrap(), &mut Silent);
    assert!(o.error.is_none(), "{:?}", o.failure());
    o
}

/// A heavy cable without drag or damping towed at 0.5 m/s from a straight, horizontal start:
/// it swings down behind the tow point.
const SWING: &str = "[cable]\nlength = 2.0\nmass_per_length = 0.5\naxial_stiffness = 1e5\nnormal_drag = 0.0\ntangential_drag = 0.0\nsegments = 20\ndamping_ratio = 0.0\n[end_body]\nmass = 0.3\nvolume = 0.0\ndrag_areas = [0.0, 0.0, 0.0]\n[vehicle]\nmodel = \"none\"\nspeed = 0.5\ntow_point = [0.0, 0.0, 0.0]\n[vehicle.motion]\ntype = \"straight\"\n[flow]\nmodel = \"uniform\"\n[initial]\nshape = \"straight\"\n[simulation]\nduration = 3.0\nintegrator = \"rk4\"\ntime_step = 1e-4\nvtk = false\n";

#[test]
fn the_budget_of_a_swing_without_drag_closes() {
    let cache = FlowCache::new();
    // Without added mass the model conserves energy exactly; what is left is the quadrature
    // and RK4's own error.
    let o = outcome(Some(SWING), &["cable.normal_added_mass=0", "end_body.added_mass=0"], &cache);
    let e = o.summary.energy;
    assert!(e.potential < -2.0, "it swings down: {e:?}");
    assert_eq!(e.drag_work, 0.0);
    assert_eq!(e.added_mass_work, 0.0);
    assert!(e.residual_fraction < 2e-3, "{e:?}");
    // With added mass the equations leave out ½ vᵀṀv; the budget books it, and closes.
    let o = outcome(Some(SWING), &[], &cache);
    let e = o.summary.energy;
    assert!(e.added_mass_work.abs() > 0.05 * e.kinetic.abs(), "{e:?}");
    assert!(e.residual_fraction < 1e-2, "{e:?}");
}

#[test]
fn the_budget_of_a_straight_start_with_contact_closes_and_matches_the_momentum_balance() {
    let cache = FlowCache::new();
    let o = outcome(None, &["initial.shape=straight", "vehicle.tow_point=paper-8", "simulation.duration=10"], &cache);
    let e = o.summary.energy;
    // The cable must really have touched: contact forces did work (the penalty spring's
    // release at the start makes the net "loss" negative here). The end state may lie a fraction
    // of a millimetre off the hull, which the regime then calls transition, not attached.
    assert!(e.contact_loss.abs() > 0.1, "no contact: {e:?}; {:?}", o.summary.regime_reason);
    assert_ne!(o.summary.regime.as_deref(), Some("free"), "{:?}", o.summary.regime_reason);
    assert!(e.residual_fraction < 1e-2, "{e:?}");
    assert!(e.damping_loss >= 0.0 && e.drag_work < 0.0 && e.tow_work > 0.0, "{e:?}");
    // At the end the tow is steady: the last interval's tow power is F_tow · V and the drag's
    // power balances it.
    let (a, b) = (&o.rows[o.rows.len() - 2], &o.rows[o.rows.len() - 1]);
    let dt = b.t - a.t;
    let tow_power = (b.budget.tow_work - a.budget.tow_work) / dt;
    let momentum = b.tow_force.x * 4.0;
    assert!((tow_power - momentum).abs() < 1e-3 * momentum, "{tow_power} W vs F·V = {momentum} W");
    let drag_power = (b.budget.drag_work - a.budget.drag_work) / dt;
    assert!((drag_power + tow_power).abs() < 1e-3 * tow_power, "drag {drag_power} W, tow {tow_power} W");
}

#[test]
fn the_jet_takes_a_share_of_the_drag_work_only_with_the_propeller() {
    let cache = FlowCache::new();
    let behind = ["vehicle.tow_point=[-4.45, 0.0, 0.0]", "simulation.duration=2"];
    let on = outcome(None, &[behind[0], behind[1], "flow.propeller=true"], &cache).summary.energy;
    let off = outcome(None, &[behind[0], behind[1], "flow.propeller=false"], &cache).summary.energy;
    // The jet streams aft past the cable: it pushes the cable the way the drag does and feeds
    // it energy, which the tow point then has to take up.
    assert!(on.drag_work_propeller > 0.05 * on.tow_work, "{on:?}");
    assert_eq!(off.drag_work_propeller, 0.0);
    assert!(on.tow_work > off.tow_work);
    let parts = on.drag_work_stream + on.drag_work_wake + on.drag_work_propeller;
    assert!((parts - on.drag_work).abs() < 1e-9 * on.drag_work.abs());
}
