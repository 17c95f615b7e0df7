//! What an output directory holds, for the rule of `--out`.

use std::path::Path;

use super::common::{MANIFEST, TOOL};
use super::study;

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
pub fn contents(dir: &Path) -> Contents {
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
    if holds_reproduction(dir) {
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

/// Whether `dir` holds an earlier result of `reproduce`: its `manifest.json` is entrobot's
/// and records the stage timings of a reproduction (a study's records a job instead).
pub fn holds_reproduction(dir: &Path) -> bool {
    let Ok(text) = std::fs::read_to_string(dir.join(MANIFEST)) else {
        return false;
    };
    let Ok(v) = serde_json::from_str::<serde_json::Value>(&text) else {
        return false;
    };
    v.get("tool").and_then(|t| t.as_str()) == Some(TOOL)
        && v.get("timings").is_some()
        && v.get("job").is_none()
}
