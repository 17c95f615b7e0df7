//! The experiment configuration: the TOML file's sections and keys, their defaults (the
//! paper's), and their validation.

use std::fmt::Write as _;
use std::path::Path;

use entrobot_sim::DEFAULT_EPSILON;
use entrobot_sim::{Explorer, LearnerKind, LearnerParams, LearningParams, ParamError, WorldParams};
use serde::{Deserialize, Serialize};

/// Which policies of a learning trial are evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum EvaluatedPolicies {
    /// Every policy of the history (SPEC §6, the paper's protocol).
    #[default]
    History,
    /// The policy in effect at every learning-time checkpoint (moves 0, 10, 20, …) and the
    /// final policy: for learners whose greedy policy changes far more often than the
    /// paper's. Their runs use the streams of `(trial, checkpoint, run)`.
    Checkpoints,
}

/// The frozen-policy evaluation protocol (SPEC §6), the `[evaluation]` section.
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
    /// The master seed: it decides every random stream (SPEC §8).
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

/// A configuration that cannot be used. Its message is one line naming where and why.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read configuration {path}: {source}")]
    Read {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML, or a key is unknown or has the wrong type.
    #[error("{origin}:{line}: {key}{message}")]
    Parse {
        /// The file.
        origin: String,
        /// Line number, from 1 (0 if unknown).
        line: usize,
        /// The key, with a trailing `: `, when known.
        key: String,
        /// What is wrong.
        message: String,
    },
    /// A value is out of range.
    #[error("{origin}: {source}")]
    Range {
        /// The file or flag it came from.
        origin: String,
        /// The key and reason.
        source: ParamError,
    },
}

impl ExperimentConfig {
    /// Reads and validates a configuration file.
    pub fn from_file(path: &Path) -> Result<ExperimentConfig, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
            path: path.display().to_string(),
            source,
        })?;
        let mut config = Self::from_toml_str(&text, &path.display().to_string())?;
        config.validate(&path.display().to_string())?;
        config.learner = config.learner.resolved();
        Ok(config)
    }

    /// Parses TOML text (keys absent from it keep their defaults); `origin` names the text in
    /// errors. The result is not yet validated: apply command-line overrides, then call
    /// [`ExperimentConfig::validate`].
    pub fn from_toml_str(text: &str, origin: &str) -> Result<ExperimentConfig, ConfigError> {
        let line_of = |span: Option<std::ops::Range<usize>>| {
            span.map_or(0, |s| {
                text[..s.start.min(text.len())].matches('\n').count() + 1
            })
        };
        let one_line = |m: &str| m.trim().replace('\n', "; ");
        let de = toml::Deserializer::parse(text).map_err(|e| ConfigError::Parse {
            origin: origin.to_string(),
            line: line_of(e.span()),
            key: String::new(),
            message: one_line(e.message()),
        })?;
        serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.inner();
            ConfigError::Parse {
                origin: origin.to_string(),
                line: line_of(inner.span()),
                key: if path == "." || path.is_empty() {
                    String::new()
                } else {
                    format!("{path}: ")
                },
                message: one_line(inner.message()),
            }
        })
    }

    /// Checks every value; the error names the key and the reason.
    pub fn validate(&self, origin: &str) -> Result<(), ConfigError> {
        let range = |source| ConfigError::Range {
            origin: origin.to_string(),
            source,
        };
        self.world.validate().map_err(range)?;
        self.learning.validate().map_err(range)?;
        self.learner.validate().map_err(range)?;
        if self.evaluation.runs == 0 {
            return Err(range(ParamError::new(
                "evaluation.runs",
                0,
                "must be at least 1",
            )));
        }
        if self.evaluation.moves == 0 {
            return Err(range(ParamError::new(
                "evaluation.moves",
                0,
                "must be at least 1",
            )));
        }
        Ok(())
    }

    /// The configuration as commented TOML that [`ExperimentConfig::from_toml_str`] reads
    /// back to the same value.
    pub fn to_commented_toml(&self) -> String {
        let w = &self.world;
        let opt = |key: &str, v: Option<f64>, centre: f64| match v {
            Some(v) => format!("{key} = {}\n", fmt_f64(v)),
            None => format!(
                "# {key} = {}    # unset: centre of the arena\n",
                fmt_f64(centre)
            ),
        };
        let stop = kebab(&w.forward_stop);
        let mut s = String::new();
        let _ = write!(
            s,
            "\
# entrobot configuration. Every value shown is the default, which reproduces the paper.
# Lengths in cm, angles in radians, rewards in points.

# Master seed: decides every random stream (SPEC §8).
seed = {seed}

[world]
arena_width = {aw}         # white area along x
arena_height = {ah}        # white area along y
robot_width = {rw}          # side of the square robot
max_forward = {mf}         # longest forward move before noise
edge_margin = {em}          # a forward move stops this far past the edge
forward_noise_max = {fn_}    # overshoot drawn from U[0, forward_noise_max)
turn_noise_max = {tn}      # turn error drawn from U[-turn_noise_max, turn_noise_max)
# Choices (SPEC): where the paper is ambiguous, the default is its reading.
sensor_inset = {si}          # sensors this far inside each corner (paper: at the corners)
forward_stop = \"{stop}\"      # \"first\": a move ends when the first front sensor is past the edge; \"both\"
{sx}{sy}start_heading = {sh}         # start heading, counter-clockwise from +x

[learning]
moves = {lm}                # moves in the learning trial, counted from 0
episode_length = {el}         # move t explores when t mod episode_length == 0

{learner}
[evaluation]
runs = {er}                # frozen runs per policy (1 = the paper's protocol)
moves = {ev}               # moves per run
policies = \"{ep}\"       # evaluate every policy of the \"history\", or the one in effect at \"checkpoints\" (every 10 moves, and the final one)
",
            seed = self.seed,
            aw = fmt_f64(w.arena_width),
            ah = fmt_f64(w.arena_height),
            rw = fmt_f64(w.robot_width),
            mf = fmt_f64(w.max_forward),
            em = fmt_f64(w.edge_margin),
            fn_ = fmt_f64(w.forward_noise_max),
            tn = fmt_f64(w.turn_noise_max),
            si = fmt_f64(w.sensor_inset),
            sx = opt("start_x", w.start_x, w.start_pose().x),
            sy = opt("start_y", w.start_y, w.start_pose().y),
            sh = fmt_f64(w.start_heading),
            lm = self.learning.moves,
            el = self.learning.episode_length,
            learner = learner_section(&self.learner),
            er = self.evaluation.runs,
            ev = self.evaluation.moves,
            ep = kebab(&self.evaluation.policies),
        );
        s
    }
}

/// The `[learner]` section for `params`' kind as commented TOML: every key of that kind,
/// with its value (or, where unset, its default in a comment).
pub fn learner_section(params: &LearnerParams) -> String {
    let kind = params.kind;
    let what = match kind {
        LearnerKind::Paper => {
            "the paper's on-policy Monte Carlo control with one-step values (SPEC §5)"
        }
        LearnerKind::MonteCarlo => {
            "on-policy Monte Carlo control with returns to the episode's end"
        }
        LearnerKind::QLearning => "tabular Q-learning",
        LearnerKind::Sarsa => "tabular SARSA",
        LearnerKind::ExpectedSarsa => "tabular expected SARSA",
    };
    let mut s = format!("[learner]\nkind = \"{}\"          # {what}\n", kind.name());
    let e = params.explorer(1);
    for &key in LearnerParams::keys(kind) {
        let (value, note): (Option<String>, &str) = match key {
            "update" => (
                Some(format!("\"{}\"", kebab(&params.update_rule()))),
                "re-evaluate the policy after \"every-move\" or only \"on-reward\" (Choice)",
            ),
            "estimate" => (
                Some(format!(
                    "\"{}\"",
                    kebab(&params.estimate.unwrap_or_default())
                )),
                "value of a state-action pair: \"mean\" or \"max\" of its rewards",
            ),
            "returns" => (
                Some(format!(
                    "\"{}\"",
                    kebab(&params.returns.unwrap_or_default())
                )),
                "\"immediate\" reward or discounted sum to the \"episode\" end",
            ),
            "visits" => (
                Some(format!("\"{}\"", kebab(&params.visits.unwrap_or_default()))),
                "update \"every\" visit or only the \"first\" of a pair per episode",
            ),
            "alpha" => (
                params.alpha_or_default().map(fmt_f64),
                if kind == LearnerKind::MonteCarlo {
                    "step size in (0, 1]; unset: sample means"
                } else {
                    "step size in (0, 1]"
                },
            ),
            "gamma" => (
                Some(fmt_f64(params.gamma_or_default())),
                "discount in [0, 1]",
            ),
            "exploration" => (
                Some(format!(
                    "\"{}\"",
                    kebab(&params.exploration.unwrap_or_default())
                )),
                "\"paper\": explore when t mod episode_length == 0; or \"epsilon-greedy\"",
            ),
            "epsilon" => (
                Some(fmt_f64(match e {
                    Explorer::EpsilonGreedy { epsilon, .. } => epsilon,
                    Explorer::Paper { .. } => params.epsilon.unwrap_or(DEFAULT_EPSILON),
                })),
                "ε of epsilon-greedy, in [0, 1] (greedy taken with probability 1 − ε + ε/5)",
            ),
            "epsilon_decay" => (
                Some(fmt_f64(params.epsilon_decay.unwrap_or(1.0))),
                "ε is multiplied by this after every move, in (0, 1]",
            ),
            "initial_value" => (
                Some(fmt_f64(params.initial_value.unwrap_or(0.0))),
                "value of an untried action (larger is optimistic)",
            ),
            _ => (None, ""),
        };
        match value {
            Some(v) => s.push_str(&format!("{key} = {v}    # {note}\n")),
            None => s.push_str(&format!("# {key} = 0.1    # {note}\n")),
        }
    }
    s
}

/// The name a unit-variant enum takes in the configuration (its serde name, e.g.
/// `"every-move"`).
fn kebab<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// A float as TOML: always with a decimal point, shortest round-trip digits.
fn fmt_f64(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'i', 'n']) {
        s
    } else {
        format!("{s}.0")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use entrobot_sim::ForwardStop;

    #[test]
    fn commented_default_reads_back() {
        let d = ExperimentConfig {
            learner: LearnerParams::default().resolved(),
            ..ExperimentConfig::default()
        };
        let back = ExperimentConfig::from_toml_str(&d.to_commented_toml(), "t").unwrap();
        assert_eq!(back, d);
        let mut c = d.clone();
        c.world.start_x = Some(20.0);
        c.learner.update = Some(entrobot_sim::UpdateRule::OnReward);
        c.world.forward_stop = ForwardStop::Both;
        let back = ExperimentConfig::from_toml_str(&c.to_commented_toml(), "t").unwrap();
        assert_eq!(back, c);
        for kind in LearnerKind::ALL {
            let c = ExperimentConfig {
                learner: LearnerParams::of_kind(kind).resolved(),
                ..ExperimentConfig::default()
            };
            let text = c.to_commented_toml();
            let back = ExperimentConfig::from_toml_str(&text, "t").unwrap();
            back.validate("t").unwrap();
            assert_eq!(back.learner.resolved(), c.learner, "{text}");
        }
    }

    #[test]
    fn errors_name_the_key() {
        let e = ExperimentConfig::from_toml_str("[world]\nfoo = 1\n", "c.toml").unwrap_err();
        let m = e.to_string();
        assert!(m.contains("foo") && m.starts_with("c.toml:2"), "{m}");
        let e = ExperimentConfig::from_toml_str("[world]\narena_width = \"x\"\n", "c.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("world.arena_width"), "{e}");
        assert!(!e.contains('\n'));
        let c = ExperimentConfig::from_toml_str("[world]\nturn_noise_max = nan\n", "c").unwrap();
        let e = c.validate("c").unwrap_err().to_string();
        assert!(e.contains("world.turn_noise_max"), "{e}");
        let c = ExperimentConfig::from_toml_str("[world]\nrobot_width = 120.0\n", "c").unwrap();
        assert!(
            c.validate("c")
                .unwrap_err()
                .to_string()
                .contains("world.robot_width")
        );
        let c = ExperimentConfig::from_toml_str("[learning]\nmoves = 0\n", "c").unwrap();
        assert!(
            c.validate("c")
                .unwrap_err()
                .to_string()
                .contains("learning.moves")
        );
        let e = ExperimentConfig::from_toml_str("seed = [", "c")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("c:1"), "{e}");
        let e = ExperimentConfig::from_toml_str("seed = -1", "c")
            .unwrap_err()
            .to_string();
        assert!(e.contains("seed"), "{e}");
    }
}
