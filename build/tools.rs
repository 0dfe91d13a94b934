//! The build script of the crates whose tests need outside tools (towline, towline-foam,
//! towline-import; docs/validation.md, "Tests that need a tool"). It looks for them and sets
//! `has_openfoam` (Debian's `openfoam`: blockMesh, snappyHexMesh, topoSet, simpleFoam,
//! postProcess) and `has_chromium`. A test that needs one is compiled with
//! `#[cfg_attr(not(has_…), ignore = "…")]`, so where the tool is missing it shows as ignored
//! instead of passing. `TOWLINE_REQUIRE_OPENFOAM=1` / `TOWLINE_REQUIRE_CHROMIUM=1` (set by CI)
//! make a missing tool stop the build.

fn found(programs: &[&str]) -> bool {
    let script = programs.iter().map(|p| format!("command -v {p}")).collect::<Vec<_>>().join(" && ");
    std::process::Command::new("sh").args(["-c", &script]).output().is_ok_and(|o| o.status.success())
}

fn main() {
    println!("cargo::rerun-if-changed=../../build/tools.rs");
    println!("cargo::rerun-if-env-changed=PATH");
    for (cfg, variable, programs, install) in [
        (
            "has_openfoam",
            "TOWLINE_REQUIRE_OPENFOAM",
            &["blockMesh", "snappyHexMesh", "topoSet", "simpleFoam", "postProcess"][..],
            "openfoam",
        ),
        ("has_chromium", "TOWLINE_REQUIRE_CHROMIUM", &["chromium"][..], "chromium"),
    ] {
        println!("cargo::rustc-check-cfg=cfg({cfg})");
        println!("cargo::rerun-if-env-changed={variable}");
        if found(programs) {
            println!("cargo::rustc-cfg={cfg}");
        } else if std::env::var(variable).is_ok_and(|v| v == "1") {
            panic!("{variable}=1 but {} is not installed (apt-get install {install})", programs.join(", "));
        }
    }
}
