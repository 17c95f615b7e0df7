//! The parameters of the robot world (model §1–3) and their validation, and the robot's pose.

use std::f64::consts::{FRAC_PI_2, TAU};

use serde::{Deserialize, Serialize};

/// Where a forward move stops (a model §3 **Choice**).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ForwardStop {
    /// The move ends when the **first** of the two front sensors is `edge_margin` past an edge
    /// (the paper's reading: either front sensor on dark disallows further movement).
    #[default]
    First,
    /// The move ends when **both** front sensors are `edge_margin` past an edge.
    Both,
}

/// The parameters of the robot world. Lengths in cm, angles in radians.
///
/// Defaults are the paper's (model §1–3). Validate with [`WorldParams::validate`] (which
/// [`RobotWorld::new`](crate::RobotWorld::new) calls).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WorldParams {
    /// Width of the white area along x (cm).
    pub arena_width: f64,
    /// Height of the white area along y (cm).
    pub arena_height: f64,
    /// Side of the square robot (cm).
    pub robot_width: f64,
    /// Longest forward move before noise (cm).
    pub max_forward: f64,
    /// How far past an edge the stopping front sensor goes (cm).
    pub edge_margin: f64,
    /// Forward overshoot is drawn from `U[0, forward_noise_max)` (cm).
    pub forward_noise_max: f64,
    /// Turn error is drawn from `U[−turn_noise_max, turn_noise_max)` (radians).
    pub turn_noise_max: f64,
    /// Distance of each sensor from its corner, inwards along both body axes (cm); the paper
    /// puts the sensors exactly at the corners (**Choice**).
    pub sensor_inset: f64,
    /// Which front sensor ends a forward move (**Choice**).
    pub forward_stop: ForwardStop,
    /// Start x of the robot's centre (cm); `None` is the centre of the arena.
    pub start_x: Option<f64>,
    /// Start y of the robot's centre (cm); `None` is the centre of the arena.
    pub start_y: Option<f64>,
    /// Start heading (radians, counter-clockwise from +x).
    pub start_heading: f64,
}

impl Default for WorldParams {
    fn default() -> Self {
        WorldParams {
            arena_width: 100.0,
            arena_height: 126.3,
            robot_width: 12.0,
            max_forward: 100.0,
            edge_margin: 0.1,
            forward_noise_max: 1.5,
            turn_noise_max: 0.06,
            sensor_inset: 0.0,
            forward_stop: ForwardStop::First,
            start_x: None,
            start_y: None,
            start_heading: 0.0,
        }
    }
}

/// An out-of-range parameter: which key, its value, and why it is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key} = {value}: {reason}")]
pub struct ParamError {
    /// The parameter's key as written in the configuration (for example `world.robot_width`).
    pub key: String,
    /// The refused value, as text.
    pub value: String,
    /// Why it is refused.
    pub reason: String,
}

impl ParamError {
    /// A new error for `key` with `value` and `reason`.
    pub fn new(key: &str, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        let mut value = value.to_string();
        // A float far from 1 prints every digit (`1e308` as 309 of them): say it in
        // scientific notation instead.
        if value.len() > 24
            && let Ok(x) = value.parse::<f64>()
        {
            value = format!("{x:e}");
        }
        ParamError {
            key: key.to_string(),
            value,
            reason: reason.into(),
        }
    }
}

fn finite(key: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ParamError::new(key, v, "must be a finite number"))
    }
}

/// The longest length any world key may take (cm): 10 km, a hundred times the paper's arena.
/// A move then travels at most `max_forward + forward_noise_max ≤ 2·10⁶` cm and earns at
/// most `2·10⁵` points, so every position, reward and total over `2⁵³` moves of `2⁵³` runs
/// stays finite (below 10⁴⁸, far from `f64::MAX`).
pub const MAX_LENGTH: f64 = 1e6;

/// The largest count a configuration may give (moves, runs, episode length): `2⁵³`, the
/// largest integer below which every count is exact as an `f64` (frequencies and means).
pub const MAX_COUNT: u64 = 1 << 53;

/// `v` at most [`MAX_LENGTH`], in `range` (for the message).
fn at_most_max_length(key: &str, v: f64, range: &str) -> Result<f64, ParamError> {
    if v <= MAX_LENGTH {
        Ok(v)
    } else {
        Err(ParamError::new(
            key,
            v,
            format!("must lie in {range} cm (at most 1e6 cm keeps every reward and sum finite)"),
        ))
    }
}

/// A length in `(0, MAX_LENGTH]`.
fn length(key: &str, v: f64) -> Result<f64, ParamError> {
    at_most_max_length(key, positive(key, v)?, "(0, 1e6]")
}

/// A length in `[0, MAX_LENGTH]`.
fn length_or_zero(key: &str, v: f64) -> Result<f64, ParamError> {
    at_most_max_length(key, non_negative(key, v)?, "[0, 1e6]")
}

fn positive(key: &str, v: f64) -> Result<f64, ParamError> {
    if finite(key, v)? > 0.0 {
        Ok(v)
    } else {
        Err(ParamError::new(key, v, "must be greater than 0"))
    }
}

fn non_negative(key: &str, v: f64) -> Result<f64, ParamError> {
    if finite(key, v)? >= 0.0 {
        Ok(v)
    } else {
        Err(ParamError::new(key, v, "must not be negative"))
    }
}

impl WorldParams {
    /// The start pose: `(start_x, start_y, start_heading)`, the centre of the arena by default.
    pub fn start_pose(&self) -> Pose {
        Pose {
            x: self.start_x.unwrap_or(self.arena_width / 2.0),
            y: self.start_y.unwrap_or(self.arena_height / 2.0),
            heading: wrap_angle(self.start_heading),
        }
    }

    /// Checks every parameter; the error names the first key that is out of range
    /// (keys are prefixed `world.`).
    pub fn validate(&self) -> Result<(), ParamError> {
        let w = length("world.arena_width", self.arena_width)?;
        let h = length("world.arena_height", self.arena_height)?;
        let r = positive("world.robot_width", self.robot_width)?;
        if r >= w.min(h) {
            return Err(ParamError::new(
                "world.robot_width",
                r,
                format!("the robot must be smaller than the arena ({w} × {h} cm)"),
            ));
        }
        length("world.max_forward", self.max_forward)?;
        length_or_zero("world.edge_margin", self.edge_margin)?;
        length_or_zero("world.forward_noise_max", self.forward_noise_max)?;
        let t = non_negative("world.turn_noise_max", self.turn_noise_max)?;
        if t > FRAC_PI_2 {
            return Err(ParamError::new(
                "world.turn_noise_max",
                t,
                "must be at most π/2 rad (a turn error larger than a quarter turn is not a turn)",
            ));
        }
        let inset = non_negative("world.sensor_inset", self.sensor_inset)?;
        if inset >= r / 2.0 {
            return Err(ParamError::new(
                "world.sensor_inset",
                inset,
                format!("must be less than half the robot width ({} cm)", r / 2.0),
            ));
        }
        if let Some(x) = self.start_x
            && !(finite("world.start_x", x)? >= 0.0 && x <= w)
        {
            return Err(ParamError::new(
                "world.start_x",
                x,
                format!("the start must lie inside the arena, 0 to {w} cm"),
            ));
        }
        if let Some(y) = self.start_y
            && !(finite("world.start_y", y)? >= 0.0 && y <= h)
        {
            return Err(ParamError::new(
                "world.start_y",
                y,
                format!("the start must lie inside the arena, 0 to {h} cm"),
            ));
        }
        finite("world.start_heading", self.start_heading)?;
        Ok(())
    }
}

/// The robot's pose: centre `(x, y)` in cm and heading in radians (counter-clockwise from
/// +x), wrapped to `[0, 2π)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Centre x (cm).
    pub x: f64,
    /// Centre y (cm).
    pub y: f64,
    /// Heading (radians, in `[0, 2π)`).
    pub heading: f64,
}

/// `a` wrapped to `[0, 2π)`.
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    // rem_euclid can round up to exactly 2π for tiny negative inputs.
    if w >= TAU { 0.0 } else { w }
}
