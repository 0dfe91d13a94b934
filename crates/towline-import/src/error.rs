//! Errors of the importers. Every variant names the file it concerns and where in it (a line, a
//! byte offset, a dictionary key or a column), and says what was wrong: the command line prints
//! them as they are.

use std::path::{Path, PathBuf};
use thiserror::Error;

/// Where in a file an error was found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    /// A 1-based line number of a text file (or of the text part of a mixed text/binary file).
    Line(usize),
    /// A byte offset from the start of the file (binary sections).
    Byte(usize),
    /// A dictionary key, XML element/attribute or array name.
    Key(String),
    /// The file as a whole.
    File,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Location::Line(l) => write!(f, "line {l}"),
            Location::Byte(b) => write!(f, "byte {b}"),
            Location::Key(k) => write!(f, "'{k}'"),
            Location::File => write!(f, "file"),
        }
    }
}

/// An error while reading or preparing an imported flow field.
#[derive(Debug, Error)]
pub enum ImportError {
    /// The file or directory could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The file's syntax or content is wrong at a known place.
    #[error("{}: {at}: {message}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// Where in the file.
        at: Location,
        /// What was wrong, and what was expected.
        message: String,
    },
    /// A CSV point cloud lacks a required column.
    #[error("{}: line {line}: no column for '{column}' (accepted names: {accepted}); the header was: {header}", path.display())]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The header line's number (1-based).
        line: usize,
        /// The quantity that has no column (`x`, `y`, `z`, `u`, `v` or `w`).
        column: &'static str,
        /// The header names that would have been accepted.
        accepted: String,
        /// The header as read.
        header: String,
    },
    /// The file is valid but uses a feature this reader does not support.
    #[error("{}: {at}: not supported: {message}", path.display())]
    Unsupported {
        /// The file.
        path: PathBuf,
        /// Where in the file.
        at: Location,
        /// What is not supported, and what to do instead.
        message: String,
    },
    /// The data are readable but inconsistent or unusable (sizes that disagree, a mesh without
    /// cells, a degenerate grid, NaN velocities).
    #[error("{}: {message}", path.display())]
    Invalid {
        /// The file or case directory.
        path: PathBuf,
        /// What is inconsistent.
        message: String,
    },
    /// A frame convention is invalid (axes not orthonormal, non-positive scale, unknown preset).
    #[error("flow frame: {0}")]
    Frame(String),
    /// Invalid interpolation parameters (e.g. a Lagrange order larger than the stations allow).
    #[error("interpolation: {0}")]
    Interpolation(String),
}

impl ImportError {
    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        ImportError::Io { path: path.to_path_buf(), source }
    }

    /// A parse error at `at` in `path`.
    pub fn parse(path: &Path, at: Location, message: impl Into<String>) -> Self {
        ImportError::Parse { path: path.to_path_buf(), at, message: message.into() }
    }

    /// An unsupported feature at `at` in `path`.
    pub fn unsupported(path: &Path, at: Location, message: impl Into<String>) -> Self {
        ImportError::Unsupported { path: path.to_path_buf(), at, message: message.into() }
    }

    /// A file that ends before its data do, found at `at` in `path`: a parse error whose message
    /// starts with "truncated: ".
    pub fn truncated(path: &Path, at: Location, message: impl Into<String>) -> Self {
        ImportError::Parse { path: path.to_path_buf(), at, message: format!("truncated: {}", message.into()) }
    }

    /// Inconsistent or unusable data in `path`.
    pub fn invalid(path: &Path, message: impl Into<String>) -> Self {
        ImportError::Invalid { path: path.to_path_buf(), message: message.into() }
    }
}

/// Result alias for the importers.
pub type Result<T> = std::result::Result<T, ImportError>;
