//! [`AnyLearner`]: the enum that dispatches statically to whichever learner a configuration
//! names.

use super::history::PolicyHistory;
use super::learner::Learner;
use super::monte_carlo::MonteCarloLearner;
use super::paper::PaperLearner;
use super::params::{LearnerKind, LearnerParams, LearningParams};
use super::td::{TdLearner, TdTarget};
use super::trial::{LearningStep, LearningTrial, drive_learning_trial, run_learning_trial};
use crate::env::Environment;
use crate::policy::Policy;
use crate::seeding::Stream;

/// Any learner a configuration can name, dispatched by `match` (no trait objects).
#[derive(Debug, Clone)]
pub enum AnyLearner {
    /// The paper's learner.
    Paper(PaperLearner),
    /// Monte Carlo control with returns.
    MonteCarlo(MonteCarloLearner),
    /// Q-learning or SARSA.
    Td(TdLearner),
}

impl AnyLearner {
    /// The learner `params` configure, for `n_states` × `n_actions`, with the exploration
    /// schedule and episodes of `learning`.
    pub fn new(
        n_states: usize,
        n_actions: usize,
        params: &LearnerParams,
        learning: &LearningParams,
    ) -> AnyLearner {
        match params.kind {
            LearnerKind::Paper => AnyLearner::Paper(PaperLearner::with_params(
                n_states,
                n_actions,
                params,
                params.explorer(learning.episode_length),
            )),
            LearnerKind::MonteCarlo => AnyLearner::MonteCarlo(MonteCarloLearner::new(
                n_states, n_actions, params, learning,
            )),
            LearnerKind::QLearning => AnyLearner::Td(TdLearner::new(
                n_states,
                n_actions,
                TdTarget::QLearning,
                params,
                learning,
            )),
            LearnerKind::Sarsa => AnyLearner::Td(TdLearner::new(
                n_states,
                n_actions,
                TdTarget::Sarsa,
                params,
                learning,
            )),
            LearnerKind::ExpectedSarsa => AnyLearner::Td(TdLearner::new(
                n_states,
                n_actions,
                TdTarget::ExpectedSarsa,
                params,
                learning,
            )),
        }
    }

    /// [`run_learning_trial`] with this learner, dispatched once per trial rather than once
    /// per move, so that the trial loop is compiled for the concrete learner.
    pub fn run<E: Environment>(
        &mut self,
        env: &mut E,
        params: &LearningParams,
        world_seed: u64,
        agent: &mut Stream,
    ) -> LearningTrial<E::Info> {
        match self {
            AnyLearner::Paper(l) => run_learning_trial(env, l, params, world_seed, agent),
            AnyLearner::MonteCarlo(l) => run_learning_trial(env, l, params, world_seed, agent),
            AnyLearner::Td(l) => run_learning_trial(env, l, params, world_seed, agent),
        }
    }

    /// [`drive_learning_trial`] with this learner, dispatched once per trial.
    pub fn drive<E: Environment>(
        &mut self,
        env: &mut E,
        params: &LearningParams,
        world_seed: u64,
        agent: &mut Stream,
        on_step: impl FnMut(LearningStep<E::Info>),
    ) -> (PolicyHistory, Vec<bool>) {
        match self {
            AnyLearner::Paper(l) => {
                drive_learning_trial(env, l, params, world_seed, agent, on_step)
            }
            AnyLearner::MonteCarlo(l) => {
                drive_learning_trial(env, l, params, world_seed, agent, on_step)
            }
            AnyLearner::Td(l) => drive_learning_trial(env, l, params, world_seed, agent, on_step),
        }
    }
}

impl Learner for AnyLearner {
    #[inline]
    fn policy(&self) -> &Policy {
        match self {
            AnyLearner::Paper(l) => Learner::policy(l),
            AnyLearner::MonteCarlo(l) => l.policy(),
            AnyLearner::Td(l) => l.policy(),
        }
    }

    #[inline(always)]
    fn act(&mut self, t: u64, state: usize, agent: &mut Stream) -> (usize, bool) {
        match self {
            AnyLearner::Paper(l) => l.act(t, state, agent),
            AnyLearner::MonteCarlo(l) => l.act(t, state, agent),
            AnyLearner::Td(l) => l.act(t, state, agent),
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
        match self {
            AnyLearner::Paper(l) => Learner::observe(l, t, state, action, reward, next, agent),
            AnyLearner::MonteCarlo(l) => l.observe(t, state, action, reward, next, agent),
            AnyLearner::Td(l) => l.observe(t, state, action, reward, next, agent),
        }
    }

    fn finish(&mut self) -> bool {
        match self {
            AnyLearner::Paper(l) => l.finish(),
            AnyLearner::MonteCarlo(l) => l.finish(),
            AnyLearner::Td(l) => l.finish(),
        }
    }
}
