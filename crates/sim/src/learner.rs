//! The paper's learner (SPEC §5): on-policy Monte Carlo control with one-step returns over a
//! single continuous walk, and the policy history it produces (the paper's Table 1).

use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::env::Environment;
use crate::policy::Policy;
use crate::seeding::Stream;
use crate::world::ParamError;

/// When the learner re-evaluates its greedy policy (a SPEC §5 **Choice**).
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
    /// The paper's on-policy Monte Carlo control with one-step values (SPEC §5).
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
    /// The sample mean of the rewards (the default, SPEC §5).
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
            && !v.is_finite()
        {
            return Err(ParamError::new(
                "learner.initial_value",
                v,
                "must be a finite number",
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

/// An exploration schedule: how a learner picks its action from its greedy policy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Explorer {
    /// Explore (uniform over all actions) when `t mod episode_length == 0`, else exploit.
    /// Build it with [`Explorer::paper`].
    Paper {
        /// Moves per episode.
        episode_length: u64,
        /// The next explore move after the last `t` asked about, so that moves asked about in
        /// order need no division.
        next_explore: u64,
    },
    /// With probability `ε_t = epsilon · decay^t` explore, else exploit.
    EpsilonGreedy {
        /// The current ε.
        epsilon: f64,
        /// Its factor per move.
        decay: f64,
    },
}

impl Explorer {
    /// The paper's schedule with episodes of `episode_length` moves (at least 1).
    pub fn paper(episode_length: u64) -> Explorer {
        Explorer::Paper {
            episode_length,
            next_explore: 0,
        }
    }

    /// The probability that move `t` is an explore move (a uniform draw over all actions),
    /// as [`Explorer::choose`] would decide it if asked next: 0 or 1 on the paper's schedule,
    /// the current ε for ε-greedy. Changes nothing.
    #[inline]
    pub fn explore_probability(&self, t: u64) -> f64 {
        match *self {
            Explorer::Paper {
                episode_length,
                next_explore,
            } => paper_schedule(t, episode_length, next_explore).0 as u8 as f64,
            Explorer::EpsilonGreedy { epsilon, .. } => epsilon,
        }
    }

    /// The action for move `t` given the greedy action (`None` = RAND) and whether it was an
    /// explore move. Exploiting a RAND state draws uniformly too (not counted as exploring).
    /// Draws from `agent` only: the paper's schedule one draw per explore or RAND move;
    /// ε-greedy one draw for the coin and one for a uniform action when needed.
    #[inline]
    pub fn choose(
        &mut self,
        t: u64,
        greedy: Option<usize>,
        n_actions: usize,
        agent: &mut Stream,
    ) -> (usize, bool) {
        let explore = match self {
            Explorer::Paper {
                episode_length,
                next_explore,
            } => {
                let explores;
                (explores, *next_explore) = paper_schedule(t, *episode_length, *next_explore);
                explores
            }
            Explorer::EpsilonGreedy { epsilon, decay } => {
                let e = *epsilon;
                *epsilon *= *decay;
                e > 0.0 && agent.random::<f64>() < e
            }
        };
        match (explore, greedy) {
            (false, Some(a)) => (a, false),
            _ => (agent.random_range(0..n_actions), explore),
        }
    }
}

/// Move `t` on the paper's schedule (`t mod episode_length == 0` explores), given
/// `next_explore`, the schedule's next explore move after the last move it was asked about:
/// whether `t` explores, and the next explore move after `t`. Moves asked about in order need
/// no division; one asked out of order is decided, and the schedule resynchronised, the slow
/// way.
#[inline(always)]
fn paper_schedule(t: u64, episode_length: u64, next_explore: u64) -> (bool, u64) {
    if t == next_explore {
        (true, t + episode_length)
    } else if t < next_explore && next_explore - t < episode_length {
        (false, next_explore)
    } else {
        (
            t.is_multiple_of(episode_length),
            t - t % episode_length + episode_length,
        )
    }
}

/// A learner driven through a learning trial by [`run_learning_trial`]: it chooses actions,
/// observes transitions, and exposes its current greedy policy (RAND where it has no
/// preference), so the trial records a policy history for every learner alike.
pub trait Learner {
    /// The greedy policy in effect.
    fn policy(&self) -> &Policy;

    /// The action for move `t` in `state`, and whether it was an explore move.
    fn act(&mut self, t: u64, state: usize, agent: &mut Stream) -> (usize, bool);

    /// Observes move `t`: `action` in `state` earned `reward` and led to `next`. Returns
    /// whether the greedy policy changed (the change takes effect at move `t + 1`).
    fn observe(
        &mut self,
        t: u64,
        state: usize,
        action: usize,
        reward: f64,
        next: usize,
        agent: &mut Stream,
    ) -> bool;

    /// Called once after the last move (a learner with pending updates applies them).
    /// Returns whether the greedy policy changed.
    fn finish(&mut self) -> bool {
        false
    }
}

/// The greedy action of one state for the value-based learners: the largest value, ties kept
/// on `current` if it is among the maxima, else the first maximum in action order; `None`
/// (RAND) while no action has been tried or while all values are still equal.
pub fn greedy_of(values: &[f64], tried: bool, current: Option<usize>) -> Option<usize> {
    if !tried {
        return None;
    }
    unrolled_for_five(values, |values| greedy_in(values, current))
}

/// Applies `rule` to one state's action values; for the robot's five actions as an array of
/// known length, so that the compiler unrolls the rule's loop into straight-line selects
/// (other environments take the general loop).
#[inline(always)]
fn unrolled_for_five<R>(values: &[f64], rule: impl Fn(&[f64]) -> R) -> R {
    match <&[f64; 5]>::try_from(values) {
        Ok(five) => rule(five),
        Err(_) => rule(values),
    }
}

/// [`greedy_of`] of a tried state.
#[inline(always)]
fn greedy_in(values: &[f64], current: Option<usize>) -> Option<usize> {
    // One pass: the first maximum, and whether every value equals the first.
    let v0 = values[0];
    let (mut max, mut first, mut all_equal) = (v0, 0, true);
    for (i, &v) in values.iter().enumerate().skip(1) {
        all_equal &= v == v0;
        if v > max {
            max = v;
            first = i;
        }
    }
    if all_equal {
        return None;
    }
    match current {
        Some(c) if values[c] == max => Some(c),
        _ => Some(first),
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
        if self.moves == 0 {
            return Err(ParamError::new("learning.moves", 0, "must be at least 1"));
        }
        if self.episode_length == 0 {
            return Err(ParamError::new(
                "learning.episode_length",
                0,
                "must be at least 1",
            ));
        }
        Ok(())
    }
}

/// The paper's learner: `Q(s, a)` is the sample mean of the immediate rewards that followed
/// `a` in `s`; the greedy policy takes, in each state, the action with the largest positive
/// value among those tried, ties kept on the current action or else broken by action order
/// (F, L, R, A, N); a state with no such action is RAND.
///
/// With `estimate = max`, `Q(s, a)` is instead the largest reward seen.
#[derive(Debug, Clone)]
pub struct PaperLearner {
    n_actions: usize,
    // `Q(s, a)` (the mean or the best of `sum`, `count`, `best`), set when it changes; 0
    // while untried: the greedy rule only looks at positive values, so an untried action
    // never competes.
    q: Vec<f64>,
    sum: Vec<f64>,
    best: Vec<f64>,
    count: Vec<u64>,
    policy: Policy,
    update: UpdateRule,
    estimate: ValueEstimate,
    explorer: Explorer,
}

impl PaperLearner {
    /// A learner with no experience (policy all RAND) for `n_states` × `n_actions`.
    /// It explores on the paper's schedule with 5-move episodes and uses sample means.
    pub fn new(n_states: usize, n_actions: usize, update: UpdateRule) -> PaperLearner {
        PaperLearner {
            n_actions,
            q: vec![0.0; n_states * n_actions],
            sum: vec![0.0; n_states * n_actions],
            best: vec![f64::NEG_INFINITY; n_states * n_actions],
            count: vec![0; n_states * n_actions],
            policy: Policy::random(n_states),
            update,
            estimate: ValueEstimate::Mean,
            explorer: Explorer::paper(5),
        }
    }

    /// The paper's learner as `params` configure it, exploring on `explorer`.
    pub fn with_params(
        n_states: usize,
        n_actions: usize,
        params: &LearnerParams,
        explorer: Explorer,
    ) -> PaperLearner {
        PaperLearner {
            estimate: params.estimate.unwrap_or_default(),
            explorer,
            ..PaperLearner::new(n_states, n_actions, params.update_rule())
        }
    }

    /// The greedy policy in effect.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// `Q(s, a)`, or `None` if `a` was never taken in `s`.
    pub fn value(&self, state: usize, action: usize) -> Option<f64> {
        let i = state * self.n_actions + action;
        (self.count[i] > 0).then_some(self.q[i])
    }

    /// `n(s, a)`: how often `a` was taken in `s`.
    pub fn visits(&self, state: usize, action: usize) -> u64 {
        self.count[state * self.n_actions + action]
    }

    /// The greedy action for `state` given the current values (SPEC §5 tie rule).
    pub fn greedy(&self, state: usize) -> Option<usize> {
        let values = &self.q[state * self.n_actions..(state + 1) * self.n_actions];
        let current = self.policy.get(state);
        unrolled_for_five(values, |values| positive_greedy(values, current))
    }

    /// Records that `action` in `state` earned `reward`, then re-evaluates the greedy policy
    /// as the update rule says. Returns whether the policy changed.
    pub fn observe(&mut self, state: usize, action: usize, reward: f64) -> bool {
        let i = state * self.n_actions + action;
        self.sum[i] += reward;
        self.best[i] = self.best[i].max(reward);
        self.count[i] += 1;
        self.q[i] = match self.estimate {
            ValueEstimate::Mean => self.sum[i] / self.count[i] as f64,
            ValueEstimate::Max => self.best[i],
        };
        match self.update {
            UpdateRule::EveryMove => self.reevaluate(state),
            UpdateRule::OnReward if reward > 0.0 => {
                let mut changed = false;
                for s in 0..self.policy.n_states() {
                    changed |= self.reevaluate(s);
                }
                changed
            }
            UpdateRule::OnReward => false,
        }
    }

    fn reevaluate(&mut self, state: usize) -> bool {
        let g = self.greedy(state);
        if g != self.policy.get(state) {
            self.policy.set(state, g);
            true
        } else {
            false
        }
    }
}

impl Learner for PaperLearner {
    fn policy(&self) -> &Policy {
        &self.policy
    }

    #[inline]
    fn act(&mut self, t: u64, state: usize, agent: &mut Stream) -> (usize, bool) {
        let greedy = self.policy.get(state);
        self.explorer.choose(t, greedy, self.n_actions, agent)
    }

    #[inline]
    fn observe(
        &mut self,
        _t: u64,
        state: usize,
        action: usize,
        reward: f64,
        _next: usize,
        _agent: &mut Stream,
    ) -> bool {
        PaperLearner::observe(self, state, action, reward)
    }
}

/// The paper learner's rule on one state's values (0 for untried actions): the first
/// largest positive value, kept on `current` if it is among the maxima; `None` if no value
/// is positive.
#[inline(always)]
fn positive_greedy(values: &[f64], current: Option<usize>) -> Option<usize> {
    let (mut first, mut max) = (0, 0.0);
    for (a, &q) in values.iter().enumerate() {
        if q > max {
            (first, max) = (a, q);
        }
    }
    if max <= 0.0 {
        return None;
    }
    match current {
        Some(c) if values[c] == max => Some(c),
        _ => Some(first),
    }
}

/// One policy of a [`PolicyHistory`]: the paper's Table 1 row.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyRecord {
    /// Its number in the history, from 1.
    pub number: usize,
    /// The first move it was in effect.
    pub first_move: u64,
    /// `T`: how many moves it was in effect (0 for a change made by the last move).
    pub moves: u64,
    /// The policy.
    pub policy: Policy,
}

/// The successive greedy policies of a learning trial. Every change is a new entry, even one
/// that restores an earlier policy; the `T` column sums to the trial length.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyHistory {
    /// The policies in order; the first is the initial policy.
    pub records: Vec<PolicyRecord>,
}

impl PolicyHistory {
    /// The number of the policy in effect at move `t` (the last one whose first move is at
    /// most `t`).
    pub fn number_at(&self, t: u64) -> usize {
        self.at(t).number
    }

    /// The policy record in effect at move `t`.
    pub fn at(&self, t: u64) -> &PolicyRecord {
        let i = self.records.partition_point(|r| r.first_move <= t);
        &self.records[i.max(1) - 1]
    }

    /// The final policy (the learner's policy after the last move).
    pub fn last(&self) -> &PolicyRecord {
        self.records
            .last()
            .expect("a history has at least one policy")
    }
}

/// One move of a learning trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LearningStep<I> {
    /// Move number, from 0.
    pub t: u64,
    /// State before the move.
    pub state: usize,
    /// Whether the move was an explore move.
    pub explore: bool,
    /// Action taken.
    pub action: usize,
    /// Reward of the move.
    pub reward: f64,
    /// Number of the policy in effect for this move.
    pub policy: usize,
    /// Environment information (the robot's pose) before the move.
    pub before: I,
}

/// A whole learning trial: every move, the policy history, and the states seen at decision
/// points.
#[derive(Debug, Clone)]
pub struct LearningTrial<I> {
    /// Every move in order.
    pub steps: Vec<LearningStep<I>>,
    /// The successive policies.
    pub history: PolicyHistory,
    /// For each state, whether it was the state before some move (`s_0 … s_{moves−1}`).
    pub visited: Vec<bool>,
}

/// Runs one learning trial of `learner` in `env` (SPEC §5): one continuous walk of
/// `params.moves` moves from the start (the environment is reset with `world_seed`); the
/// learner chooses each action (for the paper's learner: move `t` explores uniformly when
/// `t mod episode_length == 0`, otherwise it exploits the policy in effect, RAND states
/// drawing uniformly), drawing only from `agent`. A policy change made by move `t` takes
/// effect at move `t + 1`; one made when the learner finishes is kept as a final entry with
/// `T = 0`.
pub fn run_learning_trial<E: Environment, L: Learner>(
    env: &mut E,
    learner: &mut L,
    params: &LearningParams,
    world_seed: u64,
    agent: &mut Stream,
) -> LearningTrial<E::Info> {
    let mut steps = Vec::with_capacity(params.moves as usize);
    let (history, visited) =
        drive_learning_trial(env, learner, params, world_seed, agent, |s| steps.push(s));
    LearningTrial {
        steps,
        history,
        visited,
    }
}

/// [`run_learning_trial`] without keeping the moves: each is passed to `on_step`. Returns the
/// policy history and the visited states.
pub fn drive_learning_trial<E: Environment, L: Learner>(
    env: &mut E,
    learner: &mut L,
    params: &LearningParams,
    world_seed: u64,
    agent: &mut Stream,
    mut on_step: impl FnMut(LearningStep<E::Info>),
) -> (PolicyHistory, Vec<bool>) {
    let mut visited = vec![false; env.n_states()];
    let mut records = vec![PolicyRecord {
        number: 1,
        first_move: 0,
        moves: 0,
        policy: learner.policy().clone(),
    }];
    let mut state = env.reset(world_seed);
    // A learner may update several states at once and end where it began: only a policy
    // that really differs from the one in effect starts a new entry.
    let change = |records: &mut Vec<PolicyRecord>, learner: &L, first_move: u64| {
        let current = records.last_mut().expect("non-empty");
        if current.policy == *learner.policy() {
            return;
        }
        current.moves = first_move - current.first_move;
        let number = current.number + 1;
        records.push(PolicyRecord {
            number,
            first_move,
            moves: 0,
            policy: learner.policy().clone(),
        });
    };
    for t in 0..params.moves {
        visited[state] = true;
        let before = env.info();
        let (action, explore) = learner.act(t, state, agent);
        let step = env.step(action);
        on_step(LearningStep {
            t,
            state,
            explore,
            action,
            reward: step.reward,
            policy: records.len(),
            before,
        });
        if learner.observe(t, state, action, step.reward, step.state, agent) {
            change(&mut records, learner, t + 1);
        }
        state = step.state;
    }
    if learner.finish() {
        change(&mut records, learner, params.moves);
    }
    let last = records.last_mut().expect("non-empty");
    last.moves = params.moves - last.first_move;
    (PolicyHistory { records }, visited)
}
