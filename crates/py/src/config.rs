//! Backs `entrobot._config`: the configuration keys and their validation (keyword
//! arguments arrive as JSON text of the TOML file's tables).

use entrobot_lab::config::ExperimentConfig;
use entrobot_sim::{LearnerKind, LearnerParams};
use pyo3::prelude::*;
use serde_json::Value;

use crate::value_error;

/// Parses and validates a configuration given as JSON text of the TOML file's tables.
pub(crate) fn config_of(json_text: &str, origin: &str) -> PyResult<ExperimentConfig> {
    let value: Value = serde_json::from_str(json_text).map_err(value_error)?;
    let text = toml::to_string(&value).map_err(value_error)?;
    let mut config = ExperimentConfig::from_toml_str(&text, origin).map_err(value_error)?;
    config.validate(origin).map_err(value_error)?;
    config.learner = config.learner.resolved();
    Ok(config)
}

/// The configuration keys as `(section, key, kind)`, kind `float`, `int`, `str` or
/// `float-or-none`; top-level keys have section `""`.
#[pyfunction]
fn config_keys() -> Vec<(String, String, String)> {
    let d = serde_json::to_value(ExperimentConfig::default()).expect("serialisable");
    let kind_of = |v: &Value| match v {
        Value::Number(n) if n.is_f64() => "float",
        Value::Number(_) => "int",
        Value::String(_) => "str",
        Value::Bool(_) => "bool",
        _ => "float-or-none",
    };
    let mut keys = Vec::new();
    for (section, v) in d.as_object().expect("a table") {
        match v {
            Value::Object(m) if section != "learner" => {
                for (k, x) in m {
                    keys.push((section.clone(), k.clone(), kind_of(x).to_string()));
                }
            }
            Value::Object(_) => {}
            x => keys.push((String::new(), section.clone(), kind_of(x).to_string())),
        }
    }
    keys.push(("learner".into(), "kind".into(), "str".into()));
    let mut seen = std::collections::BTreeSet::new();
    for kind in LearnerKind::ALL {
        for &k in LearnerParams::keys(kind) {
            if seen.insert(k) {
                let t = match k {
                    "alpha" | "gamma" | "epsilon" | "epsilon_decay" | "initial_value" => "float",
                    _ => "str",
                };
                keys.push(("learner".into(), k.into(), t.into()));
            }
        }
    }
    keys
}

/// The validated configuration (JSON text in, JSON text out, learner resolved).
#[pyfunction]
fn validate_config(json_text: &str, origin: &str) -> PyResult<String> {
    let c = config_of(json_text, origin)?;
    serde_json::to_string(&c).map_err(value_error)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(config_keys, m)?)?;
    m.add_function(wrap_pyfunction!(validate_config, m)?)?;
    Ok(())
}
