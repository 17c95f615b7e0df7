//! The benchmark loop of `entrobot bench` and of the criterion benchmarks: frozen-policy
//! evaluation runs (world step, policy lookup or RAND draw, both streams) without the
//! per-run counting.

use std::hint::black_box;

use entrobot_sim::Policy;

use crate::config::ExperimentConfig;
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
