//! The [`Learner`] trait every learner implements, so one trial driver runs them all.

use crate::policy::Policy;
use crate::seeding::Stream;

/// A learner driven through a learning trial by [`run_learning_trial`](super::run_learning_trial): it chooses actions,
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
