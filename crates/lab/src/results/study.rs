//! The files of `entrobot study`, `sweep` and `merge`: their names and columns (the writer in
//! [`crate::study`] takes its headers from here) and typed readers of the tables the report
//! draws from.
//!
//! A study or sweep directory holds its **journal** from the start — `manifest.json` (once
//! finished), `records.jsonl` (one checksummed line per trial) and `.lock` — and its
//! **derived files**, written together as one staged set once every trial is recorded:
//! for a study `trials.csv`, `effects.csv`, `power.csv`, `by_time.csv`, `by_stage.csv`,
//! `findings.csv`, `findings_paper_like.csv`, `distributions.csv`, `final_policies.csv`,
//! `summary.json` (with the stated `answer`), `summary.txt`; for a sweep `sweep_trials.csv`,
//! `sweep_effects.csv`, `points.csv`, `point_findings.csv`, `point_power.csv`,
//! `summary.txt`; then the report's `study.html` and `figures/`.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::table::{ReadError, Table};
use crate::effects::{EFFECTS, EffectKind};
use crate::findings::FINDING_IDS;
use crate::measures::Measure;

/// The records file (the journal) of a study, sweep or shard directory.
pub const RECORDS: &str = "records.jsonl";
/// The lock file of a study, sweep or shard directory, held by the process writing it.
pub const LOCK: &str = ".lock";
/// One row per trial of a study.
pub const TRIALS: &str = "trials.csv";
/// One row per trial of a sweep, with its point and swept values.
pub const SWEEP_TRIALS: &str = "sweep_trials.csv";
/// The effects of model §10, one row per trial of a study, with their standard errors.
pub const EFFECTS_CSV: &str = "effects.csv";
/// The effects of each trial of a sweep, with its point and swept values.
pub const SWEEP_EFFECTS: &str = "sweep_effects.csv";
/// How often each finding holds at each rung of the power ladder (runs per policy).
pub const POWER: &str = "power.csv";
/// `power.csv` for each sweep point.
pub const POINT_POWER: &str = "point_power.csv";
/// Measures of the policy in effect at learning move `t`, over trials.
pub const BY_TIME: &str = "by_time.csv";
/// Measures of the k-th policy of each trial, over trials.
pub const BY_STAGE: &str = "by_stage.csv";
/// How often each finding holds, over all trials.
pub const FINDINGS: &str = "findings.csv";
/// How often each finding holds, over the paper-like trials.
pub const FINDINGS_PAPER_LIKE: &str = "findings_paper_like.csv";
/// Distributions of the number of policies and of the settle move.
pub const DISTRIBUTIONS: &str = "distributions.csv";
/// The final policies by frequency.
pub const FINAL_POLICIES: &str = "final_policies.csv";
/// One row per sweep point: every aggregate.
pub const POINTS: &str = "points.csv";
/// One row per sweep point and finding.
pub const POINT_FINDINGS: &str = "point_findings.csv";
/// The printed summary.
pub const SUMMARY_TXT: &str = "summary.txt";
/// The summary as JSON (study only).
pub const SUMMARY_JSON: &str = "summary.json";

/// The statistics columns after the label of `by_time.csv` and `by_stage.csv`.
pub const STAT_COLUMNS: [&str; 6] = ["measure", "trials", "mean", "sd", "ci_low", "ci_high"];
/// The columns of `findings.csv` and `findings_paper_like.csv` (and of `point_findings.csv`
/// after the point and its swept values): `runs` is the frozen runs per policy.
pub const FINDING_COLUMNS: [&str; 7] = [
    "finding", "holds", "trials", "fraction", "ci_low", "ci_high", "runs",
];
/// The columns of `power.csv` (and of `point_power.csv` after the point and its swept
/// values): each finding's count with the policies evaluated by `runs` frozen runs.
pub const POWER_COLUMNS: [&str; 7] = [
    "runs", "finding", "holds", "trials", "fraction", "ci_low", "ci_high",
];
/// The columns of `distributions.csv`.
pub const DISTRIBUTION_COLUMNS: [&str; 4] = ["quantity", "value", "trials", "fraction"];
/// The columns of `final_policies.csv`.
pub const FINAL_POLICY_COLUMNS: [&str; 4] = ["rank", "policy", "trials", "fraction"];

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// The columns of `trials.csv`; `sweep_trials.csv` has `point` and the swept keys first.
pub fn trial_columns() -> Vec<String> {
    let mut h = strings(&["trial", "n_policies", "settle_move", "final_policy"]);
    h.extend(strings(&FINDING_IDS));
    h.push("paper_like".into());
    h.extend(Measure::ALL.iter().map(|m| format!("final_{}", m.key())));
    h
}

/// `point` and the swept keys, then `rest`.
fn by_point(keys: &[String], rest: Vec<String>) -> Vec<String> {
    let mut h = vec!["point".to_string()];
    h.extend(keys.iter().cloned());
    h.extend(rest);
    h
}

/// The columns of `sweep_trials.csv` for the swept `keys`.
pub fn sweep_trial_columns(keys: &[String]) -> Vec<String> {
    by_point(keys, trial_columns())
}

/// The effect columns of `effects.csv` after `trial`: each effect's key, then `<key>_se`.
pub fn effect_columns() -> Vec<String> {
    EFFECTS
        .iter()
        .flat_map(|k| [k.key(), format!("{}_se", k.key())])
        .collect()
}

/// The columns of `effects.csv`: `trial`, then [`effect_columns`].
pub fn effects_columns() -> Vec<String> {
    let mut h = vec!["trial".to_string()];
    h.extend(effect_columns());
    h
}

/// The columns of `sweep_effects.csv` for the swept `keys`.
pub fn sweep_effects_columns(keys: &[String]) -> Vec<String> {
    by_point(keys, effects_columns())
}

/// The columns of `power.csv`.
pub fn power_columns() -> Vec<String> {
    strings(&POWER_COLUMNS)
}

/// The columns of `point_power.csv` for the swept `keys`.
pub fn point_power_columns(keys: &[String]) -> Vec<String> {
    by_point(keys, power_columns())
}

/// The over-trial columns of one effect in `points.csv`.
pub fn effect_summary_columns(kind: EffectKind) -> Vec<String> {
    let key = kind.key();
    let mut v: Vec<String> = ["mean", "ci_low", "ci_high", "median", "q1", "q3"]
        .iter()
        .map(|s| format!("{key}_{s}"))
        .collect();
    v.extend(kind.above().iter().map(|t| format!("{key}_gt_{t}")));
    v.extend(kind.below().iter().map(|t| format!("{key}_lt_{t}")));
    v
}

/// The columns `points.csv` adds for the answer: `runs`, each effect's over-trial
/// statistics ([`effect_summary_columns`]), then each finding's fraction at each rung of
/// `rungs` (`C1_fraction_at_5`, …; the union of the points' ladders).
pub fn point_answer_columns(rungs: &[u64]) -> Vec<String> {
    let mut h = vec!["runs".to_string()];
    for k in EFFECTS {
        h.extend(effect_summary_columns(k));
    }
    for r in rungs {
        h.extend(FINDING_IDS.iter().map(|id| format!("{id}_fraction_at_{r}")));
    }
    h
}

/// The columns of `by_time.csv` (`label` = `t`) or `by_stage.csv` (`stage`).
pub fn stat_columns(label: &str) -> Vec<String> {
    let mut h = vec![label.to_string()];
    h.extend(strings(&STAT_COLUMNS));
    h
}

/// The columns of `points.csv` for the swept `keys` and the union `rungs` of the points'
/// power ladders.
pub fn point_columns(keys: &[String], rungs: &[u64]) -> Vec<String> {
    let mut h = point_aggregate_columns(keys);
    h.extend(point_answer_columns(rungs));
    h
}

/// The columns of `points.csv` before the answer's: `point`, the swept keys, then every
/// aggregate.
fn point_aggregate_columns(keys: &[String]) -> Vec<String> {
    let mut h = strings(&[
        "trials",
        "n_policies_mean",
        "settle_move_mean",
        "paper_like_fraction",
    ]);
    for id in FINDING_IDS {
        for s in ["holds", "trials", "fraction", "ci_low", "ci_high"] {
            h.push(format!("{id}_{s}"));
        }
    }
    for m in Measure::ALL {
        for s in ["mean", "sd", "ci_low", "ci_high"] {
            h.push(format!("final_{}_{s}", m.key()));
        }
    }
    by_point(keys, h)
}

/// The columns of `point_findings.csv` for the swept `keys`.
pub fn point_finding_columns(keys: &[String]) -> Vec<String> {
    by_point(keys, strings(&FINDING_COLUMNS))
}

/// Every CSV file a finished study (`sweep = None`) or sweep (its swept keys and the union
/// of its points' power ladders) writes, with its columns.
pub fn csv_files(sweep: Option<(&[String], &[u64])>) -> Vec<(&'static str, Vec<String>)> {
    match sweep {
        None => vec![
            (TRIALS, trial_columns()),
            (EFFECTS_CSV, effects_columns()),
            (POWER, power_columns()),
            (BY_TIME, stat_columns("t")),
            (BY_STAGE, stat_columns("stage")),
            (FINDINGS, strings(&FINDING_COLUMNS)),
            (FINDINGS_PAPER_LIKE, strings(&FINDING_COLUMNS)),
            (DISTRIBUTIONS, strings(&DISTRIBUTION_COLUMNS)),
            (FINAL_POLICIES, strings(&FINAL_POLICY_COLUMNS)),
        ],
        Some((keys, rungs)) => vec![
            (SWEEP_TRIALS, sweep_trial_columns(keys)),
            (SWEEP_EFFECTS, sweep_effects_columns(keys)),
            (POINTS, point_columns(keys, rungs)),
            (POINT_FINDINGS, point_finding_columns(keys)),
            (POINT_POWER, point_power_columns(keys)),
        ],
    }
}

/// One row of `by_time.csv` or `by_stage.csv`: a measure over trials at one checkpoint or
/// stage.
#[derive(Debug, Clone, PartialEq)]
pub struct StatRow {
    /// The learning move `t` (by time) or the stage from 1 (by stage); `final` for the final
    /// policy.
    pub label: String,
    /// The measure's key ([`Measure::key`]).
    pub measure: String,
    /// Trials with a value.
    pub trials: u64,
    /// The mean over trials.
    pub mean: f64,
    /// The standard deviation (`None` with one trial).
    pub sd: Option<f64>,
    /// The 95% interval's low end.
    pub ci_low: Option<f64>,
    /// The 95% interval's high end.
    pub ci_high: Option<f64>,
}

impl StatRow {
    /// The label as a number (`None` for `final`).
    pub fn at(&self) -> Option<f64> {
        self.label.parse().ok()
    }
}

/// Reads `by_time.csv` (`label` = `t`) or `by_stage.csv` (`stage`).
pub fn read_stats(path: &Path, label: &str) -> Result<Vec<StatRow>, ReadError> {
    let t = Table::read(path)?;
    t.expect_header(&stat_columns(label))?;
    t.rows()
        .iter()
        .map(|(line, rec)| {
            let line = *line;
            Ok(StatRow {
                label: t.text(rec, 0).to_string(),
                measure: t.text(rec, 1).to_string(),
                trials: t.parse(line, rec, 2, "trials")?,
                mean: t.f64(line, rec, 3, "mean")?,
                sd: t.opt_f64(line, rec, 4, "sd")?,
                ci_low: t.opt_f64(line, rec, 5, "ci_low")?,
                ci_high: t.opt_f64(line, rec, 6, "ci_high")?,
            })
        })
        .collect()
}

/// One row of `findings.csv` or `findings_paper_like.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct FindingRow {
    /// `C1` … `C6`.
    pub finding: String,
    /// Trials where it holds.
    pub holds: u64,
    /// Trials where it applies.
    pub trials: u64,
    /// `holds / trials` (`None` with no trial).
    pub fraction: Option<f64>,
    /// The 95% Wilson interval's low end.
    pub ci_low: Option<f64>,
    /// Its high end.
    pub ci_high: Option<f64>,
    /// Frozen runs per policy.
    pub runs: u64,
}

/// Reads `findings.csv` or `findings_paper_like.csv`.
pub fn read_findings(path: &Path) -> Result<Vec<FindingRow>, ReadError> {
    let t = Table::read(path)?;
    t.expect_header(&strings(&FINDING_COLUMNS))?;
    t.rows()
        .iter()
        .map(|(line, rec)| {
            let line = *line;
            Ok(FindingRow {
                finding: t.text(rec, 0).to_string(),
                holds: t.parse(line, rec, 1, "holds")?,
                trials: t.parse(line, rec, 2, "trials")?,
                fraction: t.opt_f64(line, rec, 3, "fraction")?,
                ci_low: t.opt_f64(line, rec, 4, "ci_low")?,
                ci_high: t.opt_f64(line, rec, 5, "ci_high")?,
                runs: t.parse(line, rec, 6, "runs")?,
            })
        })
        .collect()
}

/// One row of `power.csv`: a finding's count with every policy evaluated by `runs` frozen
/// runs.
#[derive(Debug, Clone, PartialEq)]
pub struct PowerRow {
    /// The rung: frozen runs per policy.
    pub runs: u64,
    /// `C1` … `C6`.
    pub finding: String,
    /// Trials where it holds.
    pub holds: u64,
    /// Trials where it applies.
    pub trials: u64,
    /// `holds / trials` (`None` with no trial).
    pub fraction: Option<f64>,
    /// The 95% Wilson interval's low end.
    pub ci_low: Option<f64>,
    /// Its high end.
    pub ci_high: Option<f64>,
}

/// Reads `power.csv`.
pub fn read_power(path: &Path) -> Result<Vec<PowerRow>, ReadError> {
    let t = Table::read(path)?;
    t.expect_header(&power_columns())?;
    t.rows()
        .iter()
        .map(|(line, rec)| {
            let line = *line;
            Ok(PowerRow {
                runs: t.parse(line, rec, 0, "runs")?,
                finding: t.text(rec, 1).to_string(),
                holds: t.parse(line, rec, 2, "holds")?,
                trials: t.parse(line, rec, 3, "trials")?,
                fraction: t.opt_f64(line, rec, 4, "fraction")?,
                ci_low: t.opt_f64(line, rec, 5, "ci_low")?,
                ci_high: t.opt_f64(line, rec, 6, "ci_high")?,
            })
        })
        .collect()
}

/// One row of `effects.csv`: the effects of model §10 of one trial.
#[derive(Debug, Clone, PartialEq)]
pub struct EffectsRow {
    /// The trial.
    pub trial: u64,
    /// One `(value, standard error)` per effect of [`EFFECTS`], in that order (`None` where
    /// undefined).
    pub effects: Vec<(Option<f64>, Option<f64>)>,
}

/// Reads `effects.csv`.
pub fn read_effects(path: &Path) -> Result<Vec<EffectsRow>, ReadError> {
    let t = Table::read(path)?;
    let header = effects_columns();
    t.expect_header(&header)?;
    t.rows()
        .iter()
        .map(|(line, rec)| {
            let line = *line;
            let effects = (0..EFFECTS.len())
                .map(|i| {
                    let (v, se) = (1 + 2 * i, 2 + 2 * i);
                    Ok((
                        t.opt_f64(line, rec, v, &header[v])?,
                        t.opt_f64(line, rec, se, &header[se])?,
                    ))
                })
                .collect::<Result<_, ReadError>>()?;
            Ok(EffectsRow {
                trial: t.parse(line, rec, 0, "trial")?,
                effects,
            })
        })
        .collect()
}

/// The rungs of the `<finding>_fraction_at_<runs>` columns that end a `points.csv` header
/// after `fixed` columns, or `None` when the tail is not whole blocks of [`FINDING_IDS`].
fn rungs_of(header: &[String], fixed: usize) -> Option<Vec<u64>> {
    let tail = header.get(fixed..)?;
    if tail.len() % FINDING_IDS.len() != 0 {
        return None;
    }
    tail.chunks(FINDING_IDS.len())
        .map(|block| {
            let (_, r) = block[0].split_once("_fraction_at_")?;
            r.parse().ok()
        })
        .collect()
}

/// Reads `points.csv` of a sweep over `keys`, checking its columns (the power-ladder
/// columns at its end are read from the header: their rungs are the points' ladders).
pub fn read_points(path: &Path, keys: &[String]) -> Result<Table, ReadError> {
    let t = Table::read(path)?;
    let fixed = point_columns(keys, &[]).len();
    let rungs = rungs_of(t.header(), fixed).unwrap_or_default();
    t.expect_header(&point_columns(keys, &rungs))?;
    Ok(t)
}

/// A finding's count in `summary.json` (`holds` of `trials`, with its 95% Wilson interval).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FindingCountJson {
    /// `C1` … `C6`.
    pub finding: String,
    /// Trials where it holds.
    pub holds: u64,
    /// Trials where it applies.
    pub trials: u64,
    /// `holds / trials` (`None` with no trial).
    pub fraction: Option<f64>,
    /// The interval's low end.
    pub ci_low: Option<f64>,
    /// Its high end.
    pub ci_high: Option<f64>,
}

/// The fractions of the findings at one rung of the power ladder, in the answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnswerRung {
    /// Frozen runs per policy.
    pub runs: u64,
    /// Each finding's fraction of trials (`None` where none applies).
    pub fractions: std::collections::BTreeMap<String, Option<f64>>,
}

/// The `answer` object of a study's `summary.json` (model §10): the question answered from
/// the study's numbers alone, as text lines and the numbers they state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Answer {
    /// Learning trials.
    pub trials: u64,
    /// The master seed.
    pub seed: u64,
    /// Frozen runs per policy.
    pub runs: u64,
    /// The learning effect of each entropy (final − first policy).
    pub learning: Vec<serde_json::Value>,
    /// The cross-fitted rebounds of H(S) and H(A).
    pub rebound: Vec<serde_json::Value>,
    /// The cross-fitted reward dip (`null` when undefined).
    pub reward_dip: serde_json::Value,
    /// C6 over the trials that switch FR from About Face to Left.
    pub fr_switch: FindingCountJson,
    /// The findings' fractions along the power ladder.
    pub power: Vec<AnswerRung>,
    /// The answer as text: the question, then one line per claim.
    pub text: Vec<String>,
}

/// The part of a study's `summary.json` the report reads.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SummaryJson {
    /// The stated answer.
    pub answer: Answer,
    /// Learning trials.
    pub trials: u64,
    /// Frozen runs per policy.
    pub runs: u64,
    /// Each finding's count over all trials.
    pub findings: Vec<FindingCountJson>,
}

/// Reads a study's `summary.json`.
pub fn read_summary(path: &Path) -> Result<SummaryJson, ReadError> {
    super::table::read_json(path)
}
