//! Records the git commit the library is built from (docs/outputs.md: summary.json `git_hash`),
//! when it is built from a git checkout; elsewhere the hash is left out.

fn main() {
    for watched in ["../../.git/HEAD", "../../.git/refs/heads", "../../.git/packed-refs"] {
        println!("cargo::rerun-if-changed={watched}");
    }
    let hash = std::process::Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty() && s.chars().all(|c| c.is_ascii_hexdigit()));
    if let Some(h) = hash {
        println!("cargo::rustc-env=TOWLINE_GIT_HASH={h}");
    }
}
