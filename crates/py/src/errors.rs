//! The one conversion of a Rust error into Python's `ValueError`, shared by every module,
//! and the one memory check of a request before it allocates.

use entrobot_lab::limits::{self, Estimate, Limits};
use pyo3::exceptions::PyValueError;
use pyo3::{PyErr, PyResult};

/// A `ValueError` with the message of a Rust error.
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Refuses a request whose `estimate` (one of `limits::python*`) would not fit this
/// machine's memory (the smaller of `ulimit -v` and the available memory), with the
/// estimate, before anything is allocated: a `ValueError` rather than an abort of the
/// interpreter.
pub(crate) fn check_memory(estimate: &Estimate) -> PyResult<()> {
    // Forced: the move bound is the command line's; no output, so no disk.
    let limits = Limits::here(true, None);
    limits::check(estimate, &limits, None).map_err(value_error)
}
