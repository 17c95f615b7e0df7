//! Streaming accumulator: fixed memory, errors.

use entrobot_info as info;

#[test]
fn memory_is_independent_of_length() {
    let mut small = info::BlockAccumulator::new(5, 6).unwrap();
    let mut big = info::BlockAccumulator::new(5, 6).unwrap();
    let before = big.memory_bytes();
    small.extend(&[1u8, 2, 3, 4, 0, 1, 2, 3, 4, 0]).unwrap();
    let mut s = 1u64;
    for _ in 0..1_000_000 {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1);
        big.push(((s >> 33) % 5) as u8).unwrap();
        if s.is_multiple_of(1000) {
            big.end_run();
        }
    }
    assert_eq!(big.len(), 1_000_000);
    assert_eq!(small.memory_bytes(), big.memory_bytes());
    assert_eq!(before, big.memory_bytes());
    // 8 bytes × (5 + 25 + … + 5^6) plus a small constant.
    let counters: usize = (1..=6).map(|l| 5usize.pow(l)).sum();
    assert!(big.memory_bytes() >= 8 * counters && big.memory_bytes() < 8 * counters + 1024);
}

#[test]
fn errors_not_panics() {
    assert!(info::BlockAccumulator::new(0, 2).is_err());
    assert!(info::BlockAccumulator::new(2, 0).is_err());
    assert!(matches!(
        info::BlockAccumulator::new(1000, 5),
        Err(info::InfoError::StateSpaceTooLarge)
    ));
    let mut a = info::BlockAccumulator::new(3, 3).unwrap();
    assert!(matches!(
        a.block_entropy(1),
        Err(info::InfoError::EmptySeries)
    ));
    assert!(matches!(
        a.push(3u8),
        Err(info::InfoError::SymbolOutOfRange {
            symbol: 3,
            alphabet: 3
        })
    ));
    a.extend(&[0u8, 1]).unwrap();
    assert!(matches!(
        a.block_entropy(3),
        Err(info::InfoError::WindowTooLong { .. })
    ));
    assert!(a.block_entropy(4).is_err());
    assert!(a.excess_entropy(2).is_err());
    assert!(a.entropy_rate(0).is_err());
    let b = info::BlockAccumulator::new(4, 3).unwrap();
    assert!(a.append(&b).is_err());
    assert!(a.merge_runs(&b).is_err());
}

#[test]
fn end_run_separates_windows() {
    let mut a = info::BlockAccumulator::new(2, 2).unwrap();
    a.extend(&[0u8, 0, 0]).unwrap();
    a.end_run();
    a.extend(&[1u8, 1, 1]).unwrap();
    assert_eq!(a.runs(), 2);
    let c = a.block_counts(2).unwrap();
    assert_eq!(c.count(0b00), 2);
    assert_eq!(c.count(0b11), 2);
    assert_eq!(c.count(0b01), 0);
    assert_eq!(a.block_entropy(2).unwrap(), 1.0);
}

/// Long inputs exercise the spills of the narrow counters of the fast kernel: compare with the
/// accumulator and the local-value code paths, which count independently.
#[test]
fn long_series_kernel_matches_independent_paths() {
    let (x, y) = crate::common::series_1e5();
    let x4: Vec<u8> = x.iter().chain(&y).chain(&x).chain(&y).copied().collect();
    let y4: Vec<u8> = x4.iter().rev().copied().collect();
    let mut acc = info::BlockAccumulator::new(5, 4).unwrap();
    acc.extend(&x4).unwrap();
    for l in 1..=4 {
        assert_eq!(
            acc.block_counts(l).unwrap().nonzero(),
            info::block_counts(&x4, l).unwrap().nonzero(),
            "L={l}"
        );
    }
    let close = |a: f64, b: f64| (a - b).abs() < 1e-9 * b.abs().max(1e-3);
    assert!(close(
        acc.active_information(3).unwrap(),
        info::active_information(&x4, 3).unwrap()
    ));
    let lmi = info::local_mutual_information(&x4, &y4).unwrap();
    assert!(close(
        lmi.iter().sum::<f64>() / lmi.len() as f64,
        info::mutual_information(&x4, &y4).unwrap()
    ));
    let lte = info::local_transfer_entropy(&x4, &y4, 1).unwrap();
    assert!(close(
        lte.iter().sum::<f64>() / lte.len() as f64,
        info::transfer_entropy(&x4, &y4, 1).unwrap()
    ));
}
