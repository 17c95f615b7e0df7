//! The learners beyond the paper's, on small hand-built environments with known answers,
//! written against the same `Environment` interface as the robot world.

use entrobot_sim::{
    AnyLearner, Environment, ExplorationKind, Explorer, Learner, LearnerKind, LearnerParams,
    LearningParams, MonteCarloLearner, RobotWorld, Step, StreamKind, StreamPath, TdLearner,
    TdTarget, WorldParams, run_learning_trial, stream, stream_seed,
};
use rand::RngExt;
use rand_xoshiro::rand_core::SeedableRng;

/// A deterministic chain: states 0, 1, 2; action 1 moves right (from 2 back to 0 with reward
/// 1), action 0 stays put with reward 0.1.
struct Chain {
    state: usize,
}

impl Environment for Chain {
    type Info = ();
    fn n_states(&self) -> usize {
        3
    }
    fn n_actions(&self) -> usize {
        2
    }
    fn reset(&mut self, _seed: u64) -> usize {
        self.state = 0;
        0
    }
    fn state(&self) -> usize {
        self.state
    }
    fn info(&self) {}
    fn step(&mut self, action: usize) -> Step<()> {
        let (next, reward) = match (self.state, action) {
            (s, 0) => (s, 0.1),
            (2, _) => (0, 1.0),
            (s, _) => (s + 1, 0.0),
        };
        self.state = next;
        Step {
            state: next,
            reward,
            info: (),
        }
    }
}

/// Q* of the chain by value iteration.
fn chain_q_star(gamma: f64) -> [[f64; 2]; 3] {
    let mut q = [[0.0f64; 2]; 3];
    for _ in 0..10_000 {
        let v: Vec<f64> = q.iter().map(|r| r[0].max(r[1])).collect();
        let mut next = [[0.0; 2]; 3];
        for (s, row) in next.iter_mut().enumerate() {
            for (a, value) in row.iter_mut().enumerate() {
                let mut env = Chain { state: s };
                let st = env.step(a);
                *value = st.reward + gamma * v[st.state];
            }
        }
        q = next;
    }
    q
}

/// A two-armed bandit: one state; arm 0 pays 1 with probability 0.3, arm 1 with 0.6.
struct Bandit {
    rng: entrobot_sim::Stream,
}

impl Environment for Bandit {
    type Info = ();
    fn n_states(&self) -> usize {
        1
    }
    fn n_actions(&self) -> usize {
        2
    }
    fn reset(&mut self, seed: u64) -> usize {
        self.rng = entrobot_sim::Stream::seed_from_u64(seed);
        0
    }
    fn state(&self) -> usize {
        0
    }
    fn info(&self) {}
    fn step(&mut self, action: usize) -> Step<()> {
        let p = [0.3, 0.6][action];
        let reward = if self.rng.random::<f64>() < p {
            1.0
        } else {
            0.0
        };
        Step {
            state: 0,
            reward,
            info: (),
        }
    }
}

fn td_params(kind: LearnerKind, alpha: f64, gamma: f64, epsilon: f64, decay: f64) -> LearnerParams {
    LearnerParams {
        kind,
        alpha: Some(alpha),
        gamma: Some(gamma),
        exploration: Some(ExplorationKind::EpsilonGreedy),
        epsilon: Some(epsilon),
        epsilon_decay: Some(decay),
        ..LearnerParams::default()
    }
}

fn train<E: Environment, L: Learner>(env: &mut E, learner: &mut L, moves: u64, seed: u64) {
    let mut agent = entrobot_sim::Stream::seed_from_u64(seed);
    let params = LearningParams {
        moves,
        episode_length: 5,
    };
    run_learning_trial(env, learner, &params, seed ^ 1, &mut agent);
}

#[test]
fn q_learning_and_sarsa_reach_q_star_on_the_chain() {
    let gamma = 0.9;
    let q_star = chain_q_star(gamma);
    let learning = LearningParams {
        moves: 200_000,
        episode_length: 5,
    };
    for (kind, target, decay, tolerance) in [
        // Q-learning learns Q* off-policy under a fully random behaviour; the chain is
        // deterministic, so constant-α iterates converge to it exactly.
        (LearnerKind::QLearning, TdTarget::QLearning, 1.0, 1e-6),
        // SARSA learns the value of its own policy: ε decays towards 0 so that policy becomes
        // the greedy one; the non-greedy actions are then rarely updated, hence the looser
        // tolerance.
        (LearnerKind::Sarsa, TdTarget::Sarsa, 0.99995, 1e-2),
    ] {
        let params = td_params(kind, 0.1, gamma, 1.0, decay);
        let mut learner = TdLearner::new(3, 2, target, &params, &learning);
        train(&mut Chain { state: 0 }, &mut learner, learning.moves, 7);
        for (s, row) in q_star.iter().enumerate() {
            for (a, &q) in row.iter().enumerate() {
                let got = learner.value(s, a);
                assert!(
                    (got - q).abs() < tolerance,
                    "{kind:?} Q({s},{a}) = {got}, Q* = {q}"
                );
            }
        }
        // The greedy policy is the optimal one: always move right.
        assert!(
            (0..3).all(|s| learner.policy().get(s) == Some(1)),
            "{kind:?}"
        );
    }
}

/// The fixed point of expected SARSA on the chain under ε-greedy exploration with constant ε:
/// `Q(s, a) = r + γ [(1 − ε) max Q(s′, ·) + ε mean Q(s′, ·)]`, by value iteration.
fn chain_q_epsilon_greedy(gamma: f64, epsilon: f64) -> [[f64; 2]; 3] {
    let mut q = [[0.0f64; 2]; 3];
    for _ in 0..10_000 {
        let v: Vec<f64> = q
            .iter()
            .map(|r| (1.0 - epsilon) * r[0].max(r[1]) + epsilon * (r[0] + r[1]) / 2.0)
            .collect();
        let mut next = [[0.0; 2]; 3];
        for (s, row) in next.iter_mut().enumerate() {
            for (a, value) in row.iter_mut().enumerate() {
                let mut env = Chain { state: s };
                let st = env.step(a);
                *value = st.reward + gamma * v[st.state];
            }
        }
        q = next;
    }
    q
}

#[test]
fn expected_sarsa_reaches_the_value_of_its_exploring_policy_on_the_chain() {
    let (gamma, epsilon) = (0.9, 0.3);
    let q_eps = chain_q_epsilon_greedy(gamma, epsilon);
    let q_star = chain_q_star(gamma);
    let learning = LearningParams {
        moves: 200_000,
        episode_length: 5,
    };
    let params = td_params(LearnerKind::ExpectedSarsa, 0.1, gamma, epsilon, 1.0);
    let mut learner = TdLearner::new(3, 2, TdTarget::ExpectedSarsa, &params, &learning);
    train(&mut Chain { state: 0 }, &mut learner, learning.moves, 7);
    // The chain is deterministic and the target an exact expectation, so constant-α iterates
    // converge to the fixed point itself, which lies below Q* (exploration costs reward).
    for (s, row) in q_eps.iter().enumerate() {
        for (a, &q) in row.iter().enumerate() {
            let got = learner.value(s, a);
            assert!((got - q).abs() < 1e-6, "Q({s},{a}) = {got}, expected {q}");
            assert!(
                q < q_star[s][a] - 0.1,
                "Q_eps({s},{a}) = {q} vs Q* {}",
                q_star[s][a]
            );
        }
    }
    assert!((0..3).all(|s| learner.policy().get(s) == Some(1)));
}

#[test]
fn explore_probability_is_what_choose_does_next() {
    let mut agent = entrobot_sim::Stream::seed_from_u64(2);
    let mut paper = Explorer::paper(5);
    for t in 0..30 {
        let p = paper.explore_probability(t);
        let (_, explored) = paper.choose(t, Some(0), 5, &mut agent);
        assert_eq!(p, explored as u8 as f64, "t = {t}");
    }
    // Asked out of order, it still follows t mod 5.
    assert_eq!(paper.explore_probability(40), 1.0);
    assert_eq!(paper.explore_probability(7), 0.0);
    let mut eps = Explorer::EpsilonGreedy {
        epsilon: 0.4,
        decay: 0.5,
    };
    assert_eq!(eps.explore_probability(0), 0.4);
    eps.choose(0, Some(0), 5, &mut agent);
    assert_eq!(eps.explore_probability(1), 0.2);
}

#[test]
fn td_learners_estimate_bandit_means() {
    let learning = LearningParams {
        moves: 200_000,
        episode_length: 5,
    };
    for (kind, target) in [
        (LearnerKind::QLearning, TdTarget::QLearning),
        (LearnerKind::Sarsa, TdTarget::Sarsa),
        (LearnerKind::ExpectedSarsa, TdTarget::ExpectedSarsa),
    ] {
        // γ = 0: Q*(a) is the arm's mean. Constant α = 0.01 leaves a stationary spread of
        // about √(α/2 · p(1−p)) ≈ 0.035 around it.
        let params = td_params(kind, 0.01, 0.0, 1.0, 1.0);
        let mut learner = TdLearner::new(1, 2, target, &params, &learning);
        let mut bandit = Bandit {
            rng: entrobot_sim::Stream::seed_from_u64(0),
        };
        train(&mut bandit, &mut learner, learning.moves, 11);
        for (a, mean) in [(0, 0.3), (1, 0.6)] {
            let got = learner.value(0, a);
            assert!((got - mean).abs() < 0.15, "{kind:?} Q({a}) = {got}");
        }
        assert_eq!(learner.policy().get(0), Some(1));
    }
    // Monte Carlo with sample means and immediate returns converges to the means at rate
    // 1/√n: with ~100 000 pulls per arm the standard error is about 0.0016.
    let params = LearnerParams {
        kind: LearnerKind::MonteCarlo,
        returns: Some(entrobot_sim::Returns::Immediate),
        exploration: Some(ExplorationKind::EpsilonGreedy),
        epsilon: Some(1.0),
        ..LearnerParams::default()
    };
    let mut mc = MonteCarloLearner::new(1, 2, &params, &learning);
    train(
        &mut Bandit {
            rng: entrobot_sim::Stream::seed_from_u64(0),
        },
        &mut mc,
        learning.moves,
        3,
    );
    for (a, mean) in [(0, 0.3f64), (1, 0.6f64)] {
        let se = (mean * (1.0 - mean) / 100_000.0).sqrt();
        assert!(
            (mc.value(0, a) - mean).abs() < 5.0 * se,
            "MC Q({a}) = {}",
            mc.value(0, a)
        );
    }
}

#[test]
fn monte_carlo_returns_are_discounted_sums_to_the_episode_end() {
    let params = LearnerParams {
        kind: LearnerKind::MonteCarlo,
        gamma: Some(0.5),
        ..LearnerParams::default()
    };
    let learning = LearningParams {
        moves: 100,
        episode_length: 4,
    };
    let mut mc = MonteCarloLearner::new(3, 2, &params, &learning);
    let mut agent = entrobot_sim::Stream::seed_from_u64(0);
    // One episode of four moves: (s, a, r) = (0,1,1), (1,0,2), (2,1,4), (0,1,8).
    assert!(!mc.observe(0, 0, 1, 1.0, 1, &mut agent));
    mc.observe(1, 1, 0, 2.0, 2, &mut agent);
    mc.observe(2, 2, 1, 4.0, 0, &mut agent);
    let pending = mc.episode_returns();
    assert_eq!(
        pending,
        vec![1.0 + 0.5 * 2.0 + 0.25 * 4.0, 2.0 + 0.5 * 4.0, 4.0]
    );
    // The fourth move ends the episode: returns 1 + 1 + 1 + 1 = 4 (with 8 · 0.125), 2 + 2 + 2 = 6,
    // 4 + 4 = 8 and 8; (0, 1) is visited twice: every-visit mean (4 + 8) / 2 = 6.
    assert!(mc.observe(3, 0, 1, 8.0, 1, &mut agent));
    assert_eq!(mc.value(0, 1), 6.0);
    assert_eq!(mc.value(1, 0), 6.0);
    assert_eq!(mc.value(2, 1), 8.0);
    assert!(mc.episode_returns().is_empty());

    // First-visit: only the first (0, 1) of the episode counts.
    let first = LearnerParams {
        visits: Some(entrobot_sim::Visits::First),
        ..params
    };
    let mut mc = MonteCarloLearner::new(3, 2, &first, &learning);
    for (t, (s, a, r, n)) in [
        (0, 1, 1.0, 1),
        (1, 0, 2.0, 2),
        (2, 1, 4.0, 0),
        (0, 1, 8.0, 1),
    ]
    .into_iter()
    .enumerate()
    {
        mc.observe(t as u64, s, a, r, n, &mut agent);
    }
    assert_eq!(mc.value(0, 1), 4.0);
}

#[test]
fn epsilon_greedy_takes_the_greedy_action_at_the_stated_rate() {
    let eps = 0.3;
    let mut explorer = Explorer::EpsilonGreedy {
        epsilon: eps,
        decay: 1.0,
    };
    let mut agent = entrobot_sim::Stream::seed_from_u64(5);
    let n = 200_000;
    let mut greedy = 0;
    let mut explored = 0;
    for t in 0..n {
        let (a, e) = explorer.choose(t, Some(2), 5, &mut agent);
        greedy += (a == 2) as u64;
        explored += e as u64;
    }
    let p = 1.0 - eps + eps / 5.0;
    let se = (p * (1.0 - p) / n as f64).sqrt();
    let got = greedy as f64 / n as f64;
    assert!(
        (got - p).abs() < 4.0 * se,
        "greedy rate {got}, expected {p} ± {se}"
    );
    let se_e = (eps * (1.0 - eps) / n as f64).sqrt();
    assert!((explored as f64 / n as f64 - eps).abs() < 4.0 * se_e);
    // With decay, ε shrinks geometrically.
    let mut decaying = Explorer::EpsilonGreedy {
        epsilon: 1.0,
        decay: 0.5,
    };
    for t in 0..60 {
        decaying.choose(t, Some(0), 5, &mut agent);
    }
    assert!(matches!(decaying, Explorer::EpsilonGreedy { epsilon, .. } if epsilon < 1e-15));
}

#[test]
fn greedy_policy_is_rand_until_values_differ() {
    use entrobot_sim::greedy_of;
    assert_eq!(greedy_of(&[0.0; 5], false, None), None);
    assert_eq!(greedy_of(&[0.5; 5], true, None), None);
    assert_eq!(greedy_of(&[0.0, 1.0, 0.0, 1.0, 0.0], true, None), Some(1));
    assert_eq!(
        greedy_of(&[0.0, 1.0, 0.0, 1.0, 0.0], true, Some(3)),
        Some(3)
    );
    assert_eq!(
        greedy_of(&[0.0, 1.0, 0.0, 1.0, 0.0], true, Some(0)),
        Some(1)
    );
}

#[test]
fn every_learner_is_reproducible_by_seed() {
    let learning = LearningParams {
        moves: 3000,
        episode_length: 5,
    };
    for kind in LearnerKind::ALL {
        for exploration in [ExplorationKind::Paper, ExplorationKind::EpsilonGreedy] {
            let params = LearnerParams {
                kind,
                exploration: Some(exploration),
                ..LearnerParams::default()
            };
            let run = |seed: u64| {
                let mut world = RobotWorld::new(&WorldParams::default()).unwrap();
                let mut learner = AnyLearner::new(16, 5, &params, &learning);
                let path = StreamPath::Learning { trial: 0 };
                let mut agent = stream(seed, StreamKind::Agent, path);
                run_learning_trial(
                    &mut world,
                    &mut learner,
                    &learning,
                    stream_seed(seed, StreamKind::World, path),
                    &mut agent,
                )
            };
            let (a, b, c) = (run(4), run(4), run(5));
            assert_eq!(a.history, b.history, "{kind:?}");
            assert_eq!(a.steps, b.steps, "{kind:?}");
            assert_ne!(a.steps, c.steps, "{kind:?}");
            let h = &a.history.records;
            assert_eq!(h.iter().map(|r| r.moves).sum::<u64>(), learning.moves);
            assert!(h[0].policy.is_random());
            assert!(h.windows(2).all(|w| w[0].policy != w[1].policy));
        }
    }
}

#[test]
fn the_paper_learner_with_max_keeps_the_best_reward() {
    use entrobot_sim::{PaperLearner, UpdateRule, ValueEstimate};
    let params = LearnerParams {
        estimate: Some(ValueEstimate::Max),
        ..LearnerParams::default()
    };
    let mut m = PaperLearner::with_params(1, 5, &params, Explorer::paper(5));
    m.observe(0, 3, 1.0);
    m.observe(0, 1, 2.0);
    m.observe(0, 1, 0.0);
    // Mean would be 1.0 for L and tie A; max keeps 2.
    assert_eq!(m.value(0, 1), Some(2.0));
    assert_eq!(m.policy().get(0), Some(1));
    let _ = UpdateRule::EveryMove;
}

#[test]
fn the_paper_schedule_explores_exactly_when_t_is_a_multiple_of_the_episode_length() {
    // In order (the fast path), then in an arbitrary order (the resynchronising path).
    let mut agent = entrobot_sim::Stream::seed_from_u64(9);
    for length in [1, 2, 5, 7] {
        let mut explorer = Explorer::paper(length);
        let order: Vec<u64> = (0..40)
            .chain([3, 3, 70, 14, 0, 1, 35, 36, 2, 99, 98, 100])
            .collect();
        for t in order {
            let (_, explored) = explorer.choose(t, Some(1), 5, &mut agent);
            assert_eq!(
                explored,
                t % length == 0,
                "t = {t}, episode length {length}"
            );
        }
    }
}
