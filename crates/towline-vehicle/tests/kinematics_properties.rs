//! Properties of the vehicle kinematics (docs/theory.md, docs/kinematics.md; the paper's §2.1–2.2): rotations,
//! the Euler-rate relation, steady turns, phased manoeuvres and motion tables.

use towline_core::{Mat3, Vec3};
use towline_vehicle::kinematics::{euler, Motion, Phase, PhasedMotion, SteadyMotion, TableMotion, Turn};

/// The paper's tow point 6 region: a point on the hull top behind the sail, body frame, m.
const TOW_POINT: Vec3 = Vec3::new(-1.293, 0.0, 0.254);

fn angles() -> impl Iterator<Item = (f64, f64, f64)> {
    let steps = |lo: f64, hi: f64, n: usize| (0..n).map(move |i| lo + (hi - lo) * i as f64 / (n - 1) as f64);
    steps(-179.0, 179.0, 13)
        .flat_map(move |phi| steps(-89.0, 89.0, 11).flat_map(move |theta| steps(-179.0, 179.0, 13).map(move |psi| (phi, theta, psi))))
}

#[test]
fn rotations_are_orthonormal_and_euler_angles_round_trip() {
    for (phi, theta, psi) in angles() {
        let (phi, theta, psi) = (phi.to_radians(), theta.to_radians(), psi.to_radians());
        let r = euler::rotation(phi, theta, psi);
        let m = r.matrix();
        assert!((m.transpose() * m - Mat3::identity()).norm() < 1e-14);
        assert!((m.determinant() - 1.0).abs() < 1e-14);
        let (a, b, c) = euler::euler_angles(&r);
        assert!((a - phi).abs() < 1e-9 && (b - theta).abs() < 1e-9 && (c - psi).abs() < 1e-9, "{phi} {theta} {psi}");
    }
}

/// Integrating the Euler rates over a short interval turns R as dR/dt = R [ω_b]× (central
/// differences), at attitudes away from gimbal lock.
#[test]
fn euler_rate_relation_matches_finite_differences() {
    let h = 1e-6;
    let w = Vec3::new(-0.4, 0.25, 0.6);
    let skew = Mat3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0);
    for (phi, theta, psi) in angles().step_by(7) {
        let (phi, theta, psi) = (phi.to_radians(), (0.9 * theta).to_radians(), psi.to_radians());
        let rates = euler::euler_rates(phi, theta, psi, w);
        let at = |s: f64| euler::rotation(phi + s * rates.x, theta + s * rates.y, psi + s * rates.z).into_inner();
        let r_dot = (at(h) - at(-h)) / (2.0 * h);
        let expected = euler::rotation(phi, theta, psi).into_inner() * skew;
        assert!((r_dot - expected).norm() < 1e-6 * (1.0 + rates.norm()), "{phi} {theta} {psi}");
    }
}

/// A body point of a steady turn traces a circle of the analytic radius about the fixed centre,
/// and its velocity is V + ω × r (checked by central differences of its position).
fn check_tow_point_circle(turn: &Turn) {
    let centre = turn.centre().expect("a turn");
    let radius = turn.radius_of(&TOW_POINT);
    let h = 1e-4;
    for i in 0..200 {
        let t = i as f64 * 0.37;
        let pose = turn.pose(t);
        let p = pose.to_inertial(&TOW_POINT);
        assert!(((p - centre).xy().norm() - radius).abs() < 1e-9, "t = {t}");
        assert!((p.z - TOW_POINT.z).abs() < 1e-12);
        let fd = (turn.pose(t + h).to_inertial(&TOW_POINT) - turn.pose(t - h).to_inertial(&TOW_POINT)) / (2.0 * h);
        assert!((fd - pose.point_velocity(&TOW_POINT)).norm() < 1e-7, "t = {t}");
    }
}

#[test]
fn steady_turn_tow_point_traces_a_circle() {
    let turn = Turn::from_radius(4.0, 40.0, 5.0).unwrap();
    assert!((turn.radius() - 40.0).abs() < 1e-12);
    // Tow point radius from the geometry: body origin on a 40 m circle, drift 5°.
    let c = turn.centre().unwrap();
    let expected = (TOW_POINT - c).xy().norm();
    assert!((turn.radius_of(&TOW_POINT) - expected).abs() < 1e-12);
    check_tow_point_circle(&turn);
    check_tow_point_circle(&Turn::from_rudder(4.0, 8.0).unwrap());
    check_tow_point_circle(&Turn::new(4.0, -0.2, -3.0).unwrap());
}

fn straight_then_turn() -> (PhasedMotion, Turn) {
    let turn = Turn::from_rudder(4.0, 8.0).unwrap();
    let phases = vec![Phase::straight(10.0, 4.0), Phase::turn(60.0, &turn)];
    (PhasedMotion::new(phases, 60.0).unwrap(), turn)
}

#[test]
fn phases_straight_part_is_the_straight_motion() {
    let (m, _) = straight_then_turn();
    let straight = SteadyMotion::straight(4.0).unwrap();
    for i in 0..=1000 {
        let t = i as f64 * 0.01;
        let (a, b) = (m.pose(t), straight.pose(t));
        assert!((a.position - b.position).norm() < 1e-11, "t = {t}");
        assert!((a.velocity - b.velocity).norm() < 1e-11);
        assert!((a.rotation.matrix() - b.rotation.matrix()).norm() < 1e-14);
        assert!(a.angular_velocity.norm() < 1e-14);
    }
    assert!(!m.is_steady());
}

#[test]
fn phases_are_continuous_across_the_transition() {
    let (m, turn) = straight_then_turn();
    let eps = 1e-9;
    for t in [10.0, 12.0] {
        let (a, b) = (m.pose(t - eps), m.pose(t + eps));
        assert!((a.position - b.position).norm() < 1e-8);
        assert!((a.velocity - b.velocity).norm() < 1e-7);
        assert!((a.rotation.matrix() - b.rotation.matrix()).norm() < 1e-8);
        assert!((a.angular_velocity - b.angular_velocity).norm() < 1e-7);
    }
    // The velocity is the derivative of the position throughout, blend included.
    let h = 1e-4;
    for i in 0..400 {
        let t = 8.0 + i as f64 * 0.0173;
        let fd = (m.pose(t + h).position - m.pose(t - h).position) / (2.0 * h);
        assert!((fd - m.pose(t).velocity).norm() < 1e-6, "t = {t}");
    }
    // After the blend, the motion is the steady turn: constant yaw rate, speed and drift.
    let p = m.pose(40.0);
    assert!((p.angular_velocity - Vec3::new(0.0, 0.0, turn.yaw_rate())).norm() < 1e-9);
    let v_b = p.rotation.inverse() * p.velocity;
    assert!((v_b - turn.body_velocity()).norm() < 1e-9);
}

#[test]
fn pose_table_reproduces_its_rows() {
    let rows: [(f64, [f64; 3], [f64; 3]); 5] = [
        (0.0, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
        (1.0, [4.0, 0.1, -0.05], [1.0, 2.0, 3.0]),
        (2.5, [9.8, 0.6, -0.1], [-2.0, 4.0, 9.0]),
        (3.0, [11.7, 0.9, -0.2], [0.5, 5.0, 12.0]),
        (5.0, [19.0, 2.5, -0.2], [3.0, -1.0, 30.0]),
    ];
    let mut text = String::from("t,x,y,z,roll_deg,pitch_deg,yaw_deg\n");
    for (t, p, a) in &rows {
        text += &format!("{t},{},{},{},{},{},{}\n", p[0], p[1], p[2], a[0], a[1], a[2]);
    }
    let m = TableMotion::from_reader(text.as_bytes(), "poses.csv").unwrap();
    for (t, p, a) in &rows {
        let pose = m.pose(*t);
        assert!((pose.position - Vec3::from(*p)).norm() < 1e-12);
        let expected = euler::rotation(a[0].to_radians(), a[1].to_radians(), a[2].to_radians());
        assert!((pose.rotation.matrix() - expected.matrix()).norm() < 1e-12, "t = {t}");
    }
    // Velocity and angular velocity are the derivatives of the interpolated pose.
    let h = 1e-5;
    for i in 1..100 {
        let t = i as f64 * 0.0499;
        let (a, b, p) = (m.pose(t - h), m.pose(t + h), m.pose(t));
        assert!(((b.position - a.position) / (2.0 * h) - p.velocity).norm() < 1e-6);
        let r_dot = (b.rotation.into_inner() - a.rotation.into_inner()) / (2.0 * h);
        let w = p.angular_velocity;
        let skew = Mat3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0);
        assert!((r_dot - skew * p.rotation.into_inner()).norm() < 1e-6, "t = {t}");
    }
}

#[test]
fn velocity_table_at_constant_yaw_rate_is_the_closed_form_turn() {
    let (u, v, r_deg): (f64, f64, f64) = (4.0, -0.2, 6.0);
    let text = format!("t,u,v,w,p,q,r\n0,{u},{v},0,0,0,{r_deg}\n7.5,{u},{v},0,0,0,{r_deg}\n20,{u},{v},0,0,0,{r_deg}\n");
    let m = TableMotion::from_reader(text.as_bytes(), "velocities.csv").unwrap();
    let speed = (u * u + v * v).sqrt();
    let turn = Turn::new(speed, r_deg.to_radians(), (-v).atan2(u).to_degrees()).unwrap();
    for t in [0.0, 3.3, 10.0, 20.0] {
        let (a, b) = (m.pose(t), turn.pose(t));
        assert!((a.position - b.position).norm() < 1e-6, "t = {t}: {:e}", (a.position - b.position).norm());
        assert!((a.rotation.matrix() - b.rotation.matrix()).norm() < 1e-9);
        assert!((a.velocity - b.velocity).norm() < 1e-8);
        assert!((a.angular_velocity - b.angular_velocity).norm() < 1e-9);
    }
    // Past the table the rates hold: still the same turn.
    assert!((m.pose(25.0).position - turn.pose(25.0).position).norm() < 1e-6);
}

#[test]
fn every_motion_is_a_shareable_trait_object() {
    let (phased, turn) = straight_then_turn();
    let table = TableMotion::from_reader("t,u,v,w,p,q,r\n0,1,0,0,0,0,0\n1,1,0,0,0,0,0\n".as_bytes(), "t.csv").unwrap();
    let motions: Vec<Box<dyn Motion>> =
        vec![Box::new(SteadyMotion::angle_of_attack(4.0, 8.0, 0.0).unwrap()), Box::new(turn), Box::new(phased), Box::new(table)];
    for m in &motions {
        let p = m.pose(0.0);
        assert!(p.position.norm() < 1e-12);
    }
    assert!(motions[0].is_steady() && motions[1].is_steady() && !motions[2].is_steady() && !motions[3].is_steady());
}
