//! `report.html` for a run or a study folder (docs/study.md "Report"): one self-contained
//! page — inline SVG plots, tables, an inline style sheet; no scripts, no external files —
//! with the scenario, the provenance, the numbers and the plots a person looks at first.

use crate::error::{AppError, Result};
use serde_json::Value;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use towline_io::output::{write_atomic, Marker, MARKER};

/// The report's file name.
pub const REPORT: &str = "report.html";

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// An SVG file's text without its XML declaration, to inline in HTML.
fn inline_svg(text: &str) -> String {
    let t = text.trim_start();
    let t = if t.starts_with("<?xml") { t.split_once("?>").map_or(t, |(_, rest)| rest) } else { t };
    format!("<figure>{}</figure>\n", t.trim())
}

fn read(dir: &Path, name: &str) -> Result<String> {
    std::fs::read_to_string(dir.join(name)).map_err(|e| AppError::Input(format!("{}: cannot read: {e}", dir.join(name).display())))
}

const STYLE: &str = "body{font-family:sans-serif;margin:2em;max-width:1100px;color:#222}\
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}\
th{background:#eee}pre{background:#f6f6f6;padding:1em;overflow-x:auto}figure{margin:1em 0}svg{max-width:100%;height:auto}\
.free{color:#2ea043}.transition{color:#e6911e}.attached{color:#c82828}";

fn page(title: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{STYLE}</style></head>\n<body>\n<h1>{}</h1>\n{body}</body></html>\n",
        esc(title),
        esc(title)
    )
}

fn provenance(marker: &Marker) -> String {
    format!(
        "<h2>Provenance</h2>\n<table><tr><th>written by</th><td>{}</td></tr><tr><th>command</th><td>towline {}</td></tr><tr><th>state</th><td>{:?}</td></tr><tr><th>report by</th><td>towline {}</td></tr></table>\n",
        esc(&marker.written_by),
        esc(&marker.command),
        marker.state,
        env!("CARGO_PKG_VERSION")
    )
}

/// A table of a JSON object's scalar entries (nested objects get their own rows, `a.b`).
fn json_table(v: &Value) -> String {
    fn rows(prefix: &str, v: &Value, out: &mut String) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                    rows(&key, x, out);
                }
            }
            other => {
                let _ = writeln!(out, "<tr><th>{}</th><td>{}</td></tr>", esc(prefix), esc(&other.to_string()));
            }
        }
    }
    let mut out = String::from("<table>\n");
    rows("", v, &mut out);
    out.push_str("</table>\n");
    out
}

fn run_body(dir: &Path) -> Result<(String, String)> {
    let summary: Value = serde_json::from_str(&read(dir, "summary.json")?)
        .map_err(|e| AppError::Input(format!("{}: not a run's summary: {e}", dir.join("summary.json").display())))?;
    let name = summary.get("name").and_then(Value::as_str).unwrap_or("run").to_string();
    let mut b = String::new();
    if let Some(r) = summary.get("regime").and_then(Value::as_str) {
        let why = summary.get("regime_reason").and_then(Value::as_str).unwrap_or("");
        let _ = writeln!(b, "<p>Regime: <b class=\"{r}\">{r}</b> — {}</p>", esc(why));
    }
    b.push_str("<h2>Final shape</h2>\n");
    if let Ok(svg) = read(dir, "final_shape.svg") {
        b.push_str(&inline_svg(&svg));
    }
    // The run's own plots (written with its results since 2026-12-17; an older folder has none).
    for (heading, file) in [("Time histories", "timeseries.svg"), ("Tension along the cable", "tension_range.svg")] {
        if let Ok(svg) = read(dir, file) {
            let _ = writeln!(b, "<h2>{heading}</h2>");
            b.push_str(&inline_svg(&svg));
        }
    }
    b.push_str("<h2>Summary</h2>\n");
    b.push_str(&json_table(&summary));
    if let Some(path) = summary.get("scenario").and_then(Value::as_str) {
        let _ = writeln!(b, "<h2>Scenario</h2>\n<p>{}</p>", esc(path));
        match std::fs::read_to_string(path) {
            Ok(text) => {
                let _ = writeln!(b, "<pre>{}</pre>", esc(&text));
            }
            Err(_) => b.push_str("<p>(the file is not readable from here; the summary above holds the values used)</p>\n"),
        }
    }
    Ok((name, b))
}

fn study_body(dir: &Path) -> Result<(String, String)> {
    let study: Value = serde_json::from_str(&read(dir, "study.json")?)
        .map_err(|e| AppError::Input(format!("{}: not a study's table: {e}", dir.join("study.json").display())))?;
    let name = study.pointer("/spec/name").and_then(Value::as_str).unwrap_or("study").to_string();
    let mut b = String::new();
    if let Some(counts) = study.get("counts") {
        b.push_str("<h2>Regimes</h2>\n");
        b.push_str(&json_table(counts));
    }
    if let Ok(svg) = read(dir, "region_map.svg") {
        b.push_str("<h2>Region map</h2>\n");
        b.push_str(&inline_svg(&svg));
    }
    if let Ok(entries) = std::fs::read_dir(dir.join("plots")) {
        let mut files: Vec<PathBuf> = entries.flatten().map(|e| e.path()).filter(|p| p.extension().is_some_and(|x| x == "svg")).collect();
        files.sort();
        if !files.is_empty() {
            b.push_str("<h2>Final shapes over the hull</h2>\n");
        }
        for f in files {
            if let Ok(svg) = std::fs::read_to_string(&f) {
                b.push_str(&inline_svg(&svg));
            }
        }
    }
    b.push_str("<h2>Runs</h2>\n<table>\n<tr><th>run</th><th>regime</th><th>cable angle (°)</th><th>lateral (°)</th><th>least clearance (m)</th><th>on the hull (m)</th><th>tension (N)</th><th>why</th></tr>\n");
    for r in study.get("runs").and_then(Value::as_array).into_iter().flatten() {
        let s = |k: &str| r.get(k).map_or(String::new(), |v| v.as_str().map_or_else(|| v.to_string(), String::from));
        let f = |k: &str| r.get(k).and_then(Value::as_f64).map_or(String::new(), |x| format!("{x:.3}"));
        let regime = s("regime");
        let why = r.get("error").and_then(Value::as_str).map_or_else(|| s("regime_reason"), |e| format!("failed: {e}"));
        let _ = writeln!(
            b,
            "<tr><td>{}</td><td class=\"{regime}\">{regime}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&s("id")),
            f("cable_angle_deg"),
            f("lateral_deviation_deg"),
            f("min_clearance"),
            f("attached_length"),
            f("tow_tension"),
            esc(&why)
        );
    }
    b.push_str("</table>\n<h2>Study</h2>\n");
    if let Some(spec) = study.get("spec") {
        let _ = writeln!(b, "<pre>{}</pre>", esc(&serde_json::to_string_pretty(spec).unwrap_or_default()));
    }
    Ok((name, b))
}

/// Writes `dir/report.html` for the run or study folder `dir` (recognised by its marker) and
/// lists it in the marker. Returns its path.
pub fn write_report(dir: &Path) -> Result<PathBuf> {
    let marker = Marker::read(dir).ok_or_else(|| {
        AppError::Input(format!(
            "{}: not a towline results folder (no readable {MARKER}); `towline report` takes a run's or a study's --out folder",
            dir.display()
        ))
    })?;
    let (name, body) = match marker.command.as_str() {
        "run" => run_body(dir)?,
        "study" => study_body(dir)?,
        other => {
            return Err(AppError::Input(format!(
                "{}: a `towline {other}` folder; `towline report` takes a run's or a study's folder",
                dir.display()
            )))
        }
    };
    let html = page(&format!("towline {}: {name}", marker.command), &(provenance(&marker) + &body));
    let path = dir.join(REPORT);
    write_atomic(&path, html.as_bytes()).map_err(|e| AppError::Failed(format!("cannot write {}: {e}", path.display())))?;
    let mut m = marker;
    m.entries.insert(REPORT.to_string());
    write_atomic(&dir.join(MARKER), m.to_json().as_bytes())
        .map_err(|e| AppError::Failed(format!("cannot update {}: {e}", dir.join(MARKER).display())))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_files_are_inlined_without_their_xml_declaration_and_text_is_escaped() {
        let s = inline_svg("<?xml version=\"1.0\"?>\n<svg width=\"1\"></svg>");
        assert_eq!(s, "<figure><svg width=\"1\"></svg></figure>\n");
        assert_eq!(esc("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
