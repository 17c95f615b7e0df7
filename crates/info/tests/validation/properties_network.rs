//! proptest invariants of the measures over several variables.

use entrobot_info as info;
use proptest::prelude::*;

const EPS: f64 = 1e-9;

/// `m` aligned series of length `n` over `0..b`.
fn aligned(m: usize, max_b: u32, max_len: usize) -> impl Strategy<Value = Vec<Vec<u32>>> {
    (2..=max_b, 2..max_len)
        .prop_flat_map(move |(b, n)| prop::collection::vec(prop::collection::vec(0..b, n), m))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn pid_atoms_sum_to_the_mutual_information(v in aligned(3, 3, 40), two in any::<bool>()) {
        let (stimulus, sources) = (&v[0], &v[1..]);
        let sources: Vec<&Vec<u32>> = if two { sources.iter().collect() } else { sources[..1].iter().collect() };
        let lattice = info::pid(stimulus, &sources).unwrap();
        let total: f64 = lattice.nodes.iter().map(|n| n.pi).sum();
        let joint = info::black_box(&sources, None, None).unwrap();
        let mi = info::mutual_information(stimulus, &joint.runs[0]).unwrap();
        prop_assert!((total - mi).abs() < EPS, "{} vs {}", total, mi);
        prop_assert!((lattice.top().imin - mi).abs() < EPS);
        // I_min is monotone along the lattice; Williams–Beer atoms of two sources are non-negative.
        for n in &lattice.nodes {
            for &b in &n.below {
                prop_assert!(lattice.nodes[b].imin <= n.imin + EPS);
            }
            if sources.len() <= 2 {
                prop_assert!(n.pi >= -EPS, "{:?}", n);
            }
        }
        // Each source's own node carries its mutual information with the stimulus.
        for (i, s) in sources.iter().enumerate() {
            let node = lattice.node(&[&[i]]).unwrap();
            prop_assert!((node.imin - info::mutual_information(stimulus, *s).unwrap()).abs() < EPS);
        }
    }

    #[test]
    fn black_box_of_one_part_is_the_identity(v in aligned(3, 4, 30)) {
        let refs: Vec<&Vec<u32>> = v.iter().collect();
        let finest: Vec<usize> = (0..v.len()).collect();
        let parts = info::black_box_parts(&refs, &finest).unwrap();
        for (p, x) in parts.iter().zip(&v) {
            let want: Vec<u64> = x.iter().map(|&s| u64::from(s)).collect();
            prop_assert_eq!(&p.runs[0], &want);
        }
        let one = info::black_box(&refs[..1], None, None).unwrap();
        let want: Vec<u64> = v[0].iter().map(|&s| u64::from(s)).collect();
        prop_assert_eq!(&one.runs[0], &want);
        // One part holding everything is the black box of all the variables.
        let whole = info::black_box_parts(&refs, &[0, 0, 0]).unwrap();
        prop_assert_eq!(&whole[0], &info::black_box(&refs, None, None).unwrap());
    }

    #[test]
    fn black_box_histories_carry_block_entropy(v in aligned(1, 3, 40), k in 1usize..4) {
        let x = &v[0];
        prop_assume!(x.len() >= k);
        let boxed = info::black_box(&[x], Some(&[k]), None).unwrap();
        let h = info::block_entropy(&boxed.runs[0], 1).unwrap();
        prop_assert!((h - info::block_entropy(x, k).unwrap()).abs() < EPS);
    }

    #[test]
    fn integration_evidence_brackets_every_partitioning(v in aligned(3, 3, 30)) {
        let refs: Vec<&Vec<u32>> = v.iter().collect();
        let ev = info::integration_evidence(&refs).unwrap();
        for parts in info::partitions(3).skip(1) {
            let e = info::integration_evidence_part(&refs, Some(&parts)).unwrap();
            for ((lo, hi), v) in ev.min.iter().zip(&ev.max).zip(&e) {
                prop_assert!(*lo <= v + EPS && *v <= hi + EPS);
            }
        }
        // The mean of the finest evidence is Σ H(X_i) − H(X_1, X_2, X_3).
        let sum_h: f64 = v.iter().map(|x| info::block_entropy(x, 1).unwrap()).sum();
        let joint = info::black_box(&refs, None, None).unwrap();
        let h_joint = info::block_entropy(&joint.runs[0], 1).unwrap();
        prop_assert!((info::integration(&refs).unwrap() - (sum_h - h_joint)).abs() < EPS);
    }

    #[test]
    fn evidence_of_two_variables_is_their_local_mutual_information(v in aligned(2, 4, 40)) {
        let refs: Vec<&Vec<u32>> = v.iter().collect();
        let e = info::integration_evidence_part(&refs, None).unwrap();
        let local = info::local_mutual_information(&v[0], &v[1]).unwrap();
        prop_assert_eq!(e.len(), local.len());
        for (a, b) in e.iter().zip(&local) {
            prop_assert!((a - b).abs() < EPS);
        }
        // With two variables there is one partitioning into two parts.
        let ev = info::integration_evidence(&refs).unwrap();
        prop_assert_eq!(&ev.min, &ev.max);
    }

    #[test]
    fn information_flow_is_a_conditional_mutual_information(v in aligned(3, 3, 40)) {
        let (a, b, s) = (&v[0], &v[1], &v[2]);
        let f = info::information_flow(&[a], &[b], &[]).unwrap();
        prop_assert!((f - info::mutual_information(a, b).unwrap()).abs() < EPS);
        let fs = info::information_flow(&[a], &[b], &[s]).unwrap();
        prop_assert!((fs - info::conditional_mutual_information(a, b, s).unwrap()).abs() < EPS);
        prop_assert!((fs - info::information_flow(&[b], &[a], &[s]).unwrap()).abs() < EPS);
    }

    #[test]
    fn separable_information_is_its_parts(v in aligned(3, 3, 40), k in 1usize..3) {
        let (t, sources) = (&v[0], [&v[1], &v[2]]);
        prop_assume!(t.len() > k);
        let want = info::active_information(t, k).unwrap()
            + info::transfer_entropy(sources[0], t, k).unwrap()
            + info::transfer_entropy(sources[1], t, k).unwrap();
        prop_assert!((info::separable_information(&sources, t, k).unwrap() - want).abs() < EPS);
        let local = info::local_separable_information(&sources, t, k).unwrap();
        let mean = local.iter().sum::<f64>() / local.len() as f64;
        prop_assert!((mean - want).abs() < EPS);
    }

    /// The effective information of a series' own transition matrix under its empirical state
    /// distribution is the mutual information of consecutive symbols (active information, k = 1).
    #[test]
    fn effective_information_of_the_empirical_tpm_is_active_information(v in aligned(1, 4, 60)) {
        let x = &v[0];
        let tpm = info::transition_matrix(x).unwrap();
        prop_assume!(tpm.iter().all(|r| r.iter().sum::<f64>() > 0.5));
        let mut p = vec![0.0; tpm.len()];
        for &s in &x[..x.len() - 1] {
            p[s as usize] += 1.0 / (x.len() - 1) as f64;
        }
        let ei = info::effective_information(&tpm, Some(&p)).unwrap();
        prop_assert!((ei - info::active_information(x, 1).unwrap()).abs() < 1e-9);
        let uniform = info::effective_information(&tpm, None).unwrap();
        prop_assert!(uniform >= 0.0 && uniform <= (tpm.len() as f64).log2() + EPS);
    }
}
