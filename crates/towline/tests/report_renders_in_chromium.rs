//! `towline report` pages render in a real browser: a small study and a run, each reported,
//! opened in headless Chromium (Debian's `chromium`), screenshotted, and the plots found on
//! the screen by their colours — the region map's regime dots, the vehicle's silhouette, the
//! plotted lines. The pages are self-contained: no scripts, no external files.
//!
//! Needs `chromium`; where it is missing the test is compiled as ignored (build.rs), and CI
//! (TOWLINE_REQUIRE_CHROMIUM=1) refuses to build without it.

use std::path::{Path, PathBuf};
use std::process::Command;

fn towline(args: &[&str]) -> std::process::Output {
    let o = Command::new(env!("CARGO_BIN_EXE_towline")).args(args).output().expect("towline runs");
    assert!(o.status.success(), "towline {args:?}: {}", String::from_utf8_lossy(&o.stderr));
    o
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("towline-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A screenshot of `page` (width × height CSS pixels) as RGB pixels.
fn screenshot(page: &Path, width: u32, height: u32) -> (u32, u32, Vec<[u8; 3]>) {
    let png = page.with_extension("png");
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let o = Command::new("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            &format!("--window-size={width},{height}"),
            &format!("--screenshot={}", png.display()),
            &url,
        ])
        .output()
        .expect("chromium runs");
    assert!(png.exists(), "no screenshot: {}", String::from_utf8_lossy(&o.stderr));
    let decoder = png::Decoder::new(std::fs::File::open(&png).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let step = info.color_type.samples();
    let pixels = buf[..info.buffer_size()].chunks(step).map(|c| [c[0], c[1], c[2]]).collect();
    (info.width, info.height, pixels)
}

fn near(p: &[u8; 3], c: [u8; 3]) -> bool {
    p.iter().zip(c).all(|(a, b)| (*a as i32 - b as i32).abs() <= 12)
}

fn self_contained(html: &str) {
    for bad in ["<script", "<link", "src=", "@import", "url(", "<img", "<iframe"] {
        assert!(!html.contains(bad), "the page refers to something outside it: {bad}");
    }
}

#[test]
#[cfg_attr(not(has_chromium), ignore = "needs Debian's chromium (apt-get install chromium)")]
fn study_and_run_reports_render_with_their_plots() {
    let dir = scratch("study");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        "name = \"two-points\"\ntow_points = [\"paper-4\", \"paper-8\"]\nset = [\"simulation.duration=2\"]\n[[conditions]]\nname = \"straight\"\nset = []\n",
    )
    .unwrap();
    let out = dir.join("out");
    towline(&["study", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "-j", "2", "--quiet"]);
    let page = out.join("report.html");
    let html = std::fs::read_to_string(&page).unwrap();
    self_contained(&html);
    assert!(html.matches("<svg").count() >= 2, "the region map and the shapes are inlined");
    let (w, h, px) = screenshot(&page, 1200, 1400);
    assert!(w >= 1200 && h >= 1400);
    // paper-4 streams free (green), paper-8 lies on the hull (red): both dots are on screen,
    // over the grey silhouette.
    let count = |c: [u8; 3]| px.iter().filter(|p| near(p, c)).count();
    let (green, red, grey) = (count([46, 160, 67]), count([200, 40, 40]), count([205, 205, 215]));
    assert!(green > 30 && red > 30, "regime dots: {green} green, {red} red pixels");
    assert!(grey > 5000, "the vehicle's silhouette: {grey} pixels");

    // A run's report: the final shape and the time histories.
    let run = dir.join("run");
    towline(&["run", "--out", run.to_str().unwrap(), "--set", "simulation.duration=2", "--quiet"]);
    towline(&["report", run.to_str().unwrap()]);
    let page = run.join("report.html");
    let html = std::fs::read_to_string(&page).unwrap();
    self_contained(&html);
    assert!(html.contains("time histories") && html.contains("tow_tension"));
    let (_, _, px) = screenshot(&page, 1200, 2400);
    let drawn = px.iter().filter(|p| p.iter().any(|&c| c < 200)).count();
    assert!(drawn as f64 > 0.02 * px.len() as f64, "plots drawn: {drawn} of {} pixels", px.len());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_refuses_a_folder_towline_did_not_write() {
    let dir = scratch("foreign");
    let o = Command::new(env!("CARGO_BIN_EXE_towline")).args(["report", dir.to_str().unwrap()]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a towline results folder"));
    assert!(!dir.join("report.html").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
