//! The errors of case writing, running and reading, each with the context a user needs to act.

use std::path::PathBuf;

/// Everything that can go wrong in towline-foam.
#[derive(Debug, thiserror::Error)]
pub enum FoamError {
    /// A [`crate::CaseSpec`] field is out of range or inconsistent.
    #[error("invalid OpenFOAM case specification: {field} = {value}: {rule}")]
    InvalidSpec {
        /// The field, e.g. `velocity` or `propeller.diameter`.
        field: &'static str,
        /// The offending value, as text.
        value: String,
        /// What it must satisfy.
        rule: String,
    },

    /// The case directory exists, is not empty and is not a towline case, so towline will not
    /// write into it (it would have to delete files it did not create).
    #[error("{dir}: the folder holds files towline did not write (no towline-case.json); choose a new or empty folder, or give --force to write the case beside them (none of them is replaced)")]
    DirectoryNotEmpty {
        /// The directory.
        dir: PathBuf,
    },

    /// The case folder given is a file.
    #[error("{path}: is a file, not a folder; an OpenFOAM case is a folder")]
    NotAFolder {
        /// The path.
        path: PathBuf,
    },

    /// Writing the case beside someone else's files would replace one of them.
    #[error("{path}: exists and was not written by towline; the case is not written over it (move it away or choose another folder)")]
    WouldReplace {
        /// The file that would be replaced.
        path: PathBuf,
    },

    /// The directory is not a case written by [`crate::write_case`].
    #[error("{dir}: not a towline OpenFOAM case (no readable towline-case.json): {reason}")]
    NotACase {
        /// The directory.
        dir: PathBuf,
        /// Why the manifest could not be used.
        reason: String,
    },

    /// OpenFOAM (or MPI for a parallel run) is not installed or not usable.
    #[error(
        "OpenFOAM is not available: {reason}. Install the Debian package with \
         `apt-get install openfoam` (v1912; `apt-get install openmpi-bin` for parallel runs) and \
         `export WM_PROJECT_DIR=/usr/share/openfoam`"
    )]
    FoamMissing {
        /// What was not found.
        reason: String,
    },

    /// A step of the run failed.
    #[error("OpenFOAM step `{step}` failed ({status}); log {log}:\n{tail}")]
    StepFailed {
        /// The step's name, e.g. `snappyHexMesh`.
        step: String,
        /// The exit status in words (`exit code 1`, `killed by signal 9`).
        status: String,
        /// The step's log file.
        log: PathBuf,
        /// The last lines of the log.
        tail: String,
    },

    /// An OpenFOAM output file is missing or malformed.
    #[error("{path}: {reason}")]
    Output {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },

    /// A file system operation failed.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
}

/// The crate's result type.
pub type Result<T, E = FoamError> = std::result::Result<T, E>;

impl FoamError {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { path: path.into(), source }
    }

    /// An invalid-spec error.
    pub(crate) fn spec(field: &'static str, value: impl std::fmt::Display, rule: impl Into<String>) -> Self {
        Self::InvalidSpec { field, value: value.to_string(), rule: rule.into() }
    }
}
