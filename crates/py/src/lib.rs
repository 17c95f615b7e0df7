//! Python bindings of entrobot (module `entrobot._entrobot`): the robot world as a
//! single and a vectorised environment core, the information measures of `entrobot-info` on
//! numpy arrays, and the lab's `learn`, `evaluate` and `reproduce`.
//!
//! The public Python API is the pure-Python package `entrobot` (`python/entrobot`), which wraps
//! these classes and functions; this module is its engine. One Rust module per Python module
//! it backs:
//!
//! | Rust module | backs | what |
//! |---|---|---|
//! | `config` | `entrobot._config` | configuration keys, validation |
//! | `env` (`env::vector`, `env::render`) | `entrobot.env` | `RobotCore`, `VecCore`, rendering |
//! | `info` | `entrobot.info` | the information measures on numpy arrays |
//! | `lab` | `entrobot.lab` | `learn`, `evaluate`, `reproduce` as JSON documents |
//! | `protocol` | `entrobot.protocol`, `entrobot.sb3` | checkpoints: seeds, robot evaluation, effects, files |

mod config;
mod env;
mod info;
mod lab;
mod protocol;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A `ValueError` with the message of a Rust error.
fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

#[pymodule]
fn _entrobot(m: &Bound<'_, PyModule>) -> PyResult<()> {
    config::register(m)?;
    env::register(m)?;
    info::register(m)?;
    lab::register(m)?;
    protocol::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The hash of the sources this extension is built from (build.rs); the Python package
    // compares it with the one written beside its own files.
    m.add("BUILD_ID", env!("ENTROBOT_BUILD_ID"))?;
    Ok(())
}
