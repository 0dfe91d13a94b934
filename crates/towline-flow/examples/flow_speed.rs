//! Benchmark of the built-in SUBOFF flow model: the wall time to make one vehicle state's field
//! ready on rayon's threads, with where it goes, and the sampling rate afterwards on one core.
//! Run with `bash bench/flow_speed.sh` (release build).

use std::time::Instant;
use towline_core::Vec3;
use towline_flow::body_frame::BodyField;
use towline_flow::suboff_model::{SuboffFlow, SuboffFlowOptions};

fn main() {
    let straight = (Vec3::new(4.0, 0.0, 0.0), Vec3::zeros(), 0.0, "straight at 4 m/s with propeller");
    // The paper's hardest state: rudder 12° (docs/manoeuvring.md: r = 0.363 rad/s, drift 8°),
    // with sail and fin vortices and the hull's vortex pair.
    let b = 8.01f64.to_radians();
    let turn = (Vec3::new(4.0 * b.cos(), -4.0 * b.sin(), 0.0), Vec3::new(0.0, 0.0, 0.363), 12.0, "turning, rudder 12°, with propeller");
    for state in [straight, turn] {
        bench(state);
    }
}

fn bench((velocity, omega, rudder_deg, name): (Vec3, Vec3, f64, &str)) {
    let options = SuboffFlowOptions { rudder: f64::to_radians(rudder_deg), ..SuboffFlowOptions::default() };
    let t = Instant::now();
    let model = SuboffFlow::new(velocity, omega, &options).expect("the model builds");
    let build = t.elapsed().as_secs_f64();
    let b = model.build_timings();
    // Points along the paths cables take: over the hull top and in the near wake.
    let n: usize = 5_000_000;
    let points: Vec<Vec3> = (0..n)
        .map(|k| {
            let f = ((k * 7919) % n) as f64 / n as f64;
            Vec3::new(-1.3 - 6.0 * f, 0.05 * ((k % 17) as f64 / 17.0 - 0.5), 0.26 + 0.8 * f * f)
        })
        .collect();
    let t = Instant::now();
    let mut checksum = 0.0;
    for p in &points {
        checksum += model.relative_velocity(p).x;
    }
    let rate = n as f64 / t.elapsed().as_secs_f64();
    println!("SUBOFF AFF-8 {name}, grid spacing {} m:", options.grid_spacing);
    println!("  field ready in {build:.2} s (target: 3 s on this machine's cores)");
    println!(
        "    panel body {:.2} s (once per process), boundary layer {:.2} s, vortices and propeller {:.2} s, grid {:.2} s",
        b.panel_body, b.boundary_layer, b.vortices_and_propeller, b.grid
    );
    println!(
        "      of the grid: unit-motion potentials {:.2} s (once per process each), vortex grid {:.2} s; potential {:.2} s and corrections {:.2} s of CPU time",
        b.unit_potentials, b.vortex_grid, b.potential_cpu, b.corrections_cpu
    );
    println!("  sampling {:.1} million points per second (target: 10) [checksum {checksum:.3e}]", rate / 1e6);
}
