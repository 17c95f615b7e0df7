use entrobot_lab::ExperimentConfig;
use entrobot_lab::experiment::{evaluate_policies, reproduce};
use entrobot_sim::Policy;

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let c = ExperimentConfig::default();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| reproduce(&c, 0))
    };
    let (one, two) = (run(1), run(3));
    assert_eq!(one.findings, two.findings);
    for (a, b) in one.policies.iter().zip(&two.policies) {
        assert_eq!(a.evaluation.runs, b.evaluation.runs);
        assert_eq!(a.trajectory, b.trajectory);
    }
}

#[test]
fn the_first_run_does_not_depend_on_the_number_of_runs() {
    let p = Policy::parse_robot("0=F,3=A").unwrap();
    let mut c = ExperimentConfig::default();
    c.evaluation.runs = 1;
    let one = evaluate_policies(&c, 0, &[(4, &p)]);
    c.evaluation.runs = 50;
    let many = evaluate_policies(&c, 0, &[(4, &p)]);
    assert_eq!(one[0].runs[0], many[0].runs[0]);
}

#[test]
fn paper_protocol_with_one_run_has_no_intervals() {
    let mut c = ExperimentConfig::default();
    c.evaluation.runs = 1;
    let rep = reproduce(&c, 0);
    for p in &rep.policies {
        for e in p.evaluation.estimates() {
            assert_eq!(e.half_width(), None);
            assert_eq!(e.se(), 0.0);
        }
    }
    assert_eq!(rep.findings.len(), 7);
}

#[test]
fn checkpoint_evaluation_evaluates_the_policy_in_effect_every_10_moves() {
    use entrobot_lab::EvaluatedPolicies;
    use entrobot_sim::{LearnerKind, LearnerParams};
    let mut c = ExperimentConfig::default();
    c.evaluation.runs = 3;
    c.evaluation.policies = EvaluatedPolicies::Checkpoints;
    c.learner = LearnerParams::of_kind(LearnerKind::QLearning).resolved();
    let rep = reproduce(&c, 2);
    // Moves 0, 10, …, 500 and the final policy.
    assert_eq!(rep.policies.len(), 51 + 1);
    let t: u64 = rep.policies.iter().map(|p| p.record.moves).sum();
    assert_eq!(t, 502);
    for (i, p) in rep.policies[..51].iter().enumerate() {
        assert_eq!(p.record.first_move, 10 * i as u64);
        assert_eq!(p.record.number, i + 1);
        assert_eq!(
            p.record.policy,
            rep.learning.history.at(p.record.first_move).policy
        );
    }
    let last = rep.policies.last().unwrap();
    assert_eq!(last.record.policy, rep.learning.history.last().policy);
    assert_eq!(rep.findings.len(), 7);
    // The paper learner's history mode is untouched by the option's existence.
    let mut h = c.clone();
    h.evaluation.policies = EvaluatedPolicies::History;
    let rep_h = reproduce(&h, 2);
    assert_eq!(rep_h.policies.len(), rep_h.learning.history.records.len());
    // Checkpoint runs draw from their own streams: policy 1 is all-RAND in both modes, yet
    // its runs differ.
    assert!(
        rep.policies[0].record.policy.is_random() && rep_h.policies[0].record.policy.is_random()
    );
    assert_ne!(
        rep.policies[0].evaluation.runs,
        rep_h.policies[0].evaluation.runs
    );
}
