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

/// Which learner drives a trial. Only the paper's learner exists so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum LearnerKind {
    /// The paper's on-policy Monte Carlo control with one-step sample-mean values.
    #[default]
    Paper,
}

/// The parameters of the learning trial and of its learner (the `[learning]` and
/// `[learner]` sections of a configuration).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LearnerParams {
    /// Which learner.
    pub kind: LearnerKind,
    /// When the greedy policy is re-evaluated.
    pub update: UpdateRule,
}

impl Default for LearnerParams {
    fn default() -> Self {
        LearnerParams {
            kind: LearnerKind::Paper,
            update: UpdateRule::EveryMove,
        }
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
#[derive(Debug, Clone)]
pub struct PaperLearner {
    n_actions: usize,
    sum: Vec<f64>,
    count: Vec<u64>,
    policy: Policy,
    update: UpdateRule,
}

impl PaperLearner {
    /// A learner with no experience (policy all RAND) for `n_states` × `n_actions`.
    pub fn new(n_states: usize, n_actions: usize, update: UpdateRule) -> PaperLearner {
        PaperLearner {
            n_actions,
            sum: vec![0.0; n_states * n_actions],
            count: vec![0; n_states * n_actions],
            policy: Policy::random(n_states),
            update,
        }
    }

    /// The greedy policy in effect.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// `Q(s, a)`, or `None` if `a` was never taken in `s`.
    pub fn value(&self, state: usize, action: usize) -> Option<f64> {
        let i = state * self.n_actions + action;
        (self.count[i] > 0).then(|| self.sum[i] / self.count[i] as f64)
    }

    /// `n(s, a)`: how often `a` was taken in `s`.
    pub fn visits(&self, state: usize, action: usize) -> u64 {
        self.count[state * self.n_actions + action]
    }

    /// The greedy action for `state` given the current values (SPEC §5 tie rule).
    pub fn greedy(&self, state: usize) -> Option<usize> {
        let mut best: Option<(usize, f64)> = None;
        for a in 0..self.n_actions {
            if let Some(q) = self.value(state, a)
                && q > 0.0
                && best.is_none_or(|(_, b)| q > b)
            {
                best = Some((a, q));
            }
        }
        let (first, max) = best?;
        match self.policy.get(state) {
            Some(current) if self.value(state, current) == Some(max) => Some(current),
            _ => Some(first),
        }
    }

    /// Records that `action` in `state` earned `reward`, then re-evaluates the greedy policy
    /// as the update rule says. Returns whether the policy changed.
    pub fn observe(&mut self, state: usize, action: usize, reward: f64) -> bool {
        let i = state * self.n_actions + action;
        self.sum[i] += reward;
        self.count[i] += 1;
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
        let i = self.records.partition_point(|r| r.first_move <= t);
        self.records[i.max(1) - 1].number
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

/// Runs one learning trial of the paper's learner in `env` (SPEC §5): one continuous walk of
/// `params.moves` moves from the start (the environment is reset with `world_seed`); move `t`
/// explores (uniform over all actions, from `agent`) when `t mod episode_length == 0`,
/// otherwise it exploits the policy in effect (RAND states draw uniformly from `agent`).
/// A policy change made by move `t` takes effect at move `t + 1`.
pub fn run_learning_trial<E: Environment>(
    env: &mut E,
    learner: &mut PaperLearner,
    params: &LearningParams,
    world_seed: u64,
    agent: &mut Stream,
) -> LearningTrial<E::Info> {
    let n_actions = env.n_actions();
    let mut visited = vec![false; env.n_states()];
    let mut steps = Vec::with_capacity(params.moves as usize);
    let mut records = vec![PolicyRecord {
        number: 1,
        first_move: 0,
        moves: 0,
        policy: learner.policy().clone(),
    }];
    let mut state = env.reset(world_seed);
    for t in 0..params.moves {
        visited[state] = true;
        let before = env.info();
        let explore = t % params.episode_length == 0;
        let action = match (explore, learner.policy().get(state)) {
            (false, Some(a)) => a,
            _ => agent.random_range(0..n_actions),
        };
        let step = env.step(action);
        let number = records.len();
        steps.push(LearningStep {
            t,
            state,
            explore,
            action,
            reward: step.reward,
            policy: number,
            before,
        });
        if learner.observe(state, action, step.reward) {
            let current = records.last_mut().expect("non-empty");
            current.moves = t + 1 - current.first_move;
            records.push(PolicyRecord {
                number: number + 1,
                first_move: t + 1,
                moves: 0,
                policy: learner.policy().clone(),
            });
        }
        state = step.state;
    }
    let last = records.last_mut().expect("non-empty");
    last.moves = params.moves - last.first_move;
    LearningTrial {
        steps,
        history: PolicyHistory { records },
        visited,
    }
}
