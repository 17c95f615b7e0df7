//! The experiment configuration: the TOML file's sections and keys, their defaults (the
//! paper's), and the one pipeline that builds a configuration from its sources.
//!
//! Every command and binding builds its configuration the same way: a [`Sources`] stacks
//! layers — the defaults, then a file, then a sweep plan's `[config]` and point, then
//! command-line flags or Python keyword arguments — remembering which layer set each key
//! ([`Origin`]); [`Sources::validate`] checks the merged result once and returns a
//! [`Validated`] configuration, the type the experiment code takes.
//!
//! Modules: `sources` (the layers, origins and [`Validated`]), `template` (the commented TOML
//! of `entrobot config`).

mod sources;
mod template;

pub(crate) use sources::leaves;
pub use sources::{Origin, Sources, Validated};
pub use template::learner_section;

use entrobot_sim::learn::count;
use entrobot_sim::{LearnerParams, LearningParams, MAX_COUNT, ParamError, WorldParams};
use serde::{Deserialize, Serialize};

/// Which policies of a learning trial are evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum EvaluatedPolicies {
    /// Every policy of the history (model §6, the paper's protocol).
    #[default]
    History,
    /// The policy in effect at every learning-time checkpoint (moves 0, 10, 20, …) and the
    /// final policy: for learners whose greedy policy changes far more often than the
    /// paper's. Their runs use the streams of `(trial, checkpoint, run)`.
    Checkpoints,
}

/// The frozen-policy evaluation protocol (model §6), the `[evaluation]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EvaluationParams {
    /// Frozen runs per policy (`1` is the paper's protocol).
    pub runs: u64,
    /// Moves per run.
    pub moves: u64,
    /// Which policies are evaluated.
    pub policies: EvaluatedPolicies,
}

impl Default for EvaluationParams {
    fn default() -> Self {
        EvaluationParams {
            runs: 100,
            moves: 200,
            policies: EvaluatedPolicies::History,
        }
    }
}

/// A whole experiment: the master seed and the four sections of a configuration file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ExperimentConfig {
    /// The master seed: it decides every random stream (model §8).
    pub seed: u64,
    /// The robot world.
    pub world: WorldParams,
    /// The learning trial.
    pub learning: LearningParams,
    /// The learner.
    pub learner: LearnerParams,
    /// The evaluation runs.
    pub evaluation: EvaluationParams,
}

impl Default for ExperimentConfig {
    fn default() -> Self {
        ExperimentConfig {
            seed: 1,
            world: WorldParams::default(),
            learning: LearningParams::default(),
            learner: LearnerParams::default(),
            evaluation: EvaluationParams::default(),
        }
    }
}

/// A configuration that cannot be used. Its message is one line naming where and why; the
/// message carries every cause itself (no error source is chained, so nothing is printed
/// twice).
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read configuration {path}: {error}")]
    Read {
        /// The file.
        path: String,
        /// The I/O error.
        error: std::io::Error,
    },
    /// Not valid TOML, or a key is unknown or has the wrong type.
    #[error("{origin}:{}{key}{message}", line.map(|l| format!("{l}: ")).unwrap_or_else(|| " ".into()))]
    Parse {
        /// Where the text came from (a file, a plan point, a flag).
        origin: String,
        /// Line number in a file, from 1, when known.
        line: Option<usize>,
        /// The key, with a trailing `: `, when known.
        key: String,
        /// What is wrong.
        message: String,
    },
    /// A dotted key that cannot be set (such as `seed.x`, or an empty part).
    #[error("{origin}: {key}: {message}")]
    Key {
        /// Where the key came from.
        origin: String,
        /// The dotted key.
        key: String,
        /// What is wrong.
        message: String,
    },
    /// A value is out of range.
    #[error("{origin}: {param}")]
    Range {
        /// The source that set the key (or the configuration's name when no layer did).
        origin: String,
        /// The key, its value and the reason.
        param: ParamError,
    },
}

impl ConfigError {
    /// The dotted key the error is about, when it is about one.
    pub fn key(&self) -> Option<&str> {
        match self {
            ConfigError::Read { .. } => None,
            ConfigError::Parse { key, .. } => {
                Some(key.trim_end_matches(": ")).filter(|k| !k.is_empty())
            }
            ConfigError::Key { key, .. } => Some(key),
            ConfigError::Range { param, .. } => Some(&param.key),
        }
    }
}

/// Checks every value of `config`; the error names the key and the reason. The one
/// validation of a configuration: [`Sources::validate`] calls it.
fn check(config: &ExperimentConfig) -> Result<(), ParamError> {
    config.world.validate()?;
    config.learning.validate()?;
    config.learner.validate()?;
    let runs = count("evaluation.runs", config.evaluation.runs)?;
    let moves = count("evaluation.moves", config.evaluation.moves)?;
    // A policy's state counts pool every move of its runs: their sum stays exact.
    if runs.checked_mul(moves).is_none_or(|n| n > MAX_COUNT) {
        return Err(ParamError::new(
            "evaluation.runs",
            runs,
            format!(
                "with evaluation.moves = {moves}: runs × moves must be at most 2^53 = {MAX_COUNT} (a policy's pooled counts stay exact)"
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use entrobot_sim::{ForwardStop, LearnerKind};

    fn read(text: &str) -> Result<Validated, ConfigError> {
        Sources::new()
            .text(text, Origin::File("c.toml".into()))?
            .validate()
    }

    #[test]
    fn commented_default_reads_back() {
        let d = ExperimentConfig::default().validate().unwrap();
        assert_eq!(read(&d.to_commented_toml()).unwrap().config(), d.config());
        let mut c = d.clone().into_config();
        c.world.start_x = Some(20.0);
        c.learner.update = Some(entrobot_sim::UpdateRule::OnReward);
        c.world.forward_stop = ForwardStop::Both;
        let c = c.validate().unwrap();
        assert_eq!(read(&c.to_commented_toml()).unwrap().config(), c.config());
        for kind in LearnerKind::ALL {
            let c = ExperimentConfig {
                learner: LearnerParams::of_kind(kind),
                ..ExperimentConfig::default()
            }
            .validate()
            .unwrap();
            let text = c.to_commented_toml();
            assert_eq!(read(&text).unwrap().learner, c.learner, "{text}");
        }
    }

    #[test]
    fn errors_name_the_key_once() {
        let m = read("[world]\nfoo = 1\n").unwrap_err().to_string();
        assert!(m.contains("foo") && m.starts_with("c.toml:2"), "{m}");
        let e = read("[world]\narena_width = \"x\"\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("world.arena_width"), "{e}");
        assert!(!e.contains('\n'));
        for (text, key) in [
            ("[world]\nturn_noise_max = nan\n", "world.turn_noise_max"),
            ("[world]\nrobot_width = 120.0\n", "world.robot_width"),
            ("[learning]\nmoves = 0\n", "learning.moves"),
        ] {
            let e = read(text).unwrap_err();
            assert_eq!(e.key(), Some(key));
            let m = e.to_string();
            assert!(m.starts_with(&format!("c.toml: {key} = ")), "{m}");
            // Printed once: the message holds the reason, no chained source repeats it.
            assert_eq!(m.matches(key).count(), 1, "{m}");
            assert!(std::error::Error::source(&e).is_none());
        }
        let e = read("seed = [").unwrap_err().to_string();
        assert!(e.starts_with("c.toml:1"), "{e}");
        let e = read("seed = -1").unwrap_err().to_string();
        assert!(e.contains("seed"), "{e}");
    }
}
