//! The flow follows the vehicle's state (docs/theory.md): in any manoeuvre the water far from
//! the vehicle is at rest in E (plus the current), and a manoeuvre that changes state ends
//! where the steady motion of its last phase does. A flow frozen at the state of t = 0 fails
//! every one of these.

use towline_app::{run, Case, FlowCache, Outcome, Scenario, Silent};
use towline_core::Vec3;

/// SUBOFF hull length, m.
const L: f64 = 4.356;

/// The bundled default (AFF-8, paper-6, Table 1 cable, built-in flow) with `extra` TOML keys
/// appended to its sections and `set` overrides.
fn scenario(motion: &str, set: &[&str]) -> Scenario {
    let text = format!(
        "name = \"manoeuvre\"\n[vehicle]\nmodel = \"suboff-aff8\"\nspeed = 4.0\ntow_point = \"paper-6\"\n[vehicle.motion]\n{motion}\n[flow]\nmodel = \"suboff\"\n[simulation]\nvtk = false\n"
    );
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    Scenario::from_str_with(&text, "test.toml", &set).unwrap()
}

fn run_it(s: &Scenario, cache: &FlowCache) -> Outcome {
    let case = Case::build(s, cache).unwrap();
    let o = run(&case, &mut Silent);
    assert!(o.error.is_none(), "{:?}", o.error);
    o
}

fn end_body(o: &Outcome) -> Vec3 {
    Vec3::from(o.summary.end_position_body)
}

const PHASED_TURN: &str = "type = \"phases\"\nblend_time = 2.0\n[[vehicle.motion.phases]]\nduration = 10.0\ntype = \"straight\"\n[[vehicle.motion.phases]]\nduration = 30.0\ntype = \"turn\"\nyaw_rate_deg_s = 10.0";
const STEADY_TURN: &str = "type = \"turn\"\nyaw_rate_deg_s = 10.0";

/// Points `3 L` from the hull's middle ahead, abeam, above and below (body axes), frame E.
fn far_points(case: &Case, t: f64) -> Vec<Vec3> {
    let pose = case.motion.pose(t);
    let centre = Vec3::new(-0.5 * L, 0.0, 0.0);
    [Vec3::x(), Vec3::y(), -Vec3::y(), Vec3::z(), -Vec3::z(), Vec3::new(0.0, 1.0, 1.0).normalize()]
        .iter()
        .map(|d| pose.to_inertial(&(centre + d * 3.0 * L)))
        .collect()
}

fn assert_far_water_at_rest(s: &Scenario, cache: &FlowCache) {
    let case = Case::build(s, cache).unwrap();
    let u = s.vehicle.speed;
    let mut worst: f64 = 0.0;
    let mut t = 0.0;
    while t <= s.simulation.duration {
        let pts = far_points(&case, t);
        let mut out = vec![Vec3::zeros(); pts.len()];
        case.flow.velocities(t, &pts, &mut out);
        for v in &out {
            worst = worst.max((v - s.current).norm());
        }
        t += 0.25;
    }
    assert!(worst < 0.01 * u, "{}: the water 3 L away moves at {worst:.4} m/s in E (limit {:.3})", s.vehicle.motion.name(), 0.01 * u);
}

#[test]
fn far_water_is_at_rest_in_e_in_any_manoeuvre() {
    let cache = FlowCache::new();
    let grid = "flow.grid_spacing=0.05";
    let there_and_back = "type = \"phases\"\n[[vehicle.motion.phases]]\nduration = 5.0\ntype = \"straight\"\n[[vehicle.motion.phases]]\nduration = 10.0\ntype = \"turn\"\nyaw_rate_deg_s = 10.0\n[[vehicle.motion.phases]]\nduration = 10.0\ntype = \"straight\"";
    assert_far_water_at_rest(&scenario(there_and_back, &[grid, "simulation.duration=25"]), &cache);
    // A table: yaw rate swept 0 → 8 → −4 deg/s at 3.5–4 m/s.
    let dir = std::env::temp_dir().join(format!("towline-app-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let table = dir.join("motion.csv");
    std::fs::write(&table, "t,u,v,w,p,q,r\n0,4,0,0,0,0,0\n4,4,0,0,0,0,0\n8,3.8,-0.2,0,0,0,8\n14,3.5,0.1,0,0,0,-4\n20,4,0,0,0,0,0\n")
        .unwrap();
    let motion = format!("type = \"table\"\npath = \"{}\"", table.display());
    assert_far_water_at_rest(&scenario(&motion, &[grid, "simulation.duration=20"]), &cache);
    // The same turn in a cross current: the water far away moves with the current, fixed in E.
    assert_far_water_at_rest(&scenario(there_and_back, &[grid, "simulation.duration=25", "environment.current=[0.0, 0.5, 0.0]"]), &cache);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_phased_turn_ends_where_the_steady_turn_does() {
    let cache = FlowCache::new();
    for propeller in ["flow.propeller=false", "flow.propeller=true"] {
        let phased = run_it(&scenario(PHASED_TURN, &[propeller, "simulation.duration=40"]), &cache);
        let steady = run_it(&scenario(STEADY_TURN, &[propeller, "simulation.duration=30"]), &cache);
        let d = (end_body(&phased) - end_body(&steady)).norm();
        assert!(d < 0.01 * L, "{propeller}: phased {} vs steady {}: {d:.4} m apart", end_body(&phased), end_body(&steady));
        // The turn moved the end to starboard of the centreline (the frozen flow left it there).
        assert!(end_body(&steady).y.abs() > 0.3, "{}", end_body(&steady));
    }
}

#[test]
fn a_phased_turn_in_a_cross_current_ends_where_the_turn_does_at_the_same_heading() {
    // In a current the state relative to the water turns with the heading; compared at the same
    // heading (the blend delays the phased turn by half its 2 s) the two runs meet.
    let cache = FlowCache::new();
    let current = "environment.current=[0.0, 0.5, 0.0]";
    let phased = run_it(&scenario(PHASED_TURN, &[current, "simulation.duration=40"]), &cache);
    let turn = run_it(&scenario(STEADY_TURN, &[current, "simulation.duration=29"]), &cache);
    let d = (end_body(&phased) - end_body(&turn)).norm();
    assert!(d < 0.01 * L, "phased {} vs turn {}: {d:.4} m apart", end_body(&phased), end_body(&turn));
}

#[test]
fn a_change_to_angle_of_attack_reproduces_the_steady_angle_of_attack_cable() {
    let cache = FlowCache::new();
    let phased = "type = \"phases\"\n[[vehicle.motion.phases]]\nduration = 10.0\ntype = \"straight\"\n[[vehicle.motion.phases]]\nduration = 20.0\ntype = \"angle-of-attack\"\nangle_of_attack_deg = 8.0";
    let steady = "type = \"angle-of-attack\"\nangle_of_attack_deg = 8.0";
    let a = run_it(&scenario(phased, &["simulation.duration=30"]), &cache);
    let b = run_it(&scenario(steady, &["simulation.duration=20"]), &cache);
    let d = (end_body(&a) - end_body(&b)).norm();
    assert!(d < 0.01 * L, "phased {} vs steady {}: {d:.4} m apart", end_body(&a), end_body(&b));
    assert_eq!(cache.builds(), 2, "one field for the straight run, one for the angle of attack, shared by both runs");
}
