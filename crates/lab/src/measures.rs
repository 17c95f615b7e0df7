//! The measures of one run (SPEC §7): plug-in entropy of state, action and binned reward, the
//! total reward, and the uniform-state predictions. The reward binning rules live here and
//! nowhere else.

use entrobot_info::plugin_entropy;
use entrobot_sim::{Action, Policy, SensorState};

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
        if r <= 0.0 {
            return 0;
        }
        match self {
            RewardBinning::R0 => 1,
            RewardBinning::R1 => 1 + (r > 2.0) as usize,
            RewardBinning::R2 => {
                // ⌈r⌉ without a libm call: truncate, then step up unless r is an integer.
                if r > 9.0 {
                    10
                } else {
                    let k = r as usize;
                    k + (r > k as f64) as usize
                }
            }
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
}

/// Counts of one run, filled move by move without allocation.
#[derive(Debug, Clone, Default)]
pub struct RunCounts {
    states: [u64; SensorState::COUNT],
    actions: [u64; Action::COUNT],
    r0: [u64; 2],
    r1: [u64; 3],
    r2: [u64; 11],
    total_reward: f64,
}

impl RunCounts {
    /// Adds one move: the state before it, its action and its reward.
    #[inline]
    pub fn push(&mut self, state: usize, action: usize, reward: f64) {
        self.states[state] += 1;
        self.actions[action] += 1;
        self.r0[RewardBinning::R0.bin(reward)] += 1;
        self.r1[RewardBinning::R1.bin(reward)] += 1;
        self.r2[RewardBinning::R2.bin(reward)] += 1;
        self.total_reward += reward;
    }

    /// How often each state was the state before a move.
    pub fn states(&self) -> &[u64; SensorState::COUNT] {
        &self.states
    }

    /// The measures of the run.
    pub fn measures(&self) -> RunMeasures {
        let mut m = RunMeasures::default();
        m.0[Measure::TotalReward.index()] = self.total_reward;
        m.0[Measure::HState.index()] = plugin_entropy(&self.states);
        m.0[Measure::HAction.index()] = plugin_entropy(&self.actions);
        m.0[Measure::HR0.index()] = plugin_entropy(&self.r0);
        m.0[Measure::HR1.index()] = plugin_entropy(&self.r1);
        m.0[Measure::HR2.index()] = plugin_entropy(&self.r2);
        m
    }
}

/// The entropies predicted for a policy if the states of `visited` were met uniformly
/// (paper Figure 6, SPEC §7), in bits.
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
    let states: Vec<usize> = (0..visited.len()).filter(|&s| visited[s]).collect();
    if states.is_empty() {
        return Prediction {
            h_action: 0.0,
            h_state: 0.0,
        };
    }
    // Work in counts of 1/5: each state contributes 5 to its action, or 1 to each action.
    let mut weights = [0u64; Action::COUNT];
    for &s in &states {
        match policy.get(s) {
            Some(a) => weights[a] += Action::COUNT as u64,
            None => weights.iter_mut().for_each(|w| *w += 1),
        }
    }
    Prediction {
        h_action: plugin_entropy(&weights),
        h_state: (states.len() as f64).log2(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
