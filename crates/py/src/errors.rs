//! The one conversion of a Rust error into Python's `ValueError`, shared by every module.

use pyo3::PyErr;
use pyo3::exceptions::PyValueError;

/// A `ValueError` with the message of a Rust error.
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}
