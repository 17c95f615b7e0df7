//! The policy history of a learning trial (the paper's Table 1).

use crate::policy::Policy;

/// One policy of a [`PolicyHistory`]: the paper's Table 1 row.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyRecord {
    /// Its number in the history, from 1.
    pub number: usize,
    /// The first move it was in effect.
    pub first_move: u64,
    /// `T`: how many moves it was in effect (0 for a change made by the last move).
    pub moves: u64,
    /// The policy.
    pub policy: Policy,
}

/// The successive greedy policies of a learning trial. Every change is a new entry, even one
/// that restores an earlier policy; the `T` column sums to the trial length.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyHistory {
    /// The policies in order; the first is the initial policy.
    pub records: Vec<PolicyRecord>,
}

impl PolicyHistory {
    /// The number of the policy in effect at move `t` (the last one whose first move is at
    /// most `t`).
    pub fn number_at(&self, t: u64) -> usize {
        self.at(t).number
    }

    /// The policy record in effect at move `t`.
    pub fn at(&self, t: u64) -> &PolicyRecord {
        let i = self.records.partition_point(|r| r.first_move <= t);
        &self.records[i.max(1) - 1]
    }

    /// The final policy (the learner's policy after the last move).
    pub fn last(&self) -> &PolicyRecord {
        self.records
            .last()
            .expect("a history has at least one policy")
    }
}
