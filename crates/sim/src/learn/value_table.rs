//! The table of action values shared by the Monte Carlo and TD learners, with the greedy
//! policy derived from it by [`greedy_of`].

use super::greedy::greedy_of;
use crate::policy::Policy;

/// A table of action values with the greedy policy derived from it.
#[derive(Debug, Clone)]
pub(super) struct ValueTable {
    pub(super) n_actions: usize,
    pub(super) q: Vec<f64>,
    pub(super) count: Vec<u64>,
    pub(super) tried: Vec<bool>,
    pub(super) policy: Policy,
}

impl ValueTable {
    pub(super) fn new(n_states: usize, n_actions: usize, initial: f64) -> ValueTable {
        ValueTable {
            n_actions,
            q: vec![initial; n_states * n_actions],
            count: vec![0; n_states * n_actions],
            tried: vec![false; n_states],
            policy: Policy::random(n_states),
        }
    }

    #[inline]
    pub(super) fn values(&self, s: usize) -> &[f64] {
        &self.q[s * self.n_actions..(s + 1) * self.n_actions]
    }

    /// `max_a Q(s, a)`. The greedy action, when there is one, is always a maximum (the
    /// invariant [`ValueTable::update`] keeps), so no scan is needed then.
    #[inline(always)]
    pub(super) fn max(&self, s: usize) -> f64 {
        match self.policy.get(s) {
            Some(g) => self.q[s * self.n_actions + g],
            None => self
                .values(s)
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// Moves `Q(s, a)` towards `target` (sample mean when `alpha` is `None`), then
    /// re-evaluates the greedy action of `s`; returns whether it changed.
    #[inline(always)]
    pub(super) fn update(&mut self, s: usize, a: usize, target: f64, alpha: Option<f64>) -> bool {
        let i = s * self.n_actions + a;
        let old = self.q[i];
        self.q[i] = match alpha {
            None => {
                self.count[i] += 1;
                if self.count[i] == 1 {
                    target
                } else {
                    old + (target - old) / self.count[i] as f64
                }
            }
            Some(step) => old + step * (target - old),
        };
        self.tried[s] = true;
        let current = self.policy.get(s);
        // No shortcut for the updates that cannot change the greedy action: which those are
        // depends on the data, so a test for them is a badly predicted branch, dearer than
        // the short scan of `greedy_of`.
        let g = greedy_of(self.values(s), true, current);
        if g != current {
            self.policy.set(s, g);
            true
        } else {
            false
        }
    }
}
