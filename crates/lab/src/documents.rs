//! The JSON documents of `entrobot learn --json`, `entrobot evaluate --json` and `entrobot
//! analyze --json`, built once here so that the CLI and the Python package give the same
//! shapes.

use entrobot_sim::{LearningTrial, Policy, PolicyHistory, SensorState};
use serde_json::{Map, Value, json};

use crate::analysis::Analysis;
use crate::config::ExperimentConfig;
use crate::experiment::PolicyEvaluation;
use crate::measures::Measure;

/// The policies of a history: `[{"number", "first_move", "moves", "actions": {"<state
/// name>": "F"|"L"|"R"|"A"|"N"|"RAND"}}]`, every one of the 16 states in `actions`.
pub fn policy_records(history: &PolicyHistory) -> Vec<Value> {
    history
        .records
        .iter()
        .map(|r| {
            let actions: Map<String, Value> = SensorState::all()
                .map(|s| (s.name(), json!(r.policy.robot_label(s))))
                .collect();
            json!({
                "number": r.number,
                "first_move": r.first_move,
                "moves": r.moves,
                "actions": actions,
            })
        })
        .collect()
}

/// `learn --json`: `{"seed", "moves", "visited_states", "policies"}`.
pub fn learning_document<I>(config: &ExperimentConfig, trial: &LearningTrial<I>) -> Value {
    let visited: Vec<usize> = (0..trial.visited.len())
        .filter(|&s| trial.visited[s])
        .collect();
    json!({
        "seed": config.seed,
        "moves": config.learning.moves,
        "visited_states": visited,
        "policies": policy_records(&trial.history),
    })
}

/// `evaluate --json`: `{"policy", "runs", "moves", "seed", "mean": {measure: value},
/// "ci95": {measure: half-width or null}, "state_frequency": {"<state name>": fraction of all
/// moves}}`.
pub fn evaluation_document(
    config: &ExperimentConfig,
    policy: &Policy,
    eval: &PolicyEvaluation,
) -> Value {
    let total: u64 = eval.state_counts.iter().sum();
    let mut mean = Map::new();
    let mut ci = Map::new();
    for m in Measure::ALL {
        let e = eval.estimate(m);
        mean.insert(m.key().into(), json!(e.mean));
        ci.insert(m.key().into(), json!(e.half_width()));
    }
    let freq: Map<String, Value> = SensorState::all()
        .map(|s| {
            (
                s.name(),
                json!(eval.state_counts[s.index()] as f64 / total as f64),
            )
        })
        .collect();
    json!({
        "policy": policy.robot_spec(),
        "runs": config.evaluation.runs,
        "moves": config.evaluation.moves,
        "seed": config.seed,
        "mean": mean,
        "ci95": ci,
        "state_frequency": freq,
    })
}

/// `analyze --json` of the file named `file`: `{"file", "rows", "runs", "history",
/// "columns": {name: {"alphabet", "entropy": {estimator: bits}, "block_entropy": [bits],
/// "entropy_rate", "active_information", "excess_entropy"}}, "pairs": {"a->b":
/// {"mutual_information", "conditional_entropy", "transfer_entropy"}}, "skipped": [name]}`.
pub fn analysis_document(file: &str, r: &Analysis) -> Value {
    let columns: Map<String, Value> = r
        .columns
        .iter()
        .map(|(name, c)| {
            (
                name.clone(),
                json!({
                    "alphabet": c.alphabet,
                    "entropy": c.entropy,
                    "block_entropy": c.block_entropy,
                    "entropy_rate": c.entropy_rate,
                    "active_information": c.active_information,
                    "excess_entropy": c.excess_entropy,
                }),
            )
        })
        .collect();
    json!({
        "file": file,
        "rows": r.rows,
        "runs": r.runs,
        "history": r.history,
        "columns": columns,
        "pairs": r.pairs,
        "skipped": r.skipped,
    })
}
