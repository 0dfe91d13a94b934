//! Beyond a panel's edge — past the fins' tips, above the rudder's trailing edge, behind the
//! sail — the treecode field with its near-wall treatment is the panel sum itself (docs/flow.md
//! item 1). The near-wall treatment interpolates along the nearest patch's normal from the
//! surface velocity; past an edge that normal misses the point, and before the points here took
//! the edge's surface velocity: up to 0.37 U off 3–7 cm beyond the fins' tips, 0.12 U slow with
//! a 0.17 U downwash (and a lateral velocity on the centreplane of a symmetric flow) 15 cm
//! above the rudder's trailing edge.

use towline_core::Vec3;
use towline_flow::suboff_model::{SuboffFlow, SuboffFlowOptions};

#[test]
fn beyond_the_fins_and_the_rudder_the_field_is_the_panel_sum() {
    let options = SuboffFlowOptions { propeller: None, grid_spacing: 0.0, ..SuboffFlowOptions::default() };
    let model = SuboffFlow::new(Vec3::new(4.0, 0.0, 0.0), Vec3::zeros(), &options).expect("the model builds");
    let potential = model.potential();
    let l = 4.356;
    let points = [
        // Above the rudder's trailing edge (x/L 0.920), 0.05–0.15 m above its tip (r = 0.254 m).
        Vec3::new(-0.920 * l, 0.0, 0.30),
        Vec3::new(-0.920 * l, 0.0, 0.40),
        Vec3::new(-0.925 * l, 0.0, 0.30),
        Vec3::new(-0.930 * l, 0.0, 0.40),
        // Beyond the starboard and lower fins' tips.
        Vec3::new(-3.961, 0.256, -0.078),
        Vec3::new(-3.961, 0.256, -0.061),
        Vec3::new(-3.929, -0.256, 0.058),
    ];
    for p in points {
        let fast = potential.velocity_fast(p);
        let raw = potential.velocity_raw(p);
        let e = (fast - raw).norm() / 4.0;
        println!("{p:?}: treecode {:.3?} U, panel sum {:.3?} U", fast / 4.0, raw / 4.0);
        assert!(e < 0.02, "at {p:?} the field differs from the panel sum by {e} U");
    }
    // On the centreplane of the symmetric state the lateral velocity vanishes.
    for p in &points[..4] {
        assert!(potential.velocity_fast(*p).y.abs() < 1e-3 * 4.0, "lateral velocity on the centreplane at {p:?}");
    }
}
