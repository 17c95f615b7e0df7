//! The results schema, in one place: every file a command writes — its name, its columns, its
//! row types — how it is written and how it is read back, and the directory transaction that
//! writes a result as a whole.
//!
//! - [`reproduce`]: the files of `entrobot reproduce` (`manifest.json`, `policies.csv`,
//!   `learning.csv`, `trajectories.csv`, `runs.csv`, `summary.csv`, `findings.json`), their
//!   row types and [`reproduce::write_reproduction`]; [`read`]: [`ReproduceDir::read`], the
//!   directory read back and checked; [`moves`]: the row of `learning.csv` and
//!   `trajectories.csv`.
//! - [`study`]: the files of `study`, `sweep` and `merge` (`trials.csv`, `effects.csv`,
//!   `power.csv`, `by_time.csv`, …, `records.jsonl`, `manifest.json`, the `answer` of
//!   `summary.json`): names and columns, and typed readers.
//! - [`table`]: the CSV reader both use, every error naming its file and line.
//! - [`contents()`]: what an output directory holds, for the rule of `--out`.
//! - [`DirLock`]: the exclusive lock (`DIR/.lock`) of the one process writing a study's,
//!   sweep's or shard's directory.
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

pub mod checkpoints;
mod common;
mod consistency;
mod contents;
mod lock;
pub mod moves;
pub mod read;
mod read_moves;
pub mod reproduce;
mod stage;
pub mod study;
pub mod table;

pub use common::{Build, Invocation, MANIFEST, TOOL, WriteError};
pub use contents::{Contents, contents, holds_reproduction};
pub use lock::{DirLock, ExistingLocks, LockError, lock_existing};
pub use read::{Learning, ReproduceDir};
pub use stage::{Transaction, clean_beside, remove_active_staging, replace_dir, uninterrupted};
pub use table::{ReadError, ReadProblem};
