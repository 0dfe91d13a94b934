//! Valid scenarios on which the solvers used to fail, run with the defaults (adaptive implicit
//! steps, the static start): each completes, and the static solution agrees with a long time
//! integration to 0.1% of the cable length.

use towline_app::{run, Case, FlowCache, Outcome, Scenario, Silent};

fn outcome(text: &str, set: &[&str], cache: &FlowCache) -> Outcome {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    let s = Scenario::from_str_with(text, "case.toml", &set).unwrap();
    let o = run(&Case::build(&s, cache).unwrap(), &mut Silent);
    assert!(o.error.is_none(), "{:?}\n{text}", o.failure());
    o
}

fn apart(a: &Outcome, b: &Outcome) -> f64 {
    a.shape_body.iter().zip(&b.shape_body).map(|(p, q)| (p - q).norm()).fold(0.0, f64::max)
}

#[test]
fn a_heavy_cable_released_straight_through_the_hull_completes() {
    // Laid out straight down from above the hull top, the cable starts inside the hull: the old
    // fixed 0.01 s implicit step failed Newton at t = 0.
    let text = "[cable]\nlength = 1.2\nmass_per_length = 0.5\n[end_body]\nmass = 0.2\nvolume = 0.0\n[vehicle]\nmodel = \"suboff-aff1\"\ntow_point = [-2.0, 0.05, 0.45]\n[vehicle.motion]\ntype = \"fixed\"\n[initial]\nshape = \"straight\"\n[simulation]\nduration = 3.0\nvtk = false\n";
    let o = outcome(text, &[], &FlowCache::new());
    // It ends on the hull, pushed out of it: no node centre inside the surface.
    assert_eq!(o.summary.min_clearance, Some(0.0));
    assert!(o.summary.attached_length.unwrap() > 0.1);
}

#[test]
fn the_table1_cable_from_paper9_starting_into_a_tight_turn_completes() {
    let text = "[vehicle]\nmodel = \"suboff-aff1\"\nspeed = 2.0\ntow_point = \"paper-9\"\n[vehicle.motion]\ntype = \"turn\"\nradius = 25.0\n[initial]\nshape = \"straight\"\n[simulation]\nduration = 10.0\nvtk = false\n";
    let o = outcome(text, &[], &FlowCache::new());
    // And it ends where RK4 does.
    let rk = outcome(text, &["simulation.integrator=rk4"], &FlowCache::new());
    assert!(apart(&o, &rk) < 1e-3 * 6.0, "{} m", apart(&o, &rk));
}

#[test]
fn a_depressor_in_an_oblique_current_is_found_statically() {
    // 50 m of heavy cable (2.8 N/m in water) with a 390 N (wet) body, 1.5 m/s of current from
    // the side and ahead.
    let text = "[environment]\ncurrent = [1.2, 0.9, 0.0]\n[cable]\nlength = 50.0\ndiameter = 0.02\nmass_per_length = 0.6\naxial_stiffness = 2e6\nnormal_drag = 1.2\ntangential_drag = 0.01\nsegments = 50\n[end_body]\nmass = 50.0\nvolume = 0.01\ndrag_coefficients = [0.8, 1.0, 1.0]\ndrag_areas = [0.1, 0.2, 0.2]\n[vehicle.motion]\ntype = \"fixed\"\n[simulation]\nvtk = false\n";
    let cache = FlowCache::new();
    let st = outcome(text, &["simulation.duration=0.05"], &cache);
    let long = outcome(text, &["initial.shape=straight", "simulation.duration=600", "simulation.output_interval=5"], &cache);
    assert!(long.summary.steady);
    let d = apart(&st, &long);
    assert!(d < 1e-3 * 50.0, "static vs 600 s of time integration: {d} m");
}

#[test]
fn the_static_solve_on_the_built_in_flow_converges_and_matches_the_time_integration() {
    // The default scenario (the gridded built-in SUBOFF field): Newton used to stall 0.06 N
    // short; with the field's gradient in its Jacobian it converges.
    let s = Scenario::default_with(&["simulation.duration=0.05".into()]).unwrap();
    let cache = FlowCache::new();
    let st = run(&Case::build(&s, &cache).unwrap(), &mut Silent);
    assert!(st.error.is_none());
    assert!(st.notes.iter().all(|n| !n.contains("stopped")), "{:?}", st.notes);
    let long = Scenario::default_with(&["initial.shape=straight".into(), "simulation.duration=40".into()]).unwrap();
    let long = run(&Case::build(&long, &cache).unwrap(), &mut Silent);
    assert!(long.summary.steady);
    let d = apart(&st, &long);
    assert!(d < 1e-3 * 6.0, "static vs 40 s of time integration: {d} m");
    assert_eq!(cache.builds(), 1);
}

#[test]
fn a_straight_unstretched_start_takes_fixed_implicit_steps_at_every_damping() {
    // The MoorDyn benchmark's case: the Table 1 cable laid out straight and unstretched in a
    // 4 m/s stream, fixed 0.01 s steps. Every segment starts at the slack/taut kink; at
    // ρ∞ = 0.6 plain Newton jumped across it and failed at t = 0 even at 1.6e-4 s.
    let text = "[vehicle]\nmodel = \"none\"\ntow_point = [0.0, 0.0, 0.0]\n[vehicle.motion]\ntype = \"fixed\"\n[environment]\ncurrent = [4.0, 0.0, 0.0]\n[flow]\nmodel = \"uniform\"\n[simulation]\nvtk = false\ntime_step = 0.01\nduration = 20.0\noutput_interval = 1.0\n";
    let cache = FlowCache::new();
    let st = outcome(text, &["simulation.duration=0.01"], &cache);
    for rho in ["0.0", "0.6", "1.0"] {
        let o = outcome(text, &["initial.shape=straight", &format!("simulation.rho_infinity={rho}")], &cache);
        assert_eq!(o.summary.steps, 2000, "rho_infinity {rho}: no step was cut");
        let d = apart(&o, &st);
        assert!(d < 1e-3 * 6.0, "rho_infinity {rho}: 20 s from straight vs static: {d} m");
    }
}
