//! `towline flow lines` end to end: the lines behind the sail (docs/flow.md "Lines behind the
//! sail"), checked where the answer is known exactly (a uniform stream has no vorticity and
//! flows at the stream's speed; straight running is mirror-symmetric on the centreplane) and
//! where the physics requires it (the hull's boundary layer carries vorticity that the flow above
//! the sail does not; the sail's wake recovers downstream).

use std::process::Command;

fn scenario(name: &str) -> String {
    format!("{}/../../scenarios/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Runs `flow lines` into a scratch CSV and returns its rows as numbers.
fn lines(tag: &str, scenario: &str, extra: &[&str]) -> (Vec<Vec<f64>>, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("towline-flow-lines-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("lines.csv");
    let mut args = vec!["flow", "lines", scenario, "--out", csv.to_str().unwrap()];
    args.extend_from_slice(extra);
    let o = Command::new(env!("CARGO_BIN_EXE_towline")).args(&args).output().expect("towline runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut it = text.lines();
    assert_eq!(it.next(), Some("line,height,x,y,z,u,v,w,vorticity_x,vorticity_y,vorticity_z,vorticity"));
    (it.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect(), dir)
}

#[test]
fn a_uniform_stream_has_no_vorticity_along_the_lines() {
    let (rows, dir) = lines("uniform", &scenario("paper-table1-6m-uniform.toml"), &["--points", "21"]);
    assert_eq!(rows.len(), 6 * 21);
    for r in &rows {
        assert!(r[11].abs() < 1e-9, "vorticity {} in a uniform stream", r[11]);
        assert!((r[5] + 4.0).abs() < 1e-9 && r[6].abs() < 1e-9 && r[7].abs() < 1e-9, "velocity {:?}", &r[5..8]);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn behind_the_sail_the_centreplane_flow_is_symmetric_and_its_layers_carry_the_vorticity() {
    let plot_dir = std::env::temp_dir().join(format!("towline-flow-lines-plot-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&plot_dir);
    std::fs::create_dir_all(&plot_dir).unwrap();
    let plot = plot_dir.join("lines.svg");
    // 2 cm above the hull top (inside the hull's boundary layer, 3–5 cm thick here), 10 cm
    // (inside the sail's 0.206 m span) and 30 cm (10 cm above the sail's top).
    let (rows, dir) = lines("sail", &scenario("default.toml"), &["--heights", "0.02,0.10,0.30", "--plot", plot.to_str().unwrap()]);
    let x0 = rows[0][2];
    let on = |line: f64| rows.iter().filter(move |r| r[0] == line);
    // Straight running is mirror-symmetric: on the centreplane the lateral velocity and the
    // vorticity's x and z components vanish.
    for r in &rows {
        assert!(r[6].abs() < 1e-9 && r[8].abs() < 1e-6 && r[10].abs() < 1e-6, "not symmetric at x = {}, z = {}: {:?}", r[2], r[4], r);
    }
    // The hull's boundary layer shears the flow: 2 cm off the hull top, beneath the sail's
    // wake, its profile's du/dn is several 1/s (OpenFOAM at 995k cells: 4.2 1/s; at 3 cm, where
    // the sail's and the junction's wake fill the layer, 1.9), far above the vorticity 10 cm
    // above the sail, beyond the sail's own edges (more than 0.3 m aft).
    let mean = |line: f64, f: &dyn Fn(&Vec<f64>) -> f64| {
        let v: Vec<f64> = on(line).filter(|r| x0 - r[2] > 0.3).map(f).collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let (in_layer, above) = (mean(0.0, &|r| r[11]), mean(2.0, &|r| r[11]));
    println!("mean vorticity beyond 0.3 m aft: {in_layer:.2} 1/s at 2 cm, {above:.2} 1/s at 30 cm above the hull top");
    assert!(in_layer > 3.0 && in_layer > 100.0 * above, "layer {in_layer} 1/s against {above} 1/s above the sail");
    // The sail's wake recovers downstream: at 1.5 m aft the stream inside the span is faster
    // than 0.1 m aft, and above the sail it is the free stream within 5%.
    let speed = |r: &Vec<f64>| (r[5] * r[5] + r[6] * r[6] + r[7] * r[7]).sqrt() / 4.0;
    let at =
        |line: f64, aft: f64| on(line).min_by(|a, b| ((x0 - a[2]) - aft).abs().total_cmp(&((x0 - b[2]) - aft).abs())).map(speed).unwrap();
    assert!(at(1.0, 1.5) > at(1.0, 0.1), "wake at 0.1 m {} U, at 1.5 m {} U", at(1.0, 0.1), at(1.0, 1.5));
    assert!((at(2.0, 1.0) - 1.0).abs() < 0.05, "above the sail {} U", at(2.0, 1.0));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.starts_with("<!-- towline flow lines plot -->") && svg.contains("<polyline") && svg.contains("vorticity magnitude"));
    std::fs::remove_dir_all(dir).unwrap();
    std::fs::remove_dir_all(plot_dir).unwrap();
}

#[test]
fn the_lines_do_not_depend_on_the_number_of_threads() {
    let (many, d1) = lines("threads-default", &scenario("default.toml"), &["--heights", "0.05,0.2", "--points", "41"]);
    let (one, d2) = lines("threads-one", &scenario("default.toml"), &["--heights", "0.05,0.2", "--points", "41", "--threads", "1"]);
    assert_eq!(many.len(), one.len());
    for (a, b) in many.iter().zip(&one) {
        for (x, y) in a.iter().zip(b) {
            // The LU's parallel blocking may round differently; the field is otherwise the same.
            assert!((x - y).abs() <= 1e-6 * (1.0 + x.abs()), "{a:?} against {b:?}");
        }
    }
    std::fs::remove_dir_all(d1).unwrap();
    std::fs::remove_dir_all(d2).unwrap();
}
