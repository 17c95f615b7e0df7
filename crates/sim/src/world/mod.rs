//! The robot world of model §1–4: arena, pose, the four corner sensors, the five actions with
//! their noise, and the reward rules.
//!
//! Geometry is exact: with both noise terms set to zero the world is deterministic, and a
//! heading that starts on an axis stays exactly on an axis after 90° and 180° turns.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use rand::RngExt;

use crate::env::{Environment, Step};
use crate::robot::{Action, SensorState};
use crate::seeding::Stream;
use rand_xoshiro::rand_core::SeedableRng;

mod params;

pub use params::{ForwardStop, MAX_COUNT, MAX_LENGTH, ParamError, Pose, WorldParams, wrap_angle};

/// Points of reward per cm travelled forward (one point per 10 cm, model §4).
pub const POINTS_PER_CM: f64 = 0.1;
/// Reward of a path-clearing 90° turn (L or R).
pub const QUARTER_TURN_REWARD: f64 = 2.0;
/// Reward of a path-clearing about face (A).
pub const ABOUT_FACE_REWARD: f64 = 1.0;

/// The constants of one world as the lane kernel (`crate::lanes`) steps with them: the values
/// [`RobotWorld`] keeps, copied out.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LaneConsts {
    pub width: f64,
    pub height: f64,
    pub reach_x_max: f64,
    pub reach_y_max: f64,
    pub reach_min: f64,
    pub offset: f64,
    pub max_forward: f64,
    pub forward_noise: f64,
    pub turn_noise: f64,
}

/// A turn: its nominal angle, its path-clearing reward, and the signs that give the cosine
/// and sine of `base + e` from `(sin e, cos e)`.
struct Turn {
    base: f64,
    reward: f64,
    cos_from: [f64; 2],
    sin_from: [f64; 2],
}

/// L, R and A, in action order.
const TURNS: [Turn; 3] = [
    // cos(π/2 + e) = −sin e, sin(π/2 + e) = cos e
    Turn {
        base: FRAC_PI_2,
        reward: QUARTER_TURN_REWARD,
        cos_from: [-1.0, 0.0],
        sin_from: [0.0, 1.0],
    },
    // cos(−π/2 + e) = sin e, sin(−π/2 + e) = −cos e
    Turn {
        base: -FRAC_PI_2,
        reward: QUARTER_TURN_REWARD,
        cos_from: [1.0, 0.0],
        sin_from: [0.0, -1.0],
    },
    // cos(π + e) = −cos e, sin(π + e) = −sin e
    Turn {
        base: PI,
        reward: ABOUT_FACE_REWARD,
        cos_from: [0.0, -1.0],
        sin_from: [-1.0, 0.0],
    },
];

/// Noise angles up to this size use the exact short series for sine and cosine.
const SERIES_MAX: f64 = 0.1;

/// `(sin e, cos e)` for `|e| ≤ SERIES_MAX`: Taylor series to e⁹ and e¹⁰, whose truncation
/// error (below 3·10⁻¹⁸ and 3·10⁻¹⁷ relative) is under half an ulp. Multiplications by
/// constant coefficients only: no division, no libm call.
#[inline(always)]
pub(crate) fn small_sin_cos(e: f64) -> (f64, f64) {
    const S3: f64 = -1.0 / 6.0;
    const S5: f64 = 1.0 / 120.0;
    const S7: f64 = -1.0 / 5040.0;
    const S9: f64 = 1.0 / 362_880.0;
    const C2: f64 = -1.0 / 2.0;
    const C4: f64 = 1.0 / 24.0;
    const C6: f64 = -1.0 / 720.0;
    const C8: f64 = 1.0 / 40_320.0;
    const C10: f64 = -1.0 / 3_628_800.0;
    let e2 = e * e;
    let sin = e + e * e2 * (S3 + e2 * (S5 + e2 * (S7 + e2 * S9)));
    let cos = 1.0 + e2 * (C2 + e2 * (C4 + e2 * (C6 + e2 * (C8 + e2 * C10))));
    (sin, cos)
}

/// The robot in its arena: the [`Environment`] of model §1–4.
///
/// The heading is kept as its cosine and sine, rotated by each turn, so a step needs no
/// trigonometric call of the whole heading. The sensor state is computed once per step.
///
/// ```
/// use entrobot_sim::{Action, Environment, RobotWorld, WorldParams};
///
/// let mut world = RobotWorld::new(&WorldParams::default())?;
/// world.reset(42); // the start pose (arena centre, heading +x) and a fresh noise stream
/// let step = world.step_action(Action::F); // drive to the +x edge (100 cm arena)
/// assert!(world.pose().x > 93.9 && world.pose().x < 96.0); // centre 6 cm inside, ± noise
/// assert!(step.reward > 4.4); // 0.1 point per cm travelled
/// assert!(world.sensor_state().front_active()); // both front sensors past the edge
/// assert_eq!(world.step_action(Action::F).reward, 0.0); // blocked
/// # Ok::<(), entrobot_sim::ParamError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RobotWorld {
    params: WorldParams,
    // Bounds of the white area, and of the area a front sensor may reach (margin added).
    width: f64,
    height: f64,
    reach_x_max: f64,
    reach_y_max: f64,
    reach_min: f64,
    // Sensor offset from the centre along each body axis (cm).
    offset: f64,
    max_forward: f64,
    forward_noise: f64,
    turn_noise: f64,
    use_series: bool,
    both_stop: bool,
    start: Pose,
    // Current pose: centre, heading angle (wrapped), and its cosine and sine.
    x: f64,
    y: f64,
    heading: f64,
    cos: f64,
    sin: f64,
    state: SensorState,
    rng: Stream,
}

impl RobotWorld {
    /// A world with `params` (validated), at its start pose, with its stream seeded by 0
    /// until [`Environment::reset`] reseeds it.
    pub fn new(params: &WorldParams) -> Result<RobotWorld, ParamError> {
        params.validate()?;
        let start = params.start_pose();
        let m = params.edge_margin;
        let mut world = RobotWorld {
            params: params.clone(),
            width: params.arena_width,
            height: params.arena_height,
            reach_x_max: params.arena_width + m,
            reach_y_max: params.arena_height + m,
            reach_min: -m,
            offset: crate::body::Body::of(params).sensor_offset,
            max_forward: params.max_forward,
            forward_noise: params.forward_noise_max,
            turn_noise: params.turn_noise_max,
            use_series: params.turn_noise_max <= SERIES_MAX,
            both_stop: params.forward_stop == ForwardStop::Both,
            start,
            x: 0.0,
            y: 0.0,
            heading: 0.0,
            cos: 1.0,
            sin: 0.0,
            state: SensorState::default(),
            rng: Stream::seed_from_u64(0),
        };
        world.set_pose(start);
        Ok(world)
    }

    /// The parameters of this world.
    pub fn params(&self) -> &WorldParams {
        &self.params
    }

    /// The constants the lane kernel steps with: the same values this world steps with.
    pub(crate) fn lane_consts(&self) -> LaneConsts {
        LaneConsts {
            width: self.width,
            height: self.height,
            reach_x_max: self.reach_x_max,
            reach_y_max: self.reach_y_max,
            reach_min: self.reach_min,
            offset: self.offset,
            max_forward: self.max_forward,
            forward_noise: self.forward_noise,
            turn_noise: self.turn_noise,
        }
    }

    /// Whether turn noise takes the short series rather than libm's `sin_cos`.
    pub(crate) fn uses_series(&self) -> bool {
        self.use_series
    }

    /// The cosine and sine of the heading, as the world keeps them.
    pub(crate) fn cos_sin(&self) -> (f64, f64) {
        (self.cos, self.sin)
    }

    /// The world's random stream (motion noise), where it stands.
    pub(crate) fn stream(&self) -> &Stream {
        &self.rng
    }

    /// The current pose.
    #[inline]
    pub fn pose(&self) -> Pose {
        Pose {
            x: self.x,
            y: self.y,
            heading: self.heading,
        }
    }

    /// The current sensor state.
    #[inline]
    pub fn sensor_state(&self) -> SensorState {
        self.state
    }

    /// Puts the robot at `pose` (heading taken modulo 2π); the random stream is untouched.
    /// Headings that are multiples of π/2 get exact cosine and sine.
    pub fn set_pose(&mut self, pose: Pose) {
        self.x = pose.x;
        self.y = pose.y;
        self.heading = wrap_angle(pose.heading);
        let quarter = self.heading / FRAC_PI_2;
        (self.sin, self.cos) = if quarter == quarter.round() {
            match quarter as i64 % 4 {
                0 => (0.0, 1.0),
                1 => (1.0, 0.0),
                2 => (0.0, -1.0),
                _ => (-1.0, 0.0),
            }
        } else {
            self.heading.sin_cos()
        };
        self.state = self.read_sensors();
    }

    /// World positions of the sensors FL, FR, RL, RR (cm).
    pub fn sensor_positions(&self) -> [(f64, f64); 4] {
        let (p, q) = self.corner_terms();
        [
            (self.x + p, self.y + q),
            (self.x + q, self.y - p),
            (self.x - q, self.y + p),
            (self.x - p, self.y - q),
        ]
    }

    // With a the sensor offset, FL = c + (a cos − a sin, a sin + a cos) = c + (p, q), and the
    // other three are the same two terms with signs and axes exchanged.
    #[inline(always)]
    fn corner_terms(&self) -> (f64, f64) {
        let a = self.offset;
        (a * (self.cos - self.sin), a * (self.cos + self.sin))
    }

    /// Whether a sensor at `(px, py)` sees dark: strictly outside the closed white rectangle.
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    #[inline(always)]
    fn dark(&self, px: f64, py: f64) -> bool {
        // `|` rather than `||` keeps it branch-free.
        (px < 0.0) | (px > self.width) | (py < 0.0) | (py > self.height)
    }

    /// The sensor state by its definition: [`RobotWorld::dark`] at each of
    /// [`RobotWorld::sensor_positions`].
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    #[inline(always)]
    fn read_sensors_scalar(&self) -> SensorState {
        let [fl, fr, rl, rr] = self.sensor_positions();
        let bits = self.dark(fl.0, fl.1) as u8
            | (self.dark(fr.0, fr.1) as u8) << 1
            | (self.dark(rl.0, rl.1) as u8) << 2
            | (self.dark(rr.0, rr.1) as u8) << 3;
        SensorState::from_bits(bits)
    }

    #[inline(always)]
    fn read_sensors(&self) -> SensorState {
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: SSE2 is part of the x86-64 baseline, so these instructions exist on
            // every CPU this code can run on; the intrinsics touch no memory.
            unsafe { self.read_sensors_sse2() }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            self.read_sensors_scalar()
        }
    }

    /// [`RobotWorld::read_sensors_scalar`] two sensors per SSE2 register: the same additions
    /// and comparisons, so the same state (a test checks it), in about half the
    /// instructions; the hot loop reads the sensors after every move.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "sse2")]
    #[inline]
    fn read_sensors_sse2(&self) -> SensorState {
        use std::arch::x86_64::*;
        let (p, q) = self.corner_terms();
        // Lanes (low, high): FL, FR and RL, RR, as in `sensor_positions`.
        let x = _mm_set1_pd(self.x);
        let y = _mm_set1_pd(self.y);
        let front_x = _mm_add_pd(x, _mm_set_pd(q, p));
        let front_y = _mm_add_pd(y, _mm_set_pd(-p, q));
        let rear_x = _mm_sub_pd(x, _mm_set_pd(p, q));
        let rear_y = _mm_add_pd(y, _mm_set_pd(-q, p));
        let zero = _mm_setzero_pd();
        let (w, h) = (_mm_set1_pd(self.width), _mm_set1_pd(self.height));
        let dark = |px: __m128d, py: __m128d| {
            let out_x = _mm_or_pd(_mm_cmplt_pd(px, zero), _mm_cmpgt_pd(px, w));
            let out_y = _mm_or_pd(_mm_cmplt_pd(py, zero), _mm_cmpgt_pd(py, h));
            _mm_movemask_pd(_mm_or_pd(out_x, out_y)) as u8
        };
        SensorState::from_bits(dark(front_x, front_y) | dark(rear_x, rear_y) << 2)
    }

    /// Distance along the heading after which the point `(px, py)` leaves the reachable
    /// rectangle (the white area grown by `edge_margin`).
    #[inline(always)]
    fn exit_distance(&self, px: f64, py: f64) -> f64 {
        let (c, s) = (self.cos, self.sin);
        let tx = if c > 0.0 {
            (self.reach_x_max - px) / c
        } else if c < 0.0 {
            (self.reach_min - px) / c
        } else {
            f64::INFINITY
        };
        let ty = if s > 0.0 {
            (self.reach_y_max - py) / s
        } else if s < 0.0 {
            (self.reach_min - py) / s
        } else {
            f64::INFINITY
        };
        tx.min(ty)
    }

    /// The distance a forward move from the current pose would travel before noise (cm), or
    /// `None` when a front sensor is dark and the move is blocked.
    #[inline(always)]
    pub fn forward_distance(&self) -> Option<f64> {
        if self.state.front_active() {
            return None;
        }
        let (p, q) = self.corner_terms();
        let (fl_x, fl_y, fr_x, fr_y) = (self.x + p, self.y + q, self.x + q, self.y - p);
        let d_edge = if self.both_stop {
            self.exit_distance(fl_x, fl_y)
                .max(self.exit_distance(fr_x, fr_y))
        } else {
            #[cfg(target_arch = "x86_64")]
            {
                // SAFETY: SSE2 is part of the x86-64 baseline (see `read_sensors`).
                unsafe { self.first_exit_sse2(fl_x, fl_y, fr_x, fr_y) }
            }
            #[cfg(not(target_arch = "x86_64"))]
            {
                self.first_exit(fl_x, fl_y, fr_x, fr_y)
            }
        };
        Some(self.max_forward.min(d_edge))
    }

    /// The distance along the heading after which the first of the front sensors at
    /// `(fl_x, fl_y)` and `(fr_x, fr_y)` leaves the reachable rectangle (cm).
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    #[inline(always)]
    fn first_exit(&self, fl_x: f64, fl_y: f64, fr_x: f64, fr_y: f64) -> f64 {
        // The first sensor out along an axis is the one furthest along it: one division
        // per axis instead of one per sensor and axis.
        let (c, s) = (self.cos, self.sin);
        let tx = if c > 0.0 {
            (self.reach_x_max - fl_x.max(fr_x)) / c
        } else if c < 0.0 {
            (self.reach_min - fl_x.min(fr_x)) / c
        } else {
            f64::INFINITY
        };
        let ty = if s > 0.0 {
            (self.reach_y_max - fl_y.max(fr_y)) / s
        } else if s < 0.0 {
            (self.reach_min - fl_y.min(fr_y)) / s
        } else {
            f64::INFINITY
        };
        tx.min(ty)
    }

    /// [`RobotWorld::first_exit`] with both axes in one SSE2 register: one division
    /// instruction instead of two, and the side of each axis selected by masks rather than
    /// by branches (the signs of the heading change with every turn, which branch
    /// predictors guess badly). The same subtractions and divisions, so the same result (a
    /// test checks it).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "sse2")]
    #[inline]
    fn first_exit_sse2(&self, fl_x: f64, fl_y: f64, fr_x: f64, fr_y: f64) -> f64 {
        use std::arch::x86_64::*;
        // Lanes (low, high): x, y.
        let fl = _mm_set_pd(fl_y, fl_x);
        let fr = _mm_set_pd(fr_y, fr_x);
        let dir = _mm_set_pd(self.sin, self.cos);
        let zero = _mm_setzero_pd();
        let ahead = _mm_cmpgt_pd(dir, zero);
        let to_max = _mm_sub_pd(
            _mm_set_pd(self.reach_y_max, self.reach_x_max),
            _mm_max_pd(fl, fr),
        );
        let to_min = _mm_sub_pd(_mm_set1_pd(self.reach_min), _mm_min_pd(fl, fr));
        let num = _mm_or_pd(_mm_and_pd(ahead, to_max), _mm_andnot_pd(ahead, to_min));
        let t = _mm_div_pd(num, dir);
        // An axis the heading is parallel to is never left.
        let parallel = _mm_cmpeq_pd(dir, zero);
        let t = _mm_or_pd(
            _mm_and_pd(parallel, _mm_set1_pd(f64::INFINITY)),
            _mm_andnot_pd(parallel, t),
        );
        let (tx, ty) = (_mm_cvtsd_f64(t), _mm_cvtsd_f64(_mm_unpackhi_pd(t, t)));
        tx.min(ty)
    }

    /// Takes `action`; returns the next state and the reward (model §3–4).
    #[inline(always)]
    pub fn step_action(&mut self, action: Action) -> Step<Pose> {
        let before = self.state;
        let reward = match action {
            Action::F => match self.forward_distance() {
                None => 0.0,
                Some(d) => {
                    let d = d + self.forward_noise * self.rng.random::<f64>();
                    self.x += d * self.cos;
                    self.y += d * self.sin;
                    self.state = self.read_sensors();
                    d * POINTS_PER_CM
                }
            },
            Action::L | Action::R | Action::A => {
                let e = self.turn_noise * (2.0 * self.rng.random::<f64>() - 1.0);
                let (sin_e, cos_e) = if self.use_series {
                    small_sin_cos(e)
                } else {
                    e.sin_cos()
                };
                // (cos, sin) of the turn angle ±π/2 + e or π + e from those of e, by a table of
                // signs rather than a branch per action.
                let t = &TURNS[action as usize - 1];
                let ct = t.cos_from[0] * sin_e + t.cos_from[1] * cos_e;
                let st = t.sin_from[0] * sin_e + t.sin_from[1] * cos_e;
                // The rotated pair keeps unit length to within rounding: a few ulps per turn,
                // a random walk of about 1e-13 after 10^6 turns (pinned by a test), so no
                // renormalisation sits on the loop's dependency chain.
                let c = self.cos * ct - self.sin * st;
                let s = self.sin * ct + self.cos * st;
                self.cos = c;
                self.sin = s;
                let h = self.heading + t.base + e;
                let h = h - TAU * ((h >= TAU) as u8 as f64) + TAU * ((h < 0.0) as u8 as f64);
                self.heading = h;
                self.state = self.read_sensors();
                if before.front_active() && !self.state.front_active() {
                    t.reward
                } else {
                    0.0
                }
            }
            Action::N => 0.0,
        };
        Step {
            state: self.state.index(),
            reward,
            info: self.pose(),
        }
    }
}

impl Environment for RobotWorld {
    type Info = Pose;

    #[inline]
    fn n_states(&self) -> usize {
        SensorState::COUNT
    }

    #[inline]
    fn n_actions(&self) -> usize {
        Action::COUNT
    }

    fn reset(&mut self, seed: u64) -> usize {
        self.rng = Stream::seed_from_u64(seed);
        self.set_pose(self.start);
        self.state.index()
    }

    #[inline]
    fn state(&self) -> usize {
        self.state.index()
    }

    #[inline]
    fn info(&self) -> Pose {
        self.pose()
    }

    #[inline(always)]
    fn step(&mut self, action: usize) -> Step<Pose> {
        let action = Action::from_index(action).expect("action index out of range 0..5");
        self.step_action(action)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_sensor_reading_equals_the_definition() {
        let mut world = RobotWorld::new(&WorldParams::default()).unwrap();
        let a = world.offset;
        let (w, h) = (world.width, world.height);
        let mut rng = Stream::seed_from_u64(3);
        let mut poses = vec![
            // Sensors exactly on each edge (white: the rectangle is closed) and just past it.
            Pose {
                x: w - a,
                y: h - a,
                heading: 0.0,
            },
            Pose {
                x: a,
                y: a,
                heading: 0.0,
            },
            Pose {
                x: w - a + 1e-12,
                y: a - 1e-12,
                heading: 0.0,
            },
            Pose {
                x: w / 2.0,
                y: h / 2.0,
                heading: FRAC_PI_2,
            },
        ];
        for _ in 0..100_000 {
            poses.push(Pose {
                x: -20.0 + (w + 40.0) * rng.random::<f64>(),
                y: -20.0 + (h + 40.0) * rng.random::<f64>(),
                heading: TAU * rng.random::<f64>(),
            });
        }
        for pose in poses {
            world.set_pose(pose);
            assert_eq!(
                world.read_sensors(),
                world.read_sensors_scalar(),
                "{pose:?}"
            );
        }
    }

    #[test]
    fn fast_exit_distance_equals_the_definition() {
        let mut world = RobotWorld::new(&WorldParams::default()).unwrap();
        let (w, h) = (world.width, world.height);
        let mut rng = Stream::seed_from_u64(4);
        for i in 0..100_000 {
            // Every fourth heading exactly along an axis (cosine or sine exactly 0 or ±1).
            let heading = if i % 4 == 0 {
                FRAC_PI_2 * (i / 4 % 4) as f64
            } else {
                TAU * rng.random::<f64>()
            };
            world.set_pose(Pose {
                x: w * rng.random::<f64>(),
                y: h * rng.random::<f64>(),
                heading,
            });
            let (p, q) = world.corner_terms();
            let (x, y) = (world.x, world.y);
            let (fl_x, fl_y, fr_x, fr_y) = (x + p, y + q, x + q, y - p);
            let fast = world.forward_distance();
            let slow = (!world.state.front_active()).then(|| {
                world
                    .max_forward
                    .min(world.first_exit(fl_x, fl_y, fr_x, fr_y))
            });
            assert_eq!(
                fast.map(f64::to_bits),
                slow.map(f64::to_bits),
                "heading {heading}"
            );
        }
    }

    #[test]
    fn heading_keeps_unit_length_over_a_million_turns() {
        let mut w = RobotWorld::new(&WorldParams::default()).unwrap();
        w.reset(5);
        for i in 0..1_000_000u32 {
            w.step_action([Action::L, Action::R, Action::A][(i % 3) as usize]);
        }
        let norm = w.cos.hypot(w.sin);
        assert!((norm - 1.0).abs() < 1e-11, "|(cos, sin)| = {norm}");
        let (s, c) = w.heading.sin_cos();
        assert!((c - w.cos).abs() < 1e-9 && (s - w.sin).abs() < 1e-9);
    }

    #[test]
    fn series_matches_libm() {
        for i in -1000..=1000 {
            let e = i as f64 * SERIES_MAX / 1000.0;
            let (s, c) = small_sin_cos(e);
            let (s0, c0) = e.sin_cos();
            assert!(
                (s - s0).abs() <= 2.0 * f64::EPSILON * s0.abs().max(1e-300),
                "{e}"
            );
            assert!((c - c0).abs() <= 2.0 * f64::EPSILON, "{e}");
        }
    }

    #[test]
    fn wrap_angle_range() {
        for a in [-1e-18, -TAU, 0.0, TAU, 3.0 * TAU + 0.5, -0.5] {
            let w = wrap_angle(a);
            assert!((0.0..TAU).contains(&w), "{a} -> {w}");
        }
    }
}
