//! The paper's learner (model §5): on-policy Monte Carlo control with one-step returns.

use super::explore::Explorer;
use super::greedy::{positive_greedy, unrolled_for_five};
use super::learner::Learner;
use super::params::{LearnerParams, UpdateRule, ValueEstimate};
use crate::policy::Policy;
use crate::seeding::Stream;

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

    /// The greedy action for `state` given the current values (model §5 tie rule).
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
