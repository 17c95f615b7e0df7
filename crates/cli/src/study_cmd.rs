//! `entrobot study`, `entrobot sweep` and `entrobot merge`: many trials on all cores, with a
//! progress bar, clean interruption, resumption, and shards for a scheduler.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use clap::Args;
use entrobot_lab::config::Sources;
use entrobot_lab::results::Invocation;
use entrobot_lab::study::{self, Finished, Job, JobKind, Outcome, RunOptions, Shard, StudyError};
use indicatif::{ProgressBar, ProgressStyle};

use crate::flags::{self, ConfigFile, ForceFlag, Layer, LearnerFlag, SeedFlag};
use crate::out_rule::{self, Writer};
use crate::signals;

/// Units per block per thread: a block is at most this many trials per thread in memory, and
/// an interruption loses at most one block.
const BLOCK_PER_THREAD: u64 = 32;

/// The trials of a study unless `--trials` says.
const STUDY_TRIALS: u64 = 1000;

#[derive(Args, Debug)]
pub struct StudyArgs {
    #[command(flatten)]
    config: ConfigFile,
    /// Learning trials (trial i is `reproduce --trial i`).
    #[arg(long, default_value_t = STUDY_TRIALS, value_parser = flags::at_least_one, allow_negative_numbers = true)]
    trials: u64,
    /// Frozen evaluation runs per policy R [default: evaluation.runs of the configuration,
    /// 100 unless --config sets it].
    #[arg(long, value_parser = flags::at_least_one, allow_negative_numbers = true)]
    runs: Option<u64>,
    /// Also decide every finding on the first r runs of each policy, for each r of this
    /// comma-separated list (power.csv) [default: 1, 2, 5, 10, 20, 50, … below R, and R;
    /// r > R is refused].
    #[arg(long, value_name = "r,r,...", value_parser = parse_ladder)]
    power_ladder: Option<Ladder>,
    #[command(flatten)]
    seed: SeedFlag,
    #[command(flatten)]
    learner: LearnerFlag,
    /// Finish the interrupted study in DIR (its settings are read from DIR).
    #[arg(long, value_name = "DIR",
          conflicts_with_all = ["out", "shard", "force", "config", "trials", "runs", "seed", "learner", "power_ladder"])]
    resume: Option<PathBuf>,
    #[command(flatten)]
    common: Common,
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// The sweep plan (see README: Sweeps).
    #[arg(value_name = "PLAN.toml", required_unless_present = "resume")]
    plan: Option<PathBuf>,
    /// Base configuration under the plan's `[config]` (flags override both).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Trials per point [default: the plan's `trials`, else 100].
    #[arg(long, value_parser = flags::at_least_one, allow_negative_numbers = true)]
    trials: Option<u64>,
    /// Master seed of every point, unless the plan sets or sweeps `seed` [default: 1].
    #[arg(long, value_parser = flags::seed, allow_negative_numbers = true)]
    seed: Option<u64>,
    /// Also decide every finding on the first r runs of each policy, for each r of this
    /// comma-separated list (point_power.csv) [default: the ladder of docs/model.md §10 for
    /// each point's runs per policy; r above a point's runs is refused].
    #[arg(long, value_name = "r,r,...", value_parser = parse_ladder)]
    power_ladder: Option<Ladder>,
    #[command(flatten)]
    learner: LearnerFlag,
    /// Finish the interrupted sweep in DIR (its settings are read from DIR).
    #[arg(long, value_name = "DIR",
          conflicts_with_all = ["out", "shard", "force", "plan", "config", "trials", "seed", "learner", "power_ladder"])]
    resume: Option<PathBuf>,
    #[command(flatten)]
    common: Common,
}

#[derive(Args, Debug)]
struct Common {
    /// Worker threads, 1 to 1024, never more than the trials left to run [default: all
    /// cores].
    #[arg(long, value_parser = flags::threads, allow_negative_numbers = true)]
    threads: Option<u64>,
    /// Output directory (a shard writes into DIR/shard-I-of-N) [default: `study` for a study,
    /// `sweep` for a sweep]: missing or empty; a study or sweep there is resumed with
    /// --resume, and replaced (as anything else there) only with --force.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    #[command(flatten)]
    force: ForceFlag,
    /// Run only shard I of N (from 1); without it, Slurm's SLURM_ARRAY_TASK_ID,
    /// SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT choose the shard when set.
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// Print the findings (and the rest of the summary) as JSON; a sweep prints the points
    /// and, under `results`, each point's summary as a study prints it, with its `point` and
    /// `params`.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
pub struct MergeArgs {
    /// Shard directories of one study or sweep, or a directory holding them
    /// (`shard-*-of-N`, as shard runs sharing one --out write them).
    #[arg(value_name = "DIR", required = true)]
    dirs: Vec<PathBuf>,
    /// Output directory: missing or empty; anything there (an earlier merge too) is replaced
    /// only with --force.
    #[arg(long, value_name = "OUT")]
    out: PathBuf,
    #[command(flatten)]
    force: ForceFlag,
    /// Print the findings as JSON.
    #[arg(long)]
    json: bool,
}

/// The rungs of `--power-ladder` (one value to clap, not a list of values).
#[derive(Debug, Clone)]
struct Ladder(Vec<u64>);

fn parse_ladder(text: &str) -> Result<Ladder, String> {
    entrobot_lab::effects::parse_ladder(text)
        .map(Ladder)
        .map_err(|e| e.to_string())
}

/// The shard from `--shard I/N`, else from Slurm's array variables, else none.
fn resolve_shard(flag: Option<&str>) -> Result<Option<(u64, u64)>> {
    if let Some(s) = flag {
        return Ok(Some(Shard::parse(s)?));
    }
    let var = |k: &str| std::env::var(k).ok().filter(|v| !v.trim().is_empty());
    let (Some(id), Some(min), Some(count)) = (
        var("SLURM_ARRAY_TASK_ID"),
        var("SLURM_ARRAY_TASK_MIN"),
        var("SLURM_ARRAY_TASK_COUNT"),
    ) else {
        return Ok(None);
    };
    let num = |k: &str, v: &str| -> Result<u64> {
        v.trim()
            .parse()
            .with_context(|| format!("{k}={v}: not a number"))
    };
    let (id, min, count) = (
        num("SLURM_ARRAY_TASK_ID", &id)?,
        num("SLURM_ARRAY_TASK_MIN", &min)?,
        num("SLURM_ARRAY_TASK_COUNT", &count)?,
    );
    if id < min || id - min + 1 > count {
        bail!(
            "SLURM_ARRAY_TASK_ID={id} with SLURM_ARRAY_TASK_MIN={min} and SLURM_ARRAY_TASK_COUNT={count}: not a shard (use a contiguous array such as --array=1-{count})"
        );
    }
    Ok(Some((id - min + 1, count)))
}

/// A rate of `unit` per second with the precision it deserves: `648 trials/s`,
/// `1.2 k trials/s`, `12 k trials/s`, `3.4 M moves/s`, `6.5 trials/s`, `0.50 trials/s` (two
/// significant digits at least, never a long tail of decimals).
pub(crate) fn rate_text(per_s: f64, unit: &str) -> String {
    if !per_s.is_finite() || per_s <= 0.0 {
        return format!("0 {unit}/s");
    }
    let (v, prefix) = [(1e12, "T "), (1e9, "G "), (1e6, "M "), (1e3, "k ")]
        .into_iter()
        .find(|&(scale, _)| per_s >= scale)
        .map_or((per_s, ""), |(scale, p)| (per_s / scale, p));
    let decimals = if v >= 10.0 {
        0
    } else if v >= 1.0 {
        1
    } else {
        2
    };
    format!("{v:.decimals$} {prefix}{unit}/s")
}

/// Progress on stderr: a bar on a terminal, plain lines every few seconds otherwise. Rates
/// count only the trials and moves of this process (not those a resumed run found done).
struct Progress {
    bar: Option<ProgressBar>,
    label: &'static str,
    total: u64,
    initial: u64,
    done: AtomicU64,
    moves: AtomicU64,
    started: Instant,
    last_line: Mutex<Instant>,
}

impl Progress {
    fn new(label: &'static str, total: u64, initial: u64) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(total).with_style(
                ProgressStyle::with_template(
                    "{prefix} [{elapsed_precise}] {wide_bar} {pos}/{len} trials  {rate}  ETA {eta}",
                )
                .expect("a valid template")
                .with_key(
                    "rate",
                    move |state: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
                        let run = state.pos().saturating_sub(initial) as f64;
                        let secs = state.elapsed().as_secs_f64().max(1e-9);
                        let _ = w.write_str(&rate_text(run / secs, "trials"));
                    },
                ),
            );
            b.set_prefix(label);
            b.set_position(initial);
            b.reset_eta();
            b
        });
        Progress {
            bar,
            label,
            total,
            initial,
            done: AtomicU64::new(initial),
            moves: AtomicU64::new(0),
            started: Instant::now(),
            last_line: Mutex::new(Instant::now()),
        }
    }

    /// One trial of `moves` simulated moves done.
    fn tick(&self, moves: u64) {
        self.moves.fetch_add(moves, Ordering::Relaxed);
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(b) = &self.bar {
            b.inc(1);
            return;
        }
        let mut last = self.last_line.lock().expect("not poisoned");
        if last.elapsed() >= Duration::from_secs(5) || done == self.total {
            *last = Instant::now();
            let secs = self.started.elapsed().as_secs_f64();
            let rate = (done - self.initial) as f64 / secs.max(1e-9);
            let eta = (self.total - done) as f64 / rate.max(1e-9);
            eprintln!(
                "{}: {done}/{} trials, {}, ETA {eta:.0} s",
                self.label,
                self.total,
                rate_text(rate, "trials")
            );
        }
    }

    /// Trials and moves this process ran.
    fn this_process(&self) -> (u64, u64) {
        (
            self.done.load(Ordering::Relaxed) - self.initial,
            self.moves.load(Ordering::Relaxed),
        )
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.abandon();
        }
    }
}

/// A pool of `threads` workers (all cores when `None`), at most `left`.
fn pool(threads: Option<u64>, left: u64) -> Result<rayon::ThreadPool> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get() as u64);
    let n = threads.unwrap_or(cores).min(left);
    rayon::ThreadPoolBuilder::new()
        .num_threads(n as usize)
        .build()
        .context("cannot start the worker threads")
}

fn invocation(started: Instant) -> Invocation {
    Invocation {
        command_line: std::env::args().collect(),
        wall_time_s: started.elapsed().as_secs_f64(),
    }
}

/// The command that runs jobs of `kind`.
fn command(kind: JobKind) -> &'static str {
    match kind {
        JobKind::Study => "study",
        JobKind::Sweep => "sweep",
    }
}

/// Runs (or resumes) a job of `kind` to completion and writes its files (refusing a
/// directory that holds the other kind); exits 130 on SIGINT, 143 on SIGTERM, after the
/// block in progress.
fn execute(
    prepared: Result<study::Prepared, StudyError>,
    common: &Common,
    kind: JobKind,
    started: Instant,
    out: &mut dyn Write,
) -> Result<()> {
    let label = command(kind);
    let mut prepared = prepared?;
    let held = prepared.header().job.kind;
    if held != kind {
        bail!(
            "{} holds a {}: resume it with entrobot {} --resume",
            prepared.dir().display(),
            command(held),
            command(held)
        );
    }
    if let Some(w) = prepared.warning() {
        eprintln!("{w}");
    }
    let shard = prepared.header().shard;
    // A complete run given to --resume: its files are rewritten only if they differ.
    let complete = prepared.done() == shard.len();
    // No more threads than trials left: an idle thread only costs its start-up.
    let left = shard.len().saturating_sub(prepared.done()).max(1);
    let pool = pool(common.threads, left)?;
    let progress = Progress::new(label, shard.len(), prepared.done());
    let tick = |moves| progress.tick(moves);
    let opts = RunOptions {
        block: BLOCK_PER_THREAD * pool.current_num_threads() as u64,
        stop: &signals::STOP,
        progress: &tick,
    };
    // A signal now stops the run after the block in progress (every finished block stays
    // recorded), then exits 130 (SIGINT) or 143 (SIGTERM).
    signals::defer();
    let outcome = pool.install(|| study::run_units(&mut prepared, &opts));
    progress.finish();
    let dir = prepared.dir().to_path_buf();
    let (done, total) = (prepared.done(), shard.len());
    // The records file closes; the directory stays locked until its derived files are in.
    let _lock = prepared.into_lock();
    signals::exit_if_received(|| {
        eprintln!(
            "interrupted: {done} of {total} trials are recorded in {}; finish with: entrobot {label} --resume {}",
            dir.display(),
            dir.display()
        );
    });
    if let Outcome::Interrupted { .. } = outcome? {
        bail!("{label}: the run stopped before its last trial");
    }
    let unchanged = complete.then_some(dir.as_path());
    let finished = with_figures(study::finish(&dir, invocation(started))?, unchanged)?;
    print_finished(&finished, &dir, common.json, out)?;
    let seconds = started.elapsed().as_secs_f64();
    let (ran, moves) = progress.this_process();
    let resumed = if ran < shard.len() {
        format!(" ({} were recorded before)", shard.len() - ran)
    } else {
        String::new()
    };
    eprintln!(
        "{label}: {} trials done{resumed}; this run: {ran} trials in {seconds:.2} s ({moves} simulated moves, {} on {} threads)",
        shard.len(),
        rate_text(moves as f64 / seconds, "moves"),
        pool.current_num_threads()
    );
    Ok(())
}

/// Adds the report's figures and page, drawn from the staged files, to the staged set and
/// renames the whole set into place — unless `unchanged` (the directory of a run that was
/// complete before this process) already holds every staged file with the same bytes (its
/// `manifest.json` aside, which records this run's time and command line): then nothing is
/// written, and resuming a complete run is a no-op.
fn with_figures(mut pending: study::Pending, unchanged: Option<&Path>) -> Result<Finished> {
    let files = match pending.finished.job.kind {
        JobKind::Study => entrobot_report::study::render_study(pending.path())?,
        JobKind::Sweep => entrobot_report::study::render_sweep(pending.path())?,
    };
    for (path, bytes) in &files {
        pending.add(path, bytes)?;
    }
    if let Some(dir) = unchanged
        && holds_staged(dir, pending.path())
    {
        // Dropped uncommitted: the staging directory is removed.
        let study::Pending { finished, .. } = pending;
        return Ok(finished);
    }
    Ok(pending.commit()?)
}

/// Whether `dir` holds a `manifest.json` and every file staged in `staging` but that one,
/// byte for byte.
fn holds_staged(dir: &Path, staging: &Path) -> bool {
    let manifest = Path::new(entrobot_lab::results::MANIFEST);
    if !dir.join(manifest).is_file() {
        return false;
    }
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(staging.join(&rel)) else {
            return false;
        };
        for e in entries.flatten() {
            let rel = rel.join(e.file_name());
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                stack.push(rel);
            } else if rel != manifest
                && std::fs::read(staging.join(&rel)).ok() != std::fs::read(dir.join(&rel)).ok()
            {
                return false;
            }
        }
    }
    true
}

fn print_finished(f: &Finished, dir: &Path, json: bool, out: &mut dyn Write) -> Result<()> {
    if json {
        writeln!(out, "{}", serde_json::to_string_pretty(&f.json)?)?;
    } else {
        write!(out, "{}", f.summary)?;
        writeln!(out, "\nResults written to {}/", dir.display())?;
    }
    Ok(())
}

/// The part of a whole job's `estimate` that a shard of `len` of its `units` runs (its moves
/// and output; the memory per thread is the same).
fn shard_share(
    mut estimate: entrobot_lab::limits::Estimate,
    len: u64,
    units: u64,
) -> entrobot_lab::limits::Estimate {
    if units > 0 && len < units {
        let part = |n: u128| n.saturating_mul(len as u128) / units as u128;
        estimate.moves = part(estimate.moves);
        estimate.output = part(estimate.output);
    }
    estimate
}

/// The output directory of a run: `out`, or `out/shard-I-of-N` for a shard.
fn shard_dir(out: &Path, shard: &Shard) -> PathBuf {
    if shard.count == 1 {
        out.to_path_buf()
    } else {
        out.join(format!("shard-{}-of-{}", shard.index, shard.count))
    }
}

/// Starts a new run of `job` in `--out` (or its shard directory), by the rule of `--out`: a
/// missing or empty directory, or with `--force` one whose contents are replaced as a whole.
fn new_run(job: Job, common: &Common, writer: Writer) -> Result<study::Prepared> {
    let units = job.units();
    let shard = match resolve_shard(common.shard.as_deref())? {
        Some((i, n)) => Shard::of(i, n, units)?,
        None => Shard::whole(units),
    };
    let out = common.out.clone().unwrap_or_else(|| {
        PathBuf::from(match writer {
            Writer::Sweep => "sweep",
            _ => "study",
        })
    });
    // Sized before the directory is touched: this shard's trials, on its threads.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get() as u64);
    let threads = common.threads.unwrap_or(cores).min(shard.len().max(1));
    let estimate = entrobot_lab::limits::study(
        command(job.kind),
        job.points.iter().map(|p| &p.config),
        job.trials,
        threads,
    );
    let estimate = shard_share(estimate, shard.len(), units);
    flags::check_size(&estimate, &common.force, Some(&out))?;
    let force = common.force.force;
    let dir = shard_dir(&out, &shard);
    if shard.count != 1 {
        out_rule::check_shards_parent(&out, writer, force)?;
    }
    // What a killed writer left beside the directory first (an old result moved aside).
    entrobot_lab::results::clean_beside(&dir);
    let accepted = out_rule::check_out(&dir, writer, force)?;
    let prepared = if accepted.replace {
        entrobot_lab::results::replace_dir(&dir, || study::prepare_new(&dir, job, shard))?
    } else {
        // A signal waits for the directory, its lock and its header line to be written.
        entrobot_lab::results::uninterrupted(|| study::prepare_new(&dir, job, shard))?
    };
    Ok(prepared)
}

pub fn cmd_study(a: StudyArgs, started: Instant, out: &mut dyn Write) -> Result<()> {
    let prepared = match &a.resume {
        Some(dir) => study::prepare_resume(dir, JobKind::Study),
        None => {
            // The study evaluates with the configuration's runs per policy (one number means
            // one thing everywhere: `reproduce` uses the same); --runs overrides.
            let runs = crate::flags::KeyFlag("evaluation.runs", "--runs", a.runs);
            let config = a.config.load(&[&a.seed, &runs, &a.learner])?;
            let mut job = Job::study(config.into_config(), a.trials);
            job.power_ladder = a.power_ladder.clone().map(|l| l.0);
            job.check_ladders()?;
            Ok(new_run(job, &a.common, Writer::Study)?)
        }
    };
    execute(prepared, &a.common, JobKind::Study, started, out)
}

pub fn cmd_sweep(a: SweepArgs, started: Instant, out: &mut dyn Write) -> Result<()> {
    let prepared = match (&a.resume, &a.plan) {
        (Some(dir), _) => study::prepare_resume(dir, JobKind::Sweep),
        (None, None) => bail!("give the sweep plan, or --resume DIR"),
        (None, Some(plan_path)) => {
            let text = std::fs::read_to_string(plan_path)
                .with_context(|| format!("cannot read plan {}", plan_path.display()))?;
            // Under the plan: a plan that sets or sweeps learner.kind or seed still sets them
            // per point.
            let mut base = Sources::new();
            if let Some(path) = &a.config {
                base.file(path)?;
            }
            a.learner.apply(&mut base)?;
            crate::flags::set_flag(&mut base, "seed", "--seed", a.seed)?;
            let plan = study::parse_plan(&text, &plan_path.display().to_string(), &base, a.trials)?;
            let mut job = plan.job;
            job.power_ladder = a.power_ladder.clone().map(|l| l.0);
            job.check_ladders()?;
            Ok(new_run(job, &a.common, Writer::Sweep)?)
        }
    };
    execute(prepared, &a.common, JobKind::Sweep, started, out)
}

/// The shard directories `dirs` name: each one itself, or for a directory that holds no
/// records of its own, the `shard-I-of-N` directories in it, by `I`.
fn shard_dirs(dirs: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut all = Vec::new();
    for dir in dirs {
        if !dir.is_dir() || dir.join(study::RECORDS_FILE).exists() {
            all.push(dir.clone());
            continue;
        }
        let entries =
            std::fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))?;
        let mut shards: Vec<(u64, u64, PathBuf)> = Vec::new();
        for entry in entries {
            let entry = entry.with_context(|| format!("cannot read {}", dir.display()))?;
            let name = entry.file_name();
            let Some((i, n)) = name.to_str().and_then(shard_name) else {
                continue;
            };
            if entry.path().is_dir() {
                shards.push((n, i, entry.path()));
            }
        }
        if shards.is_empty() {
            // Not a shard and holds none: merge says what is missing.
            all.push(dir.clone());
        } else {
            shards.sort();
            all.extend(shards.into_iter().map(|(_, _, p)| p));
        }
    }
    Ok(all)
}

/// `(I, N)` of a directory named `shard-I-of-N`.
fn shard_name(name: &str) -> Option<(u64, u64)> {
    let (i, n) = name.strip_prefix("shard-")?.split_once("-of-")?;
    let all_digits = |t: &str| !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit());
    (all_digits(i) && all_digits(n)).then(|| Some((i.parse().ok()?, n.parse().ok()?)))?
}

pub fn cmd_merge(a: MergeArgs, started: Instant, out: &mut dyn Write) -> Result<()> {
    let dirs = shard_dirs(&a.dirs)?;
    if a.force.force {
        refuse_out_holding_input(&a.out, &dirs)?;
    }
    // Held (with the locks of what it replaces) until the merged directory is in place.
    let accepted = out_rule::check_out(&a.out, Writer::Merge, a.force.force)?;
    let pending = study::merge_into(&dirs, &a.out, invocation(started), accepted.replace)?;
    let finished = with_figures(pending, None)?;
    drop(accepted);
    print_finished(&finished, &a.out, a.json, out)
}

/// Refuses a `merge --force --out` that is one of the shard directories or holds one (it
/// would be replaced with the inputs in it).
fn refuse_out_holding_input(out: &Path, inputs: &[PathBuf]) -> Result<()> {
    let Ok(o) = std::fs::canonicalize(out) else {
        return Ok(());
    };
    if let Some(i) = inputs
        .iter()
        .find(|i| std::fs::canonicalize(i).is_ok_and(|i| i.starts_with(&o)))
    {
        bail!(
            "merge: --out {} is or holds one of the shards ({}), which --force does not replace; choose another directory",
            out.display(),
            i.display()
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{rate_text, shard_name};

    #[test]
    fn rates_print_with_sensible_precision() {
        assert_eq!(rate_text(648.3518, "trials"), "648 trials/s");
        assert_eq!(rate_text(1234.5, "trials"), "1.2 k trials/s");
        assert_eq!(rate_text(12_345.0, "moves"), "12 k moves/s");
        assert_eq!(rate_text(81.6e6, "moves"), "82 M moves/s");
        assert_eq!(rate_text(6.48, "trials"), "6.5 trials/s");
        assert_eq!(rate_text(0.5, "trials"), "0.50 trials/s");
        assert_eq!(rate_text(0.0, "moves"), "0 moves/s");
    }

    #[test]
    fn shard_names() {
        assert_eq!(shard_name("shard-2-of-10"), Some((2, 10)));
        assert_eq!(shard_name("shard-2-of-"), None);
        assert_eq!(shard_name("shard-x-of-2"), None);
        assert_eq!(shard_name("records.jsonl"), None);
    }
}
