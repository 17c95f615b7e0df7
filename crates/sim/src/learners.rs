//! The learners beyond the paper's — Monte Carlo control with episode returns, Q-learning,
//! SARSA and expected SARSA — and [`AnyLearner`], the enum that dispatches statically to whichever a
//! configuration names.
//!
//! All of them keep a table `Q(s, a)`, start from `initial_value` (default 0), and expose a
//! greedy policy by [`greedy_of`]: the largest value, ties kept on the current action if it
//! is among the maxima, else the first maximum in the order F, L, R, A, N; a state is RAND
//! while no action in it has been tried, or while its values are all still equal.

use crate::env::Environment;
use crate::learner::{
    Explorer, Learner, LearnerKind, LearnerParams, LearningParams, LearningStep, LearningTrial,
    PaperLearner, PolicyHistory, Returns, Visits, drive_learning_trial, greedy_of,
    run_learning_trial,
};
use crate::policy::Policy;
use crate::seeding::Stream;

/// A table of action values with the greedy policy derived from it.
#[derive(Debug, Clone)]
struct ValueTable {
    n_actions: usize,
    q: Vec<f64>,
    count: Vec<u64>,
    tried: Vec<bool>,
    policy: Policy,
}

impl ValueTable {
    fn new(n_states: usize, n_actions: usize, initial: f64) -> ValueTable {
        ValueTable {
            n_actions,
            q: vec![initial; n_states * n_actions],
            count: vec![0; n_states * n_actions],
            tried: vec![false; n_states],
            policy: Policy::random(n_states),
        }
    }

    #[inline]
    fn values(&self, s: usize) -> &[f64] {
        &self.q[s * self.n_actions..(s + 1) * self.n_actions]
    }

    /// `max_a Q(s, a)`. The greedy action, when there is one, is always a maximum (the
    /// invariant [`ValueTable::update`] keeps), so no scan is needed then.
    #[inline(always)]
    fn max(&self, s: usize) -> f64 {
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
    fn update(&mut self, s: usize, a: usize, target: f64, alpha: Option<f64>) -> bool {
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
            episode: Vec::with_capacity(learning.episode_length as usize),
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
            alpha: params
                .alpha_or_default()
                .unwrap_or(crate::learner::DEFAULT_TD_ALPHA),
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
