use entrobot_lab::experiment::evaluate_policies;
use entrobot_lab::{Estimate, ExperimentConfig, Measure};
use entrobot_sim::Policy;

fn config(runs: u64) -> ExperimentConfig {
    let mut c = ExperimentConfig::default();
    c.evaluation.runs = runs;
    c
}

/// `a − b` in standard errors of the difference.
fn z(a: &Estimate, b: &Estimate) -> f64 {
    (a.mean - b.mean) / a.se().hypot(b.se())
}

#[test]
fn about_face_in_fr_beats_left_in_fr() {
    // SPEC C6's mechanism: A in FR keeps the back-and-forth pattern with long runs.
    let with_a = Policy::parse_robot("0=F,1=R,2=A,3=A,4=F,8=F,12=F").unwrap();
    let with_l = Policy::parse_robot("0=F,1=R,2=L,3=A,4=F,8=F,12=F").unwrap();
    let c = config(3000);
    let ev = evaluate_policies(&c, 0, &[(1, &with_a), (2, &with_l)]);
    let (a, l) = (&ev[0], &ev[1]);
    let tr = z(
        &a.estimate(Measure::TotalReward),
        &l.estimate(Measure::TotalReward),
    );
    let hs = z(&l.estimate(Measure::HState), &a.estimate(Measure::HState));
    let ha = z(&l.estimate(Measure::HAction), &a.estimate(Measure::HAction));
    assert!(tr > 4.0, "total reward: A − L is only {tr:.2} SE");
    assert!(hs > 4.0, "state entropy: L − A is only {hs:.2} SE");
    assert!(ha > 4.0, "action entropy: L − A is only {ha:.2} SE");
}

#[test]
fn random_policy_action_entropy_is_log2_5_less_the_plugin_bias() {
    let c = config(4000);
    let ev = evaluate_policies(&c, 0, &[(1, &Policy::random(16))]);
    let e = ev[0].estimate(Measure::HAction);
    // Plug-in bias at n = 200 with K = 5: −(K − 1) / (2 n ln 2), to first order; the next
    // order is below 1e-4 bits.
    let n = c.evaluation.moves as f64;
    let expected = 5f64.log2() - 4.0 / (2.0 * n * std::f64::consts::LN_2);
    let tol = 4.0 * e.se() + 2e-4;
    assert!(
        (e.mean - expected).abs() < tol,
        "mean H(A) {} vs expected {expected} (tolerance {tol})",
        e.mean
    );
    // And it is clearly below log2 5: the bias is real.
    assert!(e.mean < 5f64.log2() - 10.0 * e.se());
}

#[test]
fn confidence_intervals_cover_at_the_nominal_rate() {
    // 200 independent batches of 30 runs of the random policy's total reward: the 95%
    // interval of each batch covers the grand mean about 95% of the time.
    let c = config(6000);
    let ev = evaluate_policies(&c, 0, &[(1, &Policy::random(16))]);
    let values: Vec<f64> = ev[0]
        .runs
        .iter()
        .map(|r| r.get(Measure::TotalReward))
        .collect();
    let grand = Estimate::of(values.iter().copied()).mean;
    let covered = values
        .chunks(30)
        .filter(|b| {
            let e = Estimate::of(b.iter().copied());
            (e.mean - grand).abs() <= e.half_width().unwrap()
        })
        .count();
    // Binomial(200, ~0.94) (t-quantile effect at n = 30): mean ≈ 188, sd ≈ 3.4.
    assert!(
        (175..=199).contains(&covered),
        "{covered} of 200 intervals cover"
    );
}
