//! The learning trial driver: one continuous walk in which a learner acts and observes, and
//! the policy history it produces.

use super::history::{PolicyHistory, PolicyRecord};
use super::learner::Learner;
use super::params::LearningParams;
use crate::env::Environment;
use crate::seeding::Stream;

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

/// Runs one learning trial of `learner` in `env` (model §5): one continuous walk of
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
    // Room for a typical history (the paper's has 11 policies) without regrowing.
    let mut records = Vec::with_capacity(16);
    records.push(PolicyRecord {
        number: 1,
        first_move: 0,
        moves: 0,
        policy: learner.policy().clone(),
    });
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
