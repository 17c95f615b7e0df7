//! One move of [`LANES`] frozen-policy runs, written lane by lane over fixed-size arrays with
//! every branch of the scalar step replaced by a select, so that the compiler turns each loop
//! over the lanes into vector instructions of whatever width the calling function enables
//! (see `super::dispatch`).
//!
//! Each lane performs exactly the operations of the scalar kernel ([`RobotWorld::step_action`]
//! on x86-64 and [`crate::rollout()`]), in the same order: Rust never contracts `a * b + c` into
//! a fused multiply-add, so vector and scalar arithmetic round alike. Where the scalar code
//! takes the maximum or minimum of the two front sensors with SSE2 `maxpd`/`minpd`, the lanes
//! use the same `a > b ? a : b` select; where it calls `f64::min`, so do the lanes.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

pub(crate) use crate::world::LaneConsts as Consts;
use crate::world::{ABOUT_FACE_REWARD, POINTS_PER_CM, QUARTER_TURN_REWARD, small_sin_cos};

/// How many runs the kernel steps together: two AVX-512 or four AVX2 registers of `f64`,
/// enough independent work to hide each run's serial dependency through its pose.
pub const LANES: usize = 16;

/// The policy table entry of a RAND state.
pub(super) const RAND: u64 = 5;

/// A packed policy table ([`Lanes::table`]) with every state RAND.
pub(super) const ALL_RAND: u64 = RAND * 0x1111_1111_1111_1111;

/// `2^-53`: the scale of `rand`'s `f64` draws (53 random bits).
const UNIT: f64 = 1.0 / (1u64 << 53) as f64;

/// The state of [`LANES`] runs, one array per quantity (structure of arrays).
#[derive(Debug, Clone)]
pub(super) struct Lanes {
    pub x: [f64; LANES],
    pub y: [f64; LANES],
    pub heading: [f64; LANES],
    pub cos: [f64; LANES],
    pub sin: [f64; LANES],
    /// The sensor state, `0..16`.
    pub state: [u64; LANES],
    /// Lane `i`'s policy, packed: bits `4 state .. 4 state + 4` of `table[i]` hold the action
    /// index of `state`, or [`RAND`] (a shift per lane instead of a gather from memory).
    pub table: [u64; LANES],
    /// The four words of each lane's world (motion noise) and agent (RAND) Xoshiro256++.
    pub world: [[u64; LANES]; 4],
    pub agent: [[u64; LANES]; 4],
    /// The action and reward of the last move.
    pub action: [u64; LANES],
    pub reward: [f64; LANES],
}

/// One Xoshiro256++ step of the generator `s` (the algorithm of `rand_xoshiro`): the output
/// and the next state.
#[inline(always)]
fn xoshiro(s: [u64; 4]) -> (u64, [u64; 4]) {
    let out = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
    let t = s[1] << 17;
    let mut n = s;
    n[2] ^= n[0];
    n[3] ^= n[1];
    n[1] ^= n[2];
    n[0] ^= n[3];
    n[2] ^= t;
    n[3] = n[3].rotate_left(45);
    (out, n)
}

#[inline(always)]
fn lane(g: &[[u64; LANES]; 4], i: usize) -> [u64; 4] {
    [g[0][i], g[1][i], g[2][i], g[3][i]]
}

#[inline(always)]
fn set_lane(g: &mut [[u64; LANES]; 4], i: usize, keep: bool, new: [u64; 4]) {
    for w in 0..4 {
        g[w][i] = if keep { new[w] } else { g[w][i] };
    }
}

/// `rand`'s `random_range(0..5)` on a `usize` (a `u32` draw, the upper half of the 64-bit
/// output, widened by 5; a second draw when the low half falls in the biased zone): the
/// first step, and whether the lane needs the second draw.
#[inline(always)]
fn range5(out: u64) -> (u64, bool, u64) {
    let prod = (out >> 32) * 5;
    let lo = prod & 0xFFFF_FFFF;
    (prod >> 32, lo > (5u32.wrapping_neg() as u64), lo)
}

/// Picks every lane's action: its policy's, or a RAND draw from its agent stream.
#[inline(always)]
pub(super) fn choose(l: &mut Lanes) {
    let mut second = [0u64; LANES];
    let mut low = [0u64; LANES];
    for i in 0..LANES {
        let entry = (l.table[i] >> ((l.state[i] & 15) * 4)) & 15;
        let rand = entry == RAND;
        let (out, next) = xoshiro(lane(&l.agent, i));
        let (drawn, biased, lo) = range5(out);
        set_lane(&mut l.agent, i, rand, next);
        l.action[i] = if rand { drawn } else { entry };
        second[i] = (rand & biased) as u64;
        low[i] = lo;
    }
    // Probability 4·2⁻³² per RAND move: the second draw of `rand`'s widening method, lane by
    // lane.
    if second.iter().fold(0, |a, &b| a | b) != 0 {
        for i in (0..LANES).filter(|&i| second[i] != 0) {
            let (out, next) = xoshiro(lane(&l.agent, i));
            set_lane(&mut l.agent, i, true, next);
            let hi = ((out >> 32) * 5) >> 32;
            l.action[i] += (low[i] + hi > 0xFFFF_FFFF) as u64;
        }
    }
}

/// The smaller of `a` and `b` as SSE2 `minpd` takes it (`b` when they are equal).
#[inline(always)]
fn min_sse(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

/// The sensor state at a pose, as `RobotWorld::read_sensors_sse2` computes it.
#[inline(always)]
fn sensors(k: &Consts, x: f64, y: f64, c: f64, s: f64) -> u64 {
    let (p, q) = (k.offset * (c - s), k.offset * (c + s));
    // A sensor is dark when `px < 0 || px > width || py < 0 || py > height`. The sign of a
    // difference of two floats is exact (`width - px < 0` exactly when `px > width`), and no
    // value here is NaN, so the four comparisons are one: the least of `px`, `width - px`,
    // `py`, `height - py` is below zero. (A `-0.0` is not below zero either way.) One
    // comparison per sensor instead of four: comparisons into mask registers all share one
    // execution port.
    let dark = |px: f64, py: f64| {
        let least = min_sse(min_sse(px, k.width - px), min_sse(py, k.height - py));
        (least < 0.0) as u64
    };
    dark(x + p, y + q)
        | dark(x + q, y + -p) << 1
        | dark(x - q, y + p) << 2
        | dark(x - p, y + -q) << 3
}

/// Recomputes every lane's sensor state from its pose (after a reset).
#[inline(always)]
pub(super) fn read_all(k: &Consts, l: &mut Lanes) {
    for i in 0..LANES {
        l.state[i] = sensors(k, l.x[i], l.y[i], l.cos[i], l.sin[i]);
    }
}

/// Distance along `(c, s)` after which `(px, py)` leaves the reachable rectangle:
/// `RobotWorld::exit_distance`.
#[inline(always)]
fn exit_distance(k: &Consts, c: f64, s: f64, px: f64, py: f64) -> f64 {
    let tx = if c > 0.0 {
        (k.reach_x_max - px) / c
    } else if c < 0.0 {
        (k.reach_min - px) / c
    } else {
        f64::INFINITY
    };
    let ty = if s > 0.0 {
        (k.reach_y_max - py) / s
    } else if s < 0.0 {
        (k.reach_min - py) / s
    } else {
        f64::INFINITY
    };
    tx.min(ty)
}

/// The front-left and front-right sensors of a pose (`RobotWorld::forward_distance`'s
/// corners).
#[inline(always)]
fn front_sensors(k: &Consts, x: f64, y: f64, c: f64, s: f64) -> ((f64, f64), (f64, f64)) {
    let (p, q) = (k.offset * (c - s), k.offset * (c + s));
    ((x + p, y + q), (x + q, y - p))
}

/// The numerators of `RobotWorld::first_exit_sse2` of one lane (the distances to the
/// reachable rectangle's sides ahead, along x and y): the same subtractions and selects.
#[inline(always)]
fn exit_numerators(k: &Consts, c: f64, s: f64, fl: (f64, f64), fr: (f64, f64)) -> (f64, f64) {
    // _mm_max_pd(fl, fr) and _mm_min_pd(fl, fr) lane by lane.
    let max_x = if fl.0 > fr.0 { fl.0 } else { fr.0 };
    let max_y = if fl.1 > fr.1 { fl.1 } else { fr.1 };
    let min_x = min_sse(fl.0, fr.0);
    let min_y = min_sse(fl.1, fr.1);
    let num_x = if c > 0.0 {
        k.reach_x_max - max_x
    } else {
        k.reach_min - min_x
    };
    let num_y = if s > 0.0 {
        k.reach_y_max - max_y
    } else {
        k.reach_min - min_y
    };
    (num_x, num_y)
}

/// `RobotWorld::first_exit_sse2` of one lane from its numerators: both divisions, then the
/// smaller quotient.
#[inline(always)]
fn first_exit(c: f64, s: f64, num_x: f64, num_y: f64) -> f64 {
    let tx = if c == 0.0 { f64::INFINITY } else { num_x / c };
    let ty = if s == 0.0 { f64::INFINITY } else { num_y / s };
    tx.min(ty)
}

/// [`first_exit`] with one division instead of two, and whether that could not be decided
/// (then the caller takes [`first_exit`]).
///
/// Which quotient is smaller is decided before dividing: `num_x / c < num_y / s` exactly when
/// `num_x s − num_y c` has the opposite sign to `c s`. Rounding is monotonic, so where the
/// rounded products `num_x s` and `num_y c` differ their order is the exact one, the exact
/// smaller quotient rounds to the smaller (or an equal) float, and dividing only its
/// numerator gives `tx.min(ty)` bit for bit. Equal products (a tie, or a zero numerator)
/// are left undecided. An axis the heading is parallel to (`c == 0`: `tx` infinite) is
/// never the first. `c` and `s` are a heading's cosine and sine (below 2 in magnitude), so a
/// nonzero quotient never rounds to zero and two zero quotients come only from two zero
/// numerators (equal products, undecided): the sign of a zero result is the scalar one.
#[inline(always)]
fn first_exit_one_division(c: f64, s: f64, num_x: f64, num_y: f64) -> (f64, bool) {
    let (xs, yc) = (num_x * s, num_y * c);
    // `xs < yc` where `c s > 0`, `yc < xs` where `c s < 0`: the sign of `xs − yc` (exact for
    // a difference of two floats, and only read where they differ) flipped by the signs of
    // `c` and `s` (only read where neither is zero): one subtraction and a three-way XOR of
    // sign bits instead of four comparisons and their masks.
    let x_smaller = ((xs - yc).to_bits() ^ c.to_bits() ^ s.to_bits()) >> 63 == 1;
    let x_first = if s == 0.0 {
        true
    } else if c == 0.0 {
        false
    } else {
        x_smaller
    };
    let (num, den) = if x_first { (num_x, c) } else { (num_y, s) };
    (num / den, xs == yc)
}

/// The first half of every lane's move: draws its world value when the move needs one
/// (an unblocked forward move or a turn), and the turn noise angle `e`.
#[inline(always)]
pub(super) fn draw(k: &Consts, l: &mut Lanes, u: &mut [f64; LANES], e: &mut [f64; LANES]) {
    for i in 0..LANES {
        let a = l.action[i];
        let forward = (a == 0) & (l.state[i] & 3 == 0);
        let turn = a.wrapping_sub(1) < 3;
        let (out, next) = xoshiro(lane(&l.world, i));
        set_lane(&mut l.world, i, forward | turn, next);
        u[i] = (out >> 11) as f64 * UNIT;
        e[i] = k.turn_noise * (2.0 * u[i] - 1.0);
    }
}

/// `(sin e, cos e)` of every lane by the scalar kernel's series (`series`) or by libm, as the
/// scalar kernel chooses for this world.
#[inline(always)]
pub(super) fn sin_cos(
    series: bool,
    e: &[f64; LANES],
    sin_e: &mut [f64; LANES],
    cos_e: &mut [f64; LANES],
) {
    if series {
        for i in 0..LANES {
            (sin_e[i], cos_e[i]) = small_sin_cos(e[i]);
        }
    } else {
        for i in 0..LANES {
            (sin_e[i], cos_e[i]) = e[i].sin_cos();
        }
    }
}

/// The cosine and sine of a turn by `base + e` (L, R or else A) from `sin e` and `cos e`, as
/// `TURNS`' `cos_from · (sin e, cos e)` and `sin_from · (sin e, cos e)` of the scalar kernel.
///
/// Each row of the table holds one `±1` and one `0`, so a product is a sign change and the
/// other is a zero, and the sum is the signed term plus that zero: `−sin e + 0·cos e` is
/// `0 − sin e` (a zero `sin e` gives `+0` either way), `sin e + 0·cos e` is `sin e + 0`, and
/// a term of `cos e` is unchanged by the zero. That takes `0·cos e = +0`, true where the short
/// series is used (`series`: `|e| ≤ 0.1`, so `cos e > 0.99`); with libm's values (any angle)
/// the products and sums are made as the scalar kernel makes them.
#[inline(always)]
fn turn_cos_sin(series: bool, l_turn: bool, r_turn: bool, sin_e: f64, cos_e: f64) -> (f64, f64) {
    if series {
        let (minus_sin, plus_sin, minus_cos) = (0.0 - sin_e, sin_e + 0.0, -cos_e);
        let ct = if l_turn {
            minus_sin
        } else if r_turn {
            plus_sin
        } else {
            minus_cos
        };
        let st = if l_turn {
            cos_e
        } else if r_turn {
            minus_cos
        } else {
            minus_sin
        };
        (ct, st)
    } else {
        let cos_from0 = if l_turn {
            -1.0
        } else if r_turn {
            1.0
        } else {
            0.0
        };
        let cos_from1 = if l_turn | r_turn { 0.0 } else { -1.0 };
        let sin_from0 = if l_turn | r_turn { 0.0 } else { -1.0 };
        let sin_from1 = if l_turn {
            1.0
        } else if r_turn {
            -1.0
        } else {
            0.0
        };
        (
            cos_from0 * sin_e + cos_from1 * cos_e,
            sin_from0 * sin_e + sin_from1 * cos_e,
        )
    }
}

/// The second half of every lane's move: the new pose, sensor state and reward
/// (`RobotWorld::step_action`, branches as selects). `both` is `ForwardStop::Both`. Without
/// `headings` the lanes' headings are left as they are: no move reads a heading (the
/// dynamics turn the cosine and sine), so a caller that reports no pose (the tallies) skips
/// them, and every other value stays bit for bit the same.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn apply(
    k: &Consts,
    series: bool,
    both: bool,
    headings: bool,
    l: &mut Lanes,
    u: &[f64; LANES],
    e: &[f64; LANES],
    sin_e: &[f64; LANES],
    cos_e: &[f64; LANES],
) {
    // The distance to the edge ahead of every lane, with one division per lane where the
    // order of the two quotients is known before dividing; lanes moving forward where it is
    // not (a tie: a numerator of zero, say) take both divisions, as the scalar kernel does.
    let mut edge = [0.0; LANES];
    // 0 or 1 per lane, as words: OR-ed together in vector registers below (a `bool` array
    // read back as one wide load would wait for its narrow stores).
    let mut undecided = [0u64; LANES];
    for i in 0..LANES {
        let forward = (l.action[i] == 0) & (l.state[i] & 3 == 0);
        let (c, s) = (l.cos[i], l.sin[i]);
        let (fl, fr) = front_sensors(k, l.x[i], l.y[i], c, s);
        if both {
            edge[i] = exit_distance(k, c, s, fl.0, fl.1).max(exit_distance(k, c, s, fr.0, fr.1));
        } else {
            let (num_x, num_y) = exit_numerators(k, c, s, fl, fr);
            let (e, tie) = first_exit_one_division(c, s, num_x, num_y);
            edge[i] = e;
            undecided[i] = (forward & tie) as u64;
        }
    }
    if !both && undecided.iter().fold(0, |a, &b| a | b) != 0 {
        for i in (0..LANES).filter(|&i| undecided[i] != 0) {
            let (c, s) = (l.cos[i], l.sin[i]);
            let (fl, fr) = front_sensors(k, l.x[i], l.y[i], c, s);
            let (num_x, num_y) = exit_numerators(k, c, s, fl, fr);
            edge[i] = first_exit(c, s, num_x, num_y);
        }
    }
    for i in 0..LANES {
        let a = l.action[i];
        let front = l.state[i] & 3 != 0;
        let forward = (a == 0) & !front;
        let turn = a.wrapping_sub(1) < 3;
        let (x, y, c, s, h) = (l.x[i], l.y[i], l.cos[i], l.sin[i], l.heading[i]);

        // Forward: `forward_distance`, then the overshoot. `max_forward` is positive and the
        // edge distance never NaN, so `f64::min` of the two is the plain select (one
        // instruction where `f64::min` takes three for its NaN rule).
        let d = min_sse(k.max_forward, edge[i]) + k.forward_noise * u[i];
        let (fx, fy) = (x + d * c, y + d * s);

        // Turns L, R, A: the table `TURNS` of the scalar kernel, selected by action.
        let (l_turn, r_turn) = (a == 1, a == 2);
        let base = if l_turn {
            FRAC_PI_2
        } else if r_turn {
            -FRAC_PI_2
        } else {
            PI
        };
        let turn_reward = if l_turn | r_turn {
            QUARTER_TURN_REWARD
        } else {
            ABOUT_FACE_REWARD
        };
        let (ct, st) = turn_cos_sin(series, l_turn, r_turn, sin_e[i], cos_e[i]);
        let tc = c * ct - s * st;
        let ts = s * ct + c * st;
        let (nx, ny) = (if forward { fx } else { x }, if forward { fy } else { y });
        let (nc, ns) = (if turn { tc } else { c }, if turn { ts } else { s });
        l.x[i] = nx;
        l.y[i] = ny;
        l.cos[i] = nc;
        l.sin[i] = ns;
        if headings {
            let th = h + base + e[i];
            // `TAU * (flag as f64)` of the scalar kernel is `TAU` or `+0.0`: selected, not
            // multiplied.
            let above = if th >= TAU { TAU } else { 0.0 };
            let below = if th < 0.0 { TAU } else { 0.0 };
            let th = th - above + below;
            l.heading[i] = if turn { th } else { h };
        }
        // A move that changes nothing reads the same state again.
        let next = sensors(k, nx, ny, nc, ns);
        l.state[i] = next;
        let cleared = front & (next & 3 == 0);
        l.reward[i] = if forward {
            d * POINTS_PER_CM
        } else if turn & cleared {
            turn_reward
        } else {
            0.0
        };
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;
    use rand::RngExt;
    use rand_xoshiro::rand_core::SeedableRng;

    use super::*;
    use crate::seeding::Stream;

    /// Values where the order of the quotients is hardest to get right: zeros of both signs,
    /// the smallest subnormal, values a few ulps apart, and ordinary ones.
    fn edgy() -> impl Strategy<Value = f64> {
        prop_oneof![
            Just(0.0),
            Just(-0.0),
            Just(f64::from_bits(1)),
            Just(-f64::from_bits(1)),
            Just(1.0),
            Just(-1.0),
            Just(std::f64::consts::FRAC_1_SQRT_2),
            Just(-std::f64::consts::FRAC_1_SQRT_2),
            Just(6.0),
            (0u64..7).prop_map(|k| f64::from_bits(0.1f64.to_bits() + k - 3)),
            -200.0..200.0f64,
            -1.0..1.0f64,
        ]
    }

    /// [`edgy`] values a heading's cosine or sine can take (within rounding of ±1).
    fn edgy_unit() -> impl Strategy<Value = f64> {
        prop_oneof![
            edgy().prop_filter("a cosine or sine", |v| v.abs() <= 1.0),
            Just(1.0 + f64::EPSILON),
            Just(-1.0 - f64::EPSILON),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        /// Wherever the one-division exit is decided it is the two-division exit, bit for bit.
        #[test]
        fn one_division_is_the_smaller_quotient(
            c in edgy_unit(), s in edgy_unit(), num_x in edgy(), num_y in edgy(),
        ) {
            prop_assume!(c != 0.0 || s != 0.0);
            let want = first_exit(c, s, num_x, num_y);
            let (got, undecided) = first_exit_one_division(c, s, num_x, num_y);
            if !undecided {
                prop_assert_eq!(got.to_bits(), want.to_bits(), "c {} s {} nx {} ny {}", c, s, num_x, num_y);
            }
        }

        /// Where the short series is used (`cos e > 0`), the turn's cosine and sine without
        /// the table's products are the products and sums, bit for bit: zeros of both signs,
        /// tiny and ordinary values of `sin e`, each of L, R and A.
        #[test]
        fn turn_without_products_is_the_table(
            sin_e in prop_oneof![edgy(), -0.1..0.1f64],
            cos_e in prop_oneof![Just(1.0), Just(1.0 - f64::EPSILON / 2.0), 0.99..1.0f64],
            turn in 0..3usize,
        ) {
            let (l_turn, r_turn) = (turn == 0, turn == 1);
            let (ct, st) = turn_cos_sin(true, l_turn, r_turn, sin_e, cos_e);
            let (want_ct, want_st) = turn_cos_sin(false, l_turn, r_turn, sin_e, cos_e);
            prop_assert_eq!(ct.to_bits(), want_ct.to_bits(), "sin e {} cos e {} turn {}", sin_e, cos_e, turn);
            prop_assert_eq!(st.to_bits(), want_st.to_bits(), "sin e {} cos e {} turn {}", sin_e, cos_e, turn);
        }

        /// One comparison per sensor is the four comparisons.
        #[test]
        fn one_comparison_per_sensor(
            x in edgy(), y in edgy(), c in edgy(), s in edgy(), w in 1.0..150.0f64,
            h in 1.0..150.0f64, offset in 0.0..10.0f64,
        ) {
            let k = Consts {
                width: w,
                height: h,
                reach_x_max: w,
                reach_y_max: h,
                reach_min: 0.0,
                offset,
                max_forward: 1.0,
                forward_noise: 0.0,
                turn_noise: 0.0,
            };
            let (p, q) = (offset * (c - s), offset * (c + s));
            let dark = |px: f64, py: f64| {
                ((px < 0.0) | (px > w) | (py < 0.0) | (py > h)) as u64
            };
            let want = dark(x + p, y + q)
                | dark(x + q, y + -p) << 1
                | dark(x - q, y + p) << 2
                | dark(x - p, y + -q) << 3;
            prop_assert_eq!(sensors(&k, x, y, c, s), want);
        }
    }

    /// Exactly on an edge, and at zero numerators, the one-division exit is undecided.
    #[test]
    fn ties_are_undecided() {
        // Heading +x, a front sensor on y = 0 with no margin: num_y is -0.0, both products 0.
        assert!(first_exit_one_division(1.0, 0.0, 44.0, -0.0).1);
        // Both numerators zero.
        assert!(first_exit_one_division(0.6, 0.8, 0.0, 0.0).1);
        // Equal products: 3/0.6 = 4/0.8 as reals.
        assert!(first_exit_one_division(0.5, 0.5, 2.0, 2.0).1);
        assert!(!first_exit_one_division(0.5, 0.5, 2.0, 3.0).1);
    }

    /// The second draw of `rand`'s `random_range(0..5)` (4 in 2³² RAND moves, too rare for
    /// the property test to meet): generator states whose next output lands in the biased
    /// zone, built by inverting the output function, then compared with `rand` itself.
    #[test]
    fn rare_second_range_draw_equals_rand() {
        // 5 · 858993459 = 2³² − 1: the low half of the product is in the biased zone.
        let hi_half: u64 = 858_993_459;
        let mut seeds = Stream::seed_from_u64(9);
        let mut second_draws = 0;
        for case in 0..64u64 {
            let out = hi_half << 32 | (seeds.random::<u64>() & 0xFFFF_FFFF);
            let s0 = 1 + case;
            // out = rotl(s0 + s3, 23) + s0.
            let s3 = out.wrapping_sub(s0).rotate_right(23).wrapping_sub(s0);
            let words = [s0, seeds.random::<u64>(), seeds.random::<u64>(), s3];
            let mut bytes = [0u8; 32];
            for (w, word) in words.iter().enumerate() {
                bytes[8 * w..8 * w + 8].copy_from_slice(&word.to_le_bytes());
            }
            let mut scalar = Stream::from_seed(bytes);
            let want: usize = scalar.random_range(0..5);
            let after = scalar.random::<u64>();

            let mut l = Lanes {
                x: [0.0; LANES],
                y: [0.0; LANES],
                heading: [0.0; LANES],
                cos: [1.0; LANES],
                sin: [0.0; LANES],
                state: [0; LANES],
                table: [ALL_RAND; LANES],
                world: [[1; LANES]; 4],
                agent: [[1; LANES]; 4],
                action: [0; LANES],
                reward: [0.0; LANES],
            };
            let lane = (case as usize) % LANES;
            for (w, &word) in words.iter().enumerate() {
                l.agent[w][lane] = word;
            }
            let (_, biased, _) = range5(xoshiro(words).0);
            second_draws += biased as u32;
            choose(&mut l);
            assert_eq!(l.action[lane], want as u64, "case {case}");
            // The lane's stream is where rand's is: the next output agrees.
            assert_eq!(xoshiro(super::lane(&l.agent, lane)).0, after, "case {case}");
        }
        assert_eq!(second_draws, 64);
    }
}
