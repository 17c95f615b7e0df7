use entrobot_sim::{
    Environment, LearningParams, PaperLearner, RobotWorld, StreamKind, StreamPath, UpdateRule,
    WorldParams, run_learning_trial, stream, stream_seed,
};

fn trial(seed: u64, moves: u64) -> entrobot_sim::LearningTrial<entrobot_sim::Pose> {
    let mut world = RobotWorld::new(&WorldParams::default()).unwrap();
    let mut learner = PaperLearner::new(16, 5, UpdateRule::EveryMove);
    let path = StreamPath::Learning { trial: 0 };
    let mut agent = stream(seed, StreamKind::Agent, path);
    let params = LearningParams {
        moves,
        episode_length: 5,
    };
    run_learning_trial(
        &mut world,
        &mut learner,
        &params,
        stream_seed(seed, StreamKind::World, path),
        &mut agent,
    )
}

#[test]
fn history_invariants_over_many_seeds() {
    for seed in 0..200 {
        let t = trial(seed, 502);
        let h = &t.history.records;
        assert_eq!(h.iter().map(|r| r.moves).sum::<u64>(), 502, "seed {seed}");
        assert!(h[0].policy.is_random());
        assert_eq!(h[0].first_move, 0);
        for (i, w) in h.windows(2).enumerate() {
            assert_ne!(
                w[0].policy,
                w[1].policy,
                "seed {seed}: policy {} repeats",
                i + 1
            );
            assert_eq!(w[1].first_move, w[0].first_move + w[0].moves);
            assert!(w[0].moves > 0, "only the last policy may have T = 0");
            assert_eq!(w[1].number, w[0].number + 1);
        }
        for s in &t.steps {
            assert_eq!(s.explore, s.t % 5 == 0);
            assert_eq!(s.policy, t.history.number_at(s.t));
        }
    }
}

#[test]
fn a_change_on_the_last_move_is_kept_with_t_zero() {
    // Find a seed and length where the last move changes the policy.
    let found = (0..50).any(|seed| {
        (2..60).any(|moves| {
            let t = trial(seed, moves);
            let last = t.history.last();
            if last.moves == 0 {
                assert_eq!(last.first_move, moves);
                assert_eq!(
                    t.history.records.iter().map(|r| r.moves).sum::<u64>(),
                    moves
                );
                true
            } else {
                false
            }
        })
    });
    assert!(found);
}

#[test]
fn tie_rule_on_a_hand_made_sequence() {
    let (f, l, r, a) = (0, 1, 2, 3);
    let mut m = PaperLearner::new(3, 5, UpdateRule::EveryMove);
    assert!(
        !m.observe(0, r, 0.0),
        "a zero value is not positive: still RAND"
    );
    assert_eq!(m.policy().get(0), None);
    assert!(m.observe(0, l, 2.0));
    assert_eq!(m.policy().get(0), Some(l));
    assert!(!m.observe(0, r, 4.0) || m.policy().get(0) == Some(r));
    // R: mean (0 + 4) / 2 = 2 ties L's 2: the current action L is kept.
    assert_eq!(m.value(0, r), Some(2.0));
    assert_eq!(m.policy().get(0), Some(l));
    assert!(!m.observe(0, f, 2.0), "F ties too: L is still kept");
    assert_eq!(m.policy().get(0), Some(l));
    // L's mean drops to 1: the maxima are F and R, and F comes first.
    assert!(m.observe(0, l, 0.0));
    assert_eq!(m.policy().get(0), Some(f));
    // In a fresh state the first maximum in F, L, R, A, N order wins.
    m.observe(1, a, 1.0);
    m.observe(1, r, 1.0);
    assert_eq!(m.policy().get(1), Some(a), "A was there first and ties");
    let mut fresh = PaperLearner::new(1, 5, UpdateRule::EveryMove);
    fresh.observe(0, a, 1.0);
    fresh.observe(0, a, 1.0);
    fresh.observe(0, r, 3.0);
    assert_eq!(fresh.policy().get(0), Some(r));
    assert_eq!(fresh.visits(0, a), 2);
}

#[test]
fn on_reward_updates_only_after_a_reward() {
    let mut m = PaperLearner::new(2, 5, UpdateRule::OnReward);
    assert!(m.observe(0, 1, 2.0));
    // A zero reward lowers L's mean but does not re-evaluate the policy...
    assert!(!m.observe(0, 1, 0.0));
    assert_eq!(m.policy().get(0), Some(1));
    m.observe(0, 1, 0.0);
    m.observe(0, 1, 0.0);
    // ...until a reward anywhere: then every state is re-evaluated (L still leads at 0.5).
    m.observe(0, 2, 0.0);
    assert!(m.observe(1, 0, 3.0));
    assert_eq!(m.policy().get(0), Some(1));
    assert_eq!(m.policy().get(1), Some(0));
}

#[test]
fn replaying_the_actions_through_the_world_alone_reproduces_the_trial() {
    let seed = 5;
    let t = trial(seed, 502);
    let mut world = RobotWorld::new(&WorldParams::default()).unwrap();
    let mut state = world.reset(stream_seed(
        seed,
        StreamKind::World,
        StreamPath::Learning { trial: 0 },
    ));
    for s in &t.steps {
        assert_eq!(state, s.state, "move {}", s.t);
        assert_eq!(world.info(), s.before, "move {}", s.t);
        let step = world.step(s.action);
        assert_eq!(step.reward, s.reward, "move {}", s.t);
        state = step.state;
    }
}

#[test]
fn same_seed_same_trial() {
    let a = trial(42, 502);
    let b = trial(42, 502);
    assert_eq!(a.history, b.history);
    assert_eq!(a.steps, b.steps);
    assert_ne!(trial(43, 502).steps, a.steps);
}

/// model §5's greedy rule recomputed from scratch, independently of the learner's
/// bookkeeping: the sample mean (or the best reward) of every tried action, the largest
/// positive one, ties kept on `current`, else the first in action order.
fn reference_greedy(
    sums: &[f64],
    counts: &[u64],
    best: &[f64],
    max_estimate: bool,
    current: Option<usize>,
) -> Option<usize> {
    let value = |a: usize| {
        (counts[a] > 0).then(|| {
            if max_estimate {
                best[a]
            } else {
                sums[a] / counts[a] as f64
            }
        })
    };
    let max = (0..sums.len())
        .filter_map(value)
        .filter(|&q| q > 0.0)
        .fold(None, |m: Option<f64>, q| Some(m.map_or(q, |m| m.max(q))))?;
    match current {
        Some(c) if value(c) == Some(max) => Some(c),
        _ => (0..sums.len()).find(|&a| value(a) == Some(max)),
    }
}

proptest::proptest! {
    /// The learner re-evaluates only the states whose greedy action can change; after every
    /// observation its policy must still be what the full rule gives.
    #[test]
    fn paper_policy_equals_the_full_greedy_rule(
        moves in proptest::collection::vec(
            // Few states and a small reward alphabet, so that ties and zero rewards are common.
            (0usize..3, 0usize..5, proptest::sample::select(vec![0.0, 0.5, 1.0, 2.0, 3.0])),
            1..200,
        ),
        max_estimate in proptest::bool::ANY,
        on_reward in proptest::bool::ANY,
    ) {
        use entrobot_sim::{Explorer, LearnerParams, ValueEstimate};
        let params = LearnerParams {
            estimate: Some(if max_estimate { ValueEstimate::Max } else { ValueEstimate::Mean }),
            update: Some(if on_reward { UpdateRule::OnReward } else { UpdateRule::EveryMove }),
            ..LearnerParams::default()
        };
        let mut learner = PaperLearner::with_params(3, 5, &params, Explorer::paper(5));
        let (mut sums, mut counts, mut best) = ([0.0; 15], [0u64; 15], [f64::NEG_INFINITY; 15]);
        let mut expected: Vec<Option<usize>> = vec![None; 3];
        for (s, a, r) in moves {
            learner.observe(s, a, r);
            let i = s * 5 + a;
            sums[i] += r;
            counts[i] += 1;
            best[i] = best[i].max(r);
            let states: Vec<usize> = match (on_reward, r > 0.0) {
                (false, _) => vec![s],
                (true, true) => (0..3).collect(),
                (true, false) => vec![],
            };
            for x in states {
                let range = x * 5..x * 5 + 5;
                expected[x] = reference_greedy(
                    &sums[range.clone()],
                    &counts[range.clone()],
                    &best[range],
                    max_estimate,
                    expected[x],
                );
            }
            for (x, &want) in expected.iter().enumerate() {
                proptest::prop_assert_eq!(learner.policy().get(x), want, "state {}", x);
            }
        }
    }
}
