//! The files of `entrobot reproduce`: their names, columns and row types, how a
//! [`Reproduction`] is staged into them ([`stage_reproduction`]) and how they are read back
//! and checked ([`ReproduceDir::read`]).
//!
//! Poses are the pose *before* the move, x and y in cm, heading in radians wrapped to
//! `[0, 2π)`; states are the bitmask FL = 1, FR = 2, RL = 4, RR = 8; actions are the
//! simulator's letters ([`Action::letter`]); entropies in bits, rewards in points.

use std::path::{Path, PathBuf};

use entrobot_sim::{Action, SensorState, wrap_angle};
use serde::{Deserialize, Serialize};

use super::table::{ReadError, ReadProblem, Table, opt_cell, read_json};
use super::{Invocation, MANIFEST, TOOL, Transaction, WriteError};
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
/// The findings of SPEC §9 for the trial.
pub const FINDINGS: &str = "findings.json";

/// `manifest.json` of a reproduction: what produced the directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReproduceManifest {
    /// The tool's name (`entrobot`).
    pub tool: String,
    /// The version of entrobot that wrote the directory.
    pub version: String,
    /// The master seed.
    pub seed: u64,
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

/// One move of a recorded trajectory (a row of `learning.csv` or `trajectories.csv`): the
/// pose before the move, the state there, the action taken and its reward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Move {
    /// Move number, from 0.
    pub t: u64,
    /// Centre x (cm).
    pub x: f64,
    /// Centre y (cm).
    pub y: f64,
    /// Heading (radians, in `[0, 2π)`).
    pub heading: f64,
    /// The sensor state bitmask (FL = 1, FR = 2, RL = 4, RR = 8).
    pub state: u8,
    /// Index of the action in [`Action::ALL`].
    pub action: u8,
    /// The reward of the move (points).
    pub reward: f64,
    /// Whether the move explored (learning trial only; `false` otherwise).
    pub explore: bool,
    /// The policy in effect (learning trial) or replayed (evaluation run).
    pub policy: u32,
}

/// The JSON form of a [`Move`] (Python's `learn`/`reproduce` records): the columns of
/// `learning.csv`, with `explore` a boolean.
#[derive(Serialize)]
struct MoveJson<'a> {
    t: u64,
    x: f64,
    y: f64,
    heading: f64,
    state: u8,
    state_name: String,
    explore: bool,
    action: &'a str,
    reward: f64,
    policy: u32,
}

impl Serialize for Move {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        MoveJson {
            t: self.t,
            x: self.x,
            y: self.y,
            heading: self.heading,
            state: self.state,
            state_name: self.state_name(),
            explore: self.explore,
            action: self.letter(),
            reward: self.reward,
            policy: self.policy,
        }
        .serialize(s)
    }
}

impl Move {
    /// The columns of `learning.csv`.
    pub fn learning_header() -> Vec<String> {
        [
            "t",
            "x",
            "y",
            "heading",
            "state",
            "state_name",
            "explore",
            "action",
            "reward",
            "policy",
        ]
        .map(String::from)
        .into()
    }

    /// The columns of `trajectories.csv`.
    pub fn trajectory_header() -> Vec<String> {
        [
            "policy",
            "t",
            "x",
            "y",
            "heading",
            "state",
            "state_name",
            "action",
            "reward",
        ]
        .map(String::from)
        .into()
    }

    /// The state's name (`FL+FR`, `none`, …).
    pub fn state_name(&self) -> String {
        SensorState::from_bits(self.state).name()
    }

    /// The action's letter.
    pub fn letter(&self) -> &'static str {
        Action::ALL[self.action as usize].letter()
    }

    /// The move of a learning step.
    pub fn of_learning(s: &entrobot_sim::LearningStep<entrobot_sim::Pose>) -> Move {
        Move {
            t: s.t,
            x: s.before.x,
            y: s.before.y,
            heading: wrap_angle(s.before.heading),
            state: s.state as u8,
            action: s.action as u8,
            reward: s.reward,
            explore: s.explore,
            policy: s.policy as u32,
        }
    }

    /// The move of a step of a frozen run of policy `policy`.
    pub fn of_run(policy: u32, s: &entrobot_sim::RolloutStep<entrobot_sim::Pose>) -> Move {
        Move {
            t: s.t,
            x: s.before.x,
            y: s.before.y,
            heading: wrap_angle(s.before.heading),
            state: s.state as u8,
            action: s.action as u8,
            reward: s.reward,
            explore: false,
            policy,
        }
    }

    fn learning_cells(&self) -> [String; 10] {
        [
            self.t.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            self.heading.to_string(),
            self.state.to_string(),
            self.state_name(),
            (self.explore as u8).to_string(),
            self.letter().to_string(),
            self.reward.to_string(),
            self.policy.to_string(),
        ]
    }

    fn trajectory_cells(&self) -> [String; 9] {
        [
            self.policy.to_string(),
            self.t.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            self.heading.to_string(),
            self.state.to_string(),
            self.state_name(),
            self.letter().to_string(),
            self.reward.to_string(),
        ]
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

const SUFFIXES: [&str; 3] = ["first", "mean", "ci95"];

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

    fn measure_keys(sequences: bool) -> Vec<String> {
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
/// a run is shorter than two moves).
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
                seed: rep.config.seed,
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

/// A reproduction's directory, read and checked: every file the report uses.
#[derive(Debug, Clone)]
pub struct ReproduceDir {
    /// The directory.
    pub dir: PathBuf,
    /// `manifest.json`.
    pub manifest: ReproduceManifest,
    /// `policies.csv`, in policy order.
    pub policies: Vec<PolicyRow>,
    /// `learning.csv`: every move of the learning trial.
    pub learning: Vec<Move>,
    /// `trajectories.csv`: the first evaluation run of each policy, by policy number.
    pub trajectories: Vec<(u32, Vec<Move>)>,
    /// `summary.csv`, in policy order.
    pub summary: Vec<SummaryRow>,
    /// `findings.json`.
    pub findings: Vec<Finding>,
}

impl ReproduceDir {
    /// Reads every file that the report uses from `dir`, refusing the first problem with its
    /// file and line.
    pub fn read(dir: &Path) -> Result<ReproduceDir, ReadError> {
        let manifest: ReproduceManifest = read_json(&dir.join(MANIFEST))?;
        let policies = read_policies(&dir.join(POLICIES))?;
        let learning = read_moves(&dir.join(LEARNING), true)?;
        let traj = read_moves(&dir.join(TRAJECTORIES), false)?;
        let summary = read_summary(&dir.join(SUMMARY))?;
        let findings = read_json::<FindingsFile>(&dir.join(FINDINGS))?.findings;

        let numbers: Vec<u32> = policies.iter().map(|p| p.number).collect();
        let known = |n: u32| numbers.contains(&n);
        let unknown = |file: &str, i: usize, m: &Move| {
            ReadError::new(
                &dir.join(file),
                Some(i as u64 + 2),
                ReadProblem::UnknownPolicy(m.policy),
            )
        };
        if let Some((i, m)) = learning.iter().enumerate().find(|(_, m)| !known(m.policy)) {
            return Err(unknown(LEARNING, i, m));
        }
        let snum: Vec<u32> = summary.iter().map(|s| s.policy).collect();
        if snum != numbers {
            return Err(ReadError::new(
                &dir.join(SUMMARY),
                None,
                ReadProblem::PolicySets {
                    found: snum,
                    expected: numbers,
                },
            ));
        }
        let mut trajectories: Vec<(u32, Vec<Move>)> = Vec::new();
        for (i, m) in traj.into_iter().enumerate() {
            if !known(m.policy) {
                return Err(unknown(TRAJECTORIES, i, &m));
            }
            match trajectories.last_mut() {
                Some((p, v)) if *p == m.policy => v.push(m),
                _ => trajectories.push((m.policy, vec![m])),
            }
        }
        Ok(ReproduceDir {
            dir: dir.to_path_buf(),
            manifest,
            policies,
            learning,
            trajectories,
            summary,
            findings,
        })
    }

    /// Reads every file, `runs.csv` too, as the rows they were written from.
    pub fn read_rows(dir: &Path) -> Result<ReproduceRows, ReadError> {
        let d = ReproduceDir::read(dir)?;
        Ok(ReproduceRows {
            findings: read_json(&dir.join(FINDINGS))?,
            runs: read_runs(&dir.join(RUNS))?,
            trajectories: d.trajectories.into_iter().flat_map(|(_, v)| v).collect(),
            manifest: d.manifest,
            policies: d.policies,
            learning: d.learning,
            summary: d.summary,
        })
    }

    /// The first evaluation run of policy `number`, if recorded.
    pub fn trajectory(&self, number: u32) -> Option<&[Move]> {
        self.trajectories
            .iter()
            .find(|(p, _)| *p == number)
            .map(|(_, v)| v.as_slice())
    }

    /// How often each state (by bitmask) was met at the decision points of the learning trial.
    pub fn learning_state_counts(&self) -> [u64; 16] {
        let mut c = [0u64; 16];
        for m in &self.learning {
            c[m.state as usize] += 1;
        }
        c
    }

    /// The states met in the learning trial, in bitmask order.
    pub fn learning_states(&self) -> Vec<SensorState> {
        let c = self.learning_state_counts();
        SensorState::all().filter(|s| c[s.index()] > 0).collect()
    }

    /// Whether the directory holds a single run per policy (no confidence intervals).
    pub fn single_run(&self) -> bool {
        self.summary
            .iter()
            .all(|s| s.measures.iter().all(|e| e.ci95.is_none()))
    }
}

const ACTION_WORDS: &str = "F L R A or N";

fn read_policies(path: &Path) -> Result<Vec<PolicyRow>, ReadError> {
    let t = Table::read(path)?;
    let (cn, cf, ct) = (t.col("policy")?, t.col("first_move")?, t.col("T")?);
    let scol: Vec<usize> = SensorState::all()
        .map(|s| t.col(&s.name()))
        .collect::<Result<_, _>>()?;
    let mut out = Vec::new();
    for (line, rec) in t.rows() {
        let mut actions = Vec::with_capacity(16);
        for (s, &c) in SensorState::all().zip(&scol) {
            let a = t.text(rec, c);
            if a != "RAND" && Action::from_letter(a).is_none() {
                return Err(t.err(
                    *line,
                    ReadProblem::NotOneOf {
                        column: s.name(),
                        value: a.to_string(),
                        expected: "an action (F L R A N RAND)",
                    },
                ));
            }
            actions.push(a.to_string());
        }
        let number: u32 = t.parse(*line, rec, cn, "policy")?;
        let expected = out.len() as u32 + 1;
        if number != expected {
            return Err(t.err(
                *line,
                ReadProblem::PolicyOrder {
                    found: number,
                    expected,
                },
            ));
        }
        out.push(PolicyRow {
            number,
            first_move: t.parse(*line, rec, cf, "first_move")?,
            moves: t.parse(*line, rec, ct, "T")?,
            actions,
        });
    }
    if out.is_empty() {
        return Err(ReadError::new(path, None, ReadProblem::NoRows("policies")));
    }
    Ok(out)
}

fn read_moves(path: &Path, learning: bool) -> Result<Vec<Move>, ReadError> {
    let t = Table::read(path)?;
    let c = |n| t.col(n);
    let (ct, cx, cy, ch, cs, ca, cr, cp) = (
        c("t")?,
        c("x")?,
        c("y")?,
        c("heading")?,
        c("state")?,
        c("action")?,
        c("reward")?,
        c("policy")?,
    );
    let ce = if learning { Some(c("explore")?) } else { None };
    let mut out = Vec::with_capacity(t.rows().len());
    for (line, rec) in t.rows() {
        let line = *line;
        let state: u8 = t.parse(line, rec, cs, "state")?;
        if state >= 16 {
            return Err(t.err(
                line,
                ReadProblem::NotOneOf {
                    column: "state".into(),
                    value: state.to_string(),
                    expected: "a state (0-15)",
                },
            ));
        }
        let a = t.text(rec, ca);
        let action = Action::ALL
            .iter()
            .position(|x| x.letter() == a)
            .ok_or_else(|| {
                t.err(
                    line,
                    ReadProblem::NotOneOf {
                        column: "action".into(),
                        value: a.to_string(),
                        expected: ACTION_WORDS,
                    },
                )
            })?;
        let explore = match ce {
            None => false,
            Some(ce) => match t.text(rec, ce) {
                "0" => false,
                "1" => true,
                e => {
                    return Err(t.err(
                        line,
                        ReadProblem::NotOneOf {
                            column: "explore".into(),
                            value: e.to_string(),
                            expected: "0 or 1",
                        },
                    ));
                }
            },
        };
        out.push(Move {
            t: t.parse(line, rec, ct, "t")?,
            x: t.f64(line, rec, cx, "x")?,
            y: t.f64(line, rec, cy, "y")?,
            heading: t.f64(line, rec, ch, "heading")?,
            state,
            action: action as u8,
            reward: t.f64(line, rec, cr, "reward")?,
            explore,
            policy: t.parse(line, rec, cp, "policy")?,
        });
    }
    if out.is_empty() {
        return Err(ReadError::new(path, None, ReadProblem::NoRows("moves")));
    }
    Ok(out)
}

/// Whether a table has the sequence measures' columns.
fn has_sequence_columns(t: &Table, suffix: &str) -> bool {
    let first = format!("{}{suffix}", SequenceMeasure::ALL[0].key());
    t.header().iter().any(|h| *h == first)
}

fn read_runs(path: &Path) -> Result<Vec<RunRow>, ReadError> {
    let t = Table::read(path)?;
    let sequences = has_sequence_columns(&t, "");
    t.expect_header(&RunRow::header(sequences))?;
    let n = Measure::COUNT;
    let mut out = Vec::new();
    for (line, rec) in t.rows() {
        let line = *line;
        let h = t.header();
        let nums = |from: usize, to: usize| -> Result<Vec<f64>, ReadError> {
            (from..to).map(|c| t.f64(line, rec, c, &h[c])).collect()
        };
        out.push(RunRow {
            policy: t.parse(line, rec, 0, "policy")?,
            run: t.parse(line, rec, 1, "run")?,
            measures: nums(2, 2 + n)?,
            sequences: nums(2 + n, h.len())?,
        });
    }
    Ok(out)
}

fn read_summary(path: &Path) -> Result<Vec<SummaryRow>, ReadError> {
    let t = Table::read(path)?;
    let (cp, cf, ct, cr) = (
        t.col("policy")?,
        t.col("first_move")?,
        t.col("T")?,
        t.col("runs")?,
    );
    let cols = |keys: Vec<String>| -> Result<Vec<(String, [usize; 3])>, ReadError> {
        keys.into_iter()
            .map(|k| {
                let c = [0, 1, 2].map(|i| t.col(&format!("{k}_{}", SUFFIXES[i])));
                let [a, b, c] = c;
                Ok((k, [a?, b?, c?]))
            })
            .collect()
    };
    let mcols = cols(SummaryRow::measure_keys(false))?;
    let scols = if has_sequence_columns(&t, "_first") {
        cols(SequenceMeasure::ALL.iter().map(|m| m.key()).collect())?
    } else {
        Vec::new()
    };
    let (cpa, cps, csp) = (
        t.col("predicted_H_action")?,
        t.col("predicted_H_state")?,
        t.col("spec")?,
    );
    let mut out = Vec::new();
    for (line, rec) in t.rows() {
        let line = *line;
        let estimates = |cols: &[(String, [usize; 3])]| -> Result<Vec<MeasureSummary>, ReadError> {
            cols.iter()
                .map(|(k, [a, b, c])| {
                    Ok(MeasureSummary {
                        first: t.f64(line, rec, *a, &format!("{k}_first"))?,
                        mean: t.f64(line, rec, *b, &format!("{k}_mean"))?,
                        ci95: t.opt_f64(line, rec, *c, &format!("{k}_ci95"))?,
                    })
                })
                .collect()
        };
        out.push(SummaryRow {
            policy: t.parse(line, rec, cp, "policy")?,
            first_move: t.parse(line, rec, cf, "first_move")?,
            moves: t.parse(line, rec, ct, "T")?,
            runs: t.parse(line, rec, cr, "runs")?,
            measures: estimates(&mcols)?,
            sequences: estimates(&scols)?,
            predicted_h_action: t.f64(line, rec, cpa, "predicted_H_action")?,
            predicted_h_state: t.f64(line, rec, cps, "predicted_H_state")?,
            spec: t.text(rec, csp).to_string(),
        });
    }
    if out.is_empty() {
        return Err(ReadError::new(path, None, ReadProblem::NoRows("policies")));
    }
    Ok(out)
}

/// Whether `dir` holds an earlier result of `reproduce`: its `manifest.json` is entrobot's
/// and records the stage timings of a reproduction (a study's records a job instead).
pub fn holds_reproduction(dir: &Path) -> bool {
    let Ok(text) = std::fs::read_to_string(dir.join(MANIFEST)) else {
        return false;
    };
    let Ok(v) = serde_json::from_str::<serde_json::Value>(&text) else {
        return false;
    };
    v.get("tool").and_then(|t| t.as_str()) == Some(TOOL)
        && v.get("timings").is_some()
        && v.get("job").is_none()
}
