//! `cp` of `flow sample` with the built-in model is the static pressure (docs/flow.md
//! "Pressure"): 2 mm off the wall, inside the boundary layer, it is the wall's pressure, which
//! the wind tunnel measured at the HU, HS, HP and HL taps of AFF-8
//! (`refdata/suboff_aff8_surface_cp.csv`; Cp referred, as in the experiment, to x/L = 0.875,
//! r/Rmax = 2.7). Before, it was 1 − |u|²/U² of the slowed flow there: +0.96 above the HU taps
//! where −0.11 was measured.

use towline_app::flow_query::RelativeFlow;
use towline_app::{load_scenario, FlowCache};
use towline_core::Vec3;
use towline_vehicle::geometry::suboff::hull;

#[test]
fn cp_two_millimetres_off_the_wall_matches_the_taps_on_all_four_meridians() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/refdata/suboff_aff8_surface_cp.csv")).unwrap();
    // The wind tunnel ran without a propeller.
    let s = load_scenario(None, &["flow.propeller=false".to_string()]).unwrap();
    let flow = RelativeFlow::of(&s, &FlowCache::new()).unwrap();
    let l = hull::LENGTH;
    let reference = flow.sample(&Vec3::new(-0.875 * l, 0.0, 2.7 * hull::R_MAX)).cp;
    let mut checked = 0;
    for meridian in ["HU", "HS", "HP", "HL"] {
        let mut diffs = Vec::new();
        for line in text.lines().filter(|l| !l.starts_with('#')) {
            let f: Vec<&str> = line.split(',').collect();
            if f.len() != 4 || !f[1].starts_with(meridian) {
                continue;
            }
            let (xl, measured): (f64, f64) = (f[2].parse().unwrap(), f[3].parse().unwrap());
            if !(0.3..=0.85).contains(&xl) {
                continue;
            }
            let s = xl * l;
            let r = hull::radius(s) + 0.002;
            // Top, starboard (−y), port (+y) and bottom of the hull, 2 mm out.
            let p = match meridian {
                "HU" => Vec3::new(-s, 0.0, r),
                "HS" => Vec3::new(-s, -r, 0.0),
                "HP" => Vec3::new(-s, r, 0.0),
                _ => Vec3::new(-s, 0.0, -r),
            };
            let q = flow.sample(&p);
            assert!(!q.inside, "{meridian} at x/L {xl}: 2 mm off the wall is inside");
            let model = (q.cp - reference) / (1.0 - reference);
            println!("{meridian} x/L {xl:.3}: measured {measured:+.3}, model {model:+.3}");
            assert!((model - measured).abs() < 0.05, "{meridian} at x/L {xl}: {model:+.3} against {measured:+.3}");
            diffs.push(model - measured);
        }
        let rms = (diffs.iter().map(|d| d * d).sum::<f64>() / diffs.len().max(1) as f64).sqrt();
        println!("{meridian}: RMS {rms:.3} over {} taps", diffs.len());
        assert!(!diffs.is_empty() && rms < 0.04, "{meridian}: RMS {rms}");
        checked += diffs.len();
    }
    assert!(checked >= 20, "{checked} taps");
}
