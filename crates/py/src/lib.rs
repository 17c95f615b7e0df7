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
//! | `info_multi` | `entrobot.info` | the measures over several variables (separable information, flow, integration, PID, black-boxing, TPM, effective information) |
//! | `compat` | `entrobot.compat.pyinform` | PyInform's `int32` series narrowed in one pass, Inform's local values |
//! | `errors` | — | the Rust-error-to-`ValueError` conversion every module uses |
//! | `lab` | `entrobot.lab` | `learn`, `evaluate`, `reproduce` as JSON documents |
//! | `protocol` | `entrobot.protocol`, `entrobot.sb3` | checkpoints: seeds, robot evaluation, effects, files |

mod compat;
mod config;
mod env;
mod errors;
mod info;
mod info_multi;
mod lab;
mod protocol;

use pyo3::prelude::*;

#[pymodule]
fn _entrobot(m: &Bound<'_, PyModule>) -> PyResult<()> {
    compat::register(m)?;
    config::register(m)?;
    env::register(m)?;
    info::register(m)?;
    info_multi::register(m)?;
    lab::register(m)?;
    protocol::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The hash of the sources this extension is built from (build.rs); the Python package
    // compares it with the one written beside its own files.
    m.add("BUILD_ID", env!("ENTROBOT_BUILD_ID"))?;
    Ok(())
}
