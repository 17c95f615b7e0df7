//! The lane kernel against the scalar kernel (its oracle): every move of every run, bit for
//! bit, on every instruction set this CPU has, for random configurations and policies.

use entrobot_sim::lanes::{
    Isa, LANES, LaneRun, LaneTallier, RunTally, TALLY_BINS, rollout_lanes_on, rollout_lanes_tally,
};
use entrobot_sim::{
    ForwardStop, Policy, Pose, RobotWorld, RolloutStep, WorldParams, rollout, stream_seed,
};
use entrobot_sim::{Stream, StreamKind, StreamPath};
use proptest::prelude::*;
use rand_xoshiro::rand_core::SeedableRng;

/// One move as plain bits: pose before (x, y, heading), state, action, reward.
type Move = (u64, u64, u64, usize, usize, u64);

fn bits(s: &RolloutStep<Pose>) -> Move {
    (
        s.before.x.to_bits(),
        s.before.y.to_bits(),
        s.before.heading.to_bits(),
        s.state,
        s.action,
        s.reward.to_bits(),
    )
}

fn scalar(world: &RobotWorld, runs: &[LaneRun], moves: u64) -> Vec<Vec<Move>> {
    runs.iter()
        .map(|r| {
            let mut w = world.clone();
            let mut agent = Stream::seed_from_u64(r.agent_seed);
            let mut out = Vec::new();
            rollout(&mut w, r.policy, r.world_seed, &mut agent, moves, |s| {
                out.push(bits(&s))
            });
            out
        })
        .collect()
}

fn lanes(isa: Isa, world: &RobotWorld, runs: &[LaneRun], moves: u64) -> Vec<Vec<Move>> {
    let mut out = vec![Vec::new(); runs.len()];
    rollout_lanes_on(isa, world, runs, moves, |first, m| {
        assert!(m.count <= LANES && first + m.count <= runs.len());
        for i in 0..m.count {
            assert_eq!(out[first + i].len() as u64, m.t);
            out[first + i].push((
                m.x[i].to_bits(),
                m.y[i].to_bits(),
                m.heading[i].to_bits(),
                m.states[i] as usize,
                m.actions[i] as usize,
                m.rewards[i].to_bits(),
            ));
        }
    });
    out
}

pub fn isas() -> Vec<Isa> {
    [Isa::Baseline, Isa::Avx2, Isa::Avx512]
        .into_iter()
        .filter(|i| i.available())
        .collect()
}

fn check(params: &WorldParams, policies: &[Policy], seed: u64, n_runs: usize, moves: u64) {
    let world = RobotWorld::new(params).unwrap();
    let runs: Vec<LaneRun> = (0..n_runs)
        .map(|i| {
            let path = StreamPath::Evaluation {
                trial: 0,
                policy: 0,
                run: i as u64,
            };
            LaneRun {
                policy: &policies[i % policies.len()],
                world_seed: stream_seed(seed, StreamKind::World, path),
                agent_seed: stream_seed(seed, StreamKind::Agent, path),
            }
        })
        .collect();
    let want = scalar(&world, &runs, moves);
    for isa in isas() {
        let got = lanes(isa, &world, &runs, moves);
        for (r, (w, g)) in want.iter().zip(&got).enumerate() {
            if let Some(t) = (0..w.len()).find(|&t| w.get(t) != g.get(t)) {
                panic!(
                    "{isa:?} run {r} move {t}: scalar {:?}, lanes {:?} ({params:?})",
                    w[t],
                    g.get(t)
                );
            }
            assert_eq!(w.len(), g.len());
        }
    }
    // The tallies of the lane loop are the counts and in-order sums of the scalar moves, on
    // every instruction set.
    let bin = |r: f64| (r * 1.7) as usize;
    let mut got = Vec::new();
    rollout_lanes_tally(&world, &runs, moves, bin, |i, t| {
        assert_eq!(i, got.len());
        got.push(t.clone());
    });
    assert_eq!(got.len(), runs.len());
    for isa in isas() {
        let mut on = Vec::new();
        LaneTallier::new_on(isa, &world).run(&runs, moves, bin, |_, t| on.push(t.clone()));
        assert_eq!(on, got, "{isa:?} tallies");
    }
    for (r, (w, g)) in want.iter().zip(&got).enumerate() {
        let mut t = RunTally {
            pairs: [0; 80],
            bins: [0; TALLY_BINS],
            total_reward: 0.0,
        };
        for &(_, _, _, state, action, reward) in w {
            let reward = f64::from_bits(reward);
            t.pairs[state * 5 + action] += 1;
            t.bins[bin(reward).min(TALLY_BINS - 1)] += 1;
            t.total_reward += reward;
        }
        assert_eq!(t.pairs, g.pairs, "run {r} pairs");
        assert_eq!(t.bins, g.bins, "run {r} bins");
        assert_eq!(
            t.total_reward.to_bits(),
            g.total_reward.to_bits(),
            "run {r} total"
        );
    }
}

#[test]
fn default_world_every_policy_kind() {
    let policies = [
        Policy::random(16),
        Policy::parse_robot("0=F,1=R,2=L,3=A,5=L,10=R,15=N").unwrap(),
        Policy::parse_robot("0=F").unwrap(),
        Policy::parse_robot("0=N").unwrap(),
    ];
    // 37 runs: two full batches and a padded one.
    check(&WorldParams::default(), &policies, 11, 37, 400);
}

/// One tallier reused for slice after slice (as each rayon job of an evaluation keeps one)
/// gives every slice the tallies a fresh one gives it: nothing of a batch leaks into the next,
/// whatever the number of moves (here not a multiple of the moves the tallies buffer).
#[test]
fn a_reused_tallier_tallies_each_slice_afresh() {
    let world = RobotWorld::new(&WorldParams::default()).unwrap();
    let policies = [
        Policy::random(16),
        Policy::parse_robot("0=F,1=R,2=L,3=A,5=L,10=R").unwrap(),
    ];
    let runs: Vec<LaneRun> = (0..45u64)
        .map(|i| LaneRun {
            policy: &policies[i as usize % 2],
            world_seed: 7 + i,
            agent_seed: 1000 + i,
        })
        .collect();
    let bin = |r: f64| (r * 1.3) as usize;
    let tally = |tallier: Option<&mut LaneTallier>, slice: &[LaneRun], moves: u64| {
        let mut out = Vec::new();
        match tallier {
            Some(t) => t.run(slice, moves, bin, |_, t| out.push(t.clone())),
            None => rollout_lanes_tally(&world, slice, moves, bin, |_, t| out.push(t.clone())),
        }
        out
    };
    let mut tallier = LaneTallier::new(&world);
    for (slice, moves) in [(&runs[..5], 131), (&runs[5..40], 77), (&runs[40..], 200)] {
        let fresh = tally(None, slice, moves);
        assert_eq!(fresh.len(), slice.len());
        assert_eq!(tally(Some(&mut tallier), slice, moves), fresh);
    }
}

#[test]
fn noiseless_world_stays_on_the_axes() {
    let params = WorldParams {
        forward_noise_max: 0.0,
        turn_noise_max: 0.0,
        ..WorldParams::default()
    };
    check(&params, &[Policy::random(16)], 3, 20, 300);
}

/// A forward move whose two exit quotients cannot be ordered before dividing (no margin, a
/// front sensor exactly on the lower edge, heading +x: the y numerator is -0.0): the lanes
/// take both divisions there, as the scalar kernel does, and agree with it.
#[test]
fn an_undecided_exit_takes_both_divisions() {
    let params = WorldParams {
        forward_noise_max: 0.0,
        turn_noise_max: 0.0,
        edge_margin: 0.0,
        start_x: Some(50.0),
        start_y: Some(6.0),
        ..WorldParams::default()
    };
    let forward = Policy::parse_robot("0=F,1=F,2=F,3=F").unwrap();
    check(&params, &[forward, Policy::random(16)], 5, 24, 40);
}

pub fn world_params() -> impl Strategy<Value = WorldParams> {
    (
        (30.0..200.0f64, 30.0..200.0f64, 2.0..25.0f64, 1.0..150.0f64),
        (
            prop_oneof![Just(0.0), 0.0..2.0f64],
            prop_oneof![Just(0.0), 0.0..5.0f64],
            prop_oneof![Just(0.0), 0.0..0.1f64, 0.1..1.5f64],
            0.0..0.45f64,
        ),
        (
            any::<bool>(),
            proptest::option::of(0.0..1.0f64),
            proptest::option::of(0.0..1.0f64),
            prop_oneof![Just(0.0), Just(std::f64::consts::FRAC_PI_2), -7.0..7.0f64],
        ),
    )
        .prop_map(
            |((w, h, r, f), (m, fnoise, tnoise, inset), (both, sx, sy, hd))| {
                let r = r.min(w.min(h) * 0.5);
                WorldParams {
                    arena_width: w,
                    arena_height: h,
                    robot_width: r,
                    max_forward: f,
                    edge_margin: m,
                    forward_noise_max: fnoise,
                    turn_noise_max: tnoise,
                    sensor_inset: inset * r,
                    forward_stop: if both {
                        ForwardStop::Both
                    } else {
                        ForwardStop::First
                    },
                    start_x: sx.map(|x| x * w),
                    start_y: sy.map(|y| y * h),
                    start_heading: hd,
                }
            },
        )
}

fn policy() -> impl Strategy<Value = Policy> {
    proptest::collection::vec(proptest::option::of(0usize..5), 16).prop_map(|actions| {
        let mut p = Policy::random(16);
        for (s, a) in actions.into_iter().enumerate() {
            p.set(s, a);
        }
        p
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn lanes_equal_the_scalar_kernel(
        params in world_params(),
        policies in proptest::collection::vec(policy(), 1..4),
        seed in any::<u64>(),
        n_runs in 1usize..40,
        moves in 1u64..250,
    ) {
        prop_assume!(params.validate().is_ok());
        check(&params, &policies, seed, n_runs, moves);
    }
}
