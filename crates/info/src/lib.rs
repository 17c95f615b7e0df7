//! # entrobot-info
//!
//! Information theory for discrete time series: entropy estimators over counts, and (to come)
//! block entropy, entropy rate, mutual and transfer information.
//!
//! This crate knows nothing of robots, simulations or files: it takes symbols and counts.
//! All values are in **bits** unless a function says otherwise.
#![deny(missing_docs)]

pub mod entropy;

pub use entropy::plugin_entropy;
