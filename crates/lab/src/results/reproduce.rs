//! The files of `entrobot reproduce`: their names, columns and row types, how a
//! [`Reproduction`] is staged into them ([`stage_reproduction`]) and how they are read back
//! and checked ([`ReproduceDir::read`](super::read::ReproduceDir::read)).
//!
//! Poses are the pose *before* the move, x and y in cm, heading in radians wrapped to
//! `[0, 2π)`; states are the bitmask FL = 1, FR = 2, RL = 4, RR = 8; actions are the
//! simulator's letters ([`Action::letter`](entrobot_sim::Action::letter)); entropies in bits,
//! rewards in points.

use std::path::Path;

use entrobot_sim::SensorState;
use serde::{Deserialize, Serialize};

use super::common::{Build, Invocation, MANIFEST, TOOL, WriteError};
pub use super::moves::Move;
use super::stage::Transaction;
use super::table::opt_cell;
use crate::comparison::{Comparison, compare};
use crate::config::ExperimentConfig;
use crate::experiment::{EvaluatedPolicy, Reproduction, Timings};
use crate::findings::Finding;
use crate::measures::{Measure, SequenceMeasure};

/// Table 1: one row per policy of the learning history.
pub const POLICIES: &str = "policies.csv";
/// Every move of the learning trial.
pub const LEARNING: &str = "learning.csv";
/// Every move of the first evaluation run of each policy.
pub const TRAJECTORIES: &str = "trajectories.csv";
/// One row per policy × frozen run.
pub const RUNS: &str = "runs.csv";
/// One row per policy: estimates of every measure.
pub const SUMMARY: &str = "summary.csv";
/// The findings of model §9 for the trial.
pub const FINDINGS: &str = "findings.json";

/// `manifest.json` of a reproduction: what produced the directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReproduceManifest {
    /// The tool's name (`entrobot`).
    pub tool: String,
    /// The version of entrobot that wrote the directory.
    pub version: String,
    /// What built it: `git_describe`, `rustc`, `target`.
    #[serde(flatten)]
    pub build: Build,
    /// The master seed.
    pub seed: u64,
    /// The trial index (model §8: its stream index; 0 unless `--trial`; 0 when read from a
    /// directory written before it was recorded).
    #[serde(default)]
    pub trial: u64,
    /// The full configuration, every key.
    pub config: ExperimentConfig,
    /// Command line and wall time (the only fields that differ between identical runs).
    pub invocation: Invocation,
    /// Time per stage (seconds).
    pub timings: Timings,
}

/// One row of `policies.csv` (the paper's Table 1).
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyRow {
    /// The policy number, from 1.
    pub number: u32,
    /// The move at which it took effect.
    pub first_move: u64,
    /// How many moves it was in effect.
    pub moves: u64,
    /// Its action in each of the 16 states, by bitmask: an action letter or `RAND`.
    pub actions: Vec<String>,
}

impl PolicyRow {
    /// The columns: `policy, first_move, T`, then every state name.
    pub fn header() -> Vec<String> {
        let mut h = vec!["policy".to_string(), "first_move".into(), "T".into()];
        h.extend(SensorState::all().map(|s| s.name()));
        h
    }

    fn cells(&self) -> Vec<String> {
        let mut row = vec![
            self.number.to_string(),
            self.first_move.to_string(),
            self.moves.to_string(),
        ];
        row.extend(self.actions.iter().cloned());
        row
    }

    fn of(p: &EvaluatedPolicy) -> PolicyRow {
        let r = &p.record;
        PolicyRow {
            number: r.number as u32,
            first_move: r.first_move,
            moves: r.moves,
            actions: SensorState::all()
                .map(|s| r.policy.robot_label(s).to_string())
                .collect(),
        }
    }
}

/// One row of `runs.csv`: the measures of one frozen run of one policy.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRow {
    /// The policy number.
    pub policy: u32,
    /// The run, from 0.
    pub run: u64,
    /// One value per [`Measure::ALL`], in that order.
    pub measures: Vec<f64>,
    /// One value per [`SequenceMeasure::ALL`], or empty when the directory has none.
    pub sequences: Vec<f64>,
}

impl RunRow {
    /// The columns, with or without the sequence measures.
    pub fn header(sequences: bool) -> Vec<String> {
        let mut h = vec!["policy".to_string(), "run".into()];
        h.extend(Measure::ALL.iter().map(|m| m.key().to_string()));
        if sequences {
            h.extend(SequenceMeasure::ALL.iter().map(|m| m.key()));
        }
        h
    }

    /// The row as a JSON object keyed by the CSV's columns.
    pub fn to_json(&self) -> serde_json::Value {
        let header = Self::header(!self.sequences.is_empty());
        let mut m = serde_json::Map::new();
        m.insert("policy".into(), self.policy.into());
        m.insert("run".into(), self.run.into());
        for (k, v) in header[2..]
            .iter()
            .zip(self.measures.iter().chain(&self.sequences))
        {
            m.insert(k.clone(), (*v).into());
        }
        serde_json::Value::Object(m)
    }

    fn cells(&self) -> Vec<String> {
        let mut row = vec![self.policy.to_string(), self.run.to_string()];
        row.extend(self.measures.iter().map(f64::to_string));
        row.extend(self.sequences.iter().map(f64::to_string));
        row
    }
}

/// A measure of `summary.csv`: its paper-style single-run value, its mean over runs and its
/// 95% half-width (absent when `runs = 1`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasureSummary {
    /// The first run's value (the paper's protocol).
    pub first: f64,
    /// The mean over runs.
    pub mean: f64,
    /// The 95% confidence half-width; `None` when there is a single run.
    pub ci95: Option<f64>,
}

/// One row of `summary.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryRow {
    /// The policy number.
    pub policy: u32,
    /// Its first move in the learning trial.
    pub first_move: u64,
    /// Moves in effect.
    pub moves: u64,
    /// Frozen evaluation runs.
    pub runs: u64,
    /// One estimate per [`Measure::ALL`], in that order.
    pub measures: Vec<MeasureSummary>,
    /// One estimate per [`SequenceMeasure::ALL`], or empty when the directory has none.
    pub sequences: Vec<MeasureSummary>,
    /// Predicted action entropy under uniformly met states (bits).
    pub predicted_h_action: f64,
    /// Predicted state entropy under uniformly met states (bits).
    pub predicted_h_state: f64,
    /// The policy as a `STATE=ACTION` spec.
    pub spec: String,
}

/// The suffixes of each measure's columns in `summary.csv`.
pub(super) const SUFFIXES: [&str; 3] = ["first", "mean", "ci95"];

impl SummaryRow {
    /// The columns, with or without the sequence measures.
    pub fn header(sequences: bool) -> Vec<String> {
        let mut h = vec![
            "policy".to_string(),
            "first_move".into(),
            "T".into(),
            "runs".into(),
        ];
        let keys = Self::measure_keys(sequences);
        for k in keys {
            h.extend(SUFFIXES.iter().map(|s| format!("{k}_{s}")));
        }
        h.extend([
            "predicted_H_action".into(),
            "predicted_H_state".into(),
            "spec".into(),
        ]);
        h
    }

    /// The keys of the measures of a row, with or without the sequence measures.
    pub fn measure_keys(sequences: bool) -> Vec<String> {
        let mut keys: Vec<String> = Measure::ALL.iter().map(|m| m.key().to_string()).collect();
        if sequences {
            keys.extend(SequenceMeasure::ALL.iter().map(|m| m.key()));
        }
        keys
    }

    /// The estimate of measure `m`.
    pub fn estimate(&self, m: Measure) -> MeasureSummary {
        self.measures[m.index()]
    }

    /// The estimate of the measure whose [`Measure::key`] is `key`.
    ///
    /// # Panics
    /// If `key` is not the key of a measure (a programming error: the keys are fixed).
    pub fn get(&self, key: &str) -> MeasureSummary {
        let m = Measure::ALL
            .into_iter()
            .find(|m| m.key() == key)
            .expect("the key of a measure");
        self.estimate(m)
    }

    fn cells(&self) -> Vec<String> {
        let mut row = vec![
            self.policy.to_string(),
            self.first_move.to_string(),
            self.moves.to_string(),
            self.runs.to_string(),
        ];
        for e in self.measures.iter().chain(&self.sequences) {
            row.extend([e.first.to_string(), e.mean.to_string(), opt_cell(e.ci95)]);
        }
        row.extend([
            self.predicted_h_action.to_string(),
            self.predicted_h_state.to_string(),
            self.spec.clone(),
        ]);
        row
    }

    /// The row as a JSON object keyed by the CSV's columns (`ci95` is `null` when absent).
    pub fn to_json(&self) -> serde_json::Value {
        let mut m = serde_json::Map::new();
        m.insert("policy".into(), self.policy.into());
        m.insert("first_move".into(), self.first_move.into());
        m.insert("T".into(), self.moves.into());
        m.insert("runs".into(), self.runs.into());
        let keys = Self::measure_keys(!self.sequences.is_empty());
        for (k, e) in keys.iter().zip(self.measures.iter().chain(&self.sequences)) {
            m.insert(format!("{k}_first"), e.first.into());
            m.insert(format!("{k}_mean"), e.mean.into());
            m.insert(format!("{k}_ci95"), e.ci95.into());
        }
        m.insert("predicted_H_action".into(), self.predicted_h_action.into());
        m.insert("predicted_H_state".into(), self.predicted_h_state.into());
        m.insert("spec".into(), self.spec.clone().into());
        serde_json::Value::Object(m)
    }
}

/// `findings.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FindingsFile {
    /// The master seed.
    pub seed: u64,
    /// The trial index.
    pub trial: u64,
    /// The number of policies evaluated.
    pub policies: usize,
    /// Frozen runs per policy.
    pub runs: u64,
    /// The findings, C1 to C6.
    pub findings: Vec<Finding>,
    /// How the trial compares with the paper's, and the seed's first paper-like trial
    /// (always written; `None` when read from a directory written before it existed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comparison: Option<Comparison>,
}

/// The rows of every file of a reproduction, as they are written.
#[derive(Debug, Clone, PartialEq)]
pub struct ReproduceRows {
    /// `manifest.json`.
    pub manifest: ReproduceManifest,
    /// `policies.csv`.
    pub policies: Vec<PolicyRow>,
    /// `learning.csv`.
    pub learning: Vec<Move>,
    /// `trajectories.csv`.
    pub trajectories: Vec<Move>,
    /// `runs.csv`.
    pub runs: Vec<RunRow>,
    /// `summary.csv`.
    pub summary: Vec<SummaryRow>,
    /// `findings.json`.
    pub findings: FindingsFile,
}

/// Whether every run of every policy has its sequence measures (a reproduction does, unless
/// a run is shorter than [`MAX_BLOCK`](crate::measures::MAX_BLOCK) moves).
fn has_sequences(rep: &Reproduction) -> bool {
    rep.policies
        .iter()
        .all(|p| p.evaluation.sequences.len() == p.evaluation.runs.len())
}

/// The `summary.csv` rows of a reproduction.
pub fn summary_rows(rep: &Reproduction) -> Vec<SummaryRow> {
    let sequences = has_sequences(rep);
    rep.policies
        .iter()
        .map(|p| {
            let r = &p.record;
            let ev = &p.evaluation;
            let measures = Measure::ALL
                .iter()
                .map(|&m| {
                    let e = ev.estimate(m);
                    MeasureSummary {
                        first: ev.first().get(m),
                        mean: e.mean,
                        ci95: e.half_width(),
                    }
                })
                .collect();
            let sequences = if sequences {
                SequenceMeasure::ALL
                    .into_iter()
                    .enumerate()
                    .map(|(i, m)| {
                        let e = ev.sequence_estimate(m).expect("sequences computed");
                        MeasureSummary {
                            first: ev.sequences[0].0[i],
                            mean: e.mean,
                            ci95: e.half_width(),
                        }
                    })
                    .collect()
            } else {
                Vec::new()
            };
            SummaryRow {
                policy: r.number as u32,
                first_move: r.first_move,
                moves: r.moves,
                runs: ev.runs.len() as u64,
                measures,
                sequences,
                predicted_h_action: p.prediction.h_action,
                predicted_h_state: p.prediction.h_state,
                spec: r.policy.robot_spec(),
            }
        })
        .collect()
}

/// The `runs.csv` rows of a reproduction.
pub fn run_rows(rep: &Reproduction) -> Vec<RunRow> {
    let sequences = has_sequences(rep);
    let mut rows = Vec::new();
    for p in &rep.policies {
        for (i, r) in p.evaluation.runs.iter().enumerate() {
            rows.push(RunRow {
                policy: p.record.number as u32,
                run: i as u64,
                measures: r.0.to_vec(),
                sequences: if sequences {
                    p.evaluation.sequences[i].0.to_vec()
                } else {
                    Vec::new()
                },
            });
        }
    }
    rows
}

impl ReproduceRows {
    /// Every row of `rep`'s files.
    pub fn of(rep: &Reproduction, invocation: Invocation) -> ReproduceRows {
        ReproduceRows {
            manifest: ReproduceManifest {
                tool: TOOL.to_string(),
                version: env!("CARGO_PKG_VERSION").to_string(),
                build: Build::current(),
                seed: rep.config.seed,
                trial: rep.trial,
                config: rep.config.clone(),
                invocation,
                timings: rep.timings,
            },
            policies: rep.policies.iter().map(PolicyRow::of).collect(),
            learning: rep.learning.steps.iter().map(Move::of_learning).collect(),
            trajectories: rep
                .policies
                .iter()
                .flat_map(|p| {
                    let n = p.record.number as u32;
                    p.trajectory.iter().map(move |s| Move::of_run(n, s))
                })
                .collect(),
            runs: run_rows(rep),
            summary: summary_rows(rep),
            findings: FindingsFile {
                seed: rep.config.seed,
                trial: rep.trial,
                policies: rep.policies.len(),
                runs: rep.config.evaluation.runs,
                findings: rep.findings.clone(),
                comparison: Some(compare(
                    &rep.config,
                    rep.trial,
                    &rep.learning.history.records,
                )),
            },
        }
    }

    /// Stages every file into `tx`.
    pub fn stage(&self, tx: &mut Transaction) -> Result<(), WriteError> {
        tx.json(MANIFEST, &self.manifest)?;
        tx.csv(POLICIES, |w| {
            w.write_record(PolicyRow::header())?;
            self.policies
                .iter()
                .try_for_each(|r| w.write_record(r.cells()))
        })?;
        tx.csv(LEARNING, |w| {
            w.write_record(Move::learning_header())?;
            self.learning
                .iter()
                .try_for_each(|m| w.write_record(m.learning_cells()))
        })?;
        tx.csv(TRAJECTORIES, |w| {
            w.write_record(Move::trajectory_header())?;
            self.trajectories
                .iter()
                .try_for_each(|m| w.write_record(m.trajectory_cells()))
        })?;
        let runs_seq = self.runs.first().is_some_and(|r| !r.sequences.is_empty());
        tx.csv(RUNS, |w| {
            w.write_record(RunRow::header(runs_seq))?;
            self.runs.iter().try_for_each(|r| w.write_record(r.cells()))
        })?;
        let sum_seq = self
            .summary
            .first()
            .is_some_and(|r| !r.sequences.is_empty());
        tx.csv(SUMMARY, |w| {
            w.write_record(SummaryRow::header(sum_seq))?;
            self.summary
                .iter()
                .try_for_each(|r| w.write_record(r.cells()))
        })?;
        tx.json(FINDINGS, &self.findings)
    }
}

/// Stages every result file of `rep` into `tx`: `manifest.json`, `policies.csv`,
/// `learning.csv`, `trajectories.csv`, `runs.csv`, `summary.csv` and `findings.json`.
pub fn stage_reproduction(
    tx: &mut Transaction,
    rep: &Reproduction,
    invocation: Invocation,
) -> Result<(), WriteError> {
    ReproduceRows::of(rep, invocation).stage(tx)
}

/// Writes every result file of `rep` as the new directory `dir` (missing or empty), in one
/// transaction.
pub fn write_reproduction(
    dir: &Path,
    rep: &Reproduction,
    invocation: Invocation,
) -> Result<(), WriteError> {
    let mut tx = Transaction::whole(dir, false)?;
    stage_reproduction(&mut tx, rep, invocation)?;
    tx.commit()
}
