//! The measures of one run (model §7): plug-in entropy of state, action and binned reward, the
//! total reward, and the uniform-state predictions. The reward binning rules live here and
//! nowhere else.

use entrobot_info::plugin_entropy;
use entrobot_info::short_entropy::ShortEntropy;
use entrobot_sim::lanes::RunTally;
use entrobot_sim::{Action, Policy, SensorState};

use crate::stats::{Estimate, welford_estimate, welford_step};

/// A binning of the continuous reward.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RewardBinning {
    /// 2 bins: `0` · `> 0`.
    R0,
    /// 3 bins: `0` · `(0, 2]` · `> 2`.
    R1,
    /// 11 bins: `0` · `(0,1]` · `(1,2]` · … · `(8,9]` · `> 9` (the last bin is open, since
    /// overshoot can make a reward exceed 10).
    R2,
}

impl RewardBinning {
    /// The number of bins.
    pub const fn bins(self) -> usize {
        match self {
            RewardBinning::R0 => 2,
            RewardBinning::R1 => 3,
            RewardBinning::R2 => 11,
        }
    }

    /// The bin of reward `r` (rewards are never negative).
    #[inline]
    pub fn bin(self, r: f64) -> usize {
        self.coarsen(Self::finest_bin(r))
    }

    /// The R2 bin of `r`: `⌈r⌉` for `0 ≤ r ≤ 9`, 10 above. R2 is the finest binning; R0 and
    /// R1 are coarsenings of it ([`RewardBinning::coarsen`]), so counting R2 bins is enough
    /// to know every binning's counts.
    #[inline(always)]
    pub(crate) fn finest_bin(r: f64) -> usize {
        // ⌈r⌉ without a libm call or a float-to-integer conversion, so that a loop over the
        // lanes of the evaluation kernel vectorises: adding 2^52 rounds `r` (here at most 9)
        // to the nearest integer `n`, kept in the low bits of the sum; `⌈r⌉` is `n`, or
        // `n + 1` where `n < r`. Every input gets the truncating ceiling's bin (a test
        // compares them).
        const TWO_52: f64 = 4_503_599_627_370_496.0;
        let m = r + TWO_52;
        let n = m - TWO_52;
        let ceil = (m.to_bits() & 15) as usize + (n < r) as usize;
        if r <= 0.0 {
            0
        } else if r > 9.0 {
            10
        } else {
            ceil
        }
    }

    /// This binning's bin of a reward whose R2 bin is `r2_bin`: R0 splits `0` from `> 0`
    /// (R2 bins 1–10), R1 splits `(0, 2]` (R2 bins 1–2) from `> 2` (R2 bins 3–10).
    #[inline]
    pub fn coarsen(self, r2_bin: usize) -> usize {
        match self {
            RewardBinning::R0 => (r2_bin > 0) as usize,
            RewardBinning::R1 => (r2_bin > 0) as usize + (r2_bin > 2) as usize,
            RewardBinning::R2 => r2_bin,
        }
    }
}

/// The measures of one run, in the order of [`Measure::ALL`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunMeasures(pub [f64; Measure::COUNT]);

/// One measure of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// Sum of rewards (points).
    TotalReward,
    /// Plug-in entropy of the state before each move (bits).
    HState,
    /// Plug-in entropy of the action (bits).
    HAction,
    /// Plug-in entropy of the reward under R0 (bits).
    HR0,
    /// Plug-in entropy of the reward under R1 (bits).
    HR1,
    /// Plug-in entropy of the reward under R2 (bits).
    HR2,
}

impl Measure {
    /// The number of measures.
    pub const COUNT: usize = 6;
    /// Every measure, in column order.
    pub const ALL: [Measure; Measure::COUNT] = [
        Measure::TotalReward,
        Measure::HState,
        Measure::HAction,
        Measure::HR0,
        Measure::HR1,
        Measure::HR2,
    ];

    /// The column and JSON key of the measure.
    pub const fn key(self) -> &'static str {
        match self {
            Measure::TotalReward => "total_reward",
            Measure::HState => "H_state",
            Measure::HAction => "H_action",
            Measure::HR0 => "H_R0",
            Measure::HR1 => "H_R1",
            Measure::HR2 => "H_R2",
        }
    }

    /// A short label for tables.
    pub const fn label(self) -> &'static str {
        match self {
            Measure::TotalReward => "reward",
            Measure::HState => "H(S)",
            Measure::HAction => "H(A)",
            Measure::HR0 => "H(R0)",
            Measure::HR1 => "H(R1)",
            Measure::HR2 => "H(R2)",
        }
    }

    /// The measure's index in [`RunMeasures`].
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl RunMeasures {
    /// The value of `m`.
    pub fn get(&self, m: Measure) -> f64 {
        self.0[m.index()]
    }

    /// Every measure's estimate over `runs`, indexed by [`Measure::index`]: bit for bit
    /// [`Estimate::of`] of each measure's values in run order, the measures' running
    /// estimates updated side by side in one pass (their divisions overlap instead of
    /// waiting on one another).
    pub fn estimates<'a>(
        runs: impl IntoIterator<Item = &'a RunMeasures>,
    ) -> [Estimate; Measure::COUNT] {
        let mut acc = MeasuresFold::default();
        for run in runs {
            acc.push(run);
        }
        acc.estimates()
    }
}

/// Every measure's [`Welford`](crate::stats::Welford) fold side by side, laid out measure by
/// measure (one count, then the means and the sums of squares as arrays), so that the six
/// updates of a run can be vector operations: bit for bit six `Welford` folds (the same
/// operations on each measure; a test compares them).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct MeasuresFold {
    n: u64,
    mean: [f64; Measure::COUNT],
    m2: [f64; Measure::COUNT],
}

impl MeasuresFold {
    /// Adds the next run: [`Welford::push`](crate::stats::Welford::push) of each measure.
    #[inline]
    pub(crate) fn push(&mut self, run: &RunMeasures) {
        self.n += 1;
        let n = self.n as f64;
        for ((mean, m2), &x) in self.mean.iter_mut().zip(&mut self.m2).zip(&run.0) {
            welford_step(mean, m2, n, x);
        }
    }

    /// [`Welford::estimate`](crate::stats::Welford::estimate) of each measure.
    pub(crate) fn estimates(&self) -> [Estimate; Measure::COUNT] {
        std::array::from_fn(|i| welford_estimate(self.n, self.mean[i], self.m2[i]))
    }
}

/// A measure of the sequences of one run beyond the paper's (issue "information toolkit"):
/// bias-corrected entropies, the dependence of action on state, block entropies and the
/// action sequence's entropy rate and excess entropy. All in bits, from `entrobot-info`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SequenceMeasure {
    /// Miller–Madow `H(S)` (`K` = states observed in the run).
    HStateMillerMadow,
    /// Miller–Madow `H(A)`.
    HActionMillerMadow,
    /// Miller–Madow `H(R0)`.
    HR0MillerMadow,
    /// Miller–Madow `H(R1)`.
    HR1MillerMadow,
    /// Miller–Madow `H(R2)`.
    HR2MillerMadow,
    /// `H(A | S)`: what the state leaves undecided about the action.
    HActionGivenState,
    /// `I(S; A)`.
    IStateAction,
    /// Block entropy `H(L)` of the action sequence, `L = 1..4`.
    HActionBlock(u8),
    /// Block entropy `H(L)` of the state sequence, `L = 1..4`.
    HStateBlock(u8),
    /// Entropy rate of the actions with history 1: `H(a_t | a_{t−1})`.
    EntropyRateAction,
    /// Excess entropy of the actions with history 1: `I(a_{t−1}; a_t)` over pairs.
    ExcessEntropyAction,
}

/// The longest block of [`SequenceMeasure::HActionBlock`] and [`SequenceMeasure::HStateBlock`].
pub const MAX_BLOCK: u8 = 4;

impl SequenceMeasure {
    /// The number of sequence measures.
    pub const COUNT: usize = 7 + 2 * MAX_BLOCK as usize + 2;

    /// Every sequence measure, in column order.
    pub const ALL: [SequenceMeasure; SequenceMeasure::COUNT] = [
        SequenceMeasure::HStateMillerMadow,
        SequenceMeasure::HActionMillerMadow,
        SequenceMeasure::HR0MillerMadow,
        SequenceMeasure::HR1MillerMadow,
        SequenceMeasure::HR2MillerMadow,
        SequenceMeasure::HActionGivenState,
        SequenceMeasure::IStateAction,
        SequenceMeasure::HActionBlock(1),
        SequenceMeasure::HActionBlock(2),
        SequenceMeasure::HActionBlock(3),
        SequenceMeasure::HActionBlock(4),
        SequenceMeasure::HStateBlock(1),
        SequenceMeasure::HStateBlock(2),
        SequenceMeasure::HStateBlock(3),
        SequenceMeasure::HStateBlock(4),
        SequenceMeasure::EntropyRateAction,
        SequenceMeasure::ExcessEntropyAction,
    ];

    /// The column key.
    pub fn key(self) -> String {
        match self {
            SequenceMeasure::HStateMillerMadow => "H_state_miller_madow".into(),
            SequenceMeasure::HActionMillerMadow => "H_action_miller_madow".into(),
            SequenceMeasure::HR0MillerMadow => "H_R0_miller_madow".into(),
            SequenceMeasure::HR1MillerMadow => "H_R1_miller_madow".into(),
            SequenceMeasure::HR2MillerMadow => "H_R2_miller_madow".into(),
            SequenceMeasure::HActionGivenState => "H_action_given_state".into(),
            SequenceMeasure::IStateAction => "I_state_action".into(),
            SequenceMeasure::HActionBlock(l) => format!("H{l}_action"),
            SequenceMeasure::HStateBlock(l) => format!("H{l}_state"),
            SequenceMeasure::EntropyRateAction => "entropy_rate_action_k1".into(),
            SequenceMeasure::ExcessEntropyAction => "excess_entropy_action_k1".into(),
        }
    }

    /// A short label for tables.
    pub fn label(self) -> String {
        match self {
            SequenceMeasure::HStateMillerMadow => "H(S) MM".into(),
            SequenceMeasure::HActionMillerMadow => "H(A) MM".into(),
            SequenceMeasure::HR0MillerMadow => "H(R0) MM".into(),
            SequenceMeasure::HR1MillerMadow => "H(R1) MM".into(),
            SequenceMeasure::HR2MillerMadow => "H(R2) MM".into(),
            SequenceMeasure::HActionGivenState => "H(A|S)".into(),
            SequenceMeasure::IStateAction => "I(S;A)".into(),
            SequenceMeasure::HActionBlock(l) => format!("H{l}(A)"),
            SequenceMeasure::HStateBlock(l) => format!("H{l}(S)"),
            SequenceMeasure::EntropyRateAction => "h(A) k=1".into(),
            SequenceMeasure::ExcessEntropyAction => "E(A) k=1".into(),
        }
    }
}

/// The sequence measures of one run, in the order of [`SequenceMeasure::ALL`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SequenceMeasures(pub [f64; SequenceMeasure::COUNT]);

/// Counts of one run, filled move by move; with [`RunCounts::with_sequences`] it also keeps
/// the state and action sequences for the [`SequenceMeasures`].
#[derive(Debug, Clone)]
pub struct RunCounts {
    // Joint state-action counts and R2 reward bins: every marginal and coarser binning is
    // summed from them once per run instead of counted at every move.
    pairs: [u64; SensorState::COUNT * Action::COUNT],
    r2: [u64; RewardBinning::R2.bins()],
    total_reward: f64,
    sequences: Option<(Vec<u8>, Vec<u8>)>,
}

impl Default for RunCounts {
    fn default() -> Self {
        RunCounts {
            pairs: [0; SensorState::COUNT * Action::COUNT],
            r2: [0; RewardBinning::R2.bins()],
            total_reward: 0.0,
            sequences: None,
        }
    }
}

impl RunCounts {
    /// Adds one move: the state before it, its action and its reward.
    #[inline]
    pub fn push(&mut self, state: usize, action: usize, reward: f64) {
        self.pairs[state * Action::COUNT + action] += 1;
        self.r2[RewardBinning::finest_bin(reward)] += 1;
        self.total_reward += reward;
        if let Some((s, a)) = &mut self.sequences {
            s.push(state as u8);
            a.push(action as u8);
        }
    }

    /// The counts of a run the lane kernel tallied ([`rollout_lanes_tally`] with
    /// [`RewardBinning`]'s R2 bins): the same counts and total as pushing its moves one by
    /// one.
    ///
    /// [`rollout_lanes_tally`]: entrobot_sim::lanes::rollout_lanes_tally
    pub fn from_tally(t: &RunTally) -> RunCounts {
        RunCounts {
            pairs: t.pairs,
            r2: std::array::from_fn(|b| t.bins[b]),
            total_reward: t.total_reward,
            sequences: None,
        }
    }

    /// The measures and state counts of a run the lane kernel tallied: bit for bit
    /// [`RunCounts::from_tally`]'s [`RunCounts::measures`] and [`RunCounts::states`], in one
    /// pass over the tally without building the counts (a study reduces every run this way).
    pub fn tally_measures(t: &RunTally) -> (RunMeasures, [u64; SensorState::COUNT]) {
        let e = ShortEntropy::new();
        // The state counts and H(S)'s terms in one pass over the pairs, in state order (the
        // order the entropy adds them), so that no count waits in a register or on the
        // stack; a run too long for the tables (known only at the end) starts again on the
        // general path.
        let mut states = [0u64; SensorState::COUNT];
        let mut actions = [0u64; Action::COUNT];
        let (mut state_terms, mut state_bins, mut moves) = (0.0, 0usize, 0u64);
        for (row, n) in t.pairs.chunks_exact(Action::COUNT).zip(&mut states) {
            let row: &[u64; Action::COUNT] = row.try_into().expect("rows of 5");
            for (o, &c) in actions.iter_mut().zip(row) {
                *o += c;
            }
            let c = row[0] + row[1] + row[2] + row[3] + row[4];
            *n = c;
            moves += c;
            state_bins += (c > 0) as usize;
            state_terms += e.small_term(c);
        }
        let r2: &[u64; RewardBinning::R2.bins()] = t.bins[..RewardBinning::R2.bins()]
            .try_into()
            .expect("11 bins");
        let positive: u64 = r2[1..].iter().sum();
        let r0 = [r2[0], positive];
        let r1 = [r2[0], r2[1] + r2[2], positive - r2[1] - r2[2]];
        // Every other histogram has the total of one of these two (integer sums of the same
        // counts), so each `log2 n` is looked up once.
        let binned = r2[0] + positive;
        if moves >= ShortEntropy::SMALL || binned >= ShortEntropy::SMALL {
            return Self::tally_measures_long(t);
        }
        let (log2_moves, log2_binned) = (e.small_log2(moves), e.small_log2(binned));
        let mut m = RunMeasures::default();
        m.0[Measure::TotalReward.index()] = t.total_reward;
        m.0[Measure::HState.index()] = e.from_sum(state_terms, state_bins, moves, log2_moves);
        m.0[Measure::HAction.index()] = e.small(&actions, moves, log2_moves);
        m.0[Measure::HR0.index()] = e.small(&r0, binned, log2_binned);
        m.0[Measure::HR1.index()] = e.small(&r1, binned, log2_binned);
        m.0[Measure::HR2.index()] = e.small(r2, binned, log2_binned);
        (m, states)
    }

    /// [`RunCounts::tally_measures`] of a run too long for the tables: the measures of its
    /// counts.
    #[cold]
    #[inline(never)]
    fn tally_measures_long(t: &RunTally) -> (RunMeasures, [u64; SensorState::COUNT]) {
        let counts = RunCounts::from_tally(t);
        (counts.measures(), counts.states())
    }

    /// The R2 bin of a reward, for [`rollout_lanes_tally`]: [`RewardBinning::bin`] of
    /// [`RewardBinning::R2`] (`⌈r⌉` for `0 ≤ r ≤ 9`, 10 above) for every input (a test
    /// compares them), computed for the lane kernel.
    ///
    /// The lane loops are compiled for AVX2 and AVX-512, where `f64::ceil` is one
    /// instruction: `⌈r⌉` plus 2^52 holds the integer in its low bits, for four instructions
    /// fewer per vector of rewards than `finest_bin`'s rounding by 2^52 without a ceiling.
    /// (On the baseline instruction set, `ceil` is a libm call, and the lanes slower anyway.)
    ///
    /// [`rollout_lanes_tally`]: entrobot_sim::lanes::rollout_lanes_tally
    #[inline(always)]
    pub fn tally_bin(reward: f64) -> usize {
        const TWO_52: f64 = 4_503_599_627_370_496.0;
        let ceil = ((reward.ceil() + TWO_52).to_bits() & 15) as usize;
        if reward <= 0.0 {
            0
        } else if reward > 9.0 {
            10
        } else {
            ceil
        }
    }

    /// Empty counts that also keep the sequences of up to `moves` moves (more grow them).
    pub fn with_sequences(moves: usize) -> RunCounts {
        RunCounts {
            sequences: Some((Vec::with_capacity(moves), Vec::with_capacity(moves))),
            ..RunCounts::default()
        }
    }

    /// The sequence measures, if the sequences were kept and the run has at least
    /// [`MAX_BLOCK`] moves (else `None`: a shorter run has no block of the longest length,
    /// whose entropy would be NaN).
    pub fn sequence_measures(&self) -> Option<SequenceMeasures> {
        use entrobot_info as info;
        let (states, actions) = self.sequences.as_ref()?;
        if states.len() < MAX_BLOCK as usize {
            return None;
        }
        let mut out = [0.0; SequenceMeasure::COUNT];
        let blocks = (MAX_BLOCK as usize).min(states.len());
        let a_blocks = info::block_entropies(actions, blocks).ok()?;
        let s_blocks = info::block_entropies(states, blocks).ok()?;
        for (slot, m) in out.iter_mut().zip(SequenceMeasure::ALL) {
            *slot = match m {
                SequenceMeasure::HStateMillerMadow => info::miller_madow_entropy(&self.states()),
                SequenceMeasure::HActionMillerMadow => info::miller_madow_entropy(&self.actions()),
                SequenceMeasure::HR0MillerMadow => {
                    self.of_rewards(RewardBinning::R0, info::miller_madow_entropy)
                }
                SequenceMeasure::HR1MillerMadow => {
                    self.of_rewards(RewardBinning::R1, info::miller_madow_entropy)
                }
                SequenceMeasure::HR2MillerMadow => {
                    self.of_rewards(RewardBinning::R2, info::miller_madow_entropy)
                }
                SequenceMeasure::HActionGivenState => {
                    info::conditional_entropy(actions, states).ok()?
                }
                SequenceMeasure::IStateAction => info::mutual_information(states, actions).ok()?,
                SequenceMeasure::HActionBlock(l) => {
                    a_blocks.get(l as usize - 1).copied().unwrap_or(f64::NAN)
                }
                SequenceMeasure::HStateBlock(l) => {
                    s_blocks.get(l as usize - 1).copied().unwrap_or(f64::NAN)
                }
                SequenceMeasure::EntropyRateAction => info::entropy_rate(actions, 1).ok()?,
                SequenceMeasure::ExcessEntropyAction => info::excess_entropy(actions, 1).ok()?,
            };
        }
        Some(SequenceMeasures(out))
    }

    /// How often each state was the state before a move.
    pub fn states(&self) -> [u64; SensorState::COUNT] {
        std::array::from_fn(|s| {
            self.pairs[s * Action::COUNT..(s + 1) * Action::COUNT]
                .iter()
                .sum()
        })
    }

    /// How often each action was taken.
    pub fn actions(&self) -> [u64; Action::COUNT] {
        let mut out = [0; Action::COUNT];
        for row in self.pairs.chunks_exact(Action::COUNT) {
            for (o, &n) in out.iter_mut().zip(row) {
                *o += n;
            }
        }
        out
    }

    /// How often a reward fell in each bin of `binning` (the first `binning.bins()` entries;
    /// the rest are zero).
    pub fn rewards(&self, binning: RewardBinning) -> [u64; RewardBinning::R2.bins()] {
        let mut out = [0; RewardBinning::R2.bins()];
        for (bin, &n) in self.r2.iter().enumerate() {
            out[binning.coarsen(bin)] += n;
        }
        out
    }

    /// `f` of the reward counts under `binning` (its `binning.bins()` bins).
    fn of_rewards(&self, binning: RewardBinning, f: impl Fn(&[u64]) -> f64) -> f64 {
        f(&self.rewards(binning)[..binning.bins()])
    }

    /// The measures of the run.
    pub fn measures(&self) -> RunMeasures {
        let mut m = RunMeasures::default();
        m.0[Measure::TotalReward.index()] = self.total_reward;
        m.0[Measure::HState.index()] = plugin_entropy(&self.states());
        m.0[Measure::HAction.index()] = plugin_entropy(&self.actions());
        m.0[Measure::HR0.index()] = self.of_rewards(RewardBinning::R0, plugin_entropy);
        m.0[Measure::HR1.index()] = self.of_rewards(RewardBinning::R1, plugin_entropy);
        m.0[Measure::HR2.index()] = self.of_rewards(RewardBinning::R2, plugin_entropy);
        m
    }
}

/// The entropies predicted for a policy if the states of `visited` were met uniformly
/// (paper Figure 6, model §7), in bits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    /// Predicted `H(A)`: the entropy of `p̂(a) = (1/|S_u|) Σ_s π(a|s)`.
    pub h_action: f64,
    /// Predicted `H(S)`: `log2 |S_u|`.
    pub h_state: f64,
}

/// The uniform-state prediction for `policy` over the states marked in `visited`
/// (`π(a|s)` is 1 for the policy's action, 1/5 for each action in a RAND state).
pub fn predict(policy: &Policy, visited: &[bool]) -> Prediction {
    // Work in counts of 1/5: each state contributes 5 to its action, or 1 to each action.
    let mut weights = [0u64; Action::COUNT];
    let mut states = 0usize;
    for s in (0..visited.len()).filter(|&s| visited[s]) {
        states += 1;
        match policy.get(s) {
            Some(a) => weights[a] += Action::COUNT as u64,
            None => weights.iter_mut().for_each(|w| *w += 1),
        }
    }
    if states == 0 {
        return Prediction {
            h_action: 0.0,
            h_state: 0.0,
        };
    }
    Prediction {
        h_action: plugin_entropy(&weights),
        h_state: (states as f64).log2(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The R2 bin as first written: truncate, then step up unless `r` is an integer.
    fn ceil_bin(r: f64) -> usize {
        if r <= 0.0 {
            0
        } else if r > 9.0 {
            10
        } else {
            let k = r as usize;
            k + (r > k as f64) as usize
        }
    }

    /// Both ways of taking the R2 bin, on edge values and 200 000 random rewards.
    #[test]
    fn finest_bin_equals_the_truncating_ceiling() {
        let mut values = vec![
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            5e-324,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
        ];
        for k in 0..=11 {
            let k = k as f64;
            values.extend([k, k.next_up(), k.next_down(), k + 0.5, k - 0.5, k + 1e-9]);
        }
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        for _ in 0..200_000 {
            // xorshift: rewards in [0, 12) at every scale of the fraction.
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            values.push((x >> 11) as f64 / (1u64 << 53) as f64 * 12.0);
        }
        for r in values {
            assert_eq!(RewardBinning::finest_bin(r), ceil_bin(r), "r = {r:e}");
            assert_eq!(RunCounts::tally_bin(r), ceil_bin(r), "tally_bin, r = {r:e}");
        }
    }

    #[test]
    fn tally_measures_are_the_measures_of_the_counts() {
        let mut x = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = |n: u64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % n
        };
        for case in 0..2000 {
            // Sparse and dense tallies, one move to thousands.
            let moves = [1, 2, 5, 200, 3000, 5000][case % 6];
            let mut t = RunTally {
                pairs: [0; SensorState::COUNT * Action::COUNT],
                bins: [0; entrobot_sim::lanes::TALLY_BINS],
                total_reward: next(1 << 20) as f64 / 7.0,
            };
            let (pairs, bins) = (1 + next(80), 1 + next(11));
            for _ in 0..moves {
                t.pairs[next(pairs) as usize] += 1;
                t.bins[next(bins) as usize] += 1;
            }
            let counts = RunCounts::from_tally(&t);
            let (m, states) = RunCounts::tally_measures(&t);
            assert_eq!(states, counts.states());
            let expected = counts.measures();
            for (a, b) in m.0.iter().zip(&expected.0) {
                assert_eq!(a.to_bits(), b.to_bits(), "case {case}");
            }
        }
    }

    #[test]
    fn the_measures_fold_is_welfords_bit_for_bit() {
        let mut x = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..300 {
            let runs: Vec<RunMeasures> = (0..case % 40)
                .map(|_| RunMeasures(std::array::from_fn(|m| next() * [300.0, 4.0, 1.0][m % 3])))
                .collect();
            let mut fold = MeasuresFold::default();
            let mut welford = [crate::stats::Welford::default(); Measure::COUNT];
            for run in &runs {
                fold.push(run);
                for (w, &x) in welford.iter_mut().zip(&run.0) {
                    w.push(x);
                }
                let (a, b) = (fold.estimates(), welford.map(|w| w.estimate()));
                for (a, b) in a.iter().zip(&b) {
                    assert_eq!(a.n, b.n);
                    assert_eq!(a.mean.to_bits(), b.mean.to_bits());
                    assert_eq!(a.sd.map(f64::to_bits), b.sd.map(f64::to_bits));
                }
            }
        }
    }

    #[test]
    fn binnings_by_hand() {
        let rewards = [0.0, 1.0, 2.0, 9.0, 10.3];
        let r0: Vec<usize> = rewards.iter().map(|&r| RewardBinning::R0.bin(r)).collect();
        let r1: Vec<usize> = rewards.iter().map(|&r| RewardBinning::R1.bin(r)).collect();
        let r2: Vec<usize> = rewards.iter().map(|&r| RewardBinning::R2.bin(r)).collect();
        assert_eq!(r0, [0, 1, 1, 1, 1]);
        assert_eq!(r1, [0, 1, 1, 2, 2]);
        assert_eq!(r2, [0, 1, 2, 9, 10]);
        assert_eq!(RewardBinning::R2.bin(0.01), 1);
        assert_eq!(RewardBinning::R2.bin(1.0001), 2);
        assert_eq!(RewardBinning::R2.bin(9.0001), 10);
        assert_eq!(RewardBinning::R1.bin(2.0001), 2);
    }

    #[test]
    fn entropies_by_hand() {
        let mut c = RunCounts::default();
        // States 0,0,3,3; actions F,F,L,R; rewards 0, 1, 2, 9 (and later 10.3).
        for (s, a, r) in [(0, 0, 0.0), (0, 0, 1.0), (3, 1, 2.0), (3, 2, 9.0)] {
            c.push(s, a, r);
        }
        let m = c.measures();
        assert_eq!(m.get(Measure::HState), 1.0);
        assert_eq!(m.get(Measure::HAction), 1.5);
        // R0: {0: 1, >0: 3}
        let h0 = -(0.25f64 * 0.25f64.log2() + 0.75 * 0.75f64.log2());
        assert!((m.get(Measure::HR0) - h0).abs() < 1e-15);
        // R1: {0: 1, (0,2]: 2, >2: 1} = 1.5 bits
        assert_eq!(m.get(Measure::HR1), 1.5);
        // R2: four distinct bins: 2 bits
        assert_eq!(m.get(Measure::HR2), 2.0);
        assert_eq!(m.get(Measure::TotalReward), 12.0);
        c.push(3, 0, 10.3);
        let m = c.measures();
        // R2 now 0,1,2,9,10: five distinct bins.
        assert!((m.get(Measure::HR2) - 5f64.log2()).abs() < 1e-15);
    }

    #[test]
    fn sequence_measures_by_hand() {
        // Actions alternate F, L; states follow the action: S = A + 3.
        let mut c = RunCounts::with_sequences(8);
        for t in 0..8 {
            let a = t % 2;
            c.push(a + 3, a, 0.0);
        }
        let m = c.sequence_measures().unwrap().0;
        let get =
            |k: SequenceMeasure| m[SequenceMeasure::ALL.iter().position(|&x| x == k).unwrap()];
        assert_eq!(get(SequenceMeasure::HActionGivenState), 0.0);
        assert_eq!(get(SequenceMeasure::IStateAction), 1.0);
        assert_eq!(get(SequenceMeasure::HActionBlock(1)), 1.0);
        // Period 2: two distinct blocks of every length; the 5 windows of length 4 are
        // FLFL ×3 and LFLF ×2.
        let h = |p: f64| -(p * p.log2() + (1.0 - p) * (1.0 - p).log2());
        assert!((get(SequenceMeasure::HActionBlock(4)) - h(0.6)).abs() < 1e-12);
        assert_eq!(get(SequenceMeasure::EntropyRateAction), 0.0);
        // I(a_{t−1}; a_t) over the 7 pairs (FL ×4, LF ×3): the past determines the next.
        assert!((get(SequenceMeasure::ExcessEntropyAction) - h(4.0 / 7.0)).abs() < 1e-12);
        // Miller–Madow: 1 + (2 − 1) / (2 · 8 · ln 2).
        let mm = 1.0 + 1.0 / (16.0 * std::f64::consts::LN_2);
        assert!((get(SequenceMeasure::HActionMillerMadow) - mm).abs() < 1e-15);
        // Without sequences there are none.
        assert!(RunCounts::default().sequence_measures().is_none());
    }

    #[test]
    fn prediction_for_a_random_policy() {
        let visited: Vec<bool> = (0..16).map(|s| [0, 1, 2, 3, 5, 10].contains(&s)).collect();
        let p = predict(&Policy::random(16), &visited);
        assert!((p.h_action - 5f64.log2()).abs() < 1e-15);
        assert!((p.h_state - 6f64.log2()).abs() < 1e-15);
        // Half the states F, half RAND: p(F) = 1/2 + 1/10, others 1/10.
        let mut half = Policy::random(16);
        for s in [0, 1, 2] {
            half.set(s, Some(0));
        }
        let p = predict(&half, &visited);
        let expect = -(0.6f64 * 0.6f64.log2() + 4.0 * 0.1 * 0.1f64.log2());
        assert!((p.h_action - expect).abs() < 1e-12);
    }
}
