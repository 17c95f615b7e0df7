//! Frozen-policy runs stepped [`LANES`] at a time: the evaluation kernel.
//!
//! The runs of an evaluation are independent and identical in shape, so the kernel keeps
//! [`LANES`] of them side by side (structure of arrays: poses, cosines and sines, sensor
//! states, both random streams of each run) and moves them all at once, branches replaced by
//! selects, the action looked up per lane in that lane's own policy table. Every lane draws
//! from its own two Xoshiro256++ streams exactly the values [`crate::rollout()`] draws for that
//! run, and computes with the same operations in the same order, so each lane's moves are
//! bit for bit those of the scalar kernel (a property test compares every move of random
//! configurations and policies). The scalar kernel stays the oracle and the fallback.
//!
//! [`RobotBatch`] steps any number of robots in the same lanes with the actions given from
//! outside (no policy, no RAND draws; the engine of the Python vector environment), each
//! robot bit for bit a [`RobotWorld`] stepped with the same actions and resets.
//!
//! The lane loops are compiled three times, for AVX-512, for AVX2 and for the baseline
//! instruction set, and [`Isa::detect`] picks the widest the CPU has at run time.
//!
//! ```
//! use entrobot_sim::lanes::{LaneRun, rollout_lanes};
//! use entrobot_sim::{Policy, RobotWorld, WorldParams};
//!
//! let world = RobotWorld::new(&WorldParams::default())?;
//! let random = Policy::random(16);
//! // 20 runs of the all-RAND policy, 200 moves each, seeds of your choosing.
//! let runs: Vec<LaneRun> = (0..20)
//!     .map(|i| LaneRun { policy: &random, world_seed: i, agent_seed: 1000 + i })
//!     .collect();
//! let mut totals = vec![0.0; runs.len()];
//! rollout_lanes(&world, &runs, 200, |first, moves| {
//!     for (lane, total) in totals[first..first + moves.count].iter_mut().enumerate() {
//!         *total += moves.rewards[lane];
//!     }
//! });
//! assert!(totals.iter().all(|&t| t > 0.0));
//! # Ok::<(), entrobot_sim::ParamError>(())
//! ```

mod batch;
mod kernel;

use kernel::{ALL_RAND, Consts, Lanes, RAND};
use rand_xoshiro::rand_core::SeedableRng;

use crate::policy::Policy;
use crate::robot::SensorState;
use crate::seeding::{SPLITMIX_GAMMA, Stream, splitmix64};
use crate::world::{ForwardStop, RobotWorld};

pub use batch::RobotBatch;
pub use kernel::LANES;

/// One run for [`rollout_lanes`]: its policy and the seeds of its two streams (as
/// [`crate::rollout()`] takes them: `world_seed` reseeds the world, `agent_seed` seeds the
/// RAND draws, see [`crate::stream_seed`]).
#[derive(Debug, Clone, Copy)]
pub struct LaneRun<'a> {
    /// The frozen policy (over the robot's 16 states).
    pub policy: &'a Policy,
    /// The seed of the world stream (motion noise).
    pub world_seed: u64,
    /// The seed of the agent stream (RAND draws).
    pub agent_seed: u64,
}

/// One move of a batch of runs, as the recorder sees it. Lane `i` is run `first + i` of the
/// runs given; lanes from `count` on are padding and must be ignored.
#[derive(Debug)]
pub struct LaneMoves<'a> {
    /// Move number, from 0.
    pub t: u64,
    /// Lanes in use.
    pub count: usize,
    /// State before the move, per lane (`0..16`).
    pub states: &'a [u64; LANES],
    /// Action taken, per lane (`0..5`, [`crate::Action`] order).
    pub actions: &'a [u64; LANES],
    /// Reward of the move (points).
    pub rewards: &'a [f64; LANES],
    /// Pose before the move: centre x (cm).
    pub x: &'a [f64; LANES],
    /// Pose before the move: centre y (cm).
    pub y: &'a [f64; LANES],
    /// Pose before the move: heading (radians, in `[0, 2π)`).
    pub heading: &'a [f64; LANES],
}

/// The instruction set the lane loops run on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Isa {
    /// AVX-512 (F, DQ, VL, BW): eight `f64` per register.
    Avx512,
    /// AVX2: four `f64` per register.
    Avx2,
    /// The target's baseline (SSE2 on x86-64): two `f64` per register, or scalar.
    Baseline,
}

impl Isa {
    /// The widest instruction set this CPU has.
    pub fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx512dq")
                && std::arch::is_x86_feature_detected!("avx512vl")
                && std::arch::is_x86_feature_detected!("avx512bw")
            {
                return Isa::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return Isa::Avx2;
            }
        }
        Isa::Baseline
    }

    /// Whether this CPU can run `self`.
    pub fn available(self) -> bool {
        match self {
            Isa::Baseline => true,
            Isa::Avx2 => matches!(Isa::detect(), Isa::Avx2 | Isa::Avx512),
            Isa::Avx512 => Isa::detect() == Isa::Avx512,
        }
    }

    /// Its name: `avx512`, `avx2` or `baseline`.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Avx512 => "avx512",
            Isa::Avx2 => "avx2",
            Isa::Baseline => "baseline",
        }
    }
}

/// Runs every run of `runs` frozen for `moves` moves in `world`'s configuration (each from
/// the start pose), [`LANES`] at a time on the widest instruction set of this CPU; after
/// each move of each batch calls `record(first, moves)` with the index in `runs` of the
/// batch's first run. `world` itself is not changed.
///
/// Every lane's moves are those [`crate::rollout()`] makes for the same run, bit for bit.
///
/// # Panics
///
/// If a policy is not over the robot's 16 states and 5 actions.
pub fn rollout_lanes(
    world: &RobotWorld,
    runs: &[LaneRun<'_>],
    moves: u64,
    record: impl FnMut(usize, &LaneMoves<'_>),
) {
    rollout_lanes_on(Isa::detect(), world, runs, moves, record)
}

/// [`rollout_lanes`] on instruction set `isa` (for tests and benchmarks).
///
/// # Panics
///
/// If this CPU lacks `isa` ([`Isa::available`]), or a policy is not over 16 states and 5
/// actions.
pub fn rollout_lanes_on(
    isa: Isa,
    world: &RobotWorld,
    runs: &[LaneRun<'_>],
    moves: u64,
    mut record: impl FnMut(usize, &LaneMoves<'_>),
) {
    let setup = Setup::new(isa, world);
    let mut lanes = setup.fresh.clone();
    for (b, batch) in runs.chunks(LANES).enumerate() {
        setup.load(&mut lanes, batch);
        let first = b * LANES;
        let count = batch.len();
        setup.run(&mut lanes, moves, &mut |t, l: &Step<'_>| {
            record(first, &l.moves(t, count));
        });
    }
}

/// What one run of [`rollout_lanes_tally`] adds up, move by move, inside the kernel.
#[derive(Debug, Clone, PartialEq)]
pub struct RunTally {
    /// How often each state-action pair was met, at `state * 5 + action` (the state before
    /// the move, the action in [`crate::Action`] order).
    pub pairs: [u64; SensorState::COUNT * 5],
    /// How often the move's reward fell in each bin of the caller's binning.
    pub bins: [u64; TALLY_BINS],
    /// The sum of the run's rewards, added in move order from `0.0` (as a scalar loop over
    /// the moves adds them, so bit for bit the same sum).
    pub total_reward: f64,
}

/// The most reward bins [`rollout_lanes_tally`] counts.
pub const TALLY_BINS: usize = 16;

/// Moves a batch's tally buffers (as one code per lane and move) before counting them.
const CODE_MOVES: usize = 64;

/// Per-lane tallies of a batch. The totals are added up side by side (a vector add per
/// move); the pair and bin of each lane's move are kept as one code (`pair * 16 + bin`) for
/// up to [`CODE_MOVES`] moves, then counted into each lane's [`RunTally`] in one tight loop
/// (cheaper than moving every index out of the vector registers to count it at once).
#[derive(Clone)]
struct Tallies {
    runs: [RunTally; LANES],
    totals: [f64; LANES],
    codes: [[u16; LANES]; CODE_MOVES],
    buffered: usize,
}

impl Tallies {
    fn reset(&mut self) {
        self.runs.fill(EMPTY_TALLY);
        self.totals = [0.0; LANES];
        self.buffered = 0;
    }

    /// Counts the buffered codes into the runs' tallies.
    fn count(&mut self) {
        for codes in &self.codes[..self.buffered] {
            for (run, &code) in self.runs.iter_mut().zip(codes) {
                run.pairs[(code >> 4) as usize] += 1;
                run.bins[(code & 15) as usize] += 1;
            }
        }
        self.buffered = 0;
    }

    /// Counts what is buffered and puts the totals into the runs' tallies.
    fn finish(&mut self) {
        self.count();
        for (run, &total) in self.runs.iter_mut().zip(&self.totals) {
            run.total_reward = total;
        }
    }
}

/// A tally of no moves.
const EMPTY_TALLY: RunTally = RunTally {
    pairs: [0; SensorState::COUNT * 5],
    bins: [0; TALLY_BINS],
    total_reward: 0.0,
};

/// Runs every run of `runs` like [`rollout_lanes`], but instead of reporting each move adds
/// up each run's state-action pair counts, reward bins (`bin(reward)`, which must be below
/// [`TALLY_BINS`]; larger values count in the last bin) and total reward inside the lane
/// loop, then calls `each(i, tally)` once per run `i` of `runs`, in order. (A caller with
/// many small slices of runs keeps a [`LaneTallier`] instead, to set the lanes up once.)
///
/// # Panics
///
/// If a policy is not over the robot's 16 states and 5 actions.
pub fn rollout_lanes_tally(
    world: &RobotWorld,
    runs: &[LaneRun<'_>],
    moves: u64,
    bin: impl Fn(f64) -> usize,
    each: impl FnMut(usize, &RunTally),
) {
    LaneTallier::new(world).run(runs, moves, bin, each)
}

/// [`rollout_lanes_tally`] with its lanes and tallies set up once for a world and reused by
/// every call of [`LaneTallier::run`] (one per thread, say), on the widest instruction set
/// of this CPU.
pub struct LaneTallier {
    setup: Setup,
    lanes: Box<Lanes>,
    tallies: Box<Tallies>,
}

impl LaneTallier {
    /// The lanes of `world`'s configuration (`world` itself is not kept).
    pub fn new(world: &RobotWorld) -> LaneTallier {
        LaneTallier::new_on(Isa::detect(), world)
    }

    /// [`LaneTallier::new`] on instruction set `isa` (for tests and benchmarks).
    ///
    /// # Panics
    ///
    /// If this CPU lacks `isa` ([`Isa::available`]).
    pub fn new_on(isa: Isa, world: &RobotWorld) -> LaneTallier {
        let setup = Setup::new(isa, world);
        let lanes = setup.fresh.clone();
        let tallies = Box::new(Tallies {
            runs: [EMPTY_TALLY; LANES],
            totals: [0.0; LANES],
            codes: [[0; LANES]; CODE_MOVES],
            buffered: 0,
        });
        LaneTallier {
            setup,
            lanes,
            tallies,
        }
    }

    /// What [`rollout_lanes_tally`] does in the world given to [`LaneTallier::new`].
    ///
    /// # Panics
    ///
    /// If a policy is not over the robot's 16 states and 5 actions.
    pub fn run(
        &mut self,
        runs: &[LaneRun<'_>],
        moves: u64,
        bin: impl Fn(f64) -> usize,
        mut each: impl FnMut(usize, &RunTally),
    ) {
        let (setup, lanes, tallies) = (&self.setup, &mut *self.lanes, &mut *self.tallies);
        for (b, batch) in runs.chunks(LANES).enumerate() {
            setup.load(lanes, batch);
            tallies.reset();
            setup.run(lanes, moves, &mut Tallier { tallies, bin: &bin });
            tallies.finish();
            for (i, tally) in tallies.runs[..batch.len()].iter().enumerate() {
                each(b * LANES + i, tally);
            }
        }
    }
}

/// What the lane loop does after each move.
trait Record {
    /// Whether [`Record::step`] reads the poses before the move (else only their states are
    /// kept for it, the poses of [`Step::before`] are zero, and the lanes' headings are not
    /// turned: nothing else reads them).
    const POSES: bool = true;

    fn step(&mut self, t: u64, step: &Step<'_>);
}

impl<F: FnMut(u64, &Step<'_>)> Record for F {
    #[inline(always)]
    fn step(&mut self, t: u64, step: &Step<'_>) {
        self(t, step)
    }
}

/// Adds every lane's move to its tallies, inlined into the lane loop.
struct Tallier<'a, B> {
    tallies: &'a mut Tallies,
    bin: &'a B,
}

impl<B: Fn(f64) -> usize> Record for Tallier<'_, B> {
    const POSES: bool = false;

    #[inline(always)]
    fn step(&mut self, _: u64, step: &Step<'_>) {
        let (states, actions, rewards) =
            (&step.before.state, &step.lanes.action, &step.lanes.reward);
        let tl = &mut *self.tallies;
        // Copies first, so that the loops over the lanes vectorise (the tallies and the
        // lanes are known apart).
        let (states, actions, rewards) = (*states, *actions, *rewards);
        // Each lane's total in move order from 0.0, as a scalar loop adds it.
        let mut totals = tl.totals;
        for (total, reward) in totals.iter_mut().zip(rewards) {
            *total += reward;
        }
        tl.totals = totals;
        let mut code = [0u16; LANES];
        for i in 0..LANES {
            let pair = (states[i] & 15) as usize * 5 + (actions[i] as usize).min(4);
            let bin = (self.bin)(rewards[i]).min(TALLY_BINS - 1);
            code[i] = (pair * TALLY_BINS + bin) as u16;
        }
        tl.codes[tl.buffered] = code;
        tl.buffered += 1;
        if tl.buffered == CODE_MOVES {
            tl.count();
        }
    }
}

/// What every batch of a world shares: the constants, the flags, the lanes at the start.
struct Setup {
    isa: Isa,
    consts: Consts,
    series: bool,
    both: bool,
    fresh: Box<Lanes>,
}

impl Setup {
    fn new(isa: Isa, world: &RobotWorld) -> Setup {
        assert!(isa.available(), "this CPU lacks {}", isa.name());
        let mut start = world.clone();
        start.set_pose(world.params().start_pose());
        let fresh = Box::new(Lanes {
            x: [start.pose().x; LANES],
            y: [start.pose().y; LANES],
            heading: [start.pose().heading; LANES],
            cos: [start.cos_sin().0; LANES],
            sin: [start.cos_sin().1; LANES],
            state: [0; LANES],
            table: [ALL_RAND; LANES],
            world: [[0; LANES]; 4],
            agent: [[0; LANES]; 4],
            action: [0; LANES],
            reward: [0.0; LANES],
        });
        Setup {
            isa,
            consts: world.lane_consts(),
            series: world.uses_series(),
            both: world.params().forward_stop == ForwardStop::Both,
            fresh,
        }
    }

    /// Resets `lanes` to the start with the policies and streams of `batch` (at most
    /// [`LANES`] runs).
    fn load(&self, lanes: &mut Lanes, batch: &[LaneRun<'_>]) {
        // Only what a batch does not overwrite below comes from the fresh lanes (the
        // tables and streams of every lane are set here).
        let fresh = &*self.fresh;
        lanes.x = fresh.x;
        lanes.y = fresh.y;
        lanes.heading = fresh.heading;
        lanes.cos = fresh.cos;
        lanes.sin = fresh.sin;
        lanes.state = fresh.state;
        lanes.action = fresh.action;
        lanes.reward = fresh.reward;
        // Runs of one policy come in a row: its table is packed once for all of them.
        let mut packed: Option<(&Policy, u64)> = None;
        for i in 0..LANES {
            // Padding lanes repeat the batch's first run; their moves are not reported.
            let run = batch.get(i).unwrap_or(&batch[0]);
            lanes.table[i] = match packed {
                Some((p, table)) if std::ptr::eq(p, run.policy) => table,
                _ => {
                    let table = pack(run.policy);
                    packed = Some((run.policy, table));
                    table
                }
            };
            let (w, a) = (words(run.world_seed), words(run.agent_seed));
            for k in 0..4 {
                lanes.world[k][i] = w[k];
                lanes.agent[k][i] = a[k];
            }
        }
    }

    /// Every move of the loaded batch.
    fn run(&self, lanes: &mut Lanes, moves: u64, record: &mut impl Record) {
        dispatch(
            self.isa,
            &self.consts,
            self.series,
            self.both,
            lanes,
            moves,
            record,
        );
    }
}

/// `policy` as a lane's packed table ([`Lanes::table`]).
///
/// # Panics
///
/// If the policy is not over the robot's 16 states and 5 actions.
fn pack(policy: &Policy) -> u64 {
    assert_eq!(
        policy.n_states(),
        SensorState::COUNT,
        "a robot policy has 16 states"
    );
    (0..SensorState::COUNT).fold(0, |packed, s| {
        let entry = policy.get(s).map_or(RAND, |a| a as u64);
        assert!(entry <= RAND, "a robot policy's actions are 0..5");
        packed | entry << (4 * s)
    })
}

/// The four state words of the stream seeded by `seed`, as `rand_xoshiro` seeds it
/// (`Stream::seed_from_u64`: four SplitMix64 outputs from `seed`, read as little-endian
/// words; a test compares them with the stream's own state).
#[inline]
fn words(seed: u64) -> [u64; 4] {
    let w = std::array::from_fn(|i| {
        splitmix64(seed.wrapping_add(SPLITMIX_GAMMA.wrapping_mul(i as u64)))
    });
    if w == [0; 4] {
        // An all-zero seed is replaced by `rand_xoshiro` (never four zero outputs of
        // SplitMix64 in a row, but the generator's own rule decides).
        return words_of(&Stream::seed_from_u64(seed));
    }
    w
}

/// The four state words of `stream` where it stands.
fn words_of(stream: &Stream) -> [u64; 4] {
    let bytes = stream.state();
    std::array::from_fn(|w| u64::from_le_bytes(bytes[8 * w..8 * w + 8].try_into().unwrap()))
}

/// The pose before the move, kept while a move is made.
struct Before {
    state: [u64; LANES],
    x: [f64; LANES],
    y: [f64; LANES],
    heading: [f64; LANES],
}

struct Step<'a> {
    before: &'a Before,
    lanes: &'a Lanes,
}

impl Step<'_> {
    #[inline(always)]
    fn moves(&self, t: u64, count: usize) -> LaneMoves<'_> {
        LaneMoves {
            t,
            count,
            states: &self.before.state,
            actions: &self.lanes.action,
            rewards: &self.lanes.reward,
            x: &self.before.x,
            y: &self.before.y,
            heading: &self.before.heading,
        }
    }
}

/// Every move of one batch, the lane loops inlined into the caller's instruction set.
#[inline(always)]
fn run_batch<R: Record>(
    k: &Consts,
    series: bool,
    both: bool,
    l: &mut Lanes,
    moves: u64,
    record: &mut R,
) {
    kernel::read_all(k, l);
    let (mut u, mut e, mut sin_e, mut cos_e) =
        ([0.0; LANES], [0.0; LANES], [0.0; LANES], [0.0; LANES]);
    let pose = |v: &[f64; LANES]| if R::POSES { *v } else { [0.0; LANES] };
    for t in 0..moves {
        let before = Before {
            state: l.state,
            x: pose(&l.x),
            y: pose(&l.y),
            heading: pose(&l.heading),
        };
        kernel::choose(l);
        kernel::draw(k, l, &mut u, &mut e);
        kernel::sin_cos(series, &e, &mut sin_e, &mut cos_e);
        kernel::apply(k, series, both, R::POSES, l, &u, &e, &sin_e, &cos_e);
        record.step(
            t,
            &Step {
                before: &before,
                lanes: l,
            },
        );
    }
}

/// [`run_batch`] compiled for `isa`, with `series` and `both` as constants.
fn dispatch<R: Record>(
    isa: Isa,
    k: &Consts,
    series: bool,
    both: bool,
    l: &mut Lanes,
    moves: u64,
    record: &mut R,
) {
    macro_rules! by_flags {
        ($f:ident) => {
            match (series, both) {
                (true, false) => $f::<true, false, R>(k, l, moves, record),
                (true, true) => $f::<true, true, R>(k, l, moves, record),
                (false, false) => $f::<false, false, R>(k, l, moves, record),
                (false, true) => $f::<false, true, R>(k, l, moves, record),
            }
        };
    }
    match isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `rollout_lanes_on` asserted that this CPU has AVX-512 F, DQ, VL and BW
        // (`Isa::available`), the features `avx512` is compiled for.
        Isa::Avx512 => unsafe { by_flags!(avx512) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `rollout_lanes_on` asserted that this CPU has AVX2.
        Isa::Avx2 => unsafe { by_flags!(avx2) },
        _ => by_flags!(baseline),
    }
}

fn baseline<const SERIES: bool, const BOTH: bool, R: Record>(
    k: &Consts,
    l: &mut Lanes,
    moves: u64,
    record: &mut R,
) {
    run_batch(k, SERIES, BOTH, l, moves, record)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn avx2<const SERIES: bool, const BOTH: bool, R: Record>(
    k: &Consts,
    l: &mut Lanes,
    moves: u64,
    record: &mut R,
) {
    run_batch(k, SERIES, BOTH, l, moves, record)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw")]
fn avx512<const SERIES: bool, const BOTH: bool, R: Record>(
    k: &Consts,
    l: &mut Lanes,
    moves: u64,
    record: &mut R,
) {
    run_batch(k, SERIES, BOTH, l, moves, record)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_are_the_seeded_streams_state() {
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        let mut seeds = vec![0, 1, u64::MAX, 0x9e37_79b9_7f4a_7c15_u64.wrapping_neg()];
        for _ in 0..10_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            seeds.push(x);
        }
        for seed in seeds {
            assert_eq!(
                words(seed),
                words_of(&Stream::seed_from_u64(seed)),
                "{seed}"
            );
        }
    }
}
