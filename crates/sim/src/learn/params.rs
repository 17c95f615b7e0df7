//! The learner's parameters (the `[learner]` and `[learning]` sections): which learner, its
//! update rule, value estimate, returns, visits, step size, discount and exploration.

use serde::{Deserialize, Serialize};

use super::explore::Explorer;
use crate::world::{MAX_COUNT, ParamError};

/// When the learner re-evaluates its greedy policy (a model §5 **Choice**).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum UpdateRule {
    /// After every move's value update (the default): a zero reward can lower a value and so
    /// change the policy.
    #[default]
    EveryMove,
    /// Only after a move that earned a reward (`r > 0`), then for every state: the paper's
    /// "a policy update was possible any time the robot received a reward".
    OnReward,
}

/// Which learner drives a trial (the `[learner]` section's `kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum LearnerKind {
    /// The paper's on-policy Monte Carlo control with one-step values (model §5).
    #[default]
    Paper,
    /// On-policy Monte Carlo control with returns to the end of the episode.
    MonteCarlo,
    /// Tabular Q-learning (off-policy TD control).
    QLearning,
    /// Tabular SARSA (on-policy TD control).
    Sarsa,
    /// Tabular expected SARSA: the next value averaged over the exploring policy.
    ExpectedSarsa,
}

impl LearnerKind {
    /// The name used in configurations and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            LearnerKind::Paper => "paper",
            LearnerKind::MonteCarlo => "monte-carlo",
            LearnerKind::QLearning => "q-learning",
            LearnerKind::Sarsa => "sarsa",
            LearnerKind::ExpectedSarsa => "expected-sarsa",
        }
    }

    /// Every kind.
    pub const ALL: [LearnerKind; 5] = [
        LearnerKind::Paper,
        LearnerKind::MonteCarlo,
        LearnerKind::QLearning,
        LearnerKind::Sarsa,
        LearnerKind::ExpectedSarsa,
    ];

    /// The kind named `name`.
    pub fn from_name(name: &str) -> Option<LearnerKind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// The value estimate of the paper's learner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ValueEstimate {
    /// The sample mean of the rewards (the default, model §5).
    #[default]
    Mean,
    /// The best reward ever seen after the state-action pair (the paper's wording allows it).
    Max,
}

/// The return a Monte Carlo learner averages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Returns {
    /// The immediate reward of the move.
    Immediate,
    /// The (discounted) sum of rewards from the move to the end of its episode.
    #[default]
    Episode,
}

/// Which visits of a state-action pair in an episode a Monte Carlo learner updates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Visits {
    /// Every visit.
    #[default]
    Every,
    /// Only the first visit in each episode.
    First,
}

/// How a learner explores.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ExplorationKind {
    /// The paper's schedule: move `t` draws uniformly over all actions when
    /// `t mod episode_length == 0` and exploits otherwise.
    #[default]
    Paper,
    /// ε-greedy: with probability ε (times `epsilon_decay^t`) a uniform draw over all
    /// actions, so the greedy action is taken with probability `1 − ε + ε/5`.
    EpsilonGreedy,
}

/// The parameters of the learner (the `[learner]` section). Keys that do not apply to the
/// chosen `kind` must be left out; absent keys take the kind's documented default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct LearnerParams {
    /// Which learner.
    pub kind: LearnerKind,
    /// `paper`: when the greedy policy is re-evaluated (default `every-move`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub update: Option<UpdateRule>,
    /// `paper`: the value estimate (default `mean`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub estimate: Option<ValueEstimate>,
    /// `monte-carlo`: the return (default `episode`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub returns: Option<Returns>,
    /// `monte-carlo`: every-visit or first-visit (default `every`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub visits: Option<Visits>,
    /// Step size in (0, 1]. `monte-carlo`: constant-α updates when given, sample means when
    /// absent (the default); `q-learning`, `sarsa`, `expected-sarsa`: default 0.1.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
    /// Discount in [0, 1] of `monte-carlo` and the TD learners (default 0.9).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
    /// Every kind: the exploration schedule (default `paper`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exploration: Option<ExplorationKind>,
    /// ε of ε-greedy exploration, in [0, 1] (default 0.1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon: Option<f64>,
    /// ε is multiplied by this after every move, in (0, 1] (default 1: no decay).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon_decay: Option<f64>,
    /// `monte-carlo` and the TD learners: the value of an untried action (default 0;
    /// larger is optimistic).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub initial_value: Option<f64>,
}

/// The largest magnitude of `initial_value`: values move from it by at most a reward per
/// move (≤ 2·10⁵ points, see [`crate::world::MAX_LENGTH`]), so over `2⁵³` moves they stay
/// below 10²² in magnitude, finite whatever the discount.
pub const MAX_INITIAL_VALUE: f64 = 1e12;

/// Default step size of the TD learners.
pub const DEFAULT_TD_ALPHA: f64 = 0.1;
/// Default discount of the learners that discount (Monte Carlo, Q-learning, SARSA).
pub const DEFAULT_GAMMA: f64 = 0.9;
/// Default ε of ε-greedy exploration.
pub const DEFAULT_EPSILON: f64 = 0.1;

impl LearnerParams {
    /// The parameters of `kind` with every default.
    pub fn of_kind(kind: LearnerKind) -> LearnerParams {
        LearnerParams {
            kind,
            ..LearnerParams::default()
        }
    }

    /// The keys that apply to this learner's kind.
    pub fn keys(kind: LearnerKind) -> &'static [&'static str] {
        match kind {
            LearnerKind::Paper => &[
                "update",
                "estimate",
                "exploration",
                "epsilon",
                "epsilon_decay",
            ],
            LearnerKind::MonteCarlo => &[
                "returns",
                "visits",
                "alpha",
                "gamma",
                "exploration",
                "epsilon",
                "epsilon_decay",
                "initial_value",
            ],
            LearnerKind::QLearning | LearnerKind::Sarsa | LearnerKind::ExpectedSarsa => &[
                "alpha",
                "gamma",
                "exploration",
                "epsilon",
                "epsilon_decay",
                "initial_value",
            ],
        }
    }

    fn given(&self) -> Vec<&'static str> {
        let mut v = Vec::new();
        let mut note = |present: bool, key| {
            if present {
                v.push(key)
            }
        };
        note(self.update.is_some(), "update");
        note(self.estimate.is_some(), "estimate");
        note(self.returns.is_some(), "returns");
        note(self.visits.is_some(), "visits");
        note(self.alpha.is_some(), "alpha");
        note(self.gamma.is_some(), "gamma");
        note(self.exploration.is_some(), "exploration");
        note(self.epsilon.is_some(), "epsilon");
        note(self.epsilon_decay.is_some(), "epsilon_decay");
        note(self.initial_value.is_some(), "initial_value");
        v
    }

    /// Checks that every key given applies to the kind and is in range (keys prefixed
    /// `learner.`).
    pub fn validate(&self) -> Result<(), ParamError> {
        let allowed = Self::keys(self.kind);
        if let Some(key) = self.given().into_iter().find(|k| !allowed.contains(k)) {
            return Err(ParamError::new(
                &format!("learner.{key}"),
                "(given)",
                format!(
                    "is not a key of kind = \"{}\" (its keys: {})",
                    self.kind.name(),
                    allowed.join(", ")
                ),
            ));
        }
        let check =
            |key: &str, v: Option<f64>, lo: f64, lo_open: bool, hi: f64, range: &str| match v {
                Some(x) if !x.is_finite() || x > hi || x < lo || (lo_open && x == lo) => Err(
                    ParamError::new(&format!("learner.{key}"), x, format!("must lie in {range}")),
                ),
                _ => Ok(()),
            };
        check("alpha", self.alpha, 0.0, true, 1.0, "(0, 1]")?;
        check("gamma", self.gamma, 0.0, false, 1.0, "[0, 1]")?;
        check("epsilon", self.epsilon, 0.0, false, 1.0, "[0, 1]")?;
        check(
            "epsilon_decay",
            self.epsilon_decay,
            0.0,
            true,
            1.0,
            "(0, 1]",
        )?;
        if let Some(v) = self.initial_value
            && (v.is_nan() || v.abs() > MAX_INITIAL_VALUE)
        {
            return Err(ParamError::new(
                "learner.initial_value",
                v,
                "must lie in [-1e12, 1e12] (values then stay finite over any trial)",
            ));
        }
        Ok(())
    }

    /// The same learner with every key of its kind set to the value it uses (defaults filled
    /// in), so that a manifest records every value. `alpha` of `monte-carlo` stays unset when
    /// it means sample means.
    pub fn resolved(&self) -> LearnerParams {
        let keys = Self::keys(self.kind);
        let has = |k: &str| keys.contains(&k);
        let explorer = self.explorer(1);
        LearnerParams {
            kind: self.kind,
            update: has("update").then(|| self.update_rule()),
            estimate: has("estimate").then(|| self.estimate.unwrap_or_default()),
            returns: has("returns").then(|| self.returns.unwrap_or_default()),
            visits: has("visits").then(|| self.visits.unwrap_or_default()),
            alpha: if has("alpha") {
                self.alpha_or_default()
            } else {
                None
            },
            gamma: has("gamma").then(|| self.gamma_or_default()),
            exploration: Some(self.exploration.unwrap_or_default()),
            epsilon: Some(match explorer {
                Explorer::EpsilonGreedy { epsilon, .. } => epsilon,
                Explorer::Paper { .. } => self.epsilon.unwrap_or(DEFAULT_EPSILON),
            }),
            epsilon_decay: Some(self.epsilon_decay.unwrap_or(1.0)),
            initial_value: has("initial_value").then(|| self.initial_value.unwrap_or(0.0)),
        }
    }

    /// The update rule of the paper's learner.
    pub fn update_rule(&self) -> UpdateRule {
        self.update.unwrap_or_default()
    }

    /// The step size for this kind (`None`: sample means).
    pub fn alpha_or_default(&self) -> Option<f64> {
        match self.kind {
            LearnerKind::QLearning | LearnerKind::Sarsa | LearnerKind::ExpectedSarsa => {
                Some(self.alpha.unwrap_or(DEFAULT_TD_ALPHA))
            }
            _ => self.alpha,
        }
    }

    /// The discount for this kind: 0.9 for every learner that has one (the paper's learner
    /// has none: its return is the immediate reward).
    pub fn gamma_or_default(&self) -> f64 {
        self.gamma.unwrap_or(DEFAULT_GAMMA)
    }

    /// The exploration schedule, with its ε and decay.
    pub fn explorer(&self, episode_length: u64) -> Explorer {
        match self.exploration.unwrap_or_default() {
            ExplorationKind::Paper => Explorer::paper(episode_length),
            ExplorationKind::EpsilonGreedy => Explorer::EpsilonGreedy {
                epsilon: self.epsilon.unwrap_or(DEFAULT_EPSILON),
                decay: self.epsilon_decay.unwrap_or(1.0),
            },
        }
    }
}

/// Checks that the count `v` of `key` lies in `[1, 2⁵³]` ([`MAX_COUNT`]).
pub fn count(key: &str, v: u64) -> Result<u64, ParamError> {
    if v == 0 {
        Err(ParamError::new(key, 0, "must be at least 1"))
    } else if v > MAX_COUNT {
        Err(ParamError::new(
            key,
            v,
            "must lie in [1, 2^53 = 9007199254740992] (counts stay exact as floating-point numbers)",
        ))
    } else {
        Ok(v)
    }
}

/// The length and the exploration schedule of a learning trial (the `[learning]` section).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LearningParams {
    /// Moves in the trial (502 in the paper), counted from 0.
    pub moves: u64,
    /// Moves per episode; move `t` explores when `t mod episode_length == 0`.
    pub episode_length: u64,
}

impl Default for LearningParams {
    fn default() -> Self {
        LearningParams {
            moves: 502,
            episode_length: 5,
        }
    }
}

impl LearningParams {
    /// Checks the parameters (keys prefixed `learning.`).
    pub fn validate(&self) -> Result<(), ParamError> {
        count("learning.moves", self.moves)?;
        count("learning.episode_length", self.episode_length)?;
        Ok(())
    }
}
