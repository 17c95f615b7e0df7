//! API behaviour: errors, labels, PyInform documentation examples, the lab's workload.

use entrobot_info as info;
use info::InfoError;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= (1e-9 * b.abs()).max(1e-12)
}

#[test]
fn typed_errors() {
    let empty: Vec<u8> = vec![];
    assert!(matches!(
        info::block_entropy(&empty, 1),
        Err(InfoError::EmptySeries)
    ));
    assert!(matches!(
        info::entropy_rate(&[0u8, 1, 0], 3),
        Err(InfoError::WindowTooLong {
            window: 4,
            longest: 3
        })
    ));
    assert!(matches!(
        info::excess_entropy(&[0u8, 1, 0], 2),
        Err(InfoError::WindowTooLong { .. })
    ));
    assert!(matches!(
        info::block_entropy(&[0u8, 1], 0),
        Err(InfoError::InvalidParameter { .. })
    ));
    assert!(matches!(
        info::mutual_information(&[0u8, 1], &[0u8, 1, 1]),
        Err(InfoError::MismatchedLengths { .. })
    ));
    assert!(matches!(
        info::Ensemble::with_alphabet(vec![&[0u8, 4][..]], 3),
        Err(InfoError::SymbolOutOfRange {
            symbol: 4,
            alphabet: 3
        })
    ));
    let runs: Vec<&[u8]> = vec![&[0, 1, 0], &[1, 1]];
    let other: Vec<&[u8]> = vec![&[0, 1, 0], &[1, 1, 0]];
    assert!(matches!(
        info::transfer_entropy(&runs, &other, 1),
        Err(InfoError::MismatchedLengths { .. })
    ));
    let no_runs: Vec<&[u8]> = vec![];
    assert!(matches!(
        info::block_entropy(&no_runs, 1),
        Err(InfoError::EmptySeries)
    ));
    assert!(info::mutual_information_significance(&[0u8, 1], &[0u8, 1], 0, 1).is_err());
    let j = info::JointCounts::from_counts(vec![1, 2]);
    assert!(j.marginal(&[1]).is_err());
    assert!(info::JointCounts::from_dense(vec![2, 2], vec![1, 2, 3]).is_err());
    // Errors print something useful.
    assert!(InfoError::EmptySeries.to_string().contains("empty"));
}

#[test]
fn symbol_map_first_seen_order() {
    let labels = ["left", "right", "left", "stop", "right"].map(String::from);
    let (map, syms) = info::SymbolMap::from_labels(labels.iter());
    assert_eq!(syms, vec![0, 1, 0, 2, 1]);
    assert_eq!(map.len(), 3);
    assert_eq!(map.label(2).unwrap(), "stop");
    assert_eq!(map.symbol(&"right".to_string()), Some(1));
    assert_eq!(map.decode_all(&syms).unwrap(), labels.to_vec());
    assert!(matches!(
        map.label(7),
        Err(InfoError::UnknownSymbol { symbol: 7, .. })
    ));
    assert_eq!(
        info::entropy_with(&syms, info::Estimator::PlugIn).unwrap(),
        info::block_entropy(&syms, 1).unwrap()
    );
}

/// Values from PyInform's documentation (transferentropy module docstring, libinform 1.0).
#[test]
fn pyinform_doc_transfer_entropy() {
    let xs = [0u8, 1, 1, 1, 1, 0, 0, 0, 0];
    let ys = [0u8, 0, 1, 1, 1, 1, 0, 0, 0];
    assert!(close(
        info::transfer_entropy(&xs, &ys, 2).unwrap(),
        0.6792696431662097
    ));
    assert_eq!(info::transfer_entropy(&ys, &xs, 2).unwrap(), 0.0);
    let local = info::local_transfer_entropy(&xs, &ys, 2).unwrap();
    let want = [
        1.0,
        0.0,
        0.5849625007211562,
        0.5849625007211562,
        1.5849625007211562,
        0.0,
        1.0,
    ];
    assert_eq!(local.len(), want.len());
    for (a, b) in local.iter().zip(want) {
        assert!((a - b).abs() < 1e-12, "{local:?}");
    }
    // Two initial conditions.
    let xs2: Vec<Vec<u8>> = vec![
        vec![1, 0, 0, 0, 0, 1, 1, 1, 1],
        vec![1, 1, 1, 1, 0, 0, 0, 1, 1],
    ];
    let ys2: Vec<Vec<u8>> = vec![
        vec![0, 0, 1, 1, 1, 1, 0, 0, 0],
        vec![1, 0, 0, 0, 0, 1, 1, 1, 0],
    ];
    assert!(close(
        info::transfer_entropy(&xs2, &ys2, 2).unwrap(),
        0.693536138896192
    ));
    // One background process.
    let ws = [0u8, 1, 1, 1, 1, 0, 1, 1, 1];
    assert!(close(
        info::conditional_transfer_entropy(&xs, &ys, &ws, 2).unwrap(),
        0.2857142857142857
    ));
    // Two background processes, combined into one joint symbol (same conditioning).
    let w1 = [1u8, 0, 1, 0, 1, 1, 1, 1, 1];
    let w2 = [1u8, 1, 0, 1, 0, 1, 1, 1, 1];
    let wj: Vec<u8> = w1.iter().zip(&w2).map(|(a, b)| a * 2 + b).collect();
    assert_eq!(
        info::conditional_transfer_entropy(&xs, &ys, &wj, 2).unwrap(),
        0.0
    );
    // Two initial conditions, two background processes. The unconditioned value matches; the
    // conditioned one (0.3396348215831049 in PyInform's docs) does not: libinform 1.0 mixes up the
    // runs of the background when there are several initial conditions — it even gives 0.3396 for
    // run 2 repeated twice, whose pooled value must equal the single-run value 0.2857 that it
    // reports itself. We follow the pooled definition, checked here on the repeated run.
    let xs3: Vec<Vec<u8>> = vec![
        vec![1, 1, 0, 1, 0, 1, 1, 0, 0],
        vec![0, 1, 0, 1, 1, 1, 0, 0, 1],
    ];
    let ys3: Vec<Vec<u8>> = vec![
        vec![1, 1, 1, 0, 1, 1, 1, 0, 0],
        vec![0, 0, 1, 0, 1, 1, 1, 0, 0],
    ];
    // PyInform's 3-D condition array is ws[process][run][t]; two processes as one joint symbol.
    let w_p1 = [[1u8, 1, 0, 1, 1, 0, 1, 0, 1], [1, 1, 1, 0, 1, 1, 1, 1, 0]];
    let w_p2 = [[1u8, 1, 1, 1, 0, 0, 0, 0, 1], [0, 0, 0, 1, 1, 1, 1, 0, 1]];
    let wj3: Vec<Vec<u8>> = (0..2)
        .map(|r| (0..9).map(|t| w_p1[r][t] * 2 + w_p2[r][t]).collect())
        .collect();
    assert!(close(
        info::transfer_entropy(&xs3, &ys3, 2).unwrap(),
        0.5364125003090668
    ));
    assert_eq!(
        info::conditional_transfer_entropy(&xs3[0], &ys3[0], &wj3[0], 2).unwrap(),
        0.0
    );
    assert!(close(
        info::conditional_transfer_entropy(&xs3[1], &ys3[1], &wj3[1], 2).unwrap(),
        0.2857142857142857
    ));
    let twice = |v: &Vec<u8>| vec![v.clone(), v.clone()];
    let pooled =
        info::conditional_transfer_entropy(&twice(&xs3[1]), &twice(&ys3[1]), &twice(&wj3[1]), 2)
            .unwrap();
    assert!(close(pooled, 0.2857142857142857));
}

#[test]
fn significance_detects_dependence() {
    let mut s = 7u64;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 33) as u8
    };
    let x: Vec<u8> = (0..400).map(|_| next() % 4).collect();
    let noise: Vec<u8> = (0..400).map(|_| next() % 4).collect();
    let mut y = vec![0u8; 400];
    for t in 1..400 {
        y[t] = if noise[t] == 0 {
            noise[t - 1]
        } else {
            x[t - 1]
        };
    }
    let te = info::transfer_entropy_significance(&x, &y, 1, 99, 5).unwrap();
    assert_eq!(te.p_value, 0.01);
    assert!(close(te.value, info::transfer_entropy(&x, &y, 1).unwrap()));
    assert!(te.surrogate_mean < te.value);
    let again = info::transfer_entropy_significance(&x, &y, 1, 99, 5).unwrap();
    assert_eq!(te, again);
    let indep = info::mutual_information_significance(&x, &noise, 99, 5).unwrap();
    assert!(indep.p_value > 0.01, "{indep:?}");
    let mi = info::mutual_information_significance(&y[1..], &x[..399], 49, 1).unwrap();
    assert_eq!(mi.p_value, 0.02);
    let ais = info::active_information_significance(&x, 1, 49, 3).unwrap();
    assert!(close(ais.value, info::active_information(&x, 1).unwrap()));
    assert!(ais.p_value > 0.02);
}

/// What the lab computes: a run of 200 states (alphabet 16) and actions (alphabet 5).
#[test]
fn lab_workload() {
    let states: Vec<u8> = (0..200u32).map(|t| ((t * 7 + t / 13) % 16) as u8).collect();
    let actions: Vec<u8> = states
        .iter()
        .enumerate()
        .map(|(t, s)| ((*s as usize + t / 50) % 5) as u8)
        .collect();
    let states_e = info::Ensemble::with_alphabet(vec![&states[..]], 16).unwrap();
    let actions_e = info::Ensemble::with_alphabet(vec![&actions[..]], 5).unwrap();
    let h_a_s = info::conditional_entropy(&actions_e, &states_e).unwrap();
    let i_sa = info::mutual_information(&states_e, &actions_e).unwrap();
    let h_a = info::block_entropy(&actions, 1).unwrap();
    assert!(close(h_a_s + i_sa, h_a));
    let hs = info::block_entropies(&states, 4).unwrap();
    assert_eq!(hs.len(), 4);
    let h1 = info::entropy_rate(&states, 1).unwrap();
    let e1 = info::excess_entropy(&states, 1).unwrap();
    assert!(close(e1, info::active_information(&states, 1).unwrap()));
    assert!(h1 >= 0.0 && e1 >= 0.0);
    // Counts route: the same values from a JointCounts.
    let j = info::JointCounts::of_series(&[&states, &actions]).unwrap();
    assert_eq!(j.radices(), &[16, 5]);
    assert!(close(j.conditional_entropy(&[1], &[0]).unwrap(), h_a_s));
    assert!(close(j.mutual_information(&[0], &[1]).unwrap(), i_sa));
    assert!(close(
        j.entropy_with(info::Estimator::PlugIn),
        info::joint_entropy(&states, &actions).unwrap()
    ));
    // u32 and usize series work the same.
    let s32: Vec<u32> = states.iter().map(|&v| v as u32).collect();
    let su: Vec<usize> = states.iter().map(|&v| v as usize).collect();
    assert_eq!(info::block_entropies(&s32, 4).unwrap(), hs);
    assert_eq!(info::block_entropies(&su, 4).unwrap(), hs);
    // Miller–Madow as the lab calls it.
    let counts = info::histogram(&actions).unwrap();
    assert!(info::miller_madow_entropy(&counts) > info::plugin_entropy(&counts));
}

#[test]
fn large_alphabet_sparse_path() {
    // 3000^3 joint states: beyond the dense limit, counted sparsely.
    let mut s = 3u64;
    let x: Vec<u32> = (0..5000)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) % 3000) as u32
        })
        .collect();
    let mut words = std::collections::HashMap::new();
    for w in x.windows(3) {
        *words.entry(w.to_vec()).or_insert(0u64) += 1;
    }
    let counts: Vec<u64> = words.values().copied().collect();
    let h3 = info::block_entropy(&x, 3).unwrap();
    assert!(close(h3, info::plugin_entropy(&counts)));
    let ais = info::active_information(&x, 2).unwrap();
    assert!(ais >= 0.0);
    assert!(close(info::block_entropies(&x, 3).unwrap()[2], h3));
    let mut big = info::JointCounts::zeros(vec![1 << 20, 1 << 20]).unwrap();
    big.add(5, 2).unwrap();
    big.add((1 << 40) - 1, 2).unwrap();
    assert!(close(big.entropy(), 1.0));
    assert!(big.add(1 << 40, 1).is_err());
    assert!(close(big.marginal(&[1]).unwrap().entropy(), 1.0));
    assert!(matches!(
        info::JointCounts::zeros(vec![u64::MAX, 2]),
        Err(InfoError::StateSpaceTooLarge)
    ));
}
