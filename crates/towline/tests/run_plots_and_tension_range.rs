//! A run's plots and tension statistics (docs/outputs.md): `timeseries.svg`, `tension_range.svg`
//! and summary.json `tension`, checked against the run's own tables, which are written by other
//! code: the statistics against timeseries.csv's tow tension and the range against the
//! final tension in final_shape.csv.

use std::process::Command;

#[test]
fn a_transient_run_writes_its_plots_and_tension_statistics_that_agree_with_its_tables() {
    let out = std::env::temp_dir().join(format!("towline-run-plots-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let scenario = format!("{}/../../scenarios/paper-table1-6m-uniform.toml", env!("CARGO_MANIFEST_DIR"));
    // Released straight and unstretched: the tension rises from zero and settles, so the range
    // over the run is wide.
    let o = Command::new(env!("CARGO_BIN_EXE_towline"))
        .args([
            "run",
            &scenario,
            "--quiet",
            "--out",
            out.to_str().unwrap(),
            "--set",
            "initial.shape=\"straight\"",
            "--set",
            "simulation.duration=8",
        ])
        .output()
        .expect("towline runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for (file, words) in [
        ("timeseries.svg", ["time histories", "tow_tension", "energy_residual"]),
        ("tension_range.svg", ["tension along the cable", "greatest", "least"]),
    ] {
        let svg = std::fs::read_to_string(out.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(svg.contains("<svg") && svg.contains("<polyline"), "{file} draws no lines");
        for w in words {
            assert!(svg.contains(w), "{file} lacks {w:?}");
        }
    }
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let t = &s["tension"];
    let get = |k: &str| t[k].as_f64().unwrap_or_else(|| panic!("summary.json tension.{k}: {t}"));
    // The tow tension column of timeseries.csv, written from the run's rows.
    let ts = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = ts.lines();
    let col = lines.next().unwrap().split(',').position(|h| h == "tow_tension").unwrap();
    let tow: Vec<f64> = lines.map(|l| l.split(',').nth(col).unwrap().parse().unwrap()).collect();
    let (lo, hi) = tow.iter().fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    let mean = tow.iter().sum::<f64>() / tow.len() as f64;
    assert!((get("tow_min") - lo).abs() < 1e-9 * hi && (get("tow_max") - hi).abs() < 1e-9 * hi, "{t} against {lo}..{hi}");
    assert!((get("tow_mean") - mean).abs() < 1e-9 * hi, "{t} against a mean of {mean}");
    assert!(hi > 1.5 * lo.max(1e-9), "the released cable's tension must vary over the run: {lo}..{hi}");
    // The final shape's tensions lie within the range's extremes, and its highest is at most
    // the run's greatest.
    let shape = std::fs::read_to_string(out.join("final_shape.csv")).unwrap();
    let final_max = shape.lines().skip(1).map(|l| l.rsplit(',').next().unwrap().parse::<f64>().unwrap()).fold(f64::MIN, f64::max);
    assert!(final_max <= get("cable_max") + 1e-9, "final tension {final_max} above the run's greatest {}", get("cable_max"));
    assert!(get("cable_max") >= hi - 1e-9 && get("cable_max_time") >= 0.0 && get("cable_max_time") <= 8.0 + 1e-9);
    std::fs::remove_dir_all(&out).unwrap();
}
