//! What every results file shares: the write error, the build and the invocation of a
//! manifest, and the manifest's name.

use super::table::ReadError;

/// A failure to write results.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// An I/O error on a file or directory.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// A CSV error.
    #[error("cannot write {path}: {source}")]
    Csv {
        /// The path.
        path: String,
        /// The error.
        source: csv::Error,
    },
    /// A value that JSON cannot hold.
    #[error("cannot write {path}: {message}")]
    Json {
        /// The path.
        path: String,
        /// serde_json's message.
        message: String,
    },
    /// The output path exists and is not a directory.
    #[error("--out {path}: exists and is not a directory")]
    NotADirectory {
        /// The path.
        path: String,
    },
    /// The output directory is not empty and may not be replaced.
    #[error("--out {path}: the directory is not empty")]
    NotEmpty {
        /// The path.
        path: String,
    },
    /// The results staged could not be read back (the report reads what was just staged).
    #[error(transparent)]
    ReadBack(#[from] ReadError),
}

/// The invocation facts recorded in a manifest: the only fields that differ between two runs
/// of the same command.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Invocation {
    /// The command line, as given.
    pub command_line: Vec<String>,
    /// Total wall time of the command so far (seconds).
    pub wall_time_s: f64,
}

/// What built the program that wrote a manifest ([`crate::provenance`]), flattened beside
/// its `version`: `git_describe`, `rustc`, `target` (empty when read from a manifest written
/// before they were recorded).
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Build {
    /// `git describe --always --dirty` at build time, or `unknown`.
    pub git_describe: String,
    /// The rustc version.
    pub rustc: String,
    /// The target triple.
    pub target: String,
}

impl Build {
    /// This program's build.
    pub fn current() -> Build {
        let b = crate::provenance::BUILD;
        Build {
            git_describe: b.git_describe.into(),
            rustc: b.rustc.into(),
            target: b.target.into(),
        }
    }
}

/// The `tool` field of every manifest.
pub const TOOL: &str = "entrobot";

/// The manifest of every results directory.
pub const MANIFEST: &str = "manifest.json";
