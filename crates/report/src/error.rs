//! The report's one error type: what can keep it from being made.

use std::path::PathBuf;

use crate::data::ReadError;
use crate::figures::DrawError;

/// A failure to make the report: an unreadable results directory, a figure that could not
/// be drawn, or a replay of a policy that was not recorded.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file of the results directory is missing or malformed.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Draw(#[from] DrawError),
    /// The replay asked for a policy with no recorded trajectory.
    #[error("--policy {policy}: no such policy in {} (policies {})", .file.display(), list(.known))]
    NoSuchPolicy {
        /// The policy asked for.
        policy: u32,
        /// The file of recorded trajectories (`trajectories.csv`).
        file: PathBuf,
        /// The policies it has.
        known: Vec<u32>,
    },
}

fn list(known: &[u32]) -> String {
    known
        .iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}
