//! Robots stepped [`LANES`] at a time with the actions given from outside: the engine of a
//! vectorised environment (`entrobot.RobotVectorEnv`).
//!
//! The lanes are those of the evaluation kernel, and so is the move: [`RobotBatch::step`]
//! writes each robot's action into its lane and runs the kernel's `draw`, `sin_cos` and
//! `apply` (no policy lookup, no RAND draw). Each robot keeps its own world stream and draws
//! from it exactly what a [`RobotWorld`] draws for the same actions, so every robot's poses,
//! states and rewards are bit for bit those of a scalar world (a property test steps random
//! configurations with random actions and resets both ways).

use super::kernel::{self, ALL_RAND, Consts, Lanes};
use super::{Isa, LANES, words, words_of};
use crate::env::Step;
use crate::robot::Action;
use crate::world::{ForwardStop, Pose, RobotWorld};

/// `n` robots in one world configuration, each with its own pose and world stream, stepped
/// together with one action per robot.
///
/// ```
/// use entrobot_sim::lanes::RobotBatch;
/// use entrobot_sim::{Action, Environment, RobotWorld, WorldParams};
///
/// let world = RobotWorld::new(&WorldParams::default())?;
/// let mut batch = RobotBatch::new(&world, 20);
/// let mut scalar = world.clone();
/// for i in 0..20 {
///     batch.reset(i, 100 + i as u64); // as `Environment::reset` of robot i
/// }
/// scalar.reset(103);
/// let actions = [Action::F; 20];
/// batch.step(&actions);
/// let want = scalar.step_action(Action::F);
/// assert_eq!(batch.pose(3), want.info);
/// assert_eq!(batch.reward(3), want.reward);
/// assert_eq!(batch.state(3), want.state);
/// # Ok::<(), entrobot_sim::ParamError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RobotBatch {
    isa: Isa,
    consts: Consts,
    series: bool,
    both: bool,
    /// A world of the configuration, for `set_pose` and the start pose.
    scratch: RobotWorld,
    /// The start pose's x, y, heading, cos, sin and sensor state.
    start: Slot,
    n: usize,
    /// `⌈n / LANES⌉` blocks; the lanes past `n` in the last one are padding, stepped with
    /// `N` (which draws nothing and changes nothing).
    blocks: Vec<Lanes>,
}

/// One robot's pose as the lanes keep it.
#[derive(Debug, Clone, Copy)]
struct Slot {
    x: f64,
    y: f64,
    heading: f64,
    cos: f64,
    sin: f64,
    state: u64,
}

impl Slot {
    fn of(world: &RobotWorld) -> Slot {
        let (p, (cos, sin)) = (world.pose(), world.cos_sin());
        Slot {
            x: p.x,
            y: p.y,
            heading: p.heading,
            cos,
            sin,
            state: world.sensor_state().index() as u64,
        }
    }
}

impl RobotBatch {
    /// `n` copies of `world` (its configuration, its pose and its stream where they stand),
    /// stepped on the widest instruction set of this CPU.
    pub fn new(world: &RobotWorld, n: usize) -> RobotBatch {
        RobotBatch::new_on(Isa::detect(), world, n)
    }

    /// [`RobotBatch::new`] on instruction set `isa` (for tests and benchmarks).
    ///
    /// # Panics
    ///
    /// If this CPU lacks `isa` ([`Isa::available`]).
    pub fn new_on(isa: Isa, world: &RobotWorld, n: usize) -> RobotBatch {
        assert!(isa.available(), "this CPU lacks {}", isa.name());
        let here = Slot::of(world);
        let stream = words_of(world.stream());
        let block = Lanes {
            x: [here.x; LANES],
            y: [here.y; LANES],
            heading: [here.heading; LANES],
            cos: [here.cos; LANES],
            sin: [here.sin; LANES],
            state: [here.state; LANES],
            table: [ALL_RAND; LANES],
            world: stream.map(|w| [w; LANES]),
            agent: [[0; LANES]; 4],
            action: [Action::N as u64; LANES],
            reward: [0.0; LANES],
        };
        let mut scratch = world.clone();
        scratch.set_pose(world.params().start_pose());
        RobotBatch {
            isa,
            consts: world.lane_consts(),
            series: world.uses_series(),
            both: world.params().forward_stop == ForwardStop::Both,
            start: Slot::of(&scratch),
            scratch,
            n,
            blocks: vec![block; n.div_ceil(LANES)],
        }
    }

    /// Bytes of memory each robot takes in the lanes (its pose, heading's cosine and sine,
    /// sensor state, both streams, last action and reward): what a caller sizing a batch
    /// before making it counts per robot.
    pub const BYTES_PER_ROBOT: usize = std::mem::size_of::<Lanes>() / LANES;

    /// The number of robots.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether there are no robots.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The instruction set the robots are stepped on.
    pub fn isa(&self) -> Isa {
        self.isa
    }

    fn index(&self, i: usize) -> (usize, usize) {
        assert!(i < self.n, "robot {i} of {}", self.n);
        (i / LANES, i % LANES)
    }

    fn put(&mut self, i: usize, s: Slot) {
        let (b, j) = self.index(i);
        let l = &mut self.blocks[b];
        (l.x[j], l.y[j], l.heading[j]) = (s.x, s.y, s.heading);
        (l.cos[j], l.sin[j], l.state[j]) = (s.cos, s.sin, s.state);
    }

    /// Robot `i` as [`crate::Environment::reset`] leaves a world: its stream reseeded by
    /// `seed`, at the start pose; returns its state. The last reward is kept.
    ///
    /// # Panics
    ///
    /// If `i >= len()`.
    pub fn reset(&mut self, i: usize, seed: u64) -> usize {
        let (b, j) = self.index(i);
        for (w, word) in words(seed).into_iter().enumerate() {
            self.blocks[b].world[w][j] = word;
        }
        self.put(i, self.start);
        self.start.state as usize
    }

    /// Puts robot `i` at `pose` as [`RobotWorld::set_pose`] does; its stream is untouched.
    ///
    /// # Panics
    ///
    /// If `i >= len()`.
    pub fn set_pose(&mut self, i: usize, pose: Pose) {
        self.scratch.set_pose(pose);
        self.put(i, Slot::of(&self.scratch));
    }

    /// Robot `i`'s pose.
    pub fn pose(&self, i: usize) -> Pose {
        let (b, j) = self.index(i);
        let l = &self.blocks[b];
        Pose {
            x: l.x[j],
            y: l.y[j],
            heading: l.heading[j],
        }
    }

    /// Robot `i`'s sensor state (`0..16`).
    pub fn state(&self, i: usize) -> usize {
        let (b, j) = self.index(i);
        self.blocks[b].state[j] as usize
    }

    /// Robot `i`'s reward at the last step (0 before the first).
    pub fn reward(&self, i: usize) -> f64 {
        let (b, j) = self.index(i);
        self.blocks[b].reward[j]
    }

    /// One move of every robot, robot `i` taking `actions[i]`: what
    /// [`RobotWorld::step_action`] does to each, bit for bit. A robot to leave as it is takes
    /// [`Action::N`] (no draw, no change, reward 0).
    ///
    /// # Panics
    ///
    /// If `actions.len() != len()`.
    pub fn step(&mut self, actions: &[Action]) {
        assert_eq!(actions.len(), self.n, "one action per robot");
        self.step_by(|i| actions[i]);
    }

    /// [`RobotBatch::step`] with robot `i` taking `action(i)` (called once per robot, in
    /// order).
    pub fn step_by(&mut self, mut action: impl FnMut(usize) -> Action) {
        let n = self.n;
        for (b, l) in self.blocks.iter_mut().enumerate() {
            for (j, a) in l.action.iter_mut().enumerate() {
                let i = b * LANES + j;
                *a = if i < n { action(i) } else { Action::N } as u64;
            }
        }
        let (k, series, both) = (&self.consts, self.series, self.both);
        dispatch(self.isa, k, series, both, &mut self.blocks);
    }

    /// Every robot's pose into `x`, `y` and `heading` (robot `i` at index `i`).
    ///
    /// # Panics
    ///
    /// If a slice's length is not `len()`.
    pub fn write_poses(&self, x: &mut [f64], y: &mut [f64], heading: &mut [f64]) {
        self.write(x, |l| &l.x);
        self.write(y, |l| &l.y);
        self.write(heading, |l| &l.heading);
    }

    /// Every robot's reward at the last step into `reward`.
    ///
    /// # Panics
    ///
    /// If `reward.len() != len()`.
    pub fn write_rewards(&self, reward: &mut [f64]) {
        self.write(reward, |l| &l.reward);
    }

    /// Every robot's sensor state (`0..16`) into `state`.
    ///
    /// # Panics
    ///
    /// If `state.len() != len()`.
    pub fn write_states<T: From<u8>>(&self, state: &mut [T]) {
        assert_eq!(state.len(), self.n, "one value per robot");
        for (out, l) in state.chunks_mut(LANES).zip(&self.blocks) {
            for (o, &s) in out.iter_mut().zip(&l.state) {
                *o = T::from(s as u8);
            }
        }
    }

    fn write(&self, out: &mut [f64], of: impl Fn(&Lanes) -> &[f64; LANES]) {
        assert_eq!(out.len(), self.n, "one value per robot");
        for (out, l) in out.chunks_mut(LANES).zip(&self.blocks) {
            out.copy_from_slice(&of(l)[..out.len()]);
        }
    }

    /// [`RobotBatch::step`], then `out(i, step)` for every robot in order: its state, reward
    /// and pose after the move, as [`RobotWorld::step_action`] returns them.
    pub fn step_with(&mut self, actions: &[Action], mut out: impl FnMut(usize, Step<Pose>)) {
        self.step(actions);
        for (b, l) in self.blocks.iter().enumerate() {
            for j in 0..LANES.min(self.n - b * LANES) {
                let info = Pose {
                    x: l.x[j],
                    y: l.y[j],
                    heading: l.heading[j],
                };
                let (state, reward) = (l.state[j] as usize, l.reward[j]);
                out(
                    b * LANES + j,
                    Step {
                        state,
                        reward,
                        info,
                    },
                );
            }
        }
    }
}

/// One move of every block, the kernel's loops inlined into the caller's instruction set.
#[inline(always)]
fn step_blocks(k: &Consts, series: bool, both: bool, blocks: &mut [Lanes]) {
    for l in blocks {
        let (mut u, mut e, mut sin_e, mut cos_e) =
            ([0.0; LANES], [0.0; LANES], [0.0; LANES], [0.0; LANES]);
        kernel::draw(k, l, &mut u, &mut e);
        kernel::sin_cos(series, &e, &mut sin_e, &mut cos_e);
        kernel::apply(k, series, both, true, l, &u, &e, &sin_e, &cos_e);
    }
}

/// [`step_blocks`] compiled for `isa`, with `series` and `both` as constants.
fn dispatch(isa: Isa, k: &Consts, series: bool, both: bool, blocks: &mut [Lanes]) {
    macro_rules! by_flags {
        ($f:ident) => {
            match (series, both) {
                (true, false) => $f::<true, false>(k, blocks),
                (true, true) => $f::<true, true>(k, blocks),
                (false, false) => $f::<false, false>(k, blocks),
                (false, true) => $f::<false, true>(k, blocks),
            }
        };
    }
    match isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `RobotBatch::new_on` asserted that this CPU has AVX-512 F, DQ, VL and BW
        // (`Isa::available`), the features `avx512` is compiled for.
        Isa::Avx512 => unsafe { by_flags!(avx512) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `RobotBatch::new_on` asserted that this CPU has AVX2.
        Isa::Avx2 => unsafe { by_flags!(avx2) },
        _ => by_flags!(baseline),
    }
}

fn baseline<const SERIES: bool, const BOTH: bool>(k: &Consts, blocks: &mut [Lanes]) {
    step_blocks(k, SERIES, BOTH, blocks)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn avx2<const SERIES: bool, const BOTH: bool>(k: &Consts, blocks: &mut [Lanes]) {
    step_blocks(k, SERIES, BOTH, blocks)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw")]
fn avx512<const SERIES: bool, const BOTH: bool>(k: &Consts, blocks: &mut [Lanes]) {
    step_blocks(k, SERIES, BOTH, blocks)
}
