//! Integration tests of the simulator: exact geometry with noise off, noise bounds,
//! the learner and its policy history, value stability, and the lane kernel against the
//! scalar one.

mod batch;
mod geometry;
mod lanes;
mod learner;
mod learners;
mod noise;
mod value_stability;

use entrobot_sim::{RobotWorld, WorldParams};

/// The paper's world with both noise terms switched off.
pub fn noiseless() -> RobotWorld {
    RobotWorld::new(&WorldParams {
        forward_noise_max: 0.0,
        turn_noise_max: 0.0,
        ..WorldParams::default()
    })
    .unwrap()
}
