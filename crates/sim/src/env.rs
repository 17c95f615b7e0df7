//! A generic discrete environment, in the spirit of Gymnasium's `reset(seed)` /
//! `step(action)`: any learner can drive any world through it.
//!
//! States and actions are indices `0..n_states()` and `0..n_actions()` (Gymnasium's
//! `Discrete` spaces). Learners are generic over `E: Environment`, so the hot loop is
//! statically dispatched and inlined.

/// The outcome of one [`Environment::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<I> {
    /// The state after the step.
    pub state: usize,
    /// The reward of the step.
    pub reward: f64,
    /// Environment-specific information after the step (for the robot world: its pose).
    pub info: I,
}

/// A discrete environment with a finite number of states and actions.
pub trait Environment {
    /// Environment-specific information returned with every step.
    type Info: Copy;

    /// The number of states; states are `0..n_states()`.
    fn n_states(&self) -> usize;

    /// The number of actions; actions are `0..n_actions()`.
    fn n_actions(&self) -> usize;

    /// Puts the environment back at its start and reseeds its own random stream with `seed`
    /// (a stream seed, see [`crate::stream_seed`]); returns the start state.
    fn reset(&mut self, seed: u64) -> usize;

    /// The current state.
    fn state(&self) -> usize;

    /// The current environment-specific information (for the robot world: its pose).
    fn info(&self) -> Self::Info;

    /// Takes `action` (an index `< n_actions()`; other values are a caller bug and panic).
    fn step(&mut self, action: usize) -> Step<Self::Info>;
}
