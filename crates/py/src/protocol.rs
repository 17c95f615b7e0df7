//! Backs `entrobot.protocol` and `entrobot.sb3`: the "checkpoints" result kind of
//! `entrobot_lab::checkpoints` — the episode seeds of every run, the robot's own evaluation
//! of robot policies, the analysis (summary, model §10 effects, findings C1–C4), and the
//! files, written and read back with their validation. JSON text in and out.

use std::path::Path;

use entrobot_lab::checkpoints::{self, Analysis, Checkpoints};
use entrobot_lab::effects::EFFECTS;
use entrobot_lab::limits;
use entrobot_lab::measures::Measure;
use entrobot_lab::results::Invocation;
use entrobot_lab::results::checkpoints::{read_checkpoints, write_checkpoints};
use entrobot_sim::Policy;
use pyo3::prelude::*;
use serde_json::{Map, Value, json};

use crate::config::config_of;
use crate::errors::{check_memory, value_error};

fn parse(json_text: &str) -> PyResult<Checkpoints> {
    serde_json::from_str(json_text).map_err(|e| value_error(format!("checkpoints: {e}")))
}

fn analysis_json(c: &Checkpoints, a: &Analysis) -> Value {
    let summary: Vec<Value> = c
        .checkpoints
        .iter()
        .zip(&a.points)
        .map(|(cp, p)| {
            let mut m = Map::new();
            m.insert("checkpoint".into(), json!(cp.checkpoint));
            m.insert("step".into(), json!(cp.step));
            m.insert("runs".into(), json!(cp.runs.len()));
            for x in Measure::ALL {
                if a.measured[x.index()] {
                    let e = &p.measures[x.index()];
                    m.insert(format!("{}_first", x.key()), json!(cp.runs[0][x.index()]));
                    m.insert(format!("{}_mean", x.key()), json!(e.mean));
                    m.insert(format!("{}_ci95", x.key()), json!(e.half_width()));
                    m.insert(format!("{}_se", x.key()), json!(e.se()));
                }
            }
            m.insert("predicted_H_action".into(), json!(cp.predicted_h_action));
            m.insert("predicted_H_state".into(), json!(cp.predicted_h_state));
            m.insert("spec".into(), json!(cp.spec));
            Value::Object(m)
        })
        .collect();
    let effects: Vec<Value> = EFFECTS
        .iter()
        .zip(&a.effects)
        .map(|(k, e)| {
            json!({"effect": k.key(), "unit": k.unit(), "value": e.value, "se": e.se,
                   "measured": a.measured[k.measure().index()]})
        })
        .collect();
    json!({"summary": summary, "effects": effects, "findings": a.findings})
}

/// The seeds of the first `count` episodes of run `run` of checkpoint `checkpoint`.
#[pyfunction]
fn protocol_episode_seeds(
    seed: u64,
    trial: u64,
    checkpoint: u64,
    run: u64,
    count: usize,
) -> Vec<u64> {
    checkpoints::episode_seeds(seed, trial, checkpoint, run, count)
}

/// The seed of the agent stream (a stochastic policy's draws) of run `run` of `checkpoint`.
#[pyfunction]
fn protocol_agent_seed(seed: u64, trial: u64, checkpoint: u64, run: u64) -> u64 {
    checkpoints::agent_seed(seed, trial, checkpoint, run)
}

/// A robot policy spec, checked and written in its canonical form.
#[pyfunction]
fn protocol_policy_spec(spec: &str) -> PyResult<String> {
    Policy::parse_robot(spec)
        .map(|p| p.robot_spec())
        .map_err(|e| value_error(format!("Policy: {spec:?}: {e}")))
}

/// Robot policies (specs) as checkpoints at `steps`, evaluated by the lab's kernel: the
/// checkpoints document as JSON.
#[pyfunction]
fn protocol_robot(
    py: Python<'_>,
    specs: Vec<String>,
    steps: Vec<u64>,
    config_json: &str,
    trial: u64,
    env: &str,
) -> PyResult<String> {
    let config = config_of(config_json, "protocol")?;
    let policies = specs
        .iter()
        .zip(steps)
        .enumerate()
        .map(|(i, (s, step))| {
            Policy::parse_robot(s)
                .map(|p| (step, p))
                .map_err(|e| value_error(format!("policies[{i}]: {e}")))
        })
        .collect::<PyResult<Vec<_>>>()?;
    // Sized before anything runs: a ValueError with the estimate where the runs would not
    // fit this machine's memory, rather than an abort of the interpreter.
    check_memory(&limits::python_checkpoints(&config, policies.len() as u64))?;
    let c = py.detach(|| checkpoints::evaluate_robot(&config, trial, &policies, env));
    serde_json::to_string(&c).map_err(value_error)
}

/// The analysis of a checkpoints document: `summary`, `effects`, `findings`.
#[pyfunction]
fn protocol_analyse(json_text: &str) -> PyResult<String> {
    let c = parse(json_text)?;
    let a = checkpoints::analyse(&c).map_err(value_error)?;
    serde_json::to_string(&analysis_json(&c, &a)).map_err(value_error)
}

/// Writes the files of a checkpoints document into `dir` (all or nothing); returns the
/// analysis as [`protocol_analyse`].
#[pyfunction]
#[pyo3(signature = (dir, json_text, command_line=None, wall_time_s=0.0))]
fn protocol_write(
    dir: &str,
    json_text: &str,
    command_line: Option<Vec<String>>,
    wall_time_s: f64,
) -> PyResult<String> {
    let c = parse(json_text)?;
    let invocation = command_line.map(|command_line| Invocation {
        command_line,
        wall_time_s,
    });
    let a = write_checkpoints(Path::new(dir), &c, invocation).map_err(value_error)?;
    serde_json::to_string(&analysis_json(&c, &a)).map_err(value_error)
}

/// Reads and validates the checkpoints result in `dir`: the document, as JSON.
#[pyfunction]
fn protocol_read(dir: &str) -> PyResult<String> {
    let c = read_checkpoints(Path::new(dir)).map_err(value_error)?;
    serde_json::to_string(&c).map_err(value_error)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(protocol_episode_seeds, m)?)?;
    m.add_function(wrap_pyfunction!(protocol_policy_spec, m)?)?;
    m.add_function(wrap_pyfunction!(protocol_robot, m)?)?;
    m.add_function(wrap_pyfunction!(protocol_agent_seed, m)?)?;
    m.add_function(wrap_pyfunction!(protocol_analyse, m)?)?;
    m.add_function(wrap_pyfunction!(protocol_write, m)?)?;
    m.add_function(wrap_pyfunction!(protocol_read, m)?)?;
    Ok(())
}
