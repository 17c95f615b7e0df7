//! The results schema, in one place: every file a command writes — its name, its columns, its
//! row types — how it is written and how it is read back, and the directory transaction that
//! writes a result as a whole.
//!
//! - [`reproduce`]: the files of `entrobot reproduce` (`manifest.json`, `policies.csv`,
//!   `learning.csv`, `trajectories.csv`, `runs.csv`, `summary.csv`, `findings.json`), their
//!   row types, [`reproduce::write_reproduction`] and [`reproduce::ReproduceDir::read`].
//! - [`study`]: the files of `study`, `sweep` and `merge` (`trials.csv`, `by_time.csv`, …,
//!   `records.jsonl`, `manifest.json`): names and columns, and typed readers.
//! - [`table`]: the CSV reader both use, every error naming its file and line.
//! - [`Transaction`]: the one staging code of every command that writes (reproduce, report,
//!   replay, study, sweep, merge).
//!
//! **Why in `lab`, not a crate of its own below `report`:** the columns are made from the
//! lab's own lists — [`Measure::key`](crate::Measure::key),
//! [`SequenceMeasure::key`](crate::SequenceMeasure::key), the findings' identifiers, the
//! configuration type that the manifest records — and from the simulator's
//! [`Action::letter`](entrobot_sim::Action::letter) and state names. A crate below `report`
//! would have to own those lists (moving the measures out of the lab) or copy them, which is
//! the duplication this module exists to end. `report` depends on the lab for the schema only:
//! it reads files with these types and runs no simulation and computes no measure.
//!
//! Adding a measure to [`Measure::ALL`](crate::Measure::ALL) adds its columns to every file
//! and reader here; nothing else lists them.

pub mod reproduce;
mod stage;
pub mod study;
pub mod table;

pub use stage::{Transaction, remove_active_staging};
pub use table::{ReadError, ReadProblem};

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

/// The `tool` field of every manifest.
pub const TOOL: &str = "entrobot";

/// The manifest of every results directory.
pub const MANIFEST: &str = "manifest.json";

/// What an output directory holds, for the rule of `--out` (a command writes into a missing
/// or empty directory, or over an earlier result of its own kind).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Contents {
    /// Nothing there.
    Missing,
    /// A directory with no entries.
    Empty,
    /// A path that is not a directory.
    NotADirectory,
    /// The result of `entrobot reproduce` (its `manifest.json` says so).
    Reproduction,
    /// A study's or sweep's run or shard (it has `records.jsonl`).
    Run,
    /// Shard directories of a run (`shard-I-of-N`), and nothing else of note.
    Shards,
    /// Anything else: its entry count and one of its names.
    Other {
        /// Entries in the directory.
        entries: usize,
        /// One of them.
        example: String,
    },
}

impl std::fmt::Display for Contents {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Contents::Missing => write!(f, "nothing"),
            Contents::Empty => write!(f, "an empty directory"),
            Contents::NotADirectory => write!(f, "a file, not a directory"),
            Contents::Reproduction => write!(f, "the result of entrobot reproduce"),
            Contents::Run => write!(f, "a study or sweep ({})", study::RECORDS),
            Contents::Shards => write!(f, "shard directories of a study or sweep"),
            Contents::Other { entries, example } => {
                write!(
                    f,
                    "{entries} entries (such as `{example}`) that entrobot did not write"
                )
            }
        }
    }
}

/// What `dir` holds.
pub fn contents(dir: &std::path::Path) -> Contents {
    if !dir.exists() {
        return Contents::Missing;
    }
    if !dir.is_dir() {
        return Contents::NotADirectory;
    }
    let names: Vec<String> = match std::fs::read_dir(dir) {
        Ok(d) => d
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect(),
        Err(_) => {
            return Contents::Other {
                entries: 0,
                example: "(unreadable)".into(),
            };
        }
    };
    if names.is_empty() {
        return Contents::Empty;
    }
    if dir.join(study::RECORDS).is_file() {
        return Contents::Run;
    }
    if reproduce::holds_reproduction(dir) {
        return Contents::Reproduction;
    }
    let shard = |n: &str| {
        n.strip_prefix("shard-")
            .and_then(|r| r.split_once("-of-"))
            .is_some_and(|(i, c)| i.parse::<u64>().is_ok() && c.parse::<u64>().is_ok())
    };
    if names.iter().all(|n| shard(n) || n == study::LOCK) {
        return Contents::Shards;
    }
    let mut sorted = names;
    sorted.sort();
    Contents::Other {
        entries: sorted.len(),
        example: sorted[0].clone(),
    }
}
