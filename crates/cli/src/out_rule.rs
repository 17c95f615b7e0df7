//! The rule of `--out` for `reproduce`, `study`, `sweep` and `merge` (issue 13, item 5).
//!
//! `--out` may be missing, empty, or hold an earlier result of the same command. `reproduce`
//! replaces an earlier reproduction as a whole (moved aside, deleted once the new one is in
//! place). A study, sweep or merge directory is never replaced implicitly: `--resume` it, or
//! pass `--force`. Anything else (a user's folder, another command's result) is refused with
//! what it holds, unless `--force`, which replaces it as a whole the same way. A directory
//! that a live process is writing (its `.lock`, or a shard's, held) is refused with the
//! holder's PID even with `--force`: the lock rule wins.

use std::path::Path;

use anyhow::{Result, bail};
use entrobot_lab::results::{Contents, ExistingLocks, contents, lock_existing};
use entrobot_lab::study::{JobKind, RecordsReader};

/// An `--out` the rule accepts.
#[derive(Debug)]
pub(crate) struct Accepted {
    /// Whether what `--out` holds is to be replaced as a whole (it is not missing or empty).
    pub(crate) replace: bool,
    /// The locks of the directory to be replaced, held until the command ends.
    pub(crate) _locks: Option<ExistingLocks>,
}

/// The command whose `--out` is checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Writer {
    Reproduce,
    Study,
    Sweep,
    Merge,
}

impl Writer {
    fn name(self) -> &'static str {
        match self {
            Writer::Reproduce => "reproduce",
            Writer::Study => "study",
            Writer::Sweep => "sweep",
            Writer::Merge => "merge",
        }
    }
}

/// What a run directory holds, in words: `a study`, `a sweep` (from its records' header).
fn run_kind(dir: &Path) -> Option<JobKind> {
    RecordsReader::open(dir).ok().map(|r| r.header().job.kind)
}

/// Applies the rule of `--out` for `writer` to `dir` (with `force`: `--force`), before any
/// work. Refusals name the directory and what it holds, and change nothing.
pub(crate) fn check_out(dir: &Path, writer: Writer, force: bool) -> Result<Accepted> {
    let name = writer.name();
    let held = contents(dir);
    let accept = |replace| Accepted {
        replace,
        _locks: None,
    };
    match held {
        Contents::Missing | Contents::Empty => return Ok(accept(false)),
        Contents::NotADirectory => {
            bail!("--out {}: exists and is not a directory", dir.display())
        }
        _ => {}
    }
    // The lock rule first: a directory being written is refused, whatever it holds.
    let mut locks = lock_existing(dir)?;
    let refusal = match (&held, writer) {
        (Contents::Reproduction, Writer::Reproduce) => None,
        (Contents::Run, Writer::Study | Writer::Sweep) => {
            let what = match run_kind(dir) {
                Some(JobKind::Study) => "a study".to_string(),
                Some(JobKind::Sweep) => "a sweep".to_string(),
                None => held.to_string(),
            };
            let resume = match run_kind(dir) {
                Some(JobKind::Sweep) => "sweep",
                Some(JobKind::Study) => "study",
                None => name,
            };
            Some(format!(
                "--out {} holds {what} (records.jsonl), which {name} never replaces implicitly: finish it with entrobot {resume} --resume {} (a complete one resumes as a no-op), choose another --out, or pass --force to replace it as a whole",
                dir.display(),
                dir.display()
            ))
        }
        (Contents::Run, _) => Some(format!(
            "--out {} holds {held}, which {name} never replaces implicitly: choose another --out, or pass --force to replace it as a whole",
            dir.display()
        )),
        (_, Writer::Reproduce) => Some(format!(
            "--out {} holds {held}: reproduce writes only into a missing or empty directory or over an earlier result of reproduce; choose another --out, or pass --force to replace it as a whole",
            dir.display()
        )),
        _ => Some(format!(
            "--out {} holds {held}: {name} writes only into a missing or empty directory; choose another --out, or pass --force to replace it as a whole",
            dir.display()
        )),
    };
    if let Some(message) = refusal
        && !force
    {
        bail!("{message} (nothing was written)");
    }
    if force {
        refuse_ancestor_of_cwd(dir)?;
    }
    // Decided: a writer refused from now on names this process.
    locks.claim()?;
    Ok(Accepted {
        replace: true,
        _locks: Some(locks),
    })
}

/// Refuses to replace a directory that holds the current directory (`--force --out .` or
/// `--out ..`: the shell would be left in a deleted directory, and more lost than asked).
fn refuse_ancestor_of_cwd(dir: &Path) -> Result<()> {
    if let (Ok(d), Ok(cwd)) = (std::fs::canonicalize(dir), std::env::current_dir())
        && let Ok(cwd) = std::fs::canonicalize(cwd)
        && cwd.starts_with(&d)
    {
        bail!(
            "--out {}: holds the current directory, which --force does not replace; run from elsewhere or choose another --out",
            dir.display()
        );
    }
    Ok(())
}

/// Whether every entry of `dir` is a directory of entrobot's runs: a shard, or a run or merge
/// (`records.jsonl`), as in a shared `--out` after `merge … --out OUT/merged`; or the lock.
fn holds_only_runs(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|entries| {
        entries.flatten().all(|e| {
            e.file_name() == ".lock"
                || matches!(contents(&e.path()), Contents::Run | Contents::Empty)
        })
    })
}

/// The parent `--out` of shard runs of one job (each writes its own `shard-I-of-N` in it):
/// missing, empty, or holding only shard, run or merge directories; anything else is refused
/// unless `--force` (which writes the shard beside it and replaces nothing but the shard's own
/// directory).
pub(crate) fn check_shards_parent(dir: &Path, writer: Writer, force: bool) -> Result<()> {
    match contents(dir) {
        Contents::Missing | Contents::Empty | Contents::Shards => Ok(()),
        Contents::Other { .. } if holds_only_runs(dir) => Ok(()),
        Contents::NotADirectory => {
            bail!("--out {}: exists and is not a directory", dir.display())
        }
        _ if force => Ok(()),
        held => bail!(
            "--out {} holds {held}: shard runs of {} share a directory that holds only their shard-I-of-N directories; choose another --out, or pass --force to write the shard into it (nothing was written)",
            dir.display(),
            writer.name()
        ),
    }
}
