//! The measurements of `entrobot bench` and the loops the criterion benchmarks time:
//! frozen-policy evaluation runs (world step, policy lookup or RAND draw, both streams)
//! without the per-run counting, and learning trials without per-move records.
//!
//! The CLI only parses the flags and prints a [`BenchReport`]; the timing lives here.

use std::hint::black_box;
use std::time::Instant;

use entrobot_sim::{
    AnyLearner, Environment, LearnerKind, LearningParams, Policy, SensorState, StreamKind,
    StreamPath, stream, stream_seed,
};

use entrobot_sim::lanes::{Isa, LANES, LaneRun, rollout_lanes_on};

use crate::config::ExperimentConfig;
use crate::experiment::{evaluation_path, evaluation_run, learning_history, world};

/// Runs `policy` frozen for at least `moves` moves in runs of `config.evaluation.moves`
/// (each run with its own streams, as in an evaluation); returns the moves made and the sum
/// of rewards (so the work cannot be optimised away).
pub fn evaluation_loop(config: &ExperimentConfig, policy: &Policy, moves: u64) -> (u64, f64) {
    let per_run = config.evaluation.moves;
    let runs = moves.div_ceil(per_run);
    let mut total = 0.0;
    let mut world = world(config);
    for run in 0..runs {
        evaluation_run(config, &mut world, policy, 0, 0, run, |s| total += s.reward);
    }
    (runs * per_run, black_box(total))
}

/// [`evaluation_loop`] through the lane kernel on instruction set `isa`: the same runs, the
/// same moves, the same sum of rewards (each lane's rewards added in its own accumulator,
/// the accumulators added at the end, so possibly rounded differently; adding the lanes'
/// rewards into one sum after every move would time a serial chain of 16 additions per
/// move that is no part of the kernel).
pub fn lanes_evaluation_loop(
    config: &ExperimentConfig,
    isa: Isa,
    policy: &Policy,
    moves: u64,
) -> (u64, f64) {
    let per_run = config.evaluation.moves;
    let runs: Vec<LaneRun> = (0..moves.div_ceil(per_run))
        .map(|run| {
            let path = evaluation_path(config, 0, 0, run);
            LaneRun {
                policy,
                world_seed: stream_seed(config.seed, StreamKind::World, path),
                agent_seed: stream_seed(config.seed, StreamKind::Agent, path),
            }
        })
        .collect();
    let mut totals = [0.0; LANES];
    rollout_lanes_on(isa, &world(config), &runs, per_run, |_, m| {
        for (i, (total, reward)) in totals.iter_mut().zip(m.rewards).enumerate() {
            // Padding lanes (from `m.count` on) repeat a run: left out.
            *total += if i < m.count { *reward } else { 0.0 };
        }
    });
    (runs.len() as u64 * per_run, black_box(totals.iter().sum()))
}

/// Runs learning trial `trial` (its streams) for `moves` moves with `config`'s learner,
/// keeping no per-move record; returns the number of policies it went through.
pub fn learning_loop(config: &ExperimentConfig, moves: u64, trial: u64) -> usize {
    let mut world = world(config);
    let learning = LearningParams {
        moves,
        ..config.learning.clone()
    };
    let mut learner = AnyLearner::new(
        world.n_states(),
        world.n_actions(),
        &config.learner,
        &learning,
    );
    let path = StreamPath::Learning { trial };
    let mut agent = stream(config.seed, StreamKind::Agent, path);
    let (history, _) = learner.drive(
        &mut world,
        &learning,
        stream_seed(config.seed, StreamKind::World, path),
        &mut agent,
        |s| {
            black_box(s.reward);
        },
    );
    history.records.len()
}

/// The median rate (moves per second) of `parts` timed calls of `part(i)`, each returning
/// the moves it made: one slow part (another process taking the core) does not decide it.
pub fn median_rate(parts: u64, mut part: impl FnMut(u64) -> u64) -> f64 {
    let mut rates: Vec<f64> = (0..parts)
        .map(|i| {
            let t = Instant::now();
            let moves = part(i);
            moves as f64 / t.elapsed().as_secs_f64()
        })
        .collect();
    rates.sort_by(f64::total_cmp);
    rates[rates.len() / 2]
}

fn median(mut rates: Vec<f64>) -> f64 {
    rates.sort_by(f64::total_cmp);
    rates[rates.len() / 2]
}

/// What `entrobot bench` measures, on one thread. Rates in moves per second.
#[derive(Debug, Clone)]
pub struct BenchReport {
    /// Moves per evaluation measurement.
    pub moves: u64,
    /// Parts each evaluation measurement is split into (the rate is the median part's).
    pub parts: u64,
    /// The final policy of learning trial 0, whose evaluation is the learned-policy rate.
    pub learned_policy: Policy,
    /// The instruction set of the lane kernel.
    pub isa: Isa,
    /// Evaluation of the all-RAND policy by the scalar kernel.
    pub scalar_random_moves_per_s: f64,
    /// Evaluation of the all-RAND policy by the lane kernel.
    pub lanes_random_moves_per_s: f64,
    /// Evaluation of the learned policy by the scalar kernel.
    pub scalar_learned_moves_per_s: f64,
    /// Evaluation of the learned policy by the lane kernel.
    pub lanes_learned_moves_per_s: f64,
    /// Learning trials of the configured learner (median trial).
    pub learning_moves_per_s: f64,
    /// Moves per learning trial.
    pub learning_trial_moves: u64,
    /// Learning trials timed.
    pub learning_trials: u64,
    /// Policies of the first timed learning trial.
    pub learning_policies: usize,
    /// The learner the learning trials ran.
    pub learner: LearnerKind,
}

impl BenchReport {
    /// Learning trials' rate over the random-policy evaluation rate of the lane kernel
    /// (the kernel evaluations use).
    pub fn learning_over_random_evaluation(&self) -> f64 {
        self.learning_moves_per_s / self.lanes_random_moves_per_s
    }

    /// The document of `entrobot bench --json`.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "isa": self.isa.name(),
            "scalar_random_moves_per_s": self.scalar_random_moves_per_s,
            "lanes_random_moves_per_s": self.lanes_random_moves_per_s,
            "lanes_over_scalar_random": self.lanes_random_moves_per_s / self.scalar_random_moves_per_s,
            "scalar_learned_moves_per_s": self.scalar_learned_moves_per_s,
            "lanes_learned_moves_per_s": self.lanes_learned_moves_per_s,
            "lanes_over_scalar_learned": self.lanes_learned_moves_per_s / self.scalar_learned_moves_per_s,
            // The kernel every evaluation uses (the lane kernel), under the earlier names.
            "random_moves_per_s": self.lanes_random_moves_per_s,
            "learned_moves_per_s": self.lanes_learned_moves_per_s,
            "learner": self.learner.name(),
            "learning_moves_per_s": self.learning_moves_per_s,
            "learning_trial_moves": self.learning_trial_moves,
            "learning_trials": self.learning_trials,
            "learning_over_random_evaluation": self.learning_over_random_evaluation(),
        })
    }
}

/// Parts each evaluation measurement is split into.
pub const PARTS: u64 = 5;

/// The fewest moves [`measure`] times: [`PARTS`] parts, each at least one evaluation run of
/// `config.evaluation.moves` per lane of the lane kernel (a smaller part times a partly
/// empty kernel, and rounding up to whole runs would time more moves than it counts).
pub fn min_moves(config: &ExperimentConfig) -> u64 {
    PARTS
        .saturating_mul(LANES as u64)
        .saturating_mul(config.evaluation.moves)
}

/// Measures the evaluation loop (random and learned policy, `moves` moves each in five
/// parts) and learning trials of `learning_moves` moves (trials 0, 1, … until `moves` moves
/// were learned), each after a short warm-up.
pub fn measure(config: &ExperimentConfig, moves: u64, learning_moves: u64) -> BenchReport {
    // The trial's moves are not kept: only its final policy is timed.
    let learned = learning_history(config, 0).history.last().policy.clone();
    let random = Policy::random(SensorState::COUNT);
    let part = moves.div_ceil(PARTS);
    let isa = Isa::detect();
    // Scalar and lane kernel part by part, alternated, so that both see the same load.
    let rates = |policy: &Policy| {
        evaluation_loop(config, policy, part / 20 + 1);
        lanes_evaluation_loop(config, isa, policy, part / 20 + 1);
        let (mut scalar, mut lanes) = (Vec::new(), Vec::new());
        for _ in 0..PARTS {
            scalar.push(median_rate(1, |_| evaluation_loop(config, policy, part).0));
            lanes.push(median_rate(1, |_| {
                lanes_evaluation_loop(config, isa, policy, part).0
            }));
        }
        (median(scalar), median(lanes))
    };
    let (scalar_random, lanes_random) = rates(&random);
    let (scalar_learned, lanes_learned) = rates(&learned);
    // Learning trials of the configured learner, each with its own streams; the warm-up
    // uses a trial index that is not measured.
    let trials = moves.div_ceil(learning_moves);
    learning_loop(config, learning_moves / 20 + 1, trials);
    let mut policies = 0;
    let learning_rate = median_rate(trials, |trial| {
        let n = learning_loop(config, learning_moves, trial);
        if trial == 0 {
            policies = n;
        }
        learning_moves
    });
    BenchReport {
        moves,
        parts: PARTS,
        learned_policy: learned,
        isa,
        scalar_random_moves_per_s: scalar_random,
        lanes_random_moves_per_s: lanes_random,
        scalar_learned_moves_per_s: scalar_learned,
        lanes_learned_moves_per_s: lanes_learned,
        learning_moves_per_s: learning_rate,
        learning_trial_moves: learning_moves,
        learning_trials: trials,
        learning_policies: policies,
        learner: config.learner.kind,
    }
}
