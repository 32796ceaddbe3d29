//! The hull: its model, the TOML hull file (parse, validate, write), and grid offset import.

pub mod model;

pub use model::{Design, FitOverrides, Hull, Station, Units};

/// Why a hull could not be read, checked or written.
#[derive(Debug, thiserror::Error)]
pub enum HullError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's reason.
        source: std::io::Error,
    },
}

impl HullError {
    /// True for errors of reading/writing files (exit code 74), false for bad data (65).
    pub fn is_io(&self) -> bool {
        matches!(self, HullError::Io { .. })
    }
}
