//! Every configuration inside the documented ranges runs to finite results (issue 13,
//! item 9): rewards, poses, every measure's mean and spread, predictions, the learner's
//! history — with the ranges' extremes drawn as often as values inside them.

use entrobot_lab::config::{EvaluatedPolicies, ExperimentConfig};
use entrobot_lab::experiment::reproduce;
use entrobot_lab::measures::Measure;
use entrobot_lab::results::reproduce::stage_reproduction;
use entrobot_lab::results::{Invocation, ReproduceDir, Transaction};
use entrobot_sim::{
    ExplorationKind, ForwardStop, LearnerKind, LearnerParams, MAX_COUNT, MAX_INITIAL_VALUE,
    MAX_LENGTH,
};
use proptest::prelude::*;

/// A length in `(0, MAX_LENGTH]`, log-uniform from 10⁻³ cm, the top end often.
fn length() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(MAX_LENGTH),
        (-3.0f64..=6.0).prop_map(|e| 10f64.powf(e).min(MAX_LENGTH)),
    ]
}

/// A value in `[0, hi]`, both ends often.
fn zero_to(hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(hi), 0.0..=hi]
}

/// A fraction in `(0, 1)`.
fn inside() -> impl Strategy<Value = f64> {
    prop_oneof![Just(1e-9), Just(1.0 - 1e-9), 0.0001f64..0.9999]
}

fn config() -> impl Strategy<Value = ExperimentConfig> {
    let world = (
        (length(), length(), inside(), inside()),
        (
            length(),
            zero_to(MAX_LENGTH),
            zero_to(MAX_LENGTH),
            zero_to(std::f64::consts::FRAC_PI_2),
        ),
        (
            proptest::option::of(zero_to(1.0)),
            proptest::option::of(zero_to(1.0)),
        ),
        (
            prop_oneof![Just(0.0), Just(-1e300), Just(1e300), -10.0f64..10.0],
            any::<bool>(),
        ),
    );
    let learner = (
        0..LearnerKind::ALL.len(),
        (
            prop_oneof![Just(1.0), 1e-6f64..=1.0],
            zero_to(1.0),
            zero_to(1.0),
        ),
        (
            prop_oneof![Just(1.0), 1e-6f64..=1.0],
            prop_oneof![
                Just(MAX_INITIAL_VALUE),
                Just(-MAX_INITIAL_VALUE),
                -10.0f64..10.0
            ],
        ),
        any::<bool>(),
    );
    let counts = (
        1u64..200,
        prop_oneof![Just(1u64), Just(MAX_COUNT), 1u64..50],
        1u64..4,
        1u64..40,
        any::<bool>(),
        any::<u64>(),
    );
    (world, learner, counts).prop_map(|(w, l, c)| {
        let ((aw, ah, rf, inset), (mf, em, fnm, tn), (sx, sy), (heading, both)) = w;
        let mut config = ExperimentConfig::default();
        let world = &mut config.world;
        world.arena_width = aw;
        world.arena_height = ah;
        world.robot_width = rf * aw.min(ah);
        world.sensor_inset = inset * world.robot_width / 2.0;
        world.max_forward = mf;
        world.edge_margin = em;
        world.forward_noise_max = fnm;
        world.turn_noise_max = tn;
        world.start_x = sx.map(|f| f * aw);
        world.start_y = sy.map(|f| f * ah);
        world.start_heading = heading;
        world.forward_stop = if both {
            ForwardStop::Both
        } else {
            ForwardStop::First
        };
        let (kind, (alpha, gamma, epsilon), (decay, initial), greedy) = l;
        let kind = LearnerKind::ALL[kind];
        let mut learner = LearnerParams::of_kind(kind);
        let keys = LearnerParams::keys(kind);
        let has = |k: &str| keys.contains(&k);
        learner.alpha = has("alpha").then_some(alpha);
        learner.gamma = has("gamma").then_some(gamma);
        learner.initial_value = has("initial_value").then_some(initial);
        learner.exploration = Some(if greedy {
            ExplorationKind::EpsilonGreedy
        } else {
            ExplorationKind::Paper
        });
        learner.epsilon = Some(epsilon);
        learner.epsilon_decay = Some(decay);
        config.learner = learner;
        let (moves, episode, runs, eval_moves, checkpoints, seed) = c;
        config.learning.moves = moves;
        config.learning.episode_length = episode;
        config.evaluation.runs = runs;
        config.evaluation.moves = eval_moves;
        config.evaluation.policies = if checkpoints {
            EvaluatedPolicies::Checkpoints
        } else {
            EvaluatedPolicies::History
        };
        config.seed = seed >> 1;
        config
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn every_configuration_in_range_runs_to_finite_results(config in config()) {
        let validated = config.clone().validate();
        prop_assert!(validated.is_ok(), "{:?}: {}", config, validated.unwrap_err());
        let rep = reproduce(&config, 0);
        for s in &rep.learning.steps {
            prop_assert!(s.reward.is_finite() && s.reward >= 0.0, "reward {} at {}", s.reward, s.t);
            prop_assert!(s.before.x.is_finite() && s.before.y.is_finite() && s.before.heading.is_finite());
        }
        for p in &rep.policies {
            for m in Measure::ALL {
                let e = p.evaluation.estimate(m);
                prop_assert!(e.mean.is_finite(), "{m:?} mean {}", e.mean);
                prop_assert!(e.sd.is_none_or(f64::is_finite), "{m:?} sd {:?}", e.sd);
            }
            // NaN is a block longer than the run (undefined, written empty); never infinite.
            for s in &p.evaluation.sequences {
                prop_assert!(s.0.iter().all(|x| !x.is_infinite()), "{:?}", s.0);
            }
            prop_assert!(p.prediction.h_action.is_finite());
            for s in &p.trajectory {
                prop_assert!(s.reward.is_finite() && s.before.x.is_finite() && s.before.y.is_finite());
            }
        }
        // Its files are written and read back (an infinite value was refused reading back
        // summary.csv; so were the NaN block entropies of runs under 4 moves and the
        // learning.csv of a short trial evaluated at checkpoints).
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("out");
        let mut tx = Transaction::whole(&dir, false).unwrap();
        let invocation = Invocation { command_line: vec!["test".into()], wall_time_s: 0.0 };
        stage_reproduction(&mut tx, &rep, invocation).unwrap();
        tx.commit().unwrap();
        let read = ReproduceDir::read(&dir);
        prop_assert!(read.is_ok(), "{}", read.unwrap_err());
    }
}
