//! On-policy Monte Carlo control with episode returns.

use super::explore::Explorer;
use super::learner::Learner;
use super::params::{LearnerParams, LearningParams, Returns, Visits};
use super::value_table::ValueTable;
use crate::policy::Policy;
use crate::seeding::Stream;

/// On-policy Monte Carlo control: after each episode (`episode_length` moves; the trial's last
/// episode may be shorter), every move's return — its reward, or the sum of rewards to the
/// episode's end discounted by γ — updates `Q(s, a)` by a sample mean (or constant α), for
/// every visit or only the first visit of each pair in the episode. The policy changes at
/// episode ends.
#[derive(Debug, Clone)]
pub struct MonteCarloLearner {
    table: ValueTable,
    explorer: Explorer,
    episode_length: u64,
    returns: Returns,
    visits: Visits,
    alpha: Option<f64>,
    gamma: f64,
    episode: Vec<(usize, usize, f64)>,
    seen: Vec<bool>,
}

impl MonteCarloLearner {
    /// A learner with no experience.
    pub fn new(
        n_states: usize,
        n_actions: usize,
        params: &LearnerParams,
        learning: &LearningParams,
    ) -> MonteCarloLearner {
        MonteCarloLearner {
            table: ValueTable::new(n_states, n_actions, params.initial_value.unwrap_or(0.0)),
            explorer: params.explorer(learning.episode_length),
            episode_length: learning.episode_length,
            returns: params.returns.unwrap_or_default(),
            visits: params.visits.unwrap_or_default(),
            alpha: params.alpha_or_default(),
            gamma: params.gamma_or_default(),
            // Grown as the episode goes (an episode may be longer than the trial): no
            // allocation sized by a configured number up front.
            episode: Vec::with_capacity(
                learning.episode_length.min(learning.moves).min(1 << 12) as usize
            ),
            seen: vec![false; n_states * n_actions],
        }
    }

    /// `Q(s, a)`.
    pub fn value(&self, s: usize, a: usize) -> f64 {
        self.table.values(s)[a]
    }

    /// The returns of the moves of the pending episode, in move order.
    pub fn episode_returns(&self) -> Vec<f64> {
        let mut g = 0.0;
        let mut out: Vec<f64> = self
            .episode
            .iter()
            .rev()
            .map(|&(_, _, r)| match self.returns {
                Returns::Immediate => r,
                Returns::Episode => {
                    g = r + self.gamma * g;
                    g
                }
            })
            .collect();
        out.reverse();
        out
    }

    fn end_episode(&mut self) -> bool {
        let returns = self.episode_returns();
        let mut changed = false;
        let n_actions = self.table.n_actions;
        for (&(s, a, _), &g) in self.episode.iter().zip(&returns) {
            let i = s * n_actions + a;
            if self.visits == Visits::First {
                if self.seen[i] {
                    continue;
                }
                self.seen[i] = true;
            }
            changed |= self.table.update(s, a, g, self.alpha);
        }
        for &(s, a, _) in &self.episode {
            self.seen[s * n_actions + a] = false;
        }
        self.episode.clear();
        changed
    }
}

impl Learner for MonteCarloLearner {
    fn policy(&self) -> &Policy {
        &self.table.policy
    }

    #[inline]
    fn act(&mut self, t: u64, state: usize, agent: &mut Stream) -> (usize, bool) {
        let greedy = self.table.policy.get(state);
        self.explorer.choose(t, greedy, self.table.n_actions, agent)
    }

    fn observe(
        &mut self,
        t: u64,
        state: usize,
        action: usize,
        reward: f64,
        _next: usize,
        _agent: &mut Stream,
    ) -> bool {
        self.episode.push((state, action, reward));
        if (t + 1).is_multiple_of(self.episode_length) {
            self.end_episode()
        } else {
            false
        }
    }

    fn finish(&mut self) -> bool {
        !self.episode.is_empty() && self.end_episode()
    }
}
