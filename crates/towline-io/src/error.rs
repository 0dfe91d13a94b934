//! Errors of scenario files: each names the file, the key, the value and the rule.

use thiserror::Error;

/// A scenario that cannot be used.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{file}: cannot read the scenario: {reason}")]
    Read {
        /// Path as given.
        file: String,
        /// The operating system's reason.
        reason: String,
    },
    /// The file is not valid TOML.
    #[error("{file}: not valid TOML: {message}")]
    Syntax {
        /// Path as given.
        file: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// A key has a value that breaks a rule (or is unknown). A value given on the command line
    /// is reported as `--set KEY=VALUE: rule`.
    #[error("{}", invalid_message(file, key, value, rule))]
    Invalid {
        /// Path as given, or `--set KEY=VALUE` for a command-line override.
        file: String,
        /// Dotted key path, e.g. `cable.length`.
        key: String,
        /// The value as written.
        value: String,
        /// The rule it breaks.
        rule: String,
    },
    /// A `--set` argument is not of the form KEY=VALUE.
    #[error("--set {argument}: expected KEY=VALUE, e.g. --set cable.segments=40")]
    Override {
        /// The argument as given.
        argument: String,
    },
}

fn invalid_message(file: &str, key: &str, value: &str, rule: &str) -> String {
    if file.starts_with(&format!("--set {key}=")) {
        // The argument already shows the key and the value.
        format!("{file}: {rule}")
    } else {
        format!("{file}: key `{key}` = {value}: {rule}")
    }
}

/// A results folder or output file that cannot be used, or could not be written.
#[derive(Debug, Error)]
pub enum OutputError {
    /// The destination is refused by the results policy (docs/outputs.md): it holds files
    /// towline did not write, is a file where a folder is needed, or is being written by
    /// another towline process. Nothing was written.
    #[error("{}: {reason}", path.display())]
    Refused {
        /// The destination as the user gave it.
        path: std::path::PathBuf,
        /// Why, and what to do instead.
        reason: String,
    },
    /// The destination could not be prepared (a parent that cannot be created, no permission,
    /// a name too long for the file system). Nothing was written.
    #[error("{}: cannot write here: {source}", path.display())]
    Unusable {
        /// The path that failed.
        path: std::path::PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// Writing or committing the results failed part-way (disk full, permissions changed).
    #[error("{}: cannot {action}: {source}", path.display())]
    Io {
        /// The path that failed.
        path: std::path::PathBuf,
        /// What towline was doing.
        action: &'static str,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The results were computed and staged but could not be put in place; they are kept in
    /// the staging folder named.
    #[error("{}: the results could not be put in place ({reason}); they are kept in {}", path.display(), staged.display())]
    NotCommitted {
        /// The destination as the user gave it.
        path: std::path::PathBuf,
        /// The staging folder that holds them.
        staged: std::path::PathBuf,
        /// What went wrong.
        reason: String,
    },
}

impl OutputError {
    /// Whether the error is the user's input (exit 2, nothing written) rather than a failure
    /// while writing (exit 1).
    pub fn is_bad_input(&self) -> bool {
        matches!(self, OutputError::Refused { .. } | OutputError::Unusable { .. })
    }
}
