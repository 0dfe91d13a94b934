//! Finds the outside tools the end-to-end tests need (docs/validation.md, "Tests that need a
//! tool"): a test that needs Debian's `chromium` is compiled as ignored where it is missing,
//! so it shows as ignored rather than passing; `TOWLINE_REQUIRE_CHROMIUM=1` (CI) makes a
//! missing one an error instead.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(has_chromium)");
    println!("cargo::rerun-if-env-changed=PATH");
    println!("cargo::rerun-if-env-changed=TOWLINE_REQUIRE_CHROMIUM");
    let found = std::process::Command::new("sh").args(["-c", "command -v chromium"]).output().is_ok_and(|o| o.status.success());
    if found {
        println!("cargo::rustc-cfg=has_chromium");
    } else if std::env::var("TOWLINE_REQUIRE_CHROMIUM").is_ok_and(|v| v == "1") {
        panic!("TOWLINE_REQUIRE_CHROMIUM=1 but `chromium` is not installed (apt-get install chromium)");
    }
}
