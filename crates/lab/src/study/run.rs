//! Running the units of a job into a records file (block by block, resumable), and writing
//! every result file from one or more records files in unit order ([`finish`], [`merge`]).

use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use super::aggregate::{Aggregator, FINDING_IDS};
use super::answer;
use super::record::{FORMAT, Header, RECORDS_FILE, RecordsReader, TrialRecord, encode_line};
use super::{Job, JobKind, Shard, StudyError};
use crate::measures::Measure;
use crate::results::study as files;
use crate::results::{Invocation, MANIFEST, TOOL, Transaction};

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
}

fn io_err(path: &Path, e: std::io::Error) -> StudyError {
    StudyError::new(format!("cannot write {}: {e}", path.display()))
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
    })
}

/// Reopens the run in `dir` after checking every recorded line; the next unit is the one
/// after the last record.
pub fn prepare_resume(dir: &Path) -> Result<Prepared, StudyError> {
    let mut reader = RecordsReader::open(dir)?;
    while reader.next_record()?.is_some() {}
    let path = dir.join(RECORDS_FILE);
    let file = OpenOptions::new()
        .append(true)
        .open(&path)
        .map_err(|e| io_err(&path, e))?;
    Ok(Prepared {
        dir: dir.to_path_buf(),
        header: reader.header().clone(),
        next: reader.next_unit(),
        file,
    })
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
        let done: Vec<Option<TrialRecord>> = (p.next..stop_at)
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
                Some(r)
            })
            .collect();
        let mut w = BufWriter::new(&mut p.file);
        let mut written = 0;
        for r in done.iter().map_while(Option::as_ref) {
            w.write_all(encode_line(r).as_bytes())
                .map_err(|e| io_err(&path, e))?;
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

/// Moves a trial simulated: its learning moves and every move of every evaluation run.
fn trial_moves(config: &crate::config::ExperimentConfig, r: &TrialRecord) -> u64 {
    config.learning.moves
        + r.policies.len() as u64 * config.evaluation.runs * config.evaluation.moves
}

/// What [`finish`] and [`merge`] wrote.
#[derive(Debug, Clone)]
pub struct Finished {
    /// The job.
    pub job: Job,
    /// The printed summary.
    pub summary: String,
    /// The summary as JSON (the findings and the rest; `--json` prints it).
    pub json: serde_json::Value,
    /// Moves simulated by the trials these files aggregate: every learning move and every
    /// move of every evaluation run.
    pub simulated_moves: u64,
}

/// The files of a finished run or merge, staged and not yet in place: the caller may add
/// its own (the report's figures, read from [`Pending::path`]) before [`Pending::commit`]
/// renames the whole set into place. Dropped uncommitted, nothing is written.
pub struct Pending {
    /// What was staged.
    pub finished: Finished,
    tx: Transaction,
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

#[derive(Serialize)]
struct StudyManifest<'a> {
    tool: &'static str,
    version: &'static str,
    #[serde(flatten)]
    build: crate::provenance::Build,
    kind: JobKind,
    trials_per_point: u64,
    points: usize,
    units: u64,
    /// Learning and evaluation moves simulated for these trials.
    simulated_moves: u64,
    /// The units these files aggregate (`null` for a whole job).
    shard: Option<Shard>,
    job: &'a Job,
    invocation: Invocation,
}

/// Stages every derived file of the complete run in `dir` (see [`merge`] for the files),
/// to be renamed into `dir` beside its records as one set.
pub fn finish(dir: &Path, invocation: Invocation) -> Result<Pending, StudyError> {
    write_results(&[dir.to_path_buf()], dir, invocation, false)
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
    write_results(inputs, out, invocation, true)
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

fn finding_cell(f: Option<bool>) -> &'static str {
    match f {
        Some(true) => "1",
        Some(false) => "0",
        None => "",
    }
}

fn trial_row(r: &TrialRecord) -> Vec<String> {
    let mut row = vec![
        r.trial.to_string(),
        r.n_policies().to_string(),
        r.settle_move.to_string(),
        r.final_policy.clone(),
    ];
    row.extend(r.findings.iter().map(|&f| finding_cell(f).to_string()));
    row.push((r.paper_like as u8).to_string());
    row.extend(r.last().means.iter().map(f64::to_string));
    row
}

fn csv_err(path: &Path, e: csv::Error) -> StudyError {
    StudyError::new(format!("cannot write {}: {e}", path.display()))
}

fn stage_rows(
    st: &mut Transaction,
    name: &str,
    header: &[String],
    rows: Vec<Vec<String>>,
) -> Result<(), StudyError> {
    st.csv(name, |w| {
        w.write_record(header)?;
        for r in rows {
            w.write_record(&r)?;
        }
        Ok(())
    })?;
    Ok(())
}

/// Streams the records of `inputs` in unit order into every result file in `out`. A merge
/// checks that the inputs tile the whole job and rewrites the records file; otherwise the one
/// input is `out` itself, whatever slice of the job it holds.
fn write_results(
    inputs: &[PathBuf],
    out: &Path,
    invocation: Invocation,
    merging: bool,
) -> Result<Pending, StudyError> {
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
    let mut tx = if merging {
        Transaction::whole(out, false)?
    } else {
        Transaction::into_dir(out)?
    };
    // On an error the transaction is dropped, and its staging directory with it.
    let finished = stage_all(&mut tx, readers, &job, shard, out, invocation, merging)?;
    Ok(Pending { finished, tx })
}

#[allow(clippy::too_many_arguments)]
fn stage_all(
    st: &mut Transaction,
    readers: Vec<(PathBuf, RecordsReader)>,
    job: &Job,
    shard: Shard,
    out: &Path,
    invocation: Invocation,
    restage_records: bool,
) -> Result<Finished, StudyError> {
    let sweep = job.kind == JobKind::Sweep;
    let keys = job.param_keys();
    let trials_name = if sweep {
        files::SWEEP_TRIALS
    } else {
        files::TRIALS
    };
    let trials_path = out.join(trials_name);
    let mut trials_csv = csv::Writer::from_writer(BufWriter::new(st.stream(trials_name)?));
    let header_row = if sweep {
        files::sweep_trial_columns(&keys)
    } else {
        files::trial_columns()
    };
    trials_csv
        .write_record(&header_row)
        .map_err(|e| csv_err(&trials_path, e))?;
    // The per-trial effects (SPEC §10), streamed beside the trials in the same order.
    let effects_name = if sweep {
        files::SWEEP_EFFECTS
    } else {
        files::EFFECTS_CSV
    };
    let effects_path = out.join(effects_name);
    let mut effects_csv = csv::Writer::from_writer(BufWriter::new(st.stream(effects_name)?));
    let effects_header = if sweep {
        files::sweep_effects_columns(&keys)
    } else {
        files::effects_columns()
    };
    effects_csv
        .write_record(&effects_header)
        .map_err(|e| csv_err(&effects_path, e))?;
    let ladders = (0..job.points.len())
        .map(|i| job.ladder(i))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| StudyError::new(e.to_string()))?;
    let records_path = out.join(RECORDS_FILE);
    let mut records = if restage_records {
        let mut w = BufWriter::new(st.stream(RECORDS_FILE)?);
        let h = Header {
            format: FORMAT.to_string(),
            job: job.clone(),
            shard,
        };
        w.write_all(encode_line(&h).as_bytes())
            .map_err(|e| io_err(&records_path, e))?;
        Some(w)
    } else {
        None
    };

    let mut all_rungs: Vec<u64> = ladders.iter().flatten().copied().collect();
    all_rungs.sort_unstable();
    all_rungs.dedup();

    // Per point: one aggregator at a time (units are point-major).
    let mut done: Vec<(usize, Aggregator)> = Vec::new();
    let mut current: Option<(usize, Aggregator)> = None;
    let mut point_rows: Vec<Vec<String>> = Vec::new();
    let mut point_finding_rows: Vec<Vec<String>> = Vec::new();
    let mut point_power_rows: Vec<Vec<String>> = Vec::new();
    let mut summary = String::new();
    let mut simulated_moves = 0u64;
    // A sweep's `--json`: per point, what `study --json` prints for a study.
    let per_point = std::cell::RefCell::new(Vec::new());
    let close = |(p, agg): (usize, Aggregator),
                 done: &mut Vec<(usize, Aggregator)>,
                 point_rows: &mut Vec<Vec<String>>,
                 point_finding_rows: &mut Vec<Vec<String>>,
                 point_power_rows: &mut Vec<Vec<String>>,
                 summary: &mut String| {
        if sweep {
            let params: Vec<String> = job.points[p]
                .params
                .iter()
                .map(|x| x.value.clone())
                .collect();
            let mut row = point_row(p, &params, &agg);
            row.extend(answer::point_cells(agg.power_effects(), &all_rungs));
            point_rows.push(row);
            for row in agg.findings_rows(false) {
                let mut r = vec![p.to_string()];
                r.extend(params.iter().cloned());
                r.extend(row);
                point_finding_rows.push(r);
            }
            for row in agg.power_effects().power_rows() {
                let mut r = vec![p.to_string()];
                r.extend(params.iter().cloned());
                r.extend(row);
                point_power_rows.push(r);
            }
            summary.push_str(&point_summary(job, p, &agg));
            let mut doc = agg.summary_json(job.points[p].config.seed);
            doc["point"] = serde_json::json!(p);
            doc["params"] = job.points[p]
                .params
                .iter()
                .map(|x| {
                    // The value's TOML text is JSON for numbers, booleans and strings.
                    let v = serde_json::from_str(&x.value).unwrap_or(serde_json::json!(x.value));
                    (x.key.clone(), v)
                })
                .collect::<serde_json::Map<_, _>>()
                .into();
            per_point.borrow_mut().push(doc);
        } else {
            done.push((p, agg));
        }
    };
    for (dir, mut reader) in readers {
        let s = reader.header().shard;
        while let Some(r) = reader.next_record()? {
            if let Some(w) = records.as_mut() {
                w.write_all(encode_line(&r).as_bytes())
                    .map_err(|e| io_err(&records_path, e))?;
            }
            if current.as_ref().is_none_or(|(p, _)| *p != r.point) {
                if let Some(c) = current.take() {
                    close(
                        c,
                        &mut done,
                        &mut point_rows,
                        &mut point_finding_rows,
                        &mut point_power_rows,
                        &mut summary,
                    );
                }
                let moves = job.points[r.point].config.learning.moves;
                let ladder = ladders[r.point].clone();
                current = Some((r.point, Aggregator::new(moves, ladder)));
            }
            let (_, agg) = current.as_mut().expect("set above");
            agg.push(&r);
            simulated_moves += trial_moves(&job.points[r.point].config, &r);
            let mut row: Vec<String> = Vec::with_capacity(header_row.len());
            if sweep {
                row.push(r.point.to_string());
                row.extend(job.points[r.point].params.iter().map(|x| x.value.clone()));
            }
            row.extend(trial_row(&r));
            trials_csv
                .write_record(&row)
                .map_err(|e| csv_err(&trials_path, e))?;
            let mut row: Vec<String> = Vec::with_capacity(effects_header.len());
            if sweep {
                row.push(r.point.to_string());
                row.extend(job.points[r.point].params.iter().map(|x| x.value.clone()));
            }
            row.push(r.trial.to_string());
            row.extend(answer::effect_cells(&r));
            effects_csv
                .write_record(&row)
                .map_err(|e| csv_err(&effects_path, e))?;
        }
        if reader.next_unit() != s.end {
            return Err(StudyError::new(format!(
                "{}: shard {}/{} is incomplete: {} of its {} trials are recorded (finish it with --resume {})",
                dir.display(),
                s.index,
                s.count,
                reader.next_unit() - s.start,
                s.len(),
                dir.display()
            )));
        }
    }
    if let Some(c) = current.take() {
        close(
            c,
            &mut done,
            &mut point_rows,
            &mut point_finding_rows,
            &mut point_power_rows,
            &mut summary,
        );
    }
    let mut inner = effects_csv
        .into_inner()
        .map_err(|e| io_err(&effects_path, e.into_error()))?;
    inner.flush().map_err(|e| io_err(&effects_path, e))?;
    let mut inner = trials_csv
        .into_inner()
        .map_err(|e| io_err(&trials_path, e.into_error()))?;
    inner.flush().map_err(|e| io_err(&trials_path, e))?;
    if let Some(mut w) = records {
        w.flush().map_err(|e| io_err(&records_path, e))?;
    }

    let json;
    if sweep {
        stage_rows(
            st,
            files::POINTS,
            &files::point_columns(&keys, &all_rungs),
            point_rows,
        )?;
        stage_rows(
            st,
            files::POINT_FINDINGS,
            &files::point_finding_columns(&keys),
            point_finding_rows,
        )?;
        stage_rows(
            st,
            files::POINT_POWER,
            &files::point_power_columns(&keys),
            point_power_rows,
        )?;
        json = serde_json::json!({
            "points": job.points.len(),
            "trials_per_point": job.trials,
            "results": per_point.take(),
        });
    } else {
        let agg = match done.pop() {
            Some((_, a)) => a,
            None => Aggregator::new(job.points[0].config.learning.moves, ladders[0].clone()),
        };
        let findings = files::FINDING_COLUMNS.map(String::from).to_vec();
        let tables = [
            (
                files::POWER,
                files::power_columns(),
                agg.power_effects().power_rows(),
            ),
            (files::BY_TIME, files::stat_columns("t"), agg.by_time_rows()),
            (
                files::BY_STAGE,
                files::stat_columns("stage"),
                agg.by_stage_rows(),
            ),
            (files::FINDINGS, findings.clone(), agg.findings_rows(false)),
            (
                files::FINDINGS_PAPER_LIKE,
                findings,
                agg.findings_rows(true),
            ),
            (
                files::DISTRIBUTIONS,
                files::DISTRIBUTION_COLUMNS.map(String::from).to_vec(),
                agg.distribution_rows(),
            ),
            (
                files::FINAL_POLICIES,
                files::FINAL_POLICY_COLUMNS.map(String::from).to_vec(),
                agg.final_policy_rows(),
            ),
        ];
        for (name, header, rows) in tables {
            stage_rows(st, name, &header, rows)?;
        }
        let c = &job.points[0].config;
        summary = agg.summary_text(c.seed, c.evaluation.runs);
        json = agg.summary_json(c.seed);
        st.json(files::SUMMARY_JSON, &json)?;
    }
    st.bytes(files::SUMMARY_TXT, summary.as_bytes())?;
    st.json(
        MANIFEST,
        &StudyManifest {
            tool: TOOL,
            version: env!("CARGO_PKG_VERSION"),
            build: crate::provenance::BUILD,
            kind: job.kind,
            trials_per_point: job.trials,
            points: job.points.len(),
            units: job.units(),
            simulated_moves,
            shard: (shard != Shard::whole(job.units())).then_some(shard),
            job,
            invocation,
        },
    )?;
    Ok(Finished {
        job: job.clone(),
        simulated_moves,
        summary,
        json,
    })
}

fn point_row(p: usize, params: &[String], agg: &Aggregator) -> Vec<String> {
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
    let mut row = vec![p.to_string()];
    row.extend(params.iter().cloned());
    row.push(agg.trials().to_string());
    row.push(opt(agg.n_policies_estimate().map(|e| e.mean)));
    row.push(opt(agg.settle_estimate().map(|e| e.mean)));
    row.push((agg.paper_like_trials() as f64 / agg.trials() as f64).to_string());
    for c in agg.findings() {
        let ci = c.interval();
        row.extend([
            c.holds.to_string(),
            c.trials.to_string(),
            opt(c.fraction()),
            opt(ci.map(|x| x.0)),
            opt(ci.map(|x| x.1)),
        ]);
    }
    for m in Measure::ALL {
        match agg.final_estimate(m) {
            Some(e) => {
                let hw = e.half_width();
                row.extend([
                    e.mean.to_string(),
                    opt(e.sd),
                    opt(hw.map(|h| e.mean - h)),
                    opt(hw.map(|h| e.mean + h)),
                ]);
            }
            None => row.extend(std::iter::repeat_n(String::new(), 4)),
        }
    }
    row
}

fn point_summary(job: &Job, p: usize, agg: &Aggregator) -> String {
    let params: Vec<String> = job.points[p]
        .params
        .iter()
        .map(|x| format!("{} = {}", x.key, x.value))
        .collect();
    let fr: Vec<String> = FINDING_IDS
        .iter()
        .zip(agg.findings())
        .map(|(id, c)| match c.fraction() {
            Some(f) => format!("{id} {f:.2}"),
            None => format!("{id} n/a"),
        })
        .collect();
    let np = agg.n_policies_estimate().map_or(0.0, |e| e.mean);
    format!(
        "point {p} ({}): {} trials, {np:.2} policies, {} runs per policy; {}\n{}",
        params.join(", "),
        agg.trials(),
        agg.runs(),
        fr.join(", "),
        super::answer::point_line(agg.power_effects())
    )
}
