//! Running the units of a job into a records file (block by block, resumable), and writing
//! every result file from one or more records files in unit order ([`finish`], [`merge`]).

use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use super::derived::{Finished, io_err, stage_all, trial_moves};
use super::record::{FORMAT, Header, RECORDS_FILE, RecordsReader, TrialRecord, encode_line};
use super::{Job, JobKind, Shard, StudyError};
use crate::results::{Contents, DirLock, Invocation, Transaction, contents};

/// How a run proceeds.
pub struct RunOptions<'a> {
    /// Units per block: a block runs in parallel and is written once done, so an interrupted
    /// run loses at most one block and memory holds at most one block of trials.
    pub block: u64,
    /// Set (by a signal handler) to stop after the units already started.
    pub stop: &'a AtomicBool,
    /// Called once per finished unit, from any thread, with the moves it simulated.
    pub progress: &'a (dyn Fn(u64) + Sync),
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Every unit of the shard is recorded.
    Complete,
    /// Stopped: `done` of the shard's `total` units are recorded.
    Interrupted {
        /// Units recorded.
        done: u64,
        /// Units in the shard.
        total: u64,
    },
}

/// A records file open for appending after its last recorded unit.
pub struct Prepared {
    dir: PathBuf,
    header: Header,
    next: u64,
    file: File,
    lock: DirLock,
    warning: Option<String>,
}

impl Prepared {
    /// The header (job and shard).
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// Units already recorded.
    pub fn done(&self) -> u64 {
        self.next - self.header.shard.start
    }

    /// The directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// What the user should know about the records as found (a torn last line dropped).
    pub fn warning(&self) -> Option<&str> {
        self.warning.as_deref()
    }

    /// Closes the records file and keeps the directory's lock, for writing the derived
    /// files.
    pub fn into_lock(self) -> DirLock {
        self.lock
    }
}

/// Starts a new run of `shard` of `job` in `dir`: refuses a directory that already holds
/// records, then writes the header line.
pub fn prepare_new(dir: &Path, job: Job, shard: Shard) -> Result<Prepared, StudyError> {
    let path = dir.join(RECORDS_FILE);
    if path.exists() {
        return Err(StudyError::new(format!(
            "{} already holds a run ({RECORDS_FILE}): finish it with --resume {}, or choose another --out",
            dir.display(),
            dir.display()
        )));
    }
    if dir.exists() && !dir.is_dir() {
        return Err(StudyError::new(format!(
            "--out {}: exists and is not a directory",
            dir.display()
        )));
    }
    std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
    let lock = DirLock::acquire(dir)?;
    let mut file = OpenOptions::new()
        .create_new(true)
        .append(true)
        .open(&path)
        .map_err(|e| io_err(&path, e))?;
    let header = Header {
        format: FORMAT.to_string(),
        job,
        shard,
    };
    file.write_all(encode_line(&header).as_bytes())
        .and_then(|()| file.flush())
        .map_err(|e| io_err(&path, e))?;
    Ok(Prepared {
        dir: dir.to_path_buf(),
        next: header.shard.start,
        header,
        file,
        lock,
        warning: None,
    })
}

/// Reopens the run in `dir` (taking its lock) after checking every recorded line; the next
/// unit is the one after the last record. A cut last line (no end of line: an append that
/// never completed, as on a full disk) is a torn tail: once every line before it checks, it
/// is dropped, with a [`Prepared::warning`] saying how many bytes; damage anywhere else is
/// refused with nothing touched, as is a run of another `kind` than the resuming command's.
pub fn prepare_resume(dir: &Path, kind: JobKind) -> Result<Prepared, StudyError> {
    let path = dir.join(RECORDS_FILE);
    if !path.is_file() {
        // Not a run: the reader says so, and nothing is created.
        RecordsReader::open(dir)?;
    }
    let lock = DirLock::acquire(dir)?;
    let (whole, len) = complete_len(&path).map_err(|e| io_err(&path, e))?;
    let torn = len - whole;
    let mut reader = RecordsReader::open_prefix(dir, whole)?;
    let held = reader.header().job.kind;
    if held != kind {
        let name = |k| match k {
            JobKind::Study => "study",
            JobKind::Sweep => "sweep",
        };
        return Err(StudyError::new(format!(
            "{} holds a {}: resume it with entrobot {} --resume",
            dir.display(),
            name(held),
            name(held)
        )));
    }
    while reader.next_record()?.is_some() {}
    let file = OpenOptions::new()
        .append(true)
        .open(&path)
        .map_err(|e| io_err(&path, e))?;
    let warning = if torn > 0 {
        file.set_len(whole)
            .and_then(|()| file.sync_all())
            .map_err(|e| io_err(&path, e))?;
        Some(format!(
            "warning: {}:{}: dropped a torn last line ({torn} bytes, no end of line: a write that never completed); resuming from unit {}",
            path.display(),
            reader.lines() + 1,
            reader.next_unit()
        ))
    } else {
        None
    };
    Ok(Prepared {
        dir: dir.to_path_buf(),
        header: reader.header().clone(),
        next: reader.next_unit(),
        file,
        lock,
        warning,
    })
}

/// The length of `path` up to its last end of line, and its whole length (the same when it
/// ends with one or holds none: a file with no complete line is left to the reader to refuse).
fn complete_len(path: &Path) -> std::io::Result<(u64, u64)> {
    use std::io::{Read, Seek, SeekFrom};
    let mut f = File::open(path)?;
    let len = f.metadata()?.len();
    let mut end = len;
    let mut buf = vec![0u8; 1 << 16];
    while end > 0 {
        let start = end.saturating_sub(buf.len() as u64);
        let chunk = &mut buf[..(end - start) as usize];
        f.seek(SeekFrom::Start(start))?;
        f.read_exact(chunk)?;
        if let Some(i) = chunk.iter().rposition(|&b| b == b'\n') {
            return Ok((start + i as u64 + 1, len));
        }
        end = start;
    }
    Ok((len, len))
}

/// Runs the remaining units of `p` in blocks on the current rayon pool, appending each
/// block's records in unit order and flushing them.
pub fn run_units(p: &mut Prepared, opts: &RunOptions) -> Result<Outcome, StudyError> {
    let path = p.dir.join(RECORDS_FILE);
    let job = &p.header.job;
    let end = p.header.shard.end;
    let block = opts.block.max(1);
    let ladders = (0..job.points.len())
        .map(|i| job.ladder(i))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| StudyError::new(e.to_string()))?;
    while p.next < end {
        if opts.stop.load(Ordering::SeqCst) {
            break;
        }
        let stop_at = (p.next + block).min(end);
        // Each record is encoded by the thread that ran it: the main thread only writes.
        let done: Vec<Option<String>> = (p.next..stop_at)
            .into_par_iter()
            .map(|u| {
                if opts.stop.load(Ordering::SeqCst) {
                    return None;
                }
                let (point, trial) = job.unit(u);
                let ladder = &ladders[point];
                let config = &job.points[point].config;
                let r = TrialRecord::run(config, u, point, trial, ladder);
                (opts.progress)(trial_moves(config, &r));
                Some(encode_line(&r))
            })
            .collect();
        let mut w = BufWriter::new(&mut p.file);
        let mut written = 0;
        for r in done.iter().map_while(Option::as_ref) {
            w.write_all(r.as_bytes()).map_err(|e| io_err(&path, e))?;
            written += 1;
        }
        w.flush().map_err(|e| io_err(&path, e))?;
        p.next += written;
        if written < done.len() as u64 {
            break;
        }
    }
    let total = p.header.shard.len();
    Ok(if p.next == end {
        Outcome::Complete
    } else {
        Outcome::Interrupted {
            done: p.done(),
            total,
        }
    })
}

/// The files of a finished run or merge, staged and not yet in place: the caller may add
/// its own (the report's figures, read from [`Pending::path`]) before [`Pending::commit`]
/// renames the whole set into place. Dropped uncommitted, nothing is written.
pub struct Pending {
    /// What was staged.
    pub finished: Finished,
    tx: Transaction,
    /// A merge's lock, staged as `.lock` and renamed into place with the directory.
    _lock: Option<DirLock>,
}

impl Pending {
    /// The staging directory, where the staged files can be read back.
    pub fn path(&self) -> &Path {
        self.tx.path()
    }

    /// Stages one more file (a path relative to the directory).
    pub fn add(&mut self, rel: &Path, bytes: &[u8]) -> Result<(), StudyError> {
        Ok(self.tx.bytes(rel, bytes)?)
    }

    /// Renames every staged file into place.
    pub fn commit(self) -> Result<Finished, StudyError> {
        self.tx.commit()?;
        Ok(self.finished)
    }
}

/// Stages every derived file of the complete run in `dir` (see [`merge`] for the files),
/// to be renamed into `dir` beside its records as one set.
pub fn finish(dir: &Path, invocation: Invocation) -> Result<Pending, StudyError> {
    write_results(&[dir.to_path_buf()], dir, invocation, None)
}

/// Checks that `inputs` (shard directories of one job) hold every unit exactly once, each
/// complete and undamaged, and writes into `out` the files a single-machine run of the job
/// writes: `records.jsonl` and, for a study, `trials.csv`, `by_time.csv`, `by_stage.csv`,
/// `findings.csv`, `findings_paper_like.csv`, `distributions.csv`, `final_policies.csv`,
/// `summary.json`, `summary.txt`; for a sweep `sweep_trials.csv`, `points.csv`,
/// `point_findings.csv`, `summary.txt`; and `manifest.json`. The files are staged as the
/// new directory `out`, in place once [`Pending::commit`]ted.
pub fn merge(
    inputs: &[PathBuf],
    out: &Path,
    invocation: Invocation,
) -> Result<Pending, StudyError> {
    merge_into(inputs, out, invocation, false)
}

/// [`merge`]; with `replace`, an `out` that holds anything (which the caller has checked, and
/// whose locks it holds: `merge --force`) is replaced as a whole at [`Pending::commit`] —
/// moved aside, and deleted once the merged directory is in place.
pub fn merge_into(
    inputs: &[PathBuf],
    out: &Path,
    invocation: Invocation,
    replace: bool,
) -> Result<Pending, StudyError> {
    if inputs.is_empty() {
        return Err(StudyError::new("merge: no shard directory given"));
    }
    let canon = |p: &Path| std::fs::canonicalize(p).ok();
    if let Some(o) = canon(out)
        && let Some(i) = inputs.iter().find(|i| canon(i) == Some(o.clone()))
    {
        return Err(StudyError::new(format!(
            "merge: --out {} is one of the shards ({}); choose another directory",
            out.display(),
            i.display()
        )));
    }
    // A merge never replaces what --out holds (a run's or shard's hours of work, a user's
    // files): it writes a missing or empty directory only.
    match contents(out) {
        Contents::Missing | Contents::Empty => {}
        _ if replace && out.is_dir() => {}
        Contents::NotADirectory => {
            return Err(StudyError::new(format!(
                "merge: --out {}: exists and is not a directory; nothing was written",
                out.display()
            )));
        }
        other => {
            return Err(StudyError::new(format!(
                "merge: --out {} holds {other}: merge writes only a missing or empty directory; choose another --out (nothing was written)",
                out.display()
            )));
        }
    }
    write_results(inputs, out, invocation, Some(replace))
}

/// Orders the readers by shard and checks they tile the job exactly once.
fn plan_inputs(inputs: &[PathBuf]) -> Result<Vec<(PathBuf, RecordsReader)>, StudyError> {
    let mut readers = Vec::new();
    for dir in inputs {
        readers.push((dir.clone(), RecordsReader::open(dir)?));
    }
    let (dir0, first) = (&readers[0].0, readers[0].1.header().clone());
    for (dir, r) in &readers[1..] {
        if r.header().job != first.job {
            return Err(StudyError::new(format!(
                "merge: {} is a shard of a different job than {} (configuration, trials or points differ)",
                dir.display(),
                dir0.display()
            )));
        }
    }
    readers.sort_by_key(|(_, r)| (r.header().shard.start, r.header().shard.end));
    let units = first.job.units();
    let mut next = 0;
    let mut prev: Option<&(PathBuf, RecordsReader)> = None;
    let missing = |from: u64, to: u64, readers: &[(PathBuf, RecordsReader)]| {
        let count = first.shard.count;
        let which: Vec<String> = (1..=count)
            .filter_map(|i| Shard::of(i, count, units).ok())
            .filter(|s| s.start < to && s.end > from && !s.is_empty())
            .filter(|s| readers.iter().all(|(_, r)| r.header().shard != *s))
            .map(|s| format!("{}/{}", s.index, s.count))
            .collect();
        let shards = if which.is_empty() {
            String::new()
        } else {
            format!(" (shard {} missing)", which.join(", "))
        };
        StudyError::new(format!(
            "merge: units {from}..{to} of {units} are in no directory given{shards}"
        ))
    };
    for item in &readers {
        let s = item.1.header().shard;
        if s.start < next {
            let (pd, ps) = prev
                .map(|(d, r)| (d.display().to_string(), r.header().shard))
                .expect("an earlier shard");
            let what = if ps == s {
                format!("are both shard {}/{}", s.index, s.count)
            } else {
                format!("overlap (units {}..{})", s.start, next.min(s.end))
            };
            return Err(StudyError::new(format!(
                "merge: {pd} and {} {what}: each trial must come from exactly one shard",
                item.0.display()
            )));
        }
        if s.start > next {
            return Err(missing(next, s.start, &readers));
        }
        next = s.end;
        prev = Some(item);
    }
    if next < units {
        return Err(missing(next, units, &readers));
    }
    Ok(readers)
}

/// Streams the records of `inputs` in unit order into every result file in `out`. A merge
/// (`Some(replace)`: whether an `out` that holds something may be replaced) checks that the
/// inputs tile the whole job and rewrites the records file; otherwise the one input is `out`
/// itself, whatever slice of the job it holds.
fn write_results(
    inputs: &[PathBuf],
    out: &Path,
    invocation: Invocation,
    merge: Option<bool>,
) -> Result<Pending, StudyError> {
    let merging = merge.is_some();
    let readers = if merging {
        plan_inputs(inputs)?
    } else {
        vec![(inputs[0].clone(), RecordsReader::open(&inputs[0])?)]
    };
    let header = readers[0].1.header().clone();
    let job = header.job.clone();
    let shard = if merging {
        Shard::whole(job.units())
    } else {
        header.shard
    };
    let mut tx = if let Some(replace) = merge {
        Transaction::whole(out, replace)?
    } else {
        Transaction::into_dir(out)?
    };
    // A merge's directory is locked from its first file: the lock file is staged with it
    // (the OS lock follows the file through the rename).
    let lock = if merging {
        Some(DirLock::acquire_file(
            out,
            &tx.path().join(crate::results::study::LOCK),
        )?)
    } else {
        None
    };
    // On an error the transaction is dropped, and its staging directory with it.
    let finished = stage_all(&mut tx, readers, &job, shard, out, invocation, merging)?;
    Ok(Pending {
        finished,
        tx,
        _lock: lock,
    })
}
