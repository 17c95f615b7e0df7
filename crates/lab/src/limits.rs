//! The size of a request, estimated before anything is allocated: the simulated moves, the
//! bytes of memory and the bytes of output of each command, and the checks against the
//! limits (`entrobot learn`, `evaluate`, `reproduce`, `study`, `sweep`).
//!
//! A request is refused up front, with its estimate, when it asks for more than
//! [`MAX_MOVES`] simulated moves (unless forced), when its memory would exceed the smaller of
//! the address-space limit (`ulimit -v`) and the available memory, or when its output would
//! not fit the free disk of its output directory. The estimates count what the code holds
//! (the moves of a learning trial that writes `learning.csv`, every run's counts and
//! measures, the first run's trajectory) with the sizes of the types that hold it; commands
//! that stream (`learn` keeps no move, `evaluate` aggregates runs as they finish) hold a
//! bounded amount whatever they are asked.

use std::mem::size_of;
use std::path::Path;

use entrobot_sim::lanes::{LaneRun, RobotBatch};
use entrobot_sim::{LearnerKind, LearningStep, PolicyRecord, Pose, RolloutStep};

use crate::config::{EvaluatedPolicies, ExperimentConfig};
use crate::experiment::{CHECKPOINT_EVERY, EVALUATION_BLOCK};
use crate::measures::{RunCounts, RunMeasures, SequenceMeasures};

/// The most simulated moves a request may ask for unless forced (`--force`): 10^10, minutes
/// to hours of work on one machine.
pub const MAX_MOVES: u64 = 10_000_000_000;

/// The most points a sweep's `[grid]` may have (the product of its lists' lengths): every
/// point is planned, with its whole configuration, before any is run.
pub const MAX_GRID_POINTS: u64 = 100_000;

/// Memory of a planned sweep point (its configuration and swept values), for messages.
pub const BYTES_PER_PLANNED_POINT: u64 = 2_048;

/// Memory every command holds whatever it is asked: the program, its tables, a few buffers.
const BASE_MEMORY: u128 = 16 << 20;

/// Bytes per move of `learning.csv` (and of the replay page that draws it), and of the report
/// reading it back.
const OUTPUT_PER_LEARNING_MOVE: u128 = 140;
/// Memory per learning move while a reproduction's report reads `learning.csv` back.
const READBACK_PER_LEARNING_MOVE: u128 = 96;
/// Bytes per row of `runs.csv` (one frozen run of one policy).
const OUTPUT_PER_RUN: u128 = 450;
/// Bytes per move of `trajectories.csv` (each policy's first run).
const OUTPUT_PER_TRAJECTORY_MOVE: u128 = 80;
/// Bytes per policy of `policies.csv`, `summary.csv`, `findings.json` and the figures.
const OUTPUT_PER_POLICY: u128 = 4_096;
/// Bytes of a results directory whatever its size (manifest, report page, figures).
const OUTPUT_BASE: u128 = 512 << 10;
/// Bytes per trial of a study's `records.jsonl` and derived tables, per evaluated policy.
const OUTPUT_PER_TRIAL_POLICY: u128 = 1_024;
/// Bytes per trial of a study's records whatever its policies.
const OUTPUT_PER_TRIAL: u128 = 2_048;

/// What a request would take.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Estimate {
    /// The command (`learn`, `evaluate`, …).
    pub command: &'static str,
    /// The keys that size it, with their values (`learning.moves = 1000000000`).
    pub request: String,
    /// Simulated moves (a lower bound where the policies are not known before learning).
    pub moves: u128,
    /// Bytes of memory at the peak.
    pub memory: u128,
    /// Bytes written to `--out` (0 for a command that only prints).
    pub output: u128,
}

/// A request refused for its size: one line with the request, the estimate and the limit.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct LimitError(pub String);

/// The policies a learning trial of `config` evaluates, at least: every checkpoint and the
/// final policy, or (evaluating the history, unknown before learning) one.
pub fn policies_at_least(config: &ExperimentConfig) -> u64 {
    match config.evaluation.policies {
        EvaluatedPolicies::History => 1,
        EvaluatedPolicies::Checkpoints => config.learning.moves.div_ceil(CHECKPOINT_EVERY) + 1,
    }
}

fn u(n: u64) -> u128 {
    n as u128
}

fn size<T>() -> u128 {
    size_of::<T>() as u128
}

/// Memory of the learner itself: the Monte Carlo learner keeps its pending episode.
fn learner_memory(config: &ExperimentConfig) -> u128 {
    let l = &config.learning;
    match config.learner.kind {
        LearnerKind::MonteCarlo => u(l.episode_length.min(l.moves)) * size::<(usize, usize, f64)>(),
        _ => 0,
    }
}

/// Memory of the records of `policies` evaluated policies (their policy and record).
fn policy_memory(policies: u128) -> u128 {
    policies * (size::<PolicyRecord>() + 64)
}

/// `entrobot learn`: the trial streams its moves (none is kept), only the policy history.
pub fn learn(config: &ExperimentConfig) -> Estimate {
    let moves = config.learning.moves;
    Estimate {
        command: "learn",
        request: format!("learning.moves = {moves}"),
        moves: u(moves),
        memory: BASE_MEMORY + learner_memory(config),
        output: 0,
    }
}

/// `entrobot evaluate`: runs aggregated as they finish, a block of them at a time.
pub fn evaluate(config: &ExperimentConfig) -> Estimate {
    let e = &config.evaluation;
    let block = u(EVALUATION_BLOCK.min(e.runs));
    Estimate {
        command: "evaluate",
        request: format!(
            "evaluation.runs = {} × evaluation.moves = {}",
            e.runs, e.moves
        ),
        moves: u(e.runs) * u(e.moves),
        memory: BASE_MEMORY + block * (size::<LaneRun<'static>>() + size::<RunCounts>()),
        output: 0,
    }
}

/// `entrobot reproduce` with `policies` evaluated policies (`known` after learning; before
/// it, [`policies_at_least`]): every learning move kept for `learning.csv`, every run's
/// counts, sequences and measures, each policy's first-run trajectory, and the files.
pub fn reproduce(config: &ExperimentConfig, policies: u64, known: bool) -> Estimate {
    let (l, e) = (&config.learning, &config.evaluation);
    let (p, runs, moves) = (u(policies), u(e.runs), u(e.moves));
    let per_run = size::<LaneRun<'static>>()
        + size::<RunCounts>()
        + size::<RunMeasures>()
        + size::<SequenceMeasures>()
        + 2 * moves;
    let memory = BASE_MEMORY
        + learner_memory(config)
        + u(l.moves) * (size::<LearningStep<Pose>>() + READBACK_PER_LEARNING_MOVE)
        + policy_memory(p)
        + p * runs * per_run
        + p * moves * size::<RolloutStep<Pose>>();
    let output = OUTPUT_BASE
        + u(l.moves) * OUTPUT_PER_LEARNING_MOVE
        + p * (runs * OUTPUT_PER_RUN + moves * OUTPUT_PER_TRAJECTORY_MOVE + OUTPUT_PER_POLICY);
    Estimate {
        command: "reproduce",
        request: format!(
            "learning.moves = {} + {} × evaluation.runs = {} × evaluation.moves = {}",
            l.moves,
            match (policies, known) {
                (1, true) => "1 policy".to_string(),
                (p, true) => format!("{p} policies"),
                (p, false) => format!("at least {p} polic{}", if p == 1 { "y" } else { "ies" }),
            },
            e.runs,
            e.moves
        ),
        moves: u(l.moves) + p * runs * moves,
        memory,
        output,
    }
}

/// Bytes of the JSON text of one learning move, of one run's measures, in the documents the
/// Python functions return (held beside the values they are made from).
const JSON_PER_LEARNING_MOVE: u128 = 200;
const JSON_PER_RUN: u128 = 400;

/// A function of the Python package's `entrobot.lab`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PythonCall {
    /// `learn`: keeps every move of its trial.
    Learn,
    /// `evaluate`: keeps every run's measures.
    Evaluate,
    /// `reproduce`: keeps the whole reproduction.
    Reproduce,
}

/// What a function of the Python package's `entrobot.lab` holds: it keeps what the command
/// of its name streams or writes, and returns it as one JSON text. Only memory is checked
/// for these (a Python caller may ask for as many moves as it likes).
pub fn python(config: &ExperimentConfig, call: PythonCall) -> Estimate {
    let (l, e) = (&config.learning, &config.evaluation);
    match call {
        PythonCall::Learn => Estimate {
            command: "entrobot.lab.learn",
            request: format!("learning.moves = {}", l.moves),
            moves: u(l.moves),
            memory: BASE_MEMORY
                + learner_memory(config)
                + u(l.moves) * (size::<LearningStep<Pose>>() + JSON_PER_LEARNING_MOVE),
            output: 0,
        },
        PythonCall::Evaluate => {
            let streamed = evaluate(config);
            Estimate {
                command: "entrobot.lab.evaluate",
                memory: streamed.memory + u(e.runs) * (size::<RunMeasures>() + JSON_PER_RUN),
                ..streamed
            }
        }
        PythonCall::Reproduce => {
            let kept = reproduce(config, policies_at_least(config), false);
            Estimate {
                command: "entrobot.lab.reproduce",
                // The document's text is about as large as the files it stands for.
                memory: kept.memory + kept.output,
                output: 0,
                ..kept
            }
        }
    }
}

/// Bytes per robot of `entrobot.RobotVectorEnv` beyond its lanes: its move count and reset
/// flag in Rust, and on the Python side the arrays a step fills and keeps (observations,
/// rewards, poses, flags, move counts: about 20 words) and the numpy `Generator` of a robot
/// reset without a seed (about 0.9 kB, measured with `tracemalloc`).
const PYTHON_PER_VECTOR_ROBOT: u128 = 1_200;

/// What `entrobot.RobotVectorEnv(num_envs = robots)` holds: every robot's lanes
/// ([`RobotBatch::BYTES_PER_ROBOT`]) and what the environment keeps per robot beside them.
/// Only memory is checked (it simulates nothing until stepped).
pub fn python_vector_env(robots: u64) -> Estimate {
    Estimate {
        command: "entrobot.RobotVectorEnv",
        request: format!("num_envs = {robots}"),
        moves: 0,
        memory: BASE_MEMORY
            + u(robots) * (RobotBatch::BYTES_PER_ROBOT as u128 + PYTHON_PER_VECTOR_ROBOT),
        output: 0,
    }
}

/// What `entrobot.protocol.evaluate` holds for `policies` robot policies on `RobotEnv` (the
/// lab's checkpoint evaluation): every run of every policy, with its streams, counts and
/// measures, its row of the checkpoints document and that row's JSON text. Only memory is
/// checked, as for the other Python functions.
pub fn python_checkpoints(config: &ExperimentConfig, policies: u64) -> Estimate {
    let e = &config.evaluation;
    let per_run = size::<LaneRun<'static>>()
        + 2 * size::<RunMeasures>()
        + size::<[u64; 16]>()
        + size::<[Option<f64>; 6]>()
        + JSON_PER_RUN;
    Estimate {
        command: "entrobot.protocol.evaluate",
        request: format!("{policies} policies × evaluation.runs = {}", e.runs),
        moves: u(policies) * u(e.runs) * u(e.moves),
        memory: BASE_MEMORY + u(policies) * u(e.runs) * per_run,
        output: 0,
    }
}

/// `entrobot study` or `sweep`: `trials` trials of each configuration of `points`, `threads`
/// trials at a time (each holding its learning moves and its runs' counts and measures).
pub fn study<'a>(
    command: &'static str,
    points: impl IntoIterator<Item = &'a ExperimentConfig>,
    trials: u64,
    threads: u64,
) -> Estimate {
    let (mut moves, mut peak, mut output, mut n) = (0u128, 0u128, OUTPUT_BASE, 0u64);
    let mut first = None;
    for config in points {
        let (l, e) = (&config.learning, &config.evaluation);
        let p = u(policies_at_least(config));
        let per_trial_moves = u(l.moves) + p * u(e.runs) * u(e.moves);
        moves = moves.saturating_add(u(trials).saturating_mul(per_trial_moves));
        let trial_memory = learner_memory(config)
            + u(l.moves) * size::<LearningStep<Pose>>()
            + policy_memory(p)
            + p * u(e.runs)
                * (size::<LaneRun<'static>>() + size::<RunCounts>() + size::<RunMeasures>());
        peak = peak.max(trial_memory);
        output = output.saturating_add(
            u(trials).saturating_mul(OUTPUT_PER_TRIAL + p * OUTPUT_PER_TRIAL_POLICY),
        );
        first.get_or_insert((l.moves, e.runs, e.moves));
        n += 1;
    }
    let (lm, er, em) = first.unwrap_or_default();
    let request = if n == 1 {
        format!(
            "{trials} trials × (learning.moves = {lm} + evaluation.runs = {er} × evaluation.moves = {em} per policy)"
        )
    } else {
        format!("{n} points × {trials} trials")
    };
    Estimate {
        command,
        request,
        moves,
        memory: BASE_MEMORY + u(threads.max(1)).saturating_mul(peak),
        output,
    }
}

/// `entrobot bench --moves MOVES --learning-moves LEARNING`: the evaluation loops (random and
/// learned policy, scalar and lanes) of `moves` moves each, holding a part's run seeds, and
/// learning trials of `learning` moves until `moves` were learned, holding one rate each.
pub fn bench(config: &ExperimentConfig, moves: u64, learning: u64) -> Estimate {
    let parts = u(crate::bench::PARTS);
    let part_runs = u(moves).div_ceil(parts) / u(config.evaluation.moves.max(1)) + 1;
    let trials = u(moves).div_ceil(u(learning.max(1)));
    Estimate {
        command: "bench",
        request: format!("--moves {moves} (--learning-moves {learning})"),
        moves: 5 * u(moves) + u(config.learning.moves),
        memory: BASE_MEMORY
            + learner_memory(config)
            + part_runs * size::<LaneRun<'static>>()
            + trials * size::<f64>(),
        output: 0,
    }
}

/// Bytes as text: `512 B`, `1.5 kB`, `72.0 GB` (powers of 1000).
pub fn bytes_text(bytes: u128) -> String {
    let b = bytes as f64;
    let units = [
        (1e15, "PB"),
        (1e12, "TB"),
        (1e9, "GB"),
        (1e6, "MB"),
        (1e3, "kB"),
    ];
    match units.iter().find(|&&(scale, _)| b >= scale) {
        Some(&(scale, unit)) => format!("{:.1} {unit}", b / scale),
        None => format!("{bytes} B"),
    }
}

/// The memory a process may take: the smaller of its address-space limit (`ulimit -v`) and
/// the system's available memory (`MemAvailable` of `/proc/meminfo`), with where each came
/// from; `None` when neither is known.
pub fn memory_limit() -> Option<(u128, &'static str)> {
    let rlimit = rustix::process::getrlimit(rustix::process::Resource::As)
        .current
        .map(|b| (u(b), "the address-space limit (ulimit -v)"));
    let available = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|t| mem_available(&t))
        .map(|b| (b, "the available memory (MemAvailable)"));
    match (rlimit, available) {
        (Some(a), Some(b)) => Some(if a.0 <= b.0 { a } else { b }),
        (a, b) => a.or(b),
    }
}

/// `MemAvailable` of a `/proc/meminfo` text, in bytes.
fn mem_available(meminfo: &str) -> Option<u128> {
    let line = meminfo.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u128 = line
        .trim_start_matches("MemAvailable:")
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()?;
    Some(kb * 1024)
}

/// The free bytes (for an unprivileged user) of the filesystem that holds `path`, or would
/// hold it: its nearest existing ancestor's; `None` when unknown.
pub fn free_disk(path: &Path) -> Option<u128> {
    let mut p = if path.as_os_str().is_empty() {
        Path::new(".")
    } else {
        path
    };
    loop {
        if p.exists() {
            let s = rustix::fs::statvfs(p).ok()?;
            return Some(u(s.f_bavail).saturating_mul(u(s.f_frsize)));
        }
        p = match p.parent() {
            Some(q) if !q.as_os_str().is_empty() => q,
            _ => Path::new("."),
        };
    }
}

/// The limits a request is checked against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Whether more than [`MAX_MOVES`] moves are allowed (`--force`).
    pub force: bool,
    /// The memory available, with where the number comes from (`None`: not checked).
    pub memory: Option<(u128, &'static str)>,
    /// The free disk of the output's filesystem (`None`: not checked).
    pub disk: Option<u128>,
}

impl Limits {
    /// This machine's limits for output into `out` (when the command writes files).
    pub fn here(force: bool, out: Option<&Path>) -> Limits {
        Limits {
            force,
            memory: memory_limit(),
            disk: out.and_then(free_disk),
        }
    }
}

/// Checks `estimate` against `limits`: the moves (unless forced), then the memory, then the
/// disk of `out` (named in the message).
pub fn check(estimate: &Estimate, limits: &Limits, out: Option<&Path>) -> Result<(), LimitError> {
    let Estimate {
        command, request, ..
    } = estimate;
    if !limits.force && estimate.moves > u(MAX_MOVES) {
        return Err(LimitError(format!(
            "{command}: {request} is {} simulated moves, more than the limit of 10^10 (hours of work): ask for fewer, or pass --force",
            estimate.moves
        )));
    }
    if let Some((limit, what)) = limits.memory
        && estimate.memory > limit
    {
        return Err(LimitError(format!(
            "{command}: {request} would take about {} of memory, more than the {} of {what}: ask for fewer",
            bytes_text(estimate.memory),
            bytes_text(limit)
        )));
    }
    if let (Some(free), Some(out)) = (limits.disk, out)
        && estimate.output > free
    {
        return Err(LimitError(format!(
            "{command}: {request} would write about {} into --out {}, more than the {} free there: free some space or choose another --out",
            bytes_text(estimate.output),
            out.display(),
            bytes_text(free)
        )));
    }
    Ok(())
}

/// The points of a sweep grid whose lists have lengths `lengths` (saturating, never
/// overflowing), refused above [`MAX_GRID_POINTS`] with the memory their plan would take.
pub fn check_grid(lengths: impl IntoIterator<Item = usize>) -> Result<u64, LimitError> {
    let n = lengths
        .into_iter()
        .fold(1u128, |n, l| n.saturating_mul(l as u128));
    if n > u(MAX_GRID_POINTS) {
        return Err(LimitError(format!(
            "grid: {n} points (the product of its lists' lengths) would take about {} of memory to plan; a sweep has at most {MAX_GRID_POINTS} points",
            bytes_text(n.saturating_mul(u(BYTES_PER_PLANNED_POINT)))
        )));
    }
    Ok(n as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> ExperimentConfig {
        ExperimentConfig::default()
    }

    fn roomy() -> Limits {
        Limits {
            force: false,
            memory: Some((1 << 40, "test")),
            disk: Some(1 << 40),
        }
    }

    #[test]
    fn checkpoint_evaluation_is_sized_by_its_policies_and_runs() {
        let mut c = config();
        assert!(check(&python_checkpoints(&c, 12), &roomy(), None).is_ok());
        // 2 policies of 10^9 runs each keep 2·10^9 runs' measures: over a terabyte.
        c.evaluation.runs = 1_000_000_000;
        let e = python_checkpoints(&c, 2);
        assert!(e.memory > 2_000_000_000 * 500, "{e:?}");
        // Forced, as the Python functions are: the move bound is the command line's.
        let forced = Limits {
            force: true,
            ..roomy()
        };
        let m = check(&e, &forced, None).unwrap_err().0;
        assert!(
            m.starts_with(
                "entrobot.protocol.evaluate: 2 policies × evaluation.runs = 1000000000 would take about"
            ),
            "{m}"
        );
    }

    #[test]
    fn a_vector_environment_is_sized_by_its_robots() {
        let e = python_vector_env(1024);
        assert!(check(&e, &roomy(), None).is_ok(), "{e:?}");
        // 10^12 robots are petabytes: refused with the estimate, before any is made.
        let e = python_vector_env(1_000_000_000_000);
        assert!(e.memory > 1_000_000_000_000 * 1_000, "{e:?}");
        let m = check(&e, &roomy(), None).unwrap_err().0;
        assert!(
            m.starts_with("entrobot.RobotVectorEnv: num_envs = 1000000000000 would take about"),
            "{m}"
        );
    }

    #[test]
    fn the_python_functions_are_sized_by_what_they_keep() {
        let mut c = config();
        for call in [
            PythonCall::Learn,
            PythonCall::Evaluate,
            PythonCall::Reproduce,
        ] {
            assert!(check(&python(&c, call), &roomy(), None).is_ok(), "{call:?}");
        }
        // Python's learn keeps every move (the CLI's streams them): 10^11 moves are tens of
        // terabytes, refused with the estimate even where the move bound does not apply.
        c.learning.moves = 100_000_000_000;
        let e = python(&c, PythonCall::Learn);
        assert!(e.memory > 100_000_000_000 * 200, "{e:?}");
        assert!(e.memory > learn(&c).memory);
        let m = check(
            &e,
            &Limits {
                force: true,
                ..roomy()
            },
            None,
        )
        .unwrap_err()
        .0;
        assert!(
            m.starts_with("entrobot.lab.learn: learning.moves = 100000000000 would take about"),
            "{m}"
        );
        // evaluate keeps each run's measures: its memory grows with the runs.
        let mut c = config();
        c.evaluation.runs = 1_000;
        let small = python(&c, PythonCall::Evaluate).memory;
        c.evaluation.runs = 1_000_000;
        let large = python(&c, PythonCall::Evaluate).memory;
        assert!(large - small >= 999_000 * 400, "{small} {large}");
        // reproduce holds the reproduction and its document.
        let c = config();
        let kept = reproduce(&c, policies_at_least(&c), false);
        assert_eq!(
            python(&c, PythonCall::Reproduce).memory,
            kept.memory + kept.output
        );
    }

    #[test]
    fn learn_streams_its_moves() {
        let mut c = config();
        c.learning.moves = 1_000_000_000;
        let e = learn(&c);
        assert_eq!(e.moves, 1_000_000_000);
        // Bounded whatever the moves: no move is kept.
        assert_eq!(e.memory, BASE_MEMORY);
        assert!(check(&e, &roomy(), None).is_ok());
        c.learning.moves = 20_000_000_000;
        let m = check(&learn(&c), &roomy(), None).unwrap_err().0;
        assert!(
            m.starts_with("learn: learning.moves = 20000000000 is 20000000000 simulated moves"),
            "{m}"
        );
        assert!(m.contains("--force"), "{m}");
        let forced = Limits {
            force: true,
            ..roomy()
        };
        assert!(check(&learn(&c), &forced, None).is_ok());
    }

    #[test]
    fn a_monte_carlo_episode_is_counted() {
        let mut c = config();
        c.learner.kind = LearnerKind::MonteCarlo;
        c.learning.moves = 1_000_000;
        c.learning.episode_length = 1 << 53;
        // The episode holds every move of the trial.
        assert_eq!(learn(&c).memory, BASE_MEMORY + 1_000_000 * 24);
    }

    #[test]
    fn evaluation_memory_does_not_grow_with_runs() {
        let mut c = config();
        c.evaluation.runs = 100_000_000;
        let e = evaluate(&c);
        assert_eq!(e.moves, 20_000_000_000);
        c.evaluation.runs = 1_000_000;
        assert_eq!(evaluate(&c).memory, e.memory);
        let m = check(&e, &roomy(), None).unwrap_err().0;
        assert!(
            m.contains("evaluation.runs = 100000000 × evaluation.moves = 200"),
            "{m}"
        );
    }

    #[test]
    fn reproduce_counts_learning_moves_runs_and_files() {
        let c = config();
        let e = reproduce(&c, 9, true);
        assert_eq!(e.moves, 502 + 9 * 100 * 200);
        // A default reproduction: a few tens of MB at most, under a few MB of files.
        assert!(e.memory < 64 << 20 && e.output < 4 << 20, "{e:?}");
        let mut big = config();
        big.learning.moves = 1_000_000_000;
        let e = reproduce(&big, 1, false);
        // Every learning move is kept for learning.csv: 10^9 × ~170 bytes.
        assert!(e.memory > 100_000_000_000, "{}", e.memory);
        let tight = Limits {
            memory: Some((8 << 30, "the address-space limit (ulimit -v)")),
            ..roomy()
        };
        let m = check(&e, &tight, None).unwrap_err().0;
        assert!(
            m.starts_with("reproduce: learning.moves = 1000000000"),
            "{m}"
        );
        assert!(
            m.contains("of memory, more than the 8.6 GB of the address-space limit"),
            "{m}"
        );
        let full = Limits {
            disk: Some(1 << 20),
            ..roomy()
        };
        let m = check(&reproduce(&c, 9, true), &full, Some(Path::new("out")))
            .unwrap_err()
            .0;
        assert!(
            m.contains("into --out out, more than the 1.0 MB free there"),
            "{m}"
        );
        // No disk is checked without an output.
        assert!(check(&reproduce(&c, 9, true), &full, None).is_ok());
    }

    #[test]
    fn checkpoints_bound_the_policies_from_below() {
        let mut c = config();
        assert_eq!(policies_at_least(&c), 1);
        c.evaluation.policies = EvaluatedPolicies::Checkpoints;
        assert_eq!(policies_at_least(&c), 51 + 1);
        c.learning.moves = 500;
        assert_eq!(policies_at_least(&c), 50 + 1);
    }

    #[test]
    fn studies_multiply_trials_points_and_threads() {
        let c = config();
        let one = study("study", [&c], 1000, 1);
        assert_eq!(one.moves, 1000 * (502 + 100 * 200));
        let two = study("sweep", [&c, &c], 1000, 4);
        assert_eq!(two.moves, 2 * one.moves);
        assert!(two.memory > one.memory);
        assert_eq!(two.request, "2 points × 1000 trials");
        // Saturating, never overflowing.
        let mut huge = config();
        huge.learning.moves = 1 << 53;
        huge.evaluation.runs = 1 << 26;
        huge.evaluation.moves = 1 << 27;
        assert!(study("study", [&huge], u64::MAX, 1024).moves > u(MAX_MOVES));
    }

    #[test]
    fn grids_are_sized_before_they_are_built() {
        assert_eq!(check_grid([5, 3]), Ok(15));
        let m = check_grid([100_000, 100_000]).unwrap_err().0;
        assert!(m.starts_with("grid: 10000000000 points"), "{m}");
        assert!(m.contains("20.5 TB of memory"), "{m}");
        assert!(check_grid([usize::MAX, usize::MAX, usize::MAX]).is_err());
    }

    #[test]
    fn sizes_and_limits_read() {
        assert_eq!(bytes_text(512), "512 B");
        assert_eq!(bytes_text(1500), "1.5 kB");
        assert_eq!(bytes_text(72_000_000_000), "72.0 GB");
        let meminfo = "MemTotal:       16000000 kB\nMemAvailable:    8000000 kB\n";
        assert_eq!(mem_available(meminfo), Some(8_192_000_000));
        assert_eq!(mem_available("MemTotal: 1 kB\n"), None);
        assert!(free_disk(Path::new("/no/such/dir/below/root")).is_some());
    }
}
