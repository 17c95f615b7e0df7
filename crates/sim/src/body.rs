//! The robot's body outline at a pose, for drawing (renderers take it from here rather than
//! recomputing the geometry; the sensor positions are [`crate::RobotWorld::sensor_positions`]).

use crate::world::{Pose, WorldParams};

/// The corners of the robot's square body (side `world.robot_width`, cm) centred at `pose`, in
/// world coordinates (cm): front-left, front-right, rear-right, rear-left, so consecutive
/// corners share an edge.
///
/// ```
/// use entrobot_sim::{Pose, WorldParams, body_corners};
/// let params = WorldParams::default(); // a 12 cm robot
/// let c = body_corners(&params, Pose { x: 50.0, y: 40.0, heading: 0.0 });
/// assert_eq!(c[0], (56.0, 46.0)); // front-left: ahead (+x) and to the left (+y)
/// assert_eq!(c[2], (44.0, 34.0)); // rear-right
/// ```
pub fn body_corners(params: &WorldParams, pose: Pose) -> [(f64, f64); 4] {
    let half = params.robot_width / 2.0;
    let (s, c) = pose.heading.sin_cos();
    // (forward, left) offsets in the body frame, rotated by the heading.
    [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)].map(|(f, l): (f64, f64)| {
        let (bf, bl) = (f * half, l * half);
        (pose.x + bf * c - bl * s, pose.y + bf * s + bl * c)
    })
}
