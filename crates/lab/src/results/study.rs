//! The files of `entrobot study`, `sweep` and `merge`: their names and columns (the writer in
//! [`crate::study`] takes its headers from here) and typed readers of the tables the report
//! draws from.
//!
//! A study or sweep directory holds its **journal** from the start — `manifest.json` (once
//! finished), `records.jsonl` (one checksummed line per trial) and `.lock` — and its
//! **derived files**, written together as one staged set once every trial is recorded:
//! for a study `trials.csv`, `by_time.csv`, `by_stage.csv`, `findings.csv`,
//! `findings_paper_like.csv`, `distributions.csv`, `final_policies.csv`, `summary.json`,
//! `summary.txt`; for a sweep `sweep_trials.csv`, `points.csv`, `point_findings.csv`,
//! `summary.txt`; then the report's `study.html` and `figures/`.

use std::path::Path;

use super::table::{ReadError, Table};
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
/// after the point and its swept values).
pub const FINDING_COLUMNS: [&str; 6] = [
    "finding", "holds", "trials", "fraction", "ci_low", "ci_high",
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

/// The columns of `by_time.csv` (`label` = `t`) or `by_stage.csv` (`stage`).
pub fn stat_columns(label: &str) -> Vec<String> {
    let mut h = vec![label.to_string()];
    h.extend(strings(&STAT_COLUMNS));
    h
}

/// The columns of `points.csv` for the swept `keys`.
pub fn point_columns(keys: &[String]) -> Vec<String> {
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

/// Every CSV file a finished study (`sweep_keys = None`) or sweep writes, with its columns.
pub fn csv_files(sweep_keys: Option<&[String]>) -> Vec<(&'static str, Vec<String>)> {
    match sweep_keys {
        None => vec![
            (TRIALS, trial_columns()),
            (BY_TIME, stat_columns("t")),
            (BY_STAGE, stat_columns("stage")),
            (FINDINGS, strings(&FINDING_COLUMNS)),
            (FINDINGS_PAPER_LIKE, strings(&FINDING_COLUMNS)),
            (DISTRIBUTIONS, strings(&DISTRIBUTION_COLUMNS)),
            (FINAL_POLICIES, strings(&FINAL_POLICY_COLUMNS)),
        ],
        Some(keys) => vec![
            (SWEEP_TRIALS, sweep_trial_columns(keys)),
            (POINTS, point_columns(keys)),
            (POINT_FINDINGS, point_finding_columns(keys)),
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
            })
        })
        .collect()
}

/// Reads `points.csv` of a sweep over `keys`, checking its columns.
pub fn read_points(path: &Path, keys: &[String]) -> Result<Table, ReadError> {
    let t = Table::read(path)?;
    t.expect_header(&point_columns(keys))?;
    Ok(t)
}
