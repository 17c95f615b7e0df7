//! Estimators on known distributions, NSB against a high-precision reference, bootstrap.

use entrobot_info as info;
use info::Estimator;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

fn true_entropy(p: &[f64]) -> f64 {
    -p.iter()
        .filter(|&&q| q > 0.0)
        .map(|&q| q * q.log2())
        .sum::<f64>()
}

fn sample_counts(p: &[f64], n: usize, rng: &mut Xoshiro256PlusPlus) -> Vec<u64> {
    let mut cum = Vec::new();
    let mut a = 0.0;
    for &q in p {
        a += q;
        cum.push(a);
    }
    let mut c = vec![0u64; p.len()];
    for _ in 0..n {
        let u: f64 = rng.random::<f64>() * a;
        let i = cum.partition_point(|&x| x <= u).min(p.len() - 1);
        c[i] += 1;
    }
    c
}

/// Mean and standard error of the mean of an estimator's bias over `reps` replicates.
fn bias(e: Estimator, p: &[f64], n: usize, reps: usize, seed: u64) -> (f64, f64) {
    let h = true_entropy(p);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let v: Vec<f64> = (0..reps)
        .map(|_| e.estimate(&sample_counts(p, n, &mut rng)) - h)
        .collect();
    let m = v.iter().sum::<f64>() / reps as f64;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (reps as f64 - 1.0);
    (m, (var / reps as f64).sqrt())
}

#[test]
fn bias_corrections_beat_plugin_at_n200() {
    // Zipf-like over 30 values, and uniform over 20: clearly undersampled at n = 200.
    let zipf: Vec<f64> = (1..=30).map(|i| 1.0 / i as f64).collect();
    let z: f64 = zipf.iter().sum();
    let zipf: Vec<f64> = zipf.iter().map(|v| v / z).collect();
    let uniform = vec![1.0 / 64.0; 64];
    for (name, p) in [("zipf30", &zipf), ("uniform64", &uniform)] {
        let reps = 600;
        // Same seed: the same samples for every estimator (paired comparison).
        let (b_pi, se_pi) = bias(Estimator::PlugIn, p, 200, reps, 11);
        assert!(b_pi < 0.0, "plug-in is biased downwards");
        for e in [
            Estimator::MillerMadow,
            Estimator::ChaoShen,
            Estimator::Jackknife,
            Estimator::Grassberger,
        ] {
            let (b, se) = bias(e, p, 200, reps, 11);
            // |bias| must be smaller than plug-in's by more than 3 combined standard errors.
            let tol = 3.0 * (se * se + se_pi * se_pi).sqrt();
            assert!(
                b.abs() + tol < b_pi.abs(),
                "{name} {e:?}: bias {b:.4} ± {se:.4} vs plug-in {b_pi:.4} ± {se_pi:.4}"
            );
        }
    }
}

#[test]
fn nsb_matches_high_precision_reference() {
    // Same definition evaluated with SciPy `quad` (epsrel 1e-13) over ln β; ndd 1.10.6 agrees to
    // 3e-8 on the last two and to 2.3e-5 on the binary ones (its quadrature is coarser).
    let cases: [(&[u64], f64); 6] = [
        (&[5, 4], 0.942_024_236_089_042_7),
        (&[5, 5], 0.951_390_688_524_119_1),
        (&[6, 6], 0.958_061_829_748_903),
        (&[4, 4, 4], 1.519_794_232_475_699_2),
        (&[0, 0, 0, 6], 0.249_926_092_690_467_95),
        (&[20107, 19935, 20007, 19916, 20035], 2.321_908_918_114_445),
    ];
    for (c, want) in cases {
        let got = info::nsb_entropy(c);
        assert!((got - want).abs() < 1e-8 * want, "{c:?}: {got} vs {want}");
    }
    assert!(info::nsb_entropy_with_alphabet(&[1, 1, 1], 2).is_err());
}

#[test]
fn estimators_on_simple_counts() {
    // Uniform over 4 with many samples: every estimator close to 2 bits.
    let c = [2500u64, 2500, 2500, 2500];
    for e in Estimator::ALL {
        let h = e.estimate(&c);
        assert!((h - 2.0).abs() < 2e-3, "{e:?} {h}");
    }
    assert!(
        (info::plugin_entropy_base(&c, std::f64::consts::E).unwrap() - 4f64.ln()).abs() < 1e-12
    );
    assert!((info::plugin_entropy_base(&c, 4.0).unwrap() - 1.0).abs() < 1e-12);
    assert!(info::plugin_entropy_base(&c, 1.0).is_err());
    // Jackknife on two equal bins by hand: n·H − (n−1)/n Σ H(−j).
    let jk = info::jackknife_entropy(&[1, 1]);
    assert!((jk - 2.0).abs() < 1e-12, "{jk}");
}

#[test]
fn bootstrap_is_seeded_and_covers() {
    let c = [40u64, 30, 20, 10];
    let a = info::bootstrap_ci(&c, Estimator::ChaoShen, 300, 0.95, 42).unwrap();
    let b = info::bootstrap_ci(&c, Estimator::ChaoShen, 300, 0.95, 42).unwrap();
    let d = info::bootstrap_ci(&c, Estimator::ChaoShen, 300, 0.95, 43).unwrap();
    assert_eq!(a, b);
    assert_ne!(a.lower, d.lower);
    assert!(a.lower < a.estimate && a.estimate < a.upper);
    assert!(a.std_error > 0.0 && a.std_error < 0.2);
    assert!(info::bootstrap_ci(&[0, 0], Estimator::PlugIn, 10, 0.9, 1).is_err());
    assert!(info::bootstrap_ci(&c, Estimator::PlugIn, 1, 0.9, 1).is_err());
    assert!(info::bootstrap_ci(&c, Estimator::PlugIn, 10, 1.5, 1).is_err());
}
