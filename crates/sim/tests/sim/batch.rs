//! `RobotBatch` (robots in lanes, actions from outside) against scalar `RobotWorld`s: the
//! same configurations, actions, seeds and resets give the same poses, states and rewards,
//! bit for bit, on every instruction set this CPU has.

use entrobot_sim::lanes::{Isa, RobotBatch};
use entrobot_sim::{Action, Environment, Pose, RobotWorld, WorldParams};
use proptest::prelude::*;

use crate::lanes::{isas, world_params};

/// What happens to every robot at one step: reset with a seed, put at a pose, or a move.
#[derive(Debug, Clone)]
enum Event {
    Reset(u64),
    SetPose(f64, f64, f64),
    Move(usize),
}

/// One robot's outcome of a step as plain bits: pose, state, reward.
type Out = (u64, u64, u64, usize, u64);

fn out_bits(p: Pose, state: usize, reward: f64) -> Out {
    (
        p.x.to_bits(),
        p.y.to_bits(),
        p.heading.to_bits(),
        state,
        reward.to_bits(),
    )
}

/// Runs `steps` (one event per robot per step) on scalar worlds and on a batch; compares
/// every robot's outcome after every step.
fn check(isa: Isa, params: &WorldParams, seeds: &[u64], steps: &[Vec<Event>]) {
    let mut start = RobotWorld::new(params).unwrap();
    start.reset(seeds[0]);
    let n = seeds.len();
    let mut scalar: Vec<RobotWorld> = vec![start.clone(); n];
    let mut batch = RobotBatch::new_on(isa, &start, n);
    assert_eq!(batch.len(), n);
    for (i, (w, &seed)) in scalar.iter_mut().zip(seeds).enumerate() {
        let s = w.reset(seed);
        assert_eq!(batch.reset(i, seed), s);
    }
    let mut last_reward = vec![0.0; n];
    for (t, events) in steps.iter().enumerate() {
        let mut actions = vec![Action::N; n];
        let mut want = Vec::with_capacity(n);
        for (i, (w, ev)) in scalar.iter_mut().zip(events.iter().cycle()).enumerate() {
            match *ev {
                Event::Reset(seed) => {
                    let s = w.reset(seed);
                    assert_eq!(batch.reset(i, seed), s, "{isa:?} step {t} robot {i}");
                }
                Event::SetPose(x, y, heading) => {
                    let p = Pose { x, y, heading };
                    w.set_pose(p);
                    batch.set_pose(i, p);
                }
                Event::Move(a) => {
                    actions[i] = Action::ALL[a];
                    last_reward[i] = w.step_action(actions[i]).reward;
                }
            }
            if !matches!(ev, Event::Move(_)) {
                // Left alone this step (action N): nothing moves, reward 0.
                last_reward[i] = 0.0;
            }
            want.push(out_bits(w.pose(), w.sensor_state().index(), last_reward[i]));
        }
        let mut got = Vec::with_capacity(n);
        batch.step_with(&actions, |i, s| {
            assert_eq!(i, got.len());
            got.push(out_bits(s.info, s.state, s.reward));
        });
        let (mut x, mut y, mut h) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut s, mut r) = (vec![0i64; n], vec![0.0; n]);
        batch.write_poses(&mut x, &mut y, &mut h);
        batch.write_states(&mut s);
        batch.write_rewards(&mut r);
        for i in 0..n {
            let p = Pose {
                x: x[i],
                y: y[i],
                heading: h[i],
            };
            assert_eq!(got[i], out_bits(p, s[i] as usize, r[i]));
            assert_eq!(
                got[i],
                out_bits(batch.pose(i), batch.state(i), batch.reward(i))
            );
            assert_eq!(
                want[i],
                got[i],
                "{isa:?} step {t} robot {i} ({:?}): scalar vs batch ({params:?})",
                events[i % events.len()]
            );
        }
    }
}

fn event(w: f64, h: f64) -> impl Strategy<Value = Event> {
    prop_oneof![
        20 => (0usize..5).prop_map(Event::Move),
        1 => any::<u64>().prop_map(Event::Reset),
        1 => (-0.2..1.2f64, -0.2..1.2f64, -7.0..7.0f64)
            .prop_map(move |(x, y, hd)| Event::SetPose(x * w, y * h, hd)),
    ]
}

#[test]
fn default_world_random_actions_and_resets() {
    use rand::RngExt;
    use rand_xoshiro::rand_core::SeedableRng;
    let mut rng = entrobot_sim::Stream::seed_from_u64(5);
    let n = 37; // two full blocks and a padded one
    let seeds: Vec<u64> = (0..n).map(|_| rng.random()).collect();
    let steps: Vec<Vec<Event>> = (0..500)
        .map(|_| {
            (0..n)
                .map(|_| {
                    if rng.random_range(0..40) == 0 {
                        Event::Reset(rng.random())
                    } else {
                        Event::Move(rng.random_range(0..5))
                    }
                })
                .collect()
        })
        .collect();
    for isa in isas() {
        check(isa, &WorldParams::default(), &seeds, &steps);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn batch_equals_scalar_worlds(
        (params, steps) in world_params().prop_flat_map(|p| {
            let (w, h) = (p.arena_width, p.arena_height);
            (Just(p), proptest::collection::vec(
                proptest::collection::vec(event(w, h), 1..40), 1..120))
        }),
        seeds in proptest::collection::vec(any::<u64>(), 1..40),
    ) {
        prop_assume!(params.validate().is_ok());
        for isa in isas() {
            check(isa, &params, &seeds, &steps);
        }
    }
}
