//! Tabular temporal-difference control: Q-learning, SARSA and expected SARSA.

use super::explore::Explorer;
use super::learner::Learner;
use super::params::{DEFAULT_TD_ALPHA, LearnerParams, LearningParams};
use super::value_table::ValueTable;
use crate::policy::Policy;
use crate::seeding::Stream;

/// Which TD target a [`TdLearner`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TdTarget {
    /// Q-learning: `r + γ max_a' Q(s', a')`.
    QLearning,
    /// SARSA: `r + γ Q(s', a')` with `a'` the action actually taken next.
    Sarsa,
    /// Expected SARSA: `r + γ Σ_a' π(a'|s') Q(s', a')` with π the exploring policy of the
    /// next move: `(1 − p) Q(s', greedy) + p · mean_a' Q(s', a')`, `p` the probability that the
    /// next move explores (on the paper's schedule 0 or 1), and the mean alone in a RAND state.
    ExpectedSarsa,
}

/// Tabular temporal-difference control: Q-learning, SARSA or expected SARSA with step size
/// α and discount γ; episodes matter only for the exploration schedule.
///
/// SARSA chooses the next action `a'` when it observes a move (from the policy before the
/// update, as the algorithm prescribes) and takes it at the next move.
#[derive(Debug, Clone)]
pub struct TdLearner {
    table: ValueTable,
    explorer: Explorer,
    target: TdTarget,
    alpha: f64,
    gamma: f64,
    next_action: Option<(usize, bool)>,
}

impl TdLearner {
    /// A learner with no experience.
    pub fn new(
        n_states: usize,
        n_actions: usize,
        target: TdTarget,
        params: &LearnerParams,
        learning: &LearningParams,
    ) -> TdLearner {
        TdLearner {
            table: ValueTable::new(n_states, n_actions, params.initial_value.unwrap_or(0.0)),
            explorer: params.explorer(learning.episode_length),
            target,
            alpha: params.alpha_or_default().unwrap_or(DEFAULT_TD_ALPHA),
            gamma: params.gamma_or_default(),
            next_action: None,
        }
    }

    /// `Q(s, a)`.
    pub fn value(&self, s: usize, a: usize) -> f64 {
        self.table.values(s)[a]
    }
}

impl Learner for TdLearner {
    fn policy(&self) -> &Policy {
        &self.table.policy
    }

    #[inline(always)]
    fn act(&mut self, t: u64, state: usize, agent: &mut Stream) -> (usize, bool) {
        match self.next_action.take() {
            Some(chosen) => chosen,
            None => {
                let greedy = self.table.policy.get(state);
                self.explorer.choose(t, greedy, self.table.n_actions, agent)
            }
        }
    }

    #[inline(always)]
    fn observe(
        &mut self,
        t: u64,
        state: usize,
        action: usize,
        reward: f64,
        next: usize,
        agent: &mut Stream,
    ) -> bool {
        let next_value = match self.target {
            TdTarget::QLearning => self.table.max(next),
            TdTarget::Sarsa => {
                let greedy = self.table.policy.get(next);
                let chosen = self
                    .explorer
                    .choose(t + 1, greedy, self.table.n_actions, agent);
                self.next_action = Some(chosen);
                self.table.values(next)[chosen.0]
            }
            TdTarget::ExpectedSarsa => {
                let values = self.table.values(next);
                let mean = values.iter().sum::<f64>() / values.len() as f64;
                match self.table.policy.get(next) {
                    Some(g) => {
                        let p = self.explorer.explore_probability(t + 1);
                        (1.0 - p) * values[g] + p * mean
                    }
                    None => mean,
                }
            }
        };
        let target = reward + self.gamma * next_value;
        self.table.update(state, action, target, Some(self.alpha))
    }
}
