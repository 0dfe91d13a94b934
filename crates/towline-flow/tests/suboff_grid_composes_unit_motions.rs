//! The built-in model's grid composes a state's potential flow from unit-motion grids computed
//! once per process (docs/flow.md "Grid"): Σ motionᵢ · Uᵢ at each node, with the unit grids of
//! v, p and r filled on half the grid as odd fields and those of u, w and q as even ones. This
//! checks the composition against the model evaluated directly (its treecode for the state
//! itself) at grid nodes, where trilinear sampling returns the node's value, for states that
//! use every parity: drift with yaw rate, pitch with angle of attack, and roll. The vortices are
//! left out (their coarser grid is interpolated at fine nodes), so what differs is the
//! composition alone.

use towline_core::Vec3;
use towline_flow::body_frame::BodyField;
use towline_flow::suboff_model::{SuboffFlow, SuboffFlowOptions};

/// Nodes of the fine part of the 3 cm grid (x from the stern's 1.5 m of wake forward, |y| and z
/// within 0.35 m and 0.55 m of the axis) outside the hull, over the hull and beside it and in
/// the wake, away from the stern fins (x from −3.5 to −4.6 m), where the panel triangulation
/// alone breaks the mirror symmetry by up to 0.1 U.
fn fine_nodes(port: bool) -> Vec<Vec3> {
    let h = 0.03;
    let x0 = -4.356 - 1.5;
    let mut out = Vec::new();
    for k in 0..60 {
        let i = (k * 37) % 190;
        let x = x0 + h * i as f64;
        if (-4.6..=-3.5).contains(&x) || x > -0.3 {
            continue;
        }
        for (j, m) in [(4usize, 9usize), (8, 12), (11, 17)] {
            let y = h * j as f64 * if port { 1.0 } else { -1.0 };
            let z = -0.35 + h * m as f64 + 0.3;
            let p = Vec3::new(x, y, z);
            if (p.y * p.y + p.z * p.z).sqrt() > 0.3 {
                out.push(p);
            }
        }
    }
    out
}

#[test]
fn grid_nodes_hold_the_directly_evaluated_potential_of_every_motion() {
    let options = SuboffFlowOptions { lifting_surfaces: false, crossflow_vortices: None, propeller: None, ..Default::default() };
    let direct_options = SuboffFlowOptions { grid_spacing: 0.0, ..options };
    let states = [
        ("drift and yaw", Vec3::new(3.98, 0.35, 0.0), Vec3::new(0.0, 0.0, 0.2)),
        ("pitch and angle of attack", Vec3::new(3.98, 0.0, -0.35), Vec3::new(0.0, 0.1, 0.0)),
        ("roll", Vec3::new(4.0, 0.0, 0.0), Vec3::new(0.3, 0.0, 0.0)),
    ];
    for (name, v, w) in states {
        let gridded = SuboffFlow::new(v, w, &options).expect("model");
        let direct = SuboffFlow::new(v, w, &direct_options).expect("model");
        let speed = v.norm();
        let worst = |port: bool| {
            fine_nodes(port).iter().map(|p| (gridded.relative_velocity(p) - direct.direct(p)).norm() / speed).fold(0.0, f64::max)
        };
        let (port, starboard) = (worst(true), worst(false));
        println!("{name}: grid against direct at nodes, largest {port:.1e} U on the computed side, {starboard:.1e} U on the mirrored side");
        // The computed half: the same numbers up to the grid's f32 storage.
        assert!(port < 1e-5, "{name}: composed potential differs from the direct one by {port:.2e} U");
        // The mirrored half: also the panel mesh's own asymmetry (0.5% U at most away from the
        // fins, tests/suboff_mirror_symmetric_states.rs); a wrong parity would give O(1).
        assert!(starboard < 3e-3, "{name}: mirrored side differs from the direct model by {starboard:.2e} U");
    }
}
