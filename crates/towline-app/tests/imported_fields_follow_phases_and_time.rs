//! Imported fields over a manoeuvre (docs/theory.md, "The flow follows the vehicle's state"):
//! a phase may bring its own field, blended in with the kinematics' smoothstep; an OpenFOAM
//! case with several time folders is read as a time series, linear in time between them; and
//! the new keys refuse bad input naming the key.

mod support;

use std::path::{Path, PathBuf};
use towline_app::{AppError, Case, FlowCache, Scenario};
use towline_core::Vec3;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-app-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The fluid velocity in E at the body-frame point (−2, 0, 0.6) at time `t`.
fn fluid_at(case: &Case, t: f64) -> Vec3 {
    let p = case.motion.pose(t).to_inertial(&Vec3::new(-2.0, 0.0, 0.6));
    let mut out = [Vec3::zeros()];
    case.flow.velocities(t, &[p], &mut out);
    out[0]
}

fn scenario_at(dir: &Path, text: &str) -> Scenario {
    let file = dir.join("scenario.toml");
    std::fs::write(&file, text).unwrap();
    Scenario::from_file(&file.to_string_lossy(), &[]).unwrap()
}

const HEAD: &str = "[vehicle]\nmodel = \"suboff-aff8\"\nspeed = 4.0\n[simulation]\nduration = 20.0\nvtk = false\n";

#[test]
fn a_phase_brings_its_own_field_blended_in_with_the_kinematics_smoothstep() {
    let dir = scratch("phase-fields");
    // Both phases run straight at 4 m/s; each case holds the onset plus its own disturbance.
    support::write_case(&dir.join("a"), &[("0", Vec3::new(-4.0, 0.0, 0.0)), ("1", Vec3::new(-4.0, 0.0, 0.1))]);
    support::write_case(&dir.join("b"), &[("0", Vec3::new(-4.0, 0.0, 0.0)), ("1", Vec3::new(-4.0, 0.1, 0.0))]);
    let s = scenario_at(
        &dir,
        &format!("{HEAD}[vehicle.motion]\ntype = \"phases\"\nblend_time = 2.0\n[[vehicle.motion.phases]]\nduration = 10.0\n[[vehicle.motion.phases]]\nduration = 10.0\nflow = {{ case = \"b\" }}\n[flow]\nmodel = \"openfoam\"\ncase = \"a\"\n"),
    );
    let cache = FlowCache::new();
    let case = Case::build(&s, &cache).unwrap();
    assert_eq!(cache.loads(), 2);
    let close = |a: Vec3, b: Vec3| (a - b).norm() < 1e-9;
    // Phase 1: case a's disturbance; the water far away at rest.
    assert!(close(fluid_at(&case, 5.0), Vec3::new(0.0, 0.0, 0.1)), "{}", fluid_at(&case, 5.0));
    // Halfway through the 2 s blend S = 1/2; a quarter in, S(1/4) = 5/32.
    assert!(close(fluid_at(&case, 11.0), Vec3::new(0.0, 0.05, 0.05)), "{}", fluid_at(&case, 11.0));
    let s4 = 5.0 / 32.0;
    assert!(close(fluid_at(&case, 10.5), Vec3::new(0.0, 0.1 * s4, 0.1 * (1.0 - s4))), "{}", fluid_at(&case, 10.5));
    assert!(close(fluid_at(&case, 15.0), Vec3::new(0.0, 0.1, 0.0)), "{}", fluid_at(&case, 15.0));
}

#[test]
fn an_openfoam_time_series_is_linear_in_time_between_folders() {
    let dir = scratch("time-series");
    support::write_case(
        &dir.join("case"),
        &[
            ("0", Vec3::new(-4.0, 0.0, 0.0)),
            ("2", Vec3::new(-4.0, 0.0, 0.2)),
            ("4", Vec3::new(-4.0, 0.0, -0.2)),
            ("6", Vec3::new(-4.0, 0.0, 0.0)),
        ],
    );
    let s = scenario_at(
        &dir,
        &format!("{HEAD}[vehicle.motion]\ntype = \"straight\"\n[flow]\nmodel = \"openfoam\"\ncase = \"case\"\ntime = \"all\"\n"),
    );
    let cache = FlowCache::new();
    let case = Case::build(&s, &cache).unwrap();
    assert_eq!(cache.loads(), 3, "the folders 2, 4 and 6 (0 is the initial guess)");
    for (t, w) in [(0.0, 0.2), (2.0, 0.2), (3.0, 0.0), (3.5, -0.1), (4.0, -0.2), (5.0, -0.1), (6.0, 0.0), (9.0, 0.0)] {
        let u = fluid_at(&case, t);
        assert!((u - Vec3::new(0.0, 0.0, w)).norm() < 1e-9, "t = {t}: {u}");
    }
}

fn refused(dir: &Path, text: &str) -> String {
    let file = dir.join("bad.toml");
    std::fs::write(&file, text).unwrap();
    let e = Scenario::from_file(&file.to_string_lossy(), &[])
        .map_err(AppError::from)
        .and_then(|s| Case::build(&s, &FlowCache::new()).map(|_| ()))
        .unwrap_err();
    assert!(e.is_bad_input(), "{e}");
    e.to_string()
}

#[test]
fn phase_fields_and_time_series_refuse_bad_input_naming_the_key() {
    let dir = scratch("phase-bad");
    support::write_case(&dir.join("a"), &[("1", Vec3::new(-4.0, 0.0, 0.0))]);
    std::fs::write(dir.join("f.csv"), "x,y,z,u,v,w\n").unwrap();
    let phases = |flow: &str| {
        format!("{HEAD}[vehicle.motion]\ntype = \"phases\"\n[[vehicle.motion.phases]]\nduration = 10.0\n[[vehicle.motion.phases]]\nduration = 10.0\nflow = {flow}\n")
    };
    let m = refused(&dir, &(phases("{ case = \"a\" }") + "[flow]\nmodel = \"suboff\"\n"));
    assert!(m.contains("vehicle.motion.phases[1].flow.case") && m.contains("imported flow.model"), "{m}");
    let m = refused(&dir, &(phases("{ path = \"f.csv\" }") + "[flow]\nmodel = \"openfoam\"\ncase = \"a\"\n"));
    assert!(m.contains("vehicle.motion.phases[1].flow.path") && m.contains("case folder"), "{m}");
    let m = refused(&dir, &(phases("{ case = \"nowhere\" }") + "[flow]\nmodel = \"openfoam\"\ncase = \"a\"\n"));
    assert!(m.contains("vehicle.motion.phases[1].flow.case") && m.contains("no such folder"), "{m}");
    let m = refused(&dir, &(phases("{ case = \"a\", path = \"f.csv\" }") + "[flow]\nmodel = \"openfoam\"\ncase = \"a\"\n"));
    assert!(m.contains("either"), "{m}");
    let m = refused(&dir, &(phases("\"a\"") + "[flow]\nmodel = \"openfoam\"\ncase = \"a\"\n"));
    assert!(m.contains("vehicle.motion.phases[1].flow") && m.contains("must be a table"), "{m}");
    let m = refused(&dir, &(phases("{ case = \"a\" }") + "[flow]\nmodel = \"openfoam\"\ncase = \"a\"\ntime = \"all\"\n"));
    assert!(m.contains("flow.time") && m.contains("\"all\""), "{m}");
    let m = refused(&dir, &format!("{HEAD}[vehicle.motion]\ntype = \"phases\"\n[[vehicle.motion.phases]]\nduration = 10.0\ntype = \"angle-of-attack\"\nangle_of_attack_deg = 95.0\n"));
    assert!(m.contains("vehicle.motion") && m.contains("angle of attack"), "{m}");
}
