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
