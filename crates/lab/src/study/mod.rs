//! Many learning trials: studies, sweeps, shards and their merge.
//!
//! A **job** is a list of points (one configuration each; a study has one point, a sweep
//! one per combination of its plan) times a number of trials per point. Its **units** are
//! the `(point, trial)` pairs in order, point-major: unit `u` is trial `u mod trials` of
//! point `u div trials`. Each unit is exactly [`crate::experiment::reproduce`] of its point's
//! configuration and trial index (model §8: trial `i` uses stream index `i`), summarised as a
//! [`TrialRecord`] with the findings decided by [`crate::findings::decide`].
//!
//! A run appends one checksummed line per unit to `records.jsonl`, in unit order, block by
//! block (the units of a block run in parallel; the block is written in order once done), so
//! an interrupted run keeps every finished block and `resume` continues after the last line.
//! Every aggregate is then computed in one streaming pass over the records, in unit order
//! ([`finish`]): a single run, a resumed run and a merge of shards read the same lines in
//! the same order and so write byte-identical files, whatever the thread count; memory does
//! not grow with the number of trials.

mod aggregate;
mod answer;
mod derived;
mod finding_count;
mod plan;
mod record;
mod run;

pub use crate::results::study::effect_columns;
pub use aggregate::{Accumulator, Aggregator, FINDING_IDS};
pub use answer::PowerEffects;
pub use derived::Finished;
pub use finding_count::{FindingCount, wilson};
pub use plan::{FigureSpec, Plan, PlanError, PlanProblem, figure_measures, parse_plan};
pub use record::{
    Change, Header, PolicySummary, RECORDS_FILE, RecordsReader, STORY, TrialRecord, checkpoints,
    paper_like, policy_at, story_changes,
};
pub use run::{
    Outcome, Pending, Prepared, RunOptions, finish, merge, merge_into, prepare_new, prepare_resume,
    run_units,
};

use serde::{Deserialize, Serialize};

use crate::config::ExperimentConfig;

/// A failure of a study, sweep or merge; its message is one line naming the file or key.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A configuration that cannot be used (a sweep point's, say): it names the key and
    /// the source that set it.
    #[error(transparent)]
    Config(#[from] crate::config::ConfigError),
    /// A sweep plan that cannot be used.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// A shard that is not `I/N` with `1 <= I <= N`.
    #[error("--shard {text}: expected I/N with 1 <= I <= N")]
    Shard {
        /// The shard as given.
        text: String,
    },
    /// Any other failure (records, results files), as its message.
    #[error("{0}")]
    Message(String),
}

impl StudyError {
    /// An error with this message.
    pub fn new(message: impl Into<String>) -> StudyError {
        StudyError::Message(message.into())
    }
}

impl From<crate::results::LockError> for StudyError {
    fn from(e: crate::results::LockError) -> Self {
        StudyError::Message(e.to_string())
    }
}

impl From<crate::results::WriteError> for StudyError {
    fn from(e: crate::results::WriteError) -> Self {
        StudyError::Message(e.to_string())
    }
}

/// What kind of job produced a records file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JobKind {
    /// `entrobot study`: one point.
    Study,
    /// `entrobot sweep`: one point per combination of the plan.
    Sweep,
}

/// One swept parameter's value at a point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Param {
    /// The dotted configuration key, e.g. `world.turn_noise_max`.
    pub key: String,
    /// The value as TOML text (as written in a CSV column).
    pub value: String,
}

/// One configuration of a job.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// The swept keys and their values (empty for a study).
    pub params: Vec<Param>,
    /// The full, validated configuration of the point.
    pub config: ExperimentConfig,
}

/// A whole job: what every shard of it must agree on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// Study or sweep.
    pub kind: JobKind,
    /// Trials per point.
    pub trials: u64,
    /// The points, in order.
    pub points: Vec<Point>,
    /// The sweep's figure (`None` for a study).
    pub figure: Option<FigureSpec>,
    /// The requested power ladder (`--power-ladder`), `None` for model §10's default ladder of
    /// each point's runs per policy.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub power_ladder: Option<Vec<u64>>,
}

impl Job {
    /// A study of `trials` trials of `config`.
    pub fn study(config: ExperimentConfig, trials: u64) -> Job {
        Job {
            kind: JobKind::Study,
            trials,
            points: vec![Point {
                params: Vec::new(),
                config,
            }],
            figure: None,
            power_ladder: None,
        }
    }

    /// The power ladder of point `p` (model §10): the requested rungs or the default for its
    /// runs per policy, ending with them; refused when a rung exceeds them.
    pub fn ladder(&self, p: usize) -> Result<Vec<u64>, crate::effects::LadderError> {
        crate::effects::ladder_for(
            self.power_ladder.as_deref(),
            self.points[p].config.evaluation.runs,
        )
    }

    /// Checks every point's ladder (before any trial runs).
    pub fn check_ladders(&self) -> Result<(), StudyError> {
        for p in 0..self.points.len() {
            self.ladder(p).map_err(|e| StudyError::new(e.to_string()))?;
        }
        Ok(())
    }

    /// The number of units (`points × trials`).
    pub fn units(&self) -> u64 {
        self.points.len() as u64 * self.trials
    }

    /// The `(point, trial)` of unit `u`.
    pub fn unit(&self, u: u64) -> (usize, u64) {
        ((u / self.trials) as usize, u % self.trials)
    }

    /// The swept keys, in column order (those of the first point).
    pub fn param_keys(&self) -> Vec<String> {
        self.points[0]
            .params
            .iter()
            .map(|p| p.key.clone())
            .collect()
    }
}

/// A deterministic slice of a job's units: shard `index` of `count` (from 1) runs units
/// `start .. end`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// From 1.
    pub index: u64,
    /// The number of shards.
    pub count: u64,
    /// First unit.
    pub start: u64,
    /// One past the last unit.
    pub end: u64,
}

impl Shard {
    /// Shard `index` of `count` of `units` units: `⌊(I−1)·U/N⌋ .. ⌊I·U/N⌋`.
    pub fn of(index: u64, count: u64, units: u64) -> Result<Shard, StudyError> {
        if count == 0 || index == 0 || index > count {
            return Err(StudyError::Shard {
                text: format!("{index}/{count}"),
            });
        }
        let cut = |i: u64| ((i as u128 * units as u128) / count as u128) as u64;
        Ok(Shard {
            index,
            count,
            start: cut(index - 1),
            end: cut(index),
        })
    }

    /// The whole job as one shard.
    pub fn whole(units: u64) -> Shard {
        Shard {
            index: 1,
            count: 1,
            start: 0,
            end: units,
        }
    }

    /// The number of units in the shard.
    pub fn len(&self) -> u64 {
        self.end - self.start
    }

    /// Whether the shard has no unit.
    pub fn is_empty(&self) -> bool {
        self.start == self.end
    }

    /// Parses `I/N`.
    pub fn parse(text: &str) -> Result<(u64, u64), StudyError> {
        let bad = || StudyError::Shard {
            text: text.to_string(),
        };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (i, n): (u64, u64) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if n == 0 || i == 0 || i > n {
            return Err(bad());
        }
        Ok((i, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_units() {
        for units in [0u64, 1, 7, 24, 40, 1000] {
            for count in 1..6 {
                let mut next = 0;
                for i in 1..=count {
                    let s = Shard::of(i, count, units).unwrap();
                    assert_eq!(s.start, next);
                    next = s.end;
                }
                assert_eq!(next, units);
            }
        }
        assert!(Shard::of(0, 3, 10).is_err());
        assert!(Shard::of(4, 3, 10).is_err());
        assert_eq!(Shard::parse("2/3").unwrap(), (2, 3));
        for bad in ["0/3", "4/3", "x", "1/0", "1/"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
