//! # entrobot-lab
//!
//! The laboratory of entrobot: it joins the simulator (`entrobot-sim`) to the
//! information-theory toolkit (`entrobot-info`). It holds the experiment configuration, the
//! protocol of the paper (one learning trial, every policy of its history evaluated by frozen
//! runs), the measures of SPEC §7 with the reward binnings, the findings of SPEC §9 (their
//! only implementation), terminal tables and the result files.
//!
//! What it is **not**: it draws no figures (that is the report's job, reading the files
//! written here) and parses no command line (the CLI's).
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
pub mod checkpoints_files;
pub mod comparison;
pub mod config;
pub mod documents;
pub mod effects;
pub mod experiment;
pub mod findings;
pub mod measures;
pub mod output;
pub mod provenance;
pub mod stats;
pub mod study;
pub mod tables;

pub use config::{ConfigError, EvaluatedPolicies, EvaluationParams, ExperimentConfig};
pub use experiment::{Reproduction, reproduce};
pub use findings::{Finding, PolicyPoint};
pub use measures::{
    Measure, RewardBinning, RunCounts, RunMeasures, SequenceMeasure, SequenceMeasures,
};
pub use stats::Estimate;
