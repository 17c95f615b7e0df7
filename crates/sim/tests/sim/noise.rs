use std::f64::consts::{FRAC_PI_2, PI, TAU};

use entrobot_sim::{
    Action, Environment, Policy, RobotWorld, StreamKind, StreamPath, WorldParams, rollout, stream,
};

/// Signed angle difference wrapped to (−π, π].
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    if d > PI { d - TAU } else { d }
}

#[test]
fn noise_stays_in_its_ranges_and_the_robot_in_the_arena() {
    let params = WorldParams::default();
    let mut w = RobotWorld::new(&params).unwrap();
    let mut agent = stream(3, StreamKind::Agent, StreamPath::Learning { trial: 0 });
    let (mut forwards, mut turns) = (0, 0);
    let (mut min_over, mut max_over) = (f64::MAX, f64::MIN);
    let (mut min_err, mut max_err) = (f64::MAX, f64::MIN);
    for seed in 0..20 {
        w.reset(seed);
        for _ in 0..5_000 {
            let action = Action::ALL[(agent_index(&mut agent)) % 5];
            let before = w.pose();
            let nominal = w.forward_distance();
            w.step_action(action);
            let after = w.pose();
            assert!((0.0..=100.0).contains(&after.x) && (0.0..=126.3).contains(&after.y));
            match action {
                Action::F => {
                    if let Some(d) = nominal {
                        let travelled = (after.x - before.x).hypot(after.y - before.y);
                        let over = travelled - d;
                        assert!((-1e-9..1.5).contains(&over), "overshoot {over}");
                        min_over = min_over.min(over);
                        max_over = max_over.max(over);
                        forwards += 1;
                    }
                }
                Action::L | Action::R | Action::A => {
                    let base = match action {
                        Action::L => FRAC_PI_2,
                        Action::R => -FRAC_PI_2,
                        _ => PI,
                    };
                    let err = angle_diff(after.heading, before.heading + base);
                    assert!((-0.06 - 1e-12..0.06).contains(&err), "turn error {err}");
                    min_err = min_err.min(err);
                    max_err = max_err.max(err);
                    turns += 1;
                }
                Action::N => assert_eq!(before, after),
            }
        }
    }
    // The draws cover their ranges (the noise is really on).
    assert!(forwards > 1000 && turns > 1000);
    assert!(min_over < 0.01 && max_over > 1.49, "{min_over} {max_over}");
    assert!(min_err < -0.0599 && max_err > 0.0599, "{min_err} {max_err}");
}

fn agent_index(rng: &mut entrobot_sim::Stream) -> usize {
    use rand::RngExt;
    rng.random_range(0..5)
}

#[test]
fn heading_and_sin_cos_stay_consistent_over_long_walks() {
    // The world rotates its heading's cosine and sine instead of recomputing them; after
    // 100 000 noisy moves they must still describe the recorded heading.
    let mut w = RobotWorld::new(&WorldParams::default()).unwrap();
    let mut agent = stream(9, StreamKind::Agent, StreamPath::Learning { trial: 0 });
    rollout(&mut w, &Policy::random(16), 11, &mut agent, 100_000, |_| {});
    let p = w.pose();
    let (s, c) = p.heading.sin_cos();
    let [fl, ..] = w.sensor_positions();
    assert!(
        (fl.0 - (p.x + 6.0 * c - 6.0 * s)).abs() < 1e-9,
        "{fl:?} {p:?}"
    );
    assert!(
        (fl.1 - (p.y + 6.0 * s + 6.0 * c)).abs() < 1e-9,
        "{fl:?} {p:?}"
    );
}
