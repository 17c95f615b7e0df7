//! Backs `entrobot.lab`: `learn`, `evaluate` and `reproduce`, JSON text out (parsed by the
//! Python side into dicts and lists of records).

use entrobot_lab::documents;
use entrobot_lab::experiment::{evaluate_policies, learning_trial, reproduce};
use entrobot_lab::limits::{self, PythonCall};
use entrobot_lab::measures::Measure;
use entrobot_lab::results::reproduce::{Move, run_rows, summary_rows};
use entrobot_sim::Policy;
use pyo3::prelude::*;
use serde_json::{Map, Value, json};

use crate::config::config_of;
use crate::errors::{check_memory, value_error};

/// The rows of learning.csv as JSON records (the results schema's [`Move`]).
fn step_records(trial: &entrobot_sim::LearningTrial<entrobot_sim::Pose>) -> Vec<Move> {
    trial.steps.iter().map(Move::of_learning).collect()
}

/// One learning trial: the CLI's `learn --json` document plus every move (`steps`, the rows
/// of learning.csv).
#[pyfunction]
fn learn(py: Python<'_>, config_json: &str, trial: u64) -> PyResult<String> {
    let config = config_of(config_json, "learn")?;
    check_memory(&limits::python(&config, PythonCall::Learn))?;
    let doc = py.detach(|| {
        let t = learning_trial(&config, trial);
        let mut doc = documents::learning_document(&config, &t);
        doc["trial"] = json!(trial);
        doc["steps"] = json!(step_records(&t));
        doc
    });
    serde_json::to_string(&doc).map_err(value_error)
}

/// Frozen runs of one policy: the CLI's `evaluate --json` document plus every run's measures.
#[pyfunction]
fn evaluate(py: Python<'_>, policy: &str, config_json: &str) -> PyResult<String> {
    let policy = Policy::parse_robot(policy).map_err(|e| value_error(format!("policy: {e}")))?;
    let config = config_of(config_json, "evaluate")?;
    check_memory(&limits::python(&config, PythonCall::Evaluate))?;
    let doc = py.detach(|| {
        let eval = evaluate_policies(&config, 0, &[(0, &policy)])
            .pop()
            .expect("one policy in, one out");
        let runs: Vec<Value> = eval
            .runs
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let mut m = Map::new();
                m.insert("run".into(), json!(i));
                for x in Measure::ALL {
                    m.insert(x.key().into(), json!(r.get(x)));
                }
                Value::Object(m)
            })
            .collect();
        let mut doc = documents::evaluation_document(&config, &policy, &eval);
        doc["run_measures"] = json!(runs);
        doc
    });
    serde_json::to_string(&doc).map_err(value_error)
}

/// The paper's experiment: configuration, policy history, per-policy measures (records like
/// summary.csv), per-run measures (records like runs.csv), learning moves and the findings.
#[pyfunction]
fn reproduce_json(py: Python<'_>, config_json: &str, trial: u64) -> PyResult<String> {
    let config = config_of(config_json, "reproduce")?;
    check_memory(&limits::python(&config, PythonCall::Reproduce))?;
    let doc = py.detach(|| {
        let rep = reproduce(&config, trial);
        let summary: Vec<Value> = summary_rows(&rep).iter().map(|r| r.to_json()).collect();
        let runs: Vec<Value> = run_rows(&rep).iter().map(|r| r.to_json()).collect();
        json!({
            "config": serde_json::to_value(&rep.config).unwrap_or(Value::Null),
            "seed": rep.config.seed,
            "trial": rep.trial,
            "policies": documents::policy_records(&rep.learning.history),
            "summary": summary,
            "runs": runs,
            "learning": step_records(&rep.learning),
            "findings": serde_json::to_value(&rep.findings).unwrap_or(Value::Null),
        })
    });
    serde_json::to_string(&doc).map_err(value_error)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(learn, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce_json, m)?)?;
    Ok(())
}
