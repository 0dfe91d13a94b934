//! SUBOFF AFF-1 (bare hull) against the DTMB tow tank and the AFF wind tunnel:
//!
//! - resistance at every speed of Liu & Huang (1998) Table 14 (`refdata/`), from the ring-source
//!   potential flow, the Thwaites/Head/Ludwieg–Tillmann boundary layer tripped at x = 0.2159 m,
//!   the friction up to the aft perpendicular and the form drag k × friction with the form
//!   factor of the project's own RANS (`AFF1_FORM_FACTOR`; no tank value enters it); fresh water
//!   at 15 °C (ITTC), the basin's temperature not being recorded in the transcription;
//! - the boundary layer at x/L = 0.904 and the surface records of Table 13 (wind tunnel,
//!   Re_L = 1.2e7), normalised like the experiment by U_ref, p_ref at x/L = 0.875, r/R = 2.7.
//!
//! Issues 4 and 13 ask for the resistance within 10 % at every speed; asserted. The thin-layer
//! Squire–Young total at the aft perpendicular (printed, column SY@AP) was 3.5–11.5 % low: its
//! form drag is less than half the RANS's (no viscous–inviscid interaction over the thick
//! stern layer). What remains: the measured total-to-ITTC-friction ratio rises from 1.08 at
//! 3.05 m/s to about 1.15 above 5 m/s, which a smooth hull's form factor does not follow
//! (trip-wire parasitic drag, which scales with U², and the strut set-up are not modelled), and
//! Head's method with Ludwieg–Tillmann friction runs 1–5 % below Schultz-Grunow on a flat plate
//! (`boundary_layer_integral.rs`).

use towline_flow::boundary_layer::{
    resistance, squire_young_drag, Aff1, BoundaryLayer, BoundaryLayerConfig, ClosureRule, Transition, Water,
};
use towline_vehicle::geometry::suboff::hull;

fn refdata(name: &str) -> String {
    let path = format!("{}/../../data/refdata/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Splits one CSV line, honouring double quotes.
fn split_csv(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// Data rows (skipping '#' comments and the header) as maps from column name to text.
fn rows(text: &str) -> Vec<std::collections::HashMap<String, String>> {
    let mut lines = text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let header = split_csv(lines.next().expect("header"));
    lines.map(|l| header.iter().cloned().zip(split_csv(l)).collect()).collect()
}

fn num(row: &std::collections::HashMap<String, String>, key: &str) -> f64 {
    row[key].trim().parse().unwrap_or_else(|_| panic!("{key} = {:?}", row[key]))
}

#[test]
fn aff1_resistance_against_the_tow_tank() {
    let model = Aff1::new(240).unwrap();
    let table = rows(&refdata("suboff_resistance_liu_huang_1998_table14.csv"));
    let data: Vec<(f64, f64)> =
        table.iter().filter(|r| r["config"].trim() == "1").map(|r| (num(r, "speed_mps"), num(r, "resistance_N"))).collect();
    assert_eq!(data.len(), 6, "six AFF-1 speeds in Table 14");
    let water = Water::FRESH_15C;
    println!(
        "AFF-1 resistance, fresh water 15 °C (ρ = {} kg/m³, ν = {:.4e} m²/s); friction to the aft perpendicular, form factor from RANS",
        water.density, water.kinematic_viscosity
    );
    println!(
        "{:>8} {:>10} {:>10} {:>8} {:>10} {:>10} {:>9} {:>9} {:>12} {:>10} {:>10} {:>10}",
        "U m/s",
        "Re_L",
        "meas N",
        "model N",
        "error %",
        "friction",
        "pressure",
        "C_T model",
        "C_T meas",
        "20°C err %",
        "SY@AP %",
        "SY@sep %"
    );
    let mut misses = Vec::new();
    let mut worst: f64 = 0.0;
    let mut ct_model = Vec::new();
    for &(u, measured) in &data {
        let (r, bl) = model.resistance(u, water).unwrap();
        let err = 100.0 * (r.total / measured - 1.0);
        let (r20, _) = model.resistance(u, Water::FRESH_20C).unwrap();
        let at_sep = resistance(&model.edge, &bl, ClosureRule::LastStation).unwrap();
        let ct_meas = measured / (0.5 * water.density * u * u * r.wetted_area);
        println!(
            "{u:>8.4} {:>10.3e} {measured:>10.1} {:>8.1} {err:>+10.1} {:>10.1} {:>9.1} {:>9.3e} {:>12.3e} {:>+10.1} {:>+10.1} {:>+10.1}",
            u * hull::LENGTH / water.kinematic_viscosity,
            r.total,
            r.friction,
            r.pressure,
            r.ct,
            ct_meas,
            100.0 * (r20.total / measured - 1.0),
            100.0 * (r.squire_young / measured - 1.0),
            100.0 * (at_sep.total / measured - 1.0),
        );
        if err.abs() > 10.0 {
            misses.push(u);
        }
        worst = worst.max(err.abs());
        ct_model.push(r.ct);
        assert!(r.friction > 0.0 && r.pressure > 0.0 && r.pressure < 0.2 * r.total);
        let sep = r.separation.expect("the layer separates at the tail");
        assert!(sep.x > 0.99 * hull::LENGTH, "separation at x/L = {}", sep.x / hull::LENGTH);
    }
    let (_, bl) = model.resistance(data[0].0, water).unwrap();
    let sep = bl.separation().unwrap();
    println!(
        "separation (H = {:.1}) at x/L = {:.4}, r = {:.4} m ({:?}); closure at the aft perpendicular x/L = {:.4}",
        sep.h,
        sep.x / hull::LENGTH,
        sep.r,
        sep.cause,
        hull::AFT_PERPENDICULAR / hull::LENGTH
    );
    // Squire–Young along the end of the pressure recovery (the closure's insensitivity).
    let u = data[0].0;
    let mut line = String::from("Squire–Young drag along the stern at 3.05 m/s, N:");
    for xl in [0.90, 0.93, 0.95, 0.97, 0.978, 0.99] {
        let st = bl.state_at(model.edge.arc_length_at_x(xl * hull::LENGTH).unwrap()).unwrap();
        line += &format!("  x/L {xl}: {:.1}", squire_young_drag(&st, u, water.density));
    }
    println!("{line}");
    if misses.is_empty() {
        println!("issue 4 requirement (±10 % at every speed): met");
    } else {
        println!("issue 4 requirement (±10 % at every speed): NOT met at {misses:?} m/s; worst {worst:.1} %");
    }
    // Within 10% at every speed (issue 13), with the form drag from the project's RANS
    // (AFF1_FORM_FACTOR; no tank value enters it). The thin-layer Squire–Young total alone
    // (column SY@AP) was 3.5–11.5% low.
    assert!(worst < 10.0, "worst error {worst:.1} % at {misses:?} m/s");
    // C_T falls with Reynolds number, as measured.
    assert!(ct_model.windows(2).all(|w| w[1] < w[0]));
}

#[test]
fn aff1_boundary_layer_at_x_over_l_0904_against_table_13() {
    let model = Aff1::new(240).unwrap();
    let l = hull::LENGTH;
    // Wind tunnel Re_L = 1.2e7, here with U∞ = 1 m/s and ρ = 1 kg/m³ (only ratios are compared).
    let cfg = BoundaryLayerConfig::new(1.0, l / 1.2e7, 1.0, Transition::Axial(0.2159));
    let bl = BoundaryLayer::solve(&model.edge, &cfg).unwrap();
    let uref_v = model.flow.velocity(0.875 * l, 2.7 * hull::R_MAX);
    let uref = uref_v[0].hypot(uref_v[1]);
    println!("U_ref/U∞ = {uref:.4} (potential flow at x/L = 0.875, r/R = 2.7)");

    // Velocity records at x/L = 0.904 (13a: r/R = 0.46 at five angles; 13b: a radial traverse at 45°).
    let xs = 0.904 * l;
    let s = model.edge.arc_length_at_x(xs).unwrap();
    let st = bl.state_at(s).unwrap();
    let rw = hull::radius(xs);
    let cos_a = model.edge.cos_wall_angle(s);
    let p = st.profile.unwrap();
    println!(
        "model at x/L = 0.904: r_w/R = {:.4}, U_e/U_ref = {:.4}, δ = {:.4} m ({:.3} R), δ* = {:.4} m, θ = {:.4} m, H = {:.3}, C_f(U_e) = {:.3e}",
        rw / hull::R_MAX,
        st.ue / uref,
        st.delta,
        st.delta / hull::R_MAX,
        st.delta_star,
        st.theta,
        st.h,
        st.cf
    );
    println!("{:>8} {:>8} {:>9} {:>12} {:>12} {:>8}", "r/R", "angle", "n m", "meas |V|", "model u", "diff");
    let mut worst: f64 = 0.0;
    for row in rows(&refdata("suboff_aff1_liu_huang_1998_table13_sample_velocity.csv")) {
        let r = num(&row, "r_over_R") * hull::R_MAX;
        let meas = num(&row, "Vx").hypot(num(&row, "Vr"));
        let n = (r - rw) * cos_a;
        let u = p.velocity(n) / uref;
        println!("{:>8.4} {:>8.1} {:>9.4} {:>12.4} {:>12.4} {:>+8.3}", r / hull::R_MAX, num(&row, "theta_deg"), n, meas, u, u - meas);
        worst = worst.max((u - meas).abs());
    }
    // Tolerance 0.15 U_ref: the thin-layer integral method gives too full a profile this far aft
    // (H ≈ 1.5 against a measured layer closer to separation, H ≈ 2, with C_f about half ours).
    assert!(worst < 0.15, "velocity within the layer off by {worst:.3} U_ref");

    // Surface records: 13e skin friction τ_w/(½ρU_ref²) and 13d C_p = (p − p_ref)/(½ρU_ref²).
    println!("{:>8} {:>9} {:>12} {:>12} {:>8}", "tap", "x/L", "measured", "model", "ratio");
    for row in rows(&refdata("suboff_aff1_liu_huang_1998_table13_sample_surface.csv")) {
        let tap = row["tap"].trim().to_string();
        let xl = num(&row, "x_over_L");
        let meas = num(&row, "value");
        let s = model.edge.arc_length_at_x(xl * l).unwrap();
        if tap.starts_with("HP") {
            let st = bl.state_at(s).unwrap();
            let cf = st.cf * (st.ue / uref).powi(2);
            println!("{tap:>8} {xl:>9.5} {meas:>12.4e} {cf:>12.4e} {:>8.2}", cf / meas);
            // Forward of the stern (x/L ≤ 0.78) within 15 %; at x/L = 0.904 the measured
            // friction is 0.57e-3 and the model's about 1.8 times that (see above): bounded at 2.5.
            if xl < 0.8 {
                assert!((cf / meas - 1.0).abs() < 0.15, "{tap}: {cf:.3e} vs {meas:.3e}");
            } else {
                assert!(cf / meas > 0.5 && cf / meas < 2.5, "{tap}: {cf:.3e} vs {meas:.3e}");
            }
        } else {
            let ue = model.edge.ue(s);
            let cp = 1.0 - (ue / uref).powi(2);
            println!("{tap:>8} {xl:>9.5} {meas:>12.4} {cp:>12.4} {:>+8.3}", cp - meas);
            // Forebody: potential flow sits below the measurements (issue 4 notes about 0.06).
            assert!((cp - meas).abs() < 0.1, "{tap}: C_p {cp:.3} vs {meas:.3}");
        }
    }
    // 13c static pressure inside the layer at x/L = 0.904, r/R = 0.60: C_p = 0.124 (0°).
    let v = model.flow.velocity(xs, 0.6 * hull::R_MAX);
    let cp = 1.0 - (v[0] * v[0] + v[1] * v[1]) / (uref * uref);
    println!("static C_p at x/L = 0.904, r/R = 0.60: measured 0.124, potential flow {cp:.3} (no displacement effect)");
    assert!((cp - 0.124).abs() < 0.08);
}
