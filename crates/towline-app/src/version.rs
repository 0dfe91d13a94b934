//! What built this towline: its version and, when built from a git checkout, the commit
//! (summary.json `towline_version`, `git_hash`; `towline --version`).

use std::sync::LazyLock;

/// The package version.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The git commit the library was built from, if it was built from a checkout.
pub const GIT_HASH: Option<&str> = option_env!("TOWLINE_GIT_HASH");

/// `0.1.0 (git 0123456789ab)`, or the bare version without a commit.
pub fn long_version() -> &'static str {
    static LONG: LazyLock<String> = LazyLock::new(|| match GIT_HASH {
        Some(h) => format!("{VERSION} (git {h})"),
        None => VERSION.to_string(),
    });
    &LONG
}
