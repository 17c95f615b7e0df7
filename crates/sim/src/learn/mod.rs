//! Learning: the learners, their parameters and exploration, and the learning trial that
//! turns a learner's walk into a [`PolicyHistory`].
//!
//! | module | role |
//! |---|---|
//! | `params` | [`LearnerParams`] and [`LearningParams`]: the `[learner]` and `[learning]` sections, validated |
//! | `explore` | [`Explorer`]: the paper's schedule and ε-greedy |
//! | `learner` | the [`Learner`] trait the trial driver runs |
//! | `greedy` | [`greedy_of`] and the paper's positive-value rule: greedy actions and their ties |
//! | `paper` | [`PaperLearner`]: the paper's one-step Monte Carlo control (model §5) |
//! | `value_table` | the `Q(s, a)` table of the Monte Carlo and TD learners |
//! | `monte_carlo` | [`MonteCarloLearner`]: Monte Carlo control with episode returns |
//! | `td` | [`TdLearner`]: Q-learning, SARSA, expected SARSA |
//! | `any` | [`AnyLearner`]: the learner a configuration names, dispatched statically |
//! | `history` | [`PolicyHistory`]: the successive greedy policies (the paper's Table 1) |
//! | `trial` | [`run_learning_trial`] and [`drive_learning_trial`]: the walk itself |
//!
//! The learners beyond the paper's keep a table `Q(s, a)`, start from `initial_value`
//! (default 0), and expose a greedy policy by [`greedy_of`]: the largest value, ties kept on
//! the current action if it is among the maxima, else the first maximum in the order F, L,
//! R, A, N; a state is RAND while no action in it has been tried, or while its values are all
//! still equal.
//!
//! ```
//! use entrobot_sim::{
//!     AnyLearner, Environment, LearnerParams, LearningParams, RobotWorld, WorldParams, stream,
//!     stream_seed, StreamKind, StreamPath,
//! };
//!
//! let mut world = RobotWorld::new(&WorldParams::default())?;
//! let learning = LearningParams::default(); // 502 moves, 5-move episodes
//! let mut learner = AnyLearner::new(
//!     world.n_states(),
//!     world.n_actions(),
//!     &LearnerParams::default(), // the paper's learner
//!     &learning,
//! );
//! let path = StreamPath::Learning { trial: 0 };
//! let mut agent = stream(7, StreamKind::Agent, path);
//! let trial = learner.run(
//!     &mut world,
//!     &learning,
//!     stream_seed(7, StreamKind::World, path),
//!     &mut agent,
//! );
//! assert_eq!(trial.steps.len(), 502);
//! assert_eq!(trial.history.records[0].number, 1);
//! assert!(trial.history.records[0].policy.is_random()); // learning starts all RAND
//! # Ok::<(), entrobot_sim::ParamError>(())
//! ```

mod any;
mod explore;
mod greedy;
mod history;
mod learner;
mod monte_carlo;
mod paper;
mod params;
mod td;
mod trial;
mod value_table;

pub use any::AnyLearner;
pub use explore::Explorer;
pub use greedy::greedy_of;
pub use history::{PolicyHistory, PolicyRecord};
pub use learner::Learner;
pub use monte_carlo::MonteCarloLearner;
pub use paper::PaperLearner;
pub use params::{
    DEFAULT_EPSILON, DEFAULT_GAMMA, DEFAULT_TD_ALPHA, ExplorationKind, LearnerKind, LearnerParams,
    LearningParams, MAX_INITIAL_VALUE, Returns, UpdateRule, ValueEstimate, Visits, count,
};
pub use td::{TdLearner, TdTarget};
pub use trial::{LearningStep, LearningTrial, drive_learning_trial, run_learning_trial};
