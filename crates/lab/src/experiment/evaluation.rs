//! The evaluation of one policy: its runs' measures and their estimates, and the summary
//! `entrobot evaluate` prints.

use entrobot_sim::SensorState;

use crate::measures::{Measure, RunMeasures, SequenceMeasure, SequenceMeasures};
use crate::stats::Estimate;

/// What `entrobot evaluate` prints of a policy's evaluation: every measure's estimate and the
/// pooled state counts, without the runs.
#[derive(Debug, Clone, PartialEq)]
pub struct EvaluationSummary {
    /// Every measure's estimate, indexed by [`Measure::index`].
    pub estimates: [Estimate; Measure::COUNT],
    /// How often each state was met, pooled over all runs.
    pub state_counts: [u64; SensorState::COUNT],
}

impl EvaluationSummary {
    /// Mean and spread of `m` over the runs.
    pub fn estimate(&self, m: Measure) -> Estimate {
        self.estimates[m.index()]
    }
}

impl From<&PolicyEvaluation> for EvaluationSummary {
    fn from(e: &PolicyEvaluation) -> EvaluationSummary {
        EvaluationSummary {
            estimates: e.estimates(),
            state_counts: e.state_counts,
        }
    }
}

/// The evaluation of one policy over `config.evaluation.runs` frozen runs.
#[derive(Debug, Clone)]
pub struct PolicyEvaluation {
    /// The measures of every run, in run order.
    pub runs: Vec<RunMeasures>,
    /// The sequence measures of every run, in run order (empty unless requested).
    pub sequences: Vec<SequenceMeasures>,
    /// How often each state was met, pooled over all runs.
    pub state_counts: [u64; SensorState::COUNT],
    /// Every measure's estimate over `runs`, computed once (a study asks for them several
    /// times per policy).
    estimates: [Estimate; Measure::COUNT],
}

impl PolicyEvaluation {
    /// The evaluation made of these runs' measures, sequence measures and pooled state
    /// counts.
    pub fn new(
        runs: Vec<RunMeasures>,
        sequences: Vec<SequenceMeasures>,
        state_counts: [u64; SensorState::COUNT],
    ) -> PolicyEvaluation {
        let estimates = RunMeasures::estimates(&runs);
        PolicyEvaluation {
            runs,
            sequences,
            state_counts,
            estimates,
        }
    }

    /// Mean and spread of `m` over the runs (as the evaluation was made).
    pub fn estimate(&self, m: Measure) -> Estimate {
        self.estimates[m.index()]
    }

    /// Every measure's estimate, indexed by [`Measure::index`].
    pub fn estimates(&self) -> [Estimate; Measure::COUNT] {
        self.estimates
    }

    /// Mean and spread of the sequence measure `m` over the runs (`None` if not computed).
    pub fn sequence_estimate(&self, m: SequenceMeasure) -> Option<Estimate> {
        let i = SequenceMeasure::ALL.iter().position(|&x| x == m)?;
        (!self.sequences.is_empty()).then(|| Estimate::of(self.sequences.iter().map(|r| r.0[i])))
    }

    /// The first run's measures: the paper's single-run values.
    pub fn first(&self) -> &RunMeasures {
        &self.runs[0]
    }
}
