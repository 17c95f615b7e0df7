//! proptest properties of the plug-in measures.

use entrobot_info as info;
use proptest::prelude::*;

const EPS: f64 = 1e-10;

fn series(max_b: u8, max_len: usize) -> impl Strategy<Value = (u8, Vec<u8>)> {
    (2..=max_b).prop_flat_map(move |b| (Just(b), prop::collection::vec(0..b, 1..max_len)))
}

fn pair(max_b: u8, max_len: usize) -> impl Strategy<Value = (Vec<u8>, Vec<u8>)> {
    (1..max_len, 2..=max_b).prop_flat_map(|(n, b)| {
        (
            prop::collection::vec(0..b, n),
            prop::collection::vec(0..b, n),
        )
    })
}

/// Block entropy over the `n` circular (wrap-around) windows of length `l`.
fn circular_block_entropy(x: &[u8], l: usize) -> f64 {
    let mut ext = x.to_vec();
    for i in 0..l - 1 {
        ext.push(x[i % x.len()]);
    }
    info::block_entropy(&ext, l).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn entropy_bounds((b, x) in series(9, 300)) {
        let h = info::block_entropy(&x, 1).unwrap();
        prop_assert!(h >= 0.0);
        prop_assert!(h <= (b as f64).log2() + EPS);
        for e in info::Estimator::ALL {
            let v = info::entropy_with(&x, e).unwrap();
            prop_assert!(v >= 0.0 && v.is_finite(), "{:?} {}", e, v);
        }
    }

    #[test]
    fn subadditivity_and_mi_symmetry((x, y) in pair(6, 300)) {
        let hx = info::block_entropy(&x, 1).unwrap();
        let hy = info::block_entropy(&y, 1).unwrap();
        let hxy = info::joint_entropy(&x, &y).unwrap();
        prop_assert!(hxy <= hx + hy + EPS);
        prop_assert!(hxy + EPS >= hx.max(hy));
        let ixy = info::mutual_information(&x, &y).unwrap();
        let iyx = info::mutual_information(&y, &x).unwrap();
        prop_assert!((ixy - iyx).abs() < EPS);
        prop_assert!(ixy >= 0.0);
        prop_assert!((ixy - (hx + hy - hxy)).abs() < EPS);
        let hx_y = info::conditional_entropy(&x, &y).unwrap();
        prop_assert!((hx_y - (hxy - hy)).abs() < EPS && hx_y >= 0.0);
        let local = info::local_mutual_information(&x, &y).unwrap();
        let mean = local.iter().sum::<f64>() / local.len() as f64;
        prop_assert!((mean - ixy).abs() < 1e-9);
    }

    #[test]
    fn relabelling_changes_nothing((b, x) in series(6, 200), seed in any::<u64>()) {
        // A permutation of the alphabet derived from the seed.
        let mut perm: Vec<u8> = (0..b).collect();
        let mut s = seed;
        for i in (1..perm.len()).rev() {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            perm.swap(i, (s >> 33) as usize % (i + 1));
        }
        let y: Vec<u8> = x.iter().map(|&v| perm[v as usize]).collect();
        for l in 1..=3.min(x.len()) {
            prop_assert!((info::block_entropy(&x, l).unwrap() - info::block_entropy(&y, l).unwrap()).abs() < EPS);
        }
        if x.len() > 2 {
            prop_assert!((info::active_information(&x, 2).unwrap() - info::active_information(&y, 2).unwrap()).abs() < EPS);
            prop_assert!((info::entropy_rate(&x, 2).unwrap() - info::entropy_rate(&y, 2).unwrap()).abs() < EPS);
            prop_assert!((info::transfer_entropy(&x, &y, 1).unwrap() - info::transfer_entropy(&y, &x, 1).unwrap()).abs() < EPS);
        }
        // Declared alphabet: estimators that use K (NSB, shrinkage) see the same K.
        let xe = info::Ensemble::with_alphabet(vec![&x[..]], b as u64).unwrap();
        let ye = info::Ensemble::with_alphabet(vec![&y[..]], b as u64).unwrap();
        for e in info::Estimator::ALL {
            prop_assert!((info::entropy_with(&xe, e).unwrap() - info::entropy_with(&ye, e).unwrap()).abs() < 1e-9, "{:?}", e);
        }
    }

    #[test]
    fn streaming_equals_batch((_b, x) in series(4, 200)) {
        let mut acc = info::BlockAccumulator::new(4, 4).unwrap();
        acc.extend(&x).unwrap();
        let xe = info::Ensemble::with_alphabet(vec![&x[..]], 4).unwrap();
        for l in 1..=4.min(x.len()) {
            prop_assert_eq!(acc.block_counts(l).unwrap().nonzero(), info::block_counts(&xe, l).unwrap().nonzero());
            prop_assert!((acc.block_entropy(l).unwrap() - info::block_entropy(&x, l).unwrap()).abs() < EPS);
        }
        let upto = info::block_entropies(&x, 4.min(x.len())).unwrap();
        for (l, h) in upto.iter().enumerate() {
            prop_assert!((h - info::block_entropy(&x, l + 1).unwrap()).abs() < EPS);
        }
        if x.len() >= 4 {
            prop_assert!((acc.active_information(3).unwrap() - info::active_information(&x, 3).unwrap()).abs() < EPS);
            prop_assert!((acc.entropy_rate(1).unwrap() - info::entropy_rate(&x, 1).unwrap()).abs() < EPS);
            prop_assert!((acc.excess_entropy(2).unwrap() - info::excess_entropy(&x, 2).unwrap()).abs() < EPS);
        }
    }

    #[test]
    fn merge_of_chunks_equals_whole((_b, x) in series(3, 150), cuts in prop::collection::vec(0usize..150, 0..6)) {
        let k = 4;
        let mut whole = info::BlockAccumulator::new(3, k).unwrap();
        whole.extend(&x).unwrap();
        let mut cuts: Vec<usize> = cuts.into_iter().map(|c| c % (x.len() + 1)).collect();
        cuts.push(0);
        cuts.push(x.len());
        cuts.sort_unstable();
        // Left fold.
        let mut merged = info::BlockAccumulator::new(3, k).unwrap();
        let mut parts = Vec::new();
        for w in cuts.windows(2) {
            let mut part = info::BlockAccumulator::new(3, k).unwrap();
            part.extend(&x[w[0]..w[1]]).unwrap();
            merged.append(&part).unwrap();
            parts.push(part);
        }
        // Right fold (associativity).
        let mut right = info::BlockAccumulator::new(3, k).unwrap();
        for p in parts.iter().rev() {
            let mut q = p.clone();
            q.append(&right).unwrap();
            right = q;
        }
        for l in 1..=k.min(x.len()) {
            let want = whole.block_counts(l).unwrap();
            prop_assert_eq!(merged.block_counts(l).unwrap(), want.clone());
            prop_assert_eq!(right.block_counts(l).unwrap(), want);
        }
        prop_assert_eq!(merged.len(), x.len() as u64);
        // Ensemble semantics: merge_runs equals the pooled batch over the chunks as runs.
        let mut ens = info::BlockAccumulator::new(3, k).unwrap();
        let runs: Vec<&[u8]> = cuts.windows(2).map(|w| &x[w[0]..w[1]]).collect();
        for p in &parts {
            ens.merge_runs(p).unwrap();
        }
        let longest = runs.iter().map(|r| r.len()).max().unwrap();
        let runs_e = info::Ensemble::with_alphabet(runs, 3).unwrap();
        for l in 1..=k.min(longest) {
            prop_assert_eq!(ens.block_counts(l).unwrap().nonzero(), info::block_counts(&runs_e, l).unwrap().nonzero());
        }
    }

    #[test]
    fn circular_block_entropy_monotone_concave((_b, x) in series(4, 120)) {
        let max_l = 6.min(x.len());
        let h: Vec<f64> = std::iter::once(0.0).chain((1..=max_l).map(|l| circular_block_entropy(&x, l))).collect();
        for l in 1..=max_l {
            prop_assert!(h[l] + EPS >= h[l - 1], "H({}) = {} < H({}) = {}", l, h[l], l - 1, h[l - 1]);
            if l >= 2 {
                prop_assert!(h[l] - h[l - 1] <= h[l - 1] - h[l - 2] + EPS, "rate not non-increasing at {}", l);
            }
        }
    }

    #[test]
    fn cmi_and_te_nonnegative((x, y) in pair(4, 200)) {
        prop_assume!(x.len() > 2);
        let te = info::transfer_entropy(&x, &y, 2).unwrap();
        prop_assert!(te >= 0.0);
        let local = info::local_transfer_entropy(&x, &y, 2).unwrap();
        prop_assert_eq!(local.len(), x.len() - 2);
        prop_assert!((local.iter().sum::<f64>() / local.len() as f64 - te).abs() < 1e-9);
        let z: Vec<u8> = x.iter().zip(&y).map(|(a, b)| (a + b) % 3).collect();
        prop_assert!(info::conditional_mutual_information(&x, &y, &z).unwrap() >= 0.0);
        let ais = info::active_information(&x, 2).unwrap();
        let la = info::local_active_information(&x, 2).unwrap();
        prop_assert!((la.iter().sum::<f64>() / la.len() as f64 - ais).abs() < 1e-9);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A hashed table once summed in hash order (a different last bit from run to run); both
    /// representations now sum in code order.
    #[test]
    fn sparse_and_dense_tables_agree_bit_for_bit(counts in prop::collection::vec(0u64..50, 2..300)) {
        let dense = info::JointCounts::from_dense(vec![counts.len() as u64], counts.clone()).unwrap();
        // The same counts, in the same code order, in a space too large for a dense table.
        let mut sparse = info::JointCounts::zeros(vec![1 << 40]).unwrap();
        for (i, &c) in counts.iter().enumerate().filter(|(_, c)| **c > 0) {
            sparse.add(i as u64 * 1_000_003 + 7, c).unwrap();
        }
        prop_assert!(sparse.dense().is_none() && dense.dense().is_some());
        prop_assert_eq!(dense.entropy().to_bits(), sparse.entropy().to_bits());
        for e in info::Estimator::ALL {
            // Shrinkage and NSB depend on the size of the space, which differs here.
            if !matches!(e, info::Estimator::Shrinkage | info::Estimator::Nsb) {
                prop_assert_eq!(dense.entropy_with(e).to_bits(), sparse.entropy_with(e).to_bits(), "{:?}", e);
            }
        }
    }
}

/// Dense counts of the `l`-blocks of `x` (alphabet `b`), counted here without the crate's kernel.
fn dense_block_counts(x: &[u8], b: u64, l: usize) -> info::JointCounts {
    let space = b.pow(l as u32);
    let mut counts = vec![0u64; space as usize];
    for w in x.windows(l) {
        counts[w.iter().fold(0u64, |c, &s| c * b + s as u64) as usize] += 1;
    }
    info::JointCounts::from_dense(vec![space], counts).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Short series in large block spaces take the sorted path (no table sized alphabet^L); its
    /// values are those of a dense table, bit for bit (same terms, same order, no −0.0).
    #[test]
    fn sorted_path_equals_dense_tables_bit_for_bit(
        (_b, x) in (5u8..=16).prop_flat_map(|b| (Just(b), prop::collection::vec(0..b, 4..120)))
    ) {
        let b = info::infer_alphabet(&x).unwrap();
        let max_len = 6.min(x.len());
        let got = info::block_entropies(&x, max_len).unwrap();
        for l in 1..=max_len {
            let dense = dense_block_counts(&x, b, l);
            prop_assert!(dense.dense().is_some());
            let want = dense.entropy();
            prop_assert_eq!(got[l - 1].to_bits(), want.to_bits(), "L = {}", l);
            prop_assert_eq!(info::block_entropy(&x, l).unwrap().to_bits(), want.to_bits());
        }
        // A histogram of a short series over a large space is not stored densely.
        let counts = info::block_counts(&x, max_len).unwrap();
        if b.pow(max_len as u32) > 1 << 12 {
            prop_assert!(counts.dense().is_none());
        }
        let constant = vec![x[0]; x.len()];
        for h in info::block_entropies(&constant, max_len).unwrap() {
            prop_assert!(h == 0.0 && h.is_sign_positive());
        }
    }
}
