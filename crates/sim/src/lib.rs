//! # entrobot-sim
//!
//! The simulator of entrobot: a square robot with four floor sensors in a white rectangular
//! arena with a dark border ([`RobotWorld`]), the paper's on-policy Monte Carlo learner
//! ([`PaperLearner`]) and four others, the learning trial that produces a [`PolicyHistory`],
//! and frozen-policy rollouts. Every number follows the model of `docs/model.md`; every modelling
//! **Choice** there is a field of [`WorldParams`] or [`LearnerParams`] with the paper's reading
//! as default.
//!
//! ## Modules
//!
//! | module | role |
//! |---|---|
//! | [`world`] | the robot world of model §1–4: arena, pose, sensors, actions with noise, rewards |
//! | [`robot`] | the five [`Action`]s and the 16 [`SensorState`]s |
//! | [`body`] | the robot's body outline at a pose, for renderers ([`body_corners`]) |
//! | [`env`](mod@env) | the [`Environment`] trait (Gymnasium-style `reset`/`step`) learners drive |
//! | [`policy`] | [`Policy`]: one action or RAND per state, and its text form |
//! | [`learn`] | the learners, their parameters and exploration, the learning trial and its history |
//! | [`rollout`](mod@rollout) | frozen-policy runs, one move at a time ([`rollout()`]): the scalar kernel |
//! | [`lanes`] | frozen-policy runs in SIMD lanes ([`lanes::rollout_lanes`]): the evaluation kernel; robots stepped with given actions ([`lanes::RobotBatch`]) |
//! | [`seeding`] | the named random streams ([`Stream`], [`stream_seed`]) |
//!
//! What this crate is **not**: it computes no entropy and writes no files. The lab crate joins
//! the simulator to the information-theory toolkit and to the outputs.
//!
//! ## Reproducibility
//!
//! Randomness comes only from [`Stream`] generators (Xoshiro256++, a portable named algorithm)
//! seeded by [`stream_seed`] from `(master seed, purpose, indices)`. A learning trial and an
//! evaluation run each use two streams: `world` (motion noise) and `agent` (explore and RAND
//! draws). Results therefore do not depend on thread count or execution order, and the same
//! world noise is seen whatever the learner does. The first values of seeded trials are pinned
//! by the `value_stability` tests.
//!
//! ## Units
//!
//! Lengths in cm, angles in radians (counter-clockwise from +x), rewards in points.

pub mod body;
pub mod env;
pub mod lanes;
pub mod learn;
pub mod policy;
pub mod robot;
pub mod rollout;
pub mod seeding;
pub mod world;

pub use body::{Body, body_corners};
pub use env::{Environment, Step};
pub use learn::{
    AnyLearner, DEFAULT_EPSILON, DEFAULT_GAMMA, DEFAULT_TD_ALPHA, ExplorationKind, Explorer,
    Learner, LearnerKind, LearnerParams, LearningParams, LearningStep, LearningTrial,
    MAX_INITIAL_VALUE, MonteCarloLearner, PaperLearner, PolicyHistory, PolicyRecord, Returns,
    TdLearner, TdTarget, UpdateRule, ValueEstimate, Visits, drive_learning_trial, greedy_of,
    run_learning_trial,
};
pub use policy::{ParsePolicyError, Policy};
pub use robot::{Action, SensorState};
pub use rollout::{RolloutStep, rollout};
pub use seeding::{Stream, StreamKind, StreamPath, stream, stream_seed};
pub use world::{
    ForwardStop, MAX_COUNT, MAX_LENGTH, ParamError, Pose, RobotWorld, WorldParams, wrap_angle,
};
