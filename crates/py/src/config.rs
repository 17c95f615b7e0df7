//! Backs `entrobot._config`: the configuration keys and their validation (keyword
//! arguments arrive as JSON text of the TOML file's tables).

use entrobot_lab::config::{ExperimentConfig, Origin, Sources, Validated};
use entrobot_sim::{LearnerKind, LearnerParams};
use pyo3::prelude::*;
use serde_json::Value;

use crate::errors::value_error;

/// The validated configuration of a Python call: its keyword arguments, sent by
/// `entrobot._config` as JSON text of `{section: {key: value}}` (top-level keys bare), each
/// one layer over the defaults of the lab's configuration pipeline, named after `caller`.
pub(crate) fn config_of(json_text: &str, caller: &str) -> PyResult<Validated> {
    let value: Value = serde_json::from_str(json_text).map_err(value_error)?;
    let Value::Object(top) = value else {
        return Err(value_error(format!(
            "{caller}: the configuration must be a table"
        )));
    };
    let mut sources = Sources::new();
    sources.name(caller);
    let mut set = |key: String, name: String, v: &Value| {
        let origin = Origin::Keyword {
            caller: caller.to_string(),
            name,
        };
        sources.set(&key, v, origin).map(drop).map_err(value_error)
    };
    for (k, v) in &top {
        match v {
            Value::Object(keys) => {
                for (key, v) in keys {
                    set(format!("{k}.{key}"), format!("{k}_{key}"), v)?;
                }
            }
            v => set(k.clone(), k.clone(), v)?,
        }
    }
    sources.validate().map_err(value_error)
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
