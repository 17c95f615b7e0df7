//! Validation of entrobot-info: reference vectors, properties, estimator bias, streaming, API.

mod api;
mod common;
mod estimators;
mod inform;
mod properties;
mod streaming;
mod vectors;
