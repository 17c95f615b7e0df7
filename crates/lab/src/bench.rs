//! The benchmark loop of `entrobot bench` and of the criterion benchmarks: frozen-policy
//! evaluation runs (world step, policy lookup or RAND draw, both streams) without the
//! per-run counting.

use std::hint::black_box;

use entrobot_sim::Policy;

use crate::config::ExperimentConfig;
use entrobot_sim::{
    AnyLearner, Environment, LearningParams, StreamKind, StreamPath, stream, stream_seed,
};

use crate::experiment::{evaluation_run, world};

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
