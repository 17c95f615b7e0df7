use entrobot_lab::{Measure, RewardBinning, RunCounts};
use proptest::prelude::*;

proptest! {
    #[test]
    fn run_entropies_lie_between_zero_and_log2_of_the_alphabet(
        moves in proptest::collection::vec((0usize..16, 0usize..5, 0.0f64..12.0), 1..300)
    ) {
        let mut c = RunCounts::default();
        let mut total = 0.0;
        for &(s, a, r) in &moves {
            c.push(s, a, r);
            total += r;
        }
        let m = c.measures();
        for (measure, k) in [
            (Measure::HState, 16usize),
            (Measure::HAction, 5),
            (Measure::HR0, RewardBinning::R0.bins()),
            (Measure::HR1, RewardBinning::R1.bins()),
            (Measure::HR2, RewardBinning::R2.bins()),
        ] {
            let h = m.get(measure);
            prop_assert!(h >= 0.0 && h <= (k as f64).log2() + 1e-12, "{:?} = {}", measure, h);
            prop_assert!(h <= (moves.len() as f64).log2() + 1e-12);
        }
        prop_assert_eq!(m.get(Measure::TotalReward), total);
    }

    #[test]
    fn coarser_binnings_never_have_more_entropy(rs in proptest::collection::vec(0.0f64..12.0, 1..300)) {
        // R0 merges R1's bins and R1 merges R2's: entropy can only drop.
        let mut c = RunCounts::default();
        for &r in &rs {
            c.push(0, 0, r);
        }
        let m = c.measures();
        prop_assert!(m.get(Measure::HR0) <= m.get(Measure::HR1) + 1e-12);
        prop_assert!(m.get(Measure::HR1) <= m.get(Measure::HR2) + 1e-12);
    }
}
