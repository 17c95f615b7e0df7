//! Validation of entrobot-info: reference vectors, properties, estimator bias, streaming, API.

mod api;
mod common;
mod dit_multivariable;
mod estimators;
mod inform;
mod inform_network;
mod properties;
mod properties_network;
mod streaming;
mod vectors;
