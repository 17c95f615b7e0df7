//! Frozen-policy runs: no learning, no explore moves; RAND states draw uniformly.

use rand::RngExt;

use crate::env::Environment;
use crate::policy::Policy;
use crate::seeding::Stream;

/// One move of a rollout: the state before it, the action, its reward, and the environment
/// information (the robot's pose) before the move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RolloutStep<I> {
    /// Move number, from 0.
    pub t: u64,
    /// State before the move.
    pub state: usize,
    /// Action taken.
    pub action: usize,
    /// Reward of the move.
    pub reward: f64,
    /// Environment information before the move.
    pub before: I,
}

/// Runs `policy` frozen for `moves` moves from the environment's start: the environment is
/// reset with `world_seed`, and RAND states draw from `agent`. Calls `on_step` for every move.
///
/// This is the hot loop of every evaluation: it allocates nothing and is statically
/// dispatched; `on_step` inlines.
///
/// ```
/// use entrobot_sim::{Policy, RobotWorld, WorldParams, rollout, stream, stream_seed};
/// use entrobot_sim::{StreamKind, StreamPath};
///
/// let path = StreamPath::Evaluation { trial: 0, policy: 0, run: 0 };
/// let mut world = RobotWorld::new(&WorldParams::default())?;
/// let mut agent = stream(1, StreamKind::Agent, path);
/// let policy = Policy::parse_robot("0=F,1=R,2=L,3=A")?; // other states RAND
/// let mut total = 0.0;
/// rollout(&mut world, &policy, stream_seed(1, StreamKind::World, path), &mut agent, 200, |s| {
///     total += s.reward
/// });
/// assert!(total > 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[inline]
pub fn rollout<E: Environment>(
    env: &mut E,
    policy: &Policy,
    world_seed: u64,
    agent: &mut Stream,
    moves: u64,
    mut on_step: impl FnMut(RolloutStep<E::Info>),
) {
    let n_actions = env.n_actions();
    let mut state = env.reset(world_seed);
    for t in 0..moves {
        let before = env.info();
        let action = match policy.get(state) {
            Some(a) => a,
            None => agent.random_range(0..n_actions),
        };
        let step = env.step(action);
        on_step(RolloutStep {
            t,
            state,
            action,
            reward: step.reward,
            before,
        });
        state = step.state;
    }
}
