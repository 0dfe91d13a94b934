//! A run with a vehicle writes its cable in the body frame too (`cable_body.pvd`) and the
//! vehicle's surface (`vehicle.vtp`) for ParaView (docs/outputs.md): the body-frame frames hold
//! the positions final_shape.csv gives in the body frame, and the surface is a closed mesh of
//! the vehicle's size.

use std::collections::HashMap;
use std::process::Command;

/// The raw appended blocks of a VTK XML file (each a UInt32 byte count and the bytes).
fn blocks(bytes: &[u8]) -> Vec<Vec<u8>> {
    let mark = b"<AppendedData encoding=\"raw\">";
    let start = bytes.windows(mark.len()).position(|w| w == mark).expect("appended data") + mark.len();
    let mut at = start + bytes[start..].iter().position(|&b| b == b'_').expect("_") + 1;
    let mut out = Vec::new();
    while at + 4 <= bytes.len() && bytes[at] != b'\n' {
        let n = u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
        out.push(bytes[at + 4..at + 4 + n].to_vec());
        at += 4 + n;
    }
    out
}

fn f64s(b: &[u8]) -> Vec<f64> {
    b.chunks(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect()
}

fn i64s(b: &[u8]) -> Vec<i64> {
    b.chunks(8).map(|c| i64::from_le_bytes(c.try_into().unwrap())).collect()
}

#[test]
fn the_body_frame_series_holds_the_body_positions_and_the_vehicle_is_a_closed_surface() {
    let out = std::env::temp_dir().join(format!("towline-body-vtk-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let o = Command::new(env!("CARGO_BIN_EXE_towline"))
        .args(["run", "--quiet", "--out", out.to_str().unwrap(), "--set", "simulation.duration=2"])
        .output()
        .expect("towline runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (e, b) = (std::fs::read_to_string(out.join("cable.pvd")).unwrap(), std::fs::read_to_string(out.join("cable_body.pvd")).unwrap());
    let files: Vec<&str> = b.lines().filter_map(|l| l.split("file=\"").nth(1)).map(|r| r.trim_end_matches("\"/>")).collect();
    assert_eq!(files.len(), e.lines().filter(|l| l.contains("file=\"")).count());
    // The last body-frame frame against final_shape.csv's xb, yb, zb.
    let last = std::fs::read(out.join(files.last().unwrap())).unwrap();
    let points = f64s(&blocks(&last)[0]);
    let shape = std::fs::read_to_string(out.join("final_shape.csv")).unwrap();
    for (i, line) in shape.lines().skip(1).enumerate() {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        for c in 0..3 {
            assert!((points[3 * i + c] - v[5 + c]).abs() < 1e-9, "node {i}: {} against {}", points[3 * i + c], v[5 + c]);
        }
    }
    // The vehicle: every edge shared by two triangles, and the SUBOFF's 4.356 m length.
    let vtp = std::fs::read(out.join("vehicle.vtp")).unwrap();
    let bl = blocks(&vtp);
    let (verts, conn, offsets) = (f64s(&bl[0]), i64s(&bl[1]), i64s(&bl[2]));
    assert_eq!(offsets.len() * 3, conn.len());
    let mut edges: HashMap<(i64, i64), usize> = HashMap::new();
    for t in conn.chunks(3) {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    assert!(edges.values().all(|&n| n == 2), "the surface is not closed");
    let xs: Vec<f64> = verts.chunks(3).map(|p| p[0]).collect();
    let (lo, hi) = xs.iter().fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!((hi - lo - 4.356).abs() < 0.01 && hi.abs() < 1e-6, "x from {lo} to {hi}");
    std::fs::remove_dir_all(&out).unwrap();
}
