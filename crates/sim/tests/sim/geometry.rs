use std::f64::consts::{FRAC_PI_2, PI, TAU};

use entrobot_sim::{Action, Environment, ForwardStop, Pose, RobotWorld, SensorState, WorldParams};
use proptest::prelude::*;

use crate::noiseless;

const EPS: f64 = 1e-9;

fn state(bits: u8) -> SensorState {
    SensorState::from_bits(bits)
}

#[test]
fn forward_from_start_reaches_the_wall() {
    let mut w = noiseless();
    w.reset(1);
    assert_eq!(
        w.pose(),
        Pose {
            x: 50.0,
            y: 63.15,
            heading: 0.0
        }
    );
    assert_eq!(w.sensor_state(), state(0));
    let step = w.step_action(Action::F);
    let p = w.pose();
    assert!((p.x - 94.1).abs() < EPS, "travelled to x = {}", p.x);
    assert_eq!(p.y, 63.15);
    assert!((step.reward - 4.41).abs() < EPS, "reward {}", step.reward);
    assert_eq!(w.sensor_state().name(), "FL+FR");
}

#[test]
fn blocked_forward_changes_nothing() {
    let mut w = noiseless();
    w.reset(1);
    w.step_action(Action::F);
    let before = w.pose();
    let s = w.sensor_state();
    let step = w.step_action(Action::F);
    assert_eq!(step.reward, 0.0);
    assert_eq!(w.pose(), before);
    assert_eq!(w.sensor_state(), s);
}

#[test]
fn blocked_forward_draws_no_noise() {
    // Two noisy worlds with one seed: one tries a blocked forward move first. Their later
    // moves must agree exactly, so the blocked move consumed no random number.
    let params = WorldParams::default();
    let mut a = RobotWorld::new(&params).unwrap();
    let mut b = RobotWorld::new(&params).unwrap();
    a.reset(7);
    b.reset(7);
    a.step_action(Action::F);
    b.step_action(Action::F);
    assert!(a.sensor_state().front_active());
    a.step_action(Action::F); // blocked
    a.step_action(Action::N);
    for act in [Action::A, Action::F, Action::L, Action::F] {
        assert_eq!(a.step_action(act), b.step_action(act));
    }
}

/// A robot at the right wall, heading slightly off +x so that only one front sensor is dark:
/// `-0.1` rad puts FL past the wall, `+0.1` puts FR past it.
fn at_wall(heading: f64) -> RobotWorld {
    let mut w = noiseless();
    w.set_pose(Pose {
        x: 94.0,
        y: 60.0,
        heading,
    });
    w
}

#[test]
fn turns_from_front_left() {
    let cases = [
        (Action::R, "RL", 2.0),
        (Action::A, "RR", 1.0),
        (Action::L, "FR", 0.0),
    ];
    for (action, after, reward) in cases {
        let mut w = at_wall(-0.1);
        assert_eq!(w.sensor_state().name(), "FL");
        let step = w.step_action(action);
        assert_eq!(w.sensor_state().name(), after, "{action}");
        assert_eq!(step.reward, reward, "{action}");
    }
}

#[test]
fn turns_from_front_right() {
    let cases = [
        (Action::L, "RR", 2.0),
        (Action::A, "RL", 1.0),
        (Action::R, "FL", 0.0),
    ];
    for (action, after, reward) in cases {
        let mut w = at_wall(0.1);
        assert_eq!(w.sensor_state().name(), "FR");
        let step = w.step_action(action);
        assert_eq!(w.sensor_state().name(), after, "{action}");
        assert_eq!(step.reward, reward, "{action}");
    }
}

#[test]
fn turns_without_front_sensor_earn_nothing() {
    let mut w = noiseless();
    for a in [Action::L, Action::R, Action::A] {
        assert_eq!(w.step_action(a).reward, 0.0);
    }
    assert_eq!(w.step_action(Action::N).reward, 0.0);
}

#[test]
fn forward_is_capped_at_100_cm_along_the_long_axis() {
    let mut w = noiseless();
    w.set_pose(Pose {
        x: 50.0,
        y: 10.0,
        heading: FRAC_PI_2,
    });
    let step = w.step_action(Action::F);
    assert_eq!(w.pose().x, 50.0);
    assert!((w.pose().y - 110.0).abs() < EPS);
    assert!((step.reward - 10.0).abs() < EPS);
    assert_eq!(w.sensor_state(), state(0));
}

#[test]
fn exact_quarter_turns_keep_axis_headings() {
    let mut w = noiseless();
    w.step_action(Action::L);
    assert_eq!(w.pose().heading, FRAC_PI_2);
    w.step_action(Action::L);
    assert_eq!(w.pose().heading, PI);
    w.step_action(Action::A);
    assert_eq!(w.pose().heading, 0.0);
    w.step_action(Action::R);
    assert!((w.pose().heading - 3.0 * FRAC_PI_2).abs() < EPS);
    // Down the short way: from the centre facing −y the front sensors (at y = 57.15) are
    // 57.25 cm from y = −0.1.
    let step = w.step_action(Action::F);
    assert!((w.pose().y - 5.9).abs() < EPS, "{:?}", w.pose());
    assert!((step.reward - 5.725).abs() < EPS);
}

#[test]
fn forward_stop_rule_first_or_both() {
    let heading = 0.3;
    let mut first = noiseless();
    first.set_pose(Pose {
        x: 50.0,
        y: 63.15,
        heading,
    });
    let mut params = first.params().clone();
    params.forward_stop = ForwardStop::Both;
    let mut both = RobotWorld::new(&params).unwrap();
    both.set_pose(Pose {
        x: 50.0,
        y: 63.15,
        heading,
    });
    let d_first = first.forward_distance().unwrap();
    let d_both = both.forward_distance().unwrap();
    assert!(d_both > d_first);
    // Under "first", exactly one front sensor sits on the margin after the move.
    first.step_action(Action::F);
    let [fl, fr, _, _] = first.sensor_positions();
    let on_margin = |p: (f64, f64)| (p.0 - 100.1).abs() < EPS || (p.1 - 126.4).abs() < EPS;
    assert!(on_margin(fl) ^ on_margin(fr));
}

#[test]
fn sensor_inset_moves_sensors_inwards() {
    let mut params = WorldParams {
        forward_noise_max: 0.0,
        turn_noise_max: 0.0,
        sensor_inset: 1.0,
        ..WorldParams::default()
    };
    let w = RobotWorld::new(&params).unwrap();
    assert_eq!(w.sensor_positions()[0], (55.0, 68.15));
    params.sensor_inset = 6.0;
    assert!(RobotWorld::new(&params).is_err());
}

proptest! {
    #[test]
    fn blocked_forward_is_a_no_op(x in 10.0..90.0f64, y in 10.0..116.0f64, h in 0.0..TAU) {
        let mut w = noiseless();
        w.set_pose(Pose { x, y, heading: h });
        // Drive to the wall (unless the 100 cm cap stops first); then forward is blocked.
        w.step_action(Action::F);
        w.step_action(Action::F);
        prop_assume!(w.sensor_state().front_active());
        let (p, s) = (w.pose(), w.sensor_state());
        let step = w.step_action(Action::F);
        prop_assert_eq!(step.reward, 0.0);
        prop_assert_eq!(w.pose(), p);
        prop_assert_eq!(w.sensor_state(), s);
    }

    #[test]
    fn state_is_the_dark_sensor_mask(x in -10.0..110.0f64, y in -10.0..136.0f64, h in 0.0..TAU) {
        let mut w = noiseless();
        w.set_pose(Pose { x, y, heading: h });
        let mut bits = 0;
        for (i, (px, py)) in w.sensor_positions().into_iter().enumerate() {
            if !(0.0..=100.0).contains(&px) || !(0.0..=126.3).contains(&py) {
                bits |= 1 << i;
            }
        }
        prop_assert_eq!(w.sensor_state().bits(), bits);
    }

    #[test]
    fn forward_moves_along_the_heading(x in 20.0..80.0f64, y in 20.0..100.0f64, h in 0.0..TAU) {
        let mut w = noiseless();
        w.set_pose(Pose { x, y, heading: h });
        let d = w.forward_distance().unwrap();
        let step = w.step_action(Action::F);
        let p = w.pose();
        prop_assert!((p.x - (x + d * h.cos())).abs() < 1e-9);
        prop_assert!((p.y - (y + d * h.sin())).abs() < 1e-9);
        prop_assert!((step.reward - d / 10.0).abs() < 1e-9);
        prop_assert!(d <= 100.0);
        // Unless capped, a front sensor ends on the margin, so the robot sees the edge.
        if d < 100.0 {
            prop_assert!(w.sensor_state().front_active());
        }
    }
}
