//! One move of a recorded trajectory: the row type of `learning.csv` and `trajectories.csv`
//! (and of Python's `learn`/`reproduce` step records).
//!
//! Poses are the pose *before* the move, x and y in cm, heading in radians wrapped to
//! `[0, 2π)`; states are the bitmask FL = 1, FR = 2, RL = 4, RR = 8; actions are the
//! simulator's letters ([`Action::letter`]); rewards in points.

use entrobot_sim::{Action, SensorState, wrap_angle};
use serde::Serialize;

/// One move of a recorded trajectory (a row of `learning.csv` or `trajectories.csv`): the
/// pose before the move, the state there, the action taken and its reward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Move {
    /// Move number, from 0.
    pub t: u64,
    /// Centre x (cm).
    pub x: f64,
    /// Centre y (cm).
    pub y: f64,
    /// Heading (radians, in `[0, 2π)`).
    pub heading: f64,
    /// The sensor state bitmask (FL = 1, FR = 2, RL = 4, RR = 8).
    pub state: u8,
    /// Index of the action in [`Action::ALL`].
    pub action: u8,
    /// The reward of the move (points).
    pub reward: f64,
    /// Whether the move explored (learning trial only; `false` otherwise).
    pub explore: bool,
    /// The policy in effect (learning trial) or replayed (evaluation run).
    pub policy: u32,
}

/// The JSON form of a [`Move`] (Python's `learn`/`reproduce` records): the columns of
/// `learning.csv`, with `explore` a boolean.
#[derive(Serialize)]
struct MoveJson<'a> {
    t: u64,
    x: f64,
    y: f64,
    heading: f64,
    state: u8,
    state_name: String,
    explore: bool,
    action: &'a str,
    reward: f64,
    policy: u32,
}

impl Serialize for Move {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        MoveJson {
            t: self.t,
            x: self.x,
            y: self.y,
            heading: self.heading,
            state: self.state,
            state_name: self.state_name(),
            explore: self.explore,
            action: self.letter(),
            reward: self.reward,
            policy: self.policy,
        }
        .serialize(s)
    }
}

impl Move {
    /// The columns of `learning.csv`.
    pub fn learning_header() -> Vec<String> {
        [
            "t",
            "x",
            "y",
            "heading",
            "state",
            "state_name",
            "explore",
            "action",
            "reward",
            "policy",
        ]
        .map(String::from)
        .into()
    }

    /// The columns of `trajectories.csv`.
    pub fn trajectory_header() -> Vec<String> {
        [
            "policy",
            "t",
            "x",
            "y",
            "heading",
            "state",
            "state_name",
            "action",
            "reward",
        ]
        .map(String::from)
        .into()
    }

    /// The state's name (`FL+FR`, `none`, …).
    pub fn state_name(&self) -> String {
        SensorState::from_bits(self.state).name()
    }

    /// The action's letter.
    pub fn letter(&self) -> &'static str {
        Action::ALL[self.action as usize].letter()
    }

    /// The move of a learning step.
    pub fn of_learning(s: &entrobot_sim::LearningStep<entrobot_sim::Pose>) -> Move {
        Move {
            t: s.t,
            x: s.before.x,
            y: s.before.y,
            heading: wrap_angle(s.before.heading),
            state: s.state as u8,
            action: s.action as u8,
            reward: s.reward,
            explore: s.explore,
            policy: s.policy as u32,
        }
    }

    /// The move of a step of a frozen run of policy `policy`.
    pub fn of_run(policy: u32, s: &entrobot_sim::RolloutStep<entrobot_sim::Pose>) -> Move {
        Move {
            t: s.t,
            x: s.before.x,
            y: s.before.y,
            heading: wrap_angle(s.before.heading),
            state: s.state as u8,
            action: s.action as u8,
            reward: s.reward,
            explore: false,
            policy,
        }
    }

    pub(super) fn learning_cells(&self) -> [String; 10] {
        [
            self.t.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            self.heading.to_string(),
            self.state.to_string(),
            self.state_name(),
            (self.explore as u8).to_string(),
            self.letter().to_string(),
            self.reward.to_string(),
            self.policy.to_string(),
        ]
    }

    pub(super) fn trajectory_cells(&self) -> [String; 9] {
        [
            self.policy.to_string(),
            self.t.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            self.heading.to_string(),
            self.state.to_string(),
            self.state_name(),
            self.letter().to_string(),
            self.reward.to_string(),
        ]
    }
}
