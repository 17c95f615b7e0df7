//! The JSON documents of `entrobot learn --json`, `entrobot evaluate --json` and `entrobot
//! analyze --json`, built once here so that the CLI and the Python package give the same
//! shapes.

use entrobot_sim::{LearningTrial, Policy, PolicyHistory, SensorState};
use serde_json::{Map, Value, json};

use crate::analysis::Analysis;
use crate::comparison::Comparison;
use crate::config::ExperimentConfig;
use crate::experiment::{EvaluationSummary, Reproduction};
use crate::measures::Measure;
use crate::stats::Estimate;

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
    eval: impl Into<EvaluationSummary>,
) -> Value {
    let eval: EvaluationSummary = eval.into();
    let total: u64 = eval.state_counts.iter().sum();
    let (mean, ci) = means_and_ci(|m| eval.estimate(m));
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

/// Every measure's mean and 95% half-width (`null` without spread) over `eval`'s runs.
fn means_and_ci(
    estimate: impl Fn(Measure) -> Estimate,
) -> (Map<String, Value>, Map<String, Value>) {
    let mut mean = Map::new();
    let mut ci = Map::new();
    for m in Measure::ALL {
        let e = estimate(m);
        mean.insert(m.key().into(), json!(e.mean));
        ci.insert(m.key().into(), json!(e.half_width()));
    }
    (mean, ci)
}

/// `reproduce --json`: `{"seed", "trial", "learning_moves", "runs", "moves", "policies":
/// [{"number", "first_move", "moves", "actions", "mean": {measure: value}, "ci95": {measure:
/// half-width or null}, "predicted_H_action", "predicted_H_state"}], "findings": [{"id",
/// "claim", "applies", "holds", "evidence"}], "comparison": {"paper_like", "changes",
/// "verdict", "first_paper_like_trial", "lines"}, "out"}` — what the text prints, and where
/// the files went.
pub fn reproduction_document(rep: &Reproduction, comparison: &Comparison, out: &str) -> Value {
    let records = policy_records(&rep.learning.history);
    let policies: Vec<Value> = rep
        .policies
        .iter()
        .zip(records)
        .map(|(p, mut record)| {
            let (mean, ci) = means_and_ci(|m| p.evaluation.estimate(m));
            record["mean"] = Value::Object(mean);
            record["ci95"] = Value::Object(ci);
            record["predicted_H_action"] = json!(p.prediction.h_action);
            record["predicted_H_state"] = json!(p.prediction.h_state);
            record
        })
        .collect();
    json!({
        "seed": rep.config.seed,
        "trial": rep.trial,
        "learning_moves": rep.config.learning.moves,
        "runs": rep.config.evaluation.runs,
        "moves": rep.config.evaluation.moves,
        "policies": policies,
        "findings": rep.findings,
        "comparison": comparison,
        "out": out,
    })
}

/// `analyze --json` of the file named `file`: `{"file", "rows", "runs", "history",
/// "columns": {name: {"alphabet", "entropy": {estimator: bits}, "block_entropy": [bits],
/// "entropy_rate", "active_information", "excess_entropy"}}, "pairs": {"a->b":
/// {"mutual_information", "conditional_entropy", "transfer_entropy"}}, "skipped": [name]}`.
/// Each column and pair also has `"undersampled"`: the keys of its values estimated from
/// too few observations for their joint alphabet, each with `{"joint_states",
/// "observations"}` (for `block_entropy`, a list like the values' with `null` where a length
/// is sampled well enough); `{}` when every value is.
pub fn analysis_document(file: &str, r: &Analysis) -> Value {
    let columns: Map<String, Value> = r
        .columns
        .iter()
        .map(|(name, c)| {
            (name.clone(), {
                let mut o = json!({
                    "alphabet": c.alphabet,
                    "entropy": c.entropy,
                    "block_entropy": c.block_entropy,
                    "entropy_rate": c.entropy_rate,
                    "active_information": c.active_information,
                    "excess_entropy": c.excess_entropy,
                    "undersampled": c.undersampled,
                });
                // Asked for with --past/--future only.
                if let Some(p) = &c.predictive_information {
                    o["predictive_information"] = json!(p);
                }
                o
            })
        })
        .collect();
    let mut doc = json!({
        "file": file,
        "rows": r.rows,
        "runs": r.runs,
        "history": r.history,
        "columns": columns,
        "pairs": r.pairs,
        "skipped": r.skipped,
    });
    // Asked for with --condition and --integration only.
    if !r.conditions.is_empty() {
        doc["conditions"] = json!(r.conditions);
    }
    if let Some(g) = &r.integration {
        doc["integration"] = json!(g);
    }
    doc
}
