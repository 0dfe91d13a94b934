//! The flow cache: a sweep over the paper's twelve tow points with an imported OpenFOAM field
//! reads the case once, and every run sees the same field.

mod support;

use towline_app::sweep::{paper_points, run_sweep, sweep_scenarios};
use towline_app::FlowCache;
use towline_core::Vec3;

#[test]
fn a_sweep_over_twelve_tow_points_reads_the_openfoam_case_once() {
    let dir = std::env::temp_dir().join(format!("towline-app-sweep-case-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    support::write_case(&dir, &[("0", Vec3::new(-4.0, 0.0, 0.0)), ("100", Vec3::new(-4.0, 0.0, 0.0))]);
    let set: Vec<String> = [
        "vehicle.model=suboff-aff8",
        "vehicle.speed=4.0",
        "flow.model=openfoam",
        &format!("flow.case={}", dir.display()),
        "simulation.duration=0.5",
        "simulation.vtk=false",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let scenarios = sweep_scenarios(None, &set, &paper_points()).unwrap();
    let cache = FlowCache::new();
    let mut seen = 0;
    let runs = run_sweep(scenarios, &cache, &mut |_| seen += 1).unwrap();
    assert_eq!((runs.len(), seen), (12, 12));
    assert_eq!(cache.loads(), 1, "the case was read {} times", cache.loads());
    assert_eq!(cache.builds(), 0);
    for r in &runs {
        assert!(r.outcome.error.is_none(), "{}: {:?}", r.label, r.outcome.error);
        // The field is the free stream: the buoyant cable streams aft and slightly up.
        assert!(r.outcome.summary.cable_angle_deg < 5.0, "{}: {}", r.label, r.outcome.summary.cable_angle_deg);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
