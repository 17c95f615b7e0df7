//! Integration tests of the lab: statistical properties of the evaluation protocol (seeded,
//! with tolerances from the standard error) and determinism.

mod determinism;
mod properties;
mod results;
mod statistics;
