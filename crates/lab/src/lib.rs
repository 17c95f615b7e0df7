//! # entrobot-lab
//!
//! The laboratory of entrobot: it joins the simulator (`entrobot-sim`) to the
//! information-theory toolkit (`entrobot-info`). It holds the experiment configuration, the
//! protocol of the paper (one learning trial, every policy of its history evaluated by frozen
//! runs), the measures of model §7 with the reward binnings, the findings of model §9 (their
//! only implementation), terminal tables and the result files.
//!
//! What it is **not**: it draws no figures (that is the report's job, reading the files
//! written here) and parses no command line (the CLI's).
//!
//! ## Modules
//!
//! | module | role |
//! | --- | --- |
//! | [`config`] | the configuration: its keys and defaults, and the one pipeline of layered sources ([`config::Sources`]) into a [`config::Validated`] configuration |
//! | [`experiment`] | the protocol: the learning trial, every policy evaluated by frozen runs (through `entrobot_sim::lanes`), [`reproduce`] |
//! | [`measures`] | the measures of one run: entropies of state, action and binned reward, total reward, sequence measures |
//! | [`limits`] | the size of a request (moves, memory, output per command) estimated before anything is allocated, and the checks against `--force`, the memory and the disk |
//! | [`stats`] | mean, standard error and 95% half-width over runs ([`Estimate`]) |
//! | [`findings`] | the paper's findings C1–C6 decided for one trial |
//! | [`comparison`] | how one trial compares with the paper's, and the seed's first paper-like trial |
//! | [`effects`] | effect sizes (learning effect, cross-fitted rebound and reward dip) and the power ladder |
//! | [`study`] | many trials: studies, sweeps, shards, resumption and merges, with their aggregates and the stated answer |
//! | [`results`] | the results schema: every file's name, columns and rows, written and read back, and the directory transaction |
//! | [`documents`] | the JSON documents of `learn`, `evaluate` and `reproduce --json` (the CLI and Python print the same) |
//! | [`tables`] | the terminal tables and texts |
//! | [`analysis`] | `entrobot analyze`: the information toolkit on the discrete columns of any CSV or TSV |
//! | [`bench`](mod@bench) | what `entrobot bench` and the criterion benchmarks time |
//! | [`provenance`] | what built this program (version, rustc, target), for every manifest |
//!
//! ## Reproducibility
//!
//! Every run draws from its own streams, seeded from `(seed, purpose, trial, policy, run)`;
//! parallel work is collected in index order, so the same configuration gives byte-identical
//! files whatever the thread count.
#![deny(missing_docs)]

pub mod analysis;
pub mod bench;
pub mod checkpoints;
pub mod comparison;
pub mod config;
pub mod documents;
pub mod effects;
pub mod experiment;
pub mod findings;
pub mod limits;
pub mod measures;
pub mod provenance;
pub mod results;
pub mod stats;
pub mod study;
pub mod tables;

pub use config::{ConfigError, EvaluatedPolicies, EvaluationParams, ExperimentConfig};
pub use experiment::{Reproduction, reproduce};
pub use findings::{Finding, PolicyPoint};
pub use measures::{
    Measure, RewardBinning, RunCounts, RunMeasures, SequenceMeasure, SequenceMeasures,
};
pub use stats::{Estimate, Welford};
