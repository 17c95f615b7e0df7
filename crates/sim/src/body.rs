//! The robot's body and sensors as shapes: where its corners, its four sensors and its front
//! are, in its own frame and in the world, for a pose. The simulator reads its sensors at
//! [`Body::sensors`] (through [`Body::sensor_offset`]); the figures, the replay and the Python
//! renderer draw the same points ([`Body`], [`body_corners`]), so a drawing cannot disagree
//! with the simulation.

use crate::world::{Pose, WorldParams};

/// The robot's square body and the placement of its sensors (cm).
///
/// Body-frame points are `(forward, left)` offsets from the centre: `forward` along the
/// heading, `left` a quarter turn counter-clockwise from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Side of the square body (cm).
    pub side: f64,
    /// Distance of each sensor from the centre along both body axes (cm): half the side less
    /// the sensor inset.
    pub sensor_offset: f64,
}

impl Body {
    /// The body of the world `params` (its `robot_width` and `sensor_inset`).
    ///
    /// ```
    /// use entrobot_sim::{Body, WorldParams};
    /// let body = Body::of(&WorldParams::default());
    /// assert_eq!(body.side, 12.0);
    /// assert_eq!(body.sensor_offset, 6.0); // the paper's sensors sit at the corners
    /// ```
    pub fn of(params: &WorldParams) -> Body {
        Body {
            side: params.robot_width,
            sensor_offset: params.robot_width / 2.0 - params.sensor_inset,
        }
    }

    /// The corners front-left, front-right, rear-right, rear-left, in the body frame (cm).
    pub fn corners(&self) -> [(f64, f64); 4] {
        let h = self.side / 2.0;
        [(h, h), (h, -h), (-h, -h), (-h, h)]
    }

    /// The sensors FL, FR, RL, RR (the bit order of a sensor state), in the body frame (cm).
    pub fn sensors(&self) -> [(f64, f64); 4] {
        let a = self.sensor_offset;
        [(a, a), (a, -a), (-a, a), (-a, -a)]
    }

    /// The middle of the front edge, in the body frame (cm).
    pub fn front(&self) -> (f64, f64) {
        (self.side / 2.0, 0.0)
    }

    /// The world position (cm) of the body-frame point `(forward, left)` for `pose`.
    pub fn to_world(pose: Pose, (forward, left): (f64, f64)) -> (f64, f64) {
        let (s, c) = pose.heading.sin_cos();
        (
            pose.x + forward * c - left * s,
            pose.y + forward * s + left * c,
        )
    }

    /// The corners ([`Body::corners`]) in the world for `pose` (cm).
    pub fn corners_at(&self, pose: Pose) -> [(f64, f64); 4] {
        self.corners().map(|p| Body::to_world(pose, p))
    }

    /// The sensors FL, FR, RL, RR ([`Body::sensors`]) in the world for `pose` (cm).
    pub fn sensors_at(&self, pose: Pose) -> [(f64, f64); 4] {
        self.sensors().map(|p| Body::to_world(pose, p))
    }
}

/// The corners of the robot's square body (side `world.robot_width`, cm) centred at `pose`, in
/// world coordinates (cm): front-left, front-right, rear-right, rear-left, so consecutive
/// corners share an edge ([`Body::corners_at`]).
///
/// ```
/// use entrobot_sim::{Pose, WorldParams, body_corners};
/// let params = WorldParams::default(); // a 12 cm robot
/// let c = body_corners(&params, Pose { x: 50.0, y: 40.0, heading: 0.0 });
/// assert_eq!(c[0], (56.0, 46.0)); // front-left: ahead (+x) and to the left (+y)
/// assert_eq!(c[2], (44.0, 34.0)); // rear-right
/// ```
pub fn body_corners(params: &WorldParams, pose: Pose) -> [(f64, f64); 4] {
    Body::of(params).corners_at(pose)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::RobotWorld;

    #[test]
    fn the_drawn_sensors_are_where_the_simulator_reads_them() {
        let params = WorldParams {
            sensor_inset: 1.5,
            ..WorldParams::default()
        };
        let body = Body::of(&params);
        let mut world = RobotWorld::new(&params).unwrap();
        for i in 0..200 {
            let pose = Pose {
                x: 10.0 + 0.37 * i as f64,
                y: 20.0 + 0.51 * i as f64,
                heading: 0.113 * i as f64,
            };
            world.set_pose(pose);
            for (a, b) in body.sensors_at(pose).iter().zip(world.sensor_positions()) {
                assert!(
                    (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9,
                    "{pose:?}"
                );
            }
        }
    }

    #[test]
    fn corners_at_a_quarter_turn() {
        let body = Body::of(&WorldParams::default());
        let pose = Pose {
            x: 50.0,
            y: 60.0,
            heading: std::f64::consts::FRAC_PI_2,
        };
        // Facing +y, the front-left corner is towards −x and +y.
        let fl = body.corners_at(pose)[0];
        assert!(
            (fl.0 - 44.0).abs() < 1e-12 && (fl.1 - 66.0).abs() < 1e-12,
            "{fl:?}"
        );
    }
}
