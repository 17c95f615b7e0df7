//! Reading a reproduction's directory back and checking it: every file of
//! [`super::reproduce`], each error naming its file and line.

use std::path::{Path, PathBuf};

use entrobot_sim::{Action, SensorState};

use super::common::MANIFEST;
use super::consistency::{check_findings, check_runs, check_summary, inconsistent, key_line};
use super::read_moves::{read_trajectories, stream_learning};
use super::reproduce::{
    FINDINGS, FindingsFile, LEARNING, MeasureSummary, Move, POLICIES, PolicyRow, RUNS,
    ReproduceManifest, ReproduceRows, RunRow, SUFFIXES, SUMMARY, SummaryRow, TRAJECTORIES,
};
use super::table::{ReadError, ReadProblem, Table, read_json, read_text};
use crate::comparison::Comparison;
use crate::findings::Finding;
use crate::measures::{Measure, SequenceMeasure};
use crate::{ConfigError, EvaluatedPolicies};

/// What the report keeps of `learning.csv`, which can hold millions of moves: the file is
/// validated record by record when the directory is read, and its moves are streamed again
/// when a page needs them ([`ReproduceDir::learning_moves`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Learning {
    /// Moves in the file (the sum of `policies.csv`'s `T`).
    pub moves: u64,
    /// How often each state (by bitmask) was met at the decision points.
    pub state_counts: [u64; 16],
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
    /// `learning.csv`, validated: its length and state counts (the moves themselves through
    /// [`ReproduceDir::learning_moves`]).
    pub learning: Learning,
    /// `trajectories.csv`: the first evaluation run of each policy, by policy number.
    pub trajectories: Vec<(u32, Vec<Move>)>,
    /// `summary.csv`, in policy order.
    pub summary: Vec<SummaryRow>,
    /// `findings.json`'s findings.
    pub findings: Vec<Finding>,
    /// `findings.json`'s trial index.
    pub trial: u64,
    /// `findings.json`'s comparison with the paper's trial (`None` in directories written
    /// before it existed).
    pub comparison: Option<Comparison>,
}

impl ReproduceDir {
    /// Reads every file that the report uses from `dir` and checks them with the rules that
    /// wrote them (the manifest's configuration as `--config` checks one, every file against
    /// `policies.csv`, `runs.csv` against `summary.csv`), refusing the first problem with its
    /// file and line. `learning.csv` and `runs.csv` are streamed, not held.
    pub fn read(dir: &Path) -> Result<ReproduceDir, ReadError> {
        let manifest = read_manifest(&dir.join(MANIFEST))?;
        let policies = read_policies(&dir.join(POLICIES))?;
        let mut state_counts = [0u64; 16];
        let moves = stream_learning(&dir.join(LEARNING), &policies, history(&manifest), |m| {
            state_counts[m.state as usize] += 1;
        })?;
        let trajectories = read_trajectories(
            &dir.join(TRAJECTORIES),
            &policies,
            manifest.config.evaluation.moves,
        )?;
        let summary = read_summary(&dir.join(SUMMARY))?;
        check_summary(&dir.join(SUMMARY), &summary, &policies, &manifest)?;
        check_runs(&dir.join(RUNS), &summary)?;
        let findings_path = dir.join(FINDINGS);
        let file: FindingsFile = read_json(&findings_path)?;
        check_findings(&findings_path, &file, &manifest, policies.len())?;
        let FindingsFile {
            findings,
            trial,
            comparison,
            ..
        } = file;
        Ok(ReproduceDir {
            dir: dir.to_path_buf(),
            manifest,
            policies,
            learning: Learning {
                moves,
                state_counts,
            },
            trajectories,
            summary,
            findings,
            trial,
            comparison,
        })
    }

    /// Reads every file, `runs.csv` and all of `learning.csv` too, as the rows they were
    /// written from.
    pub fn read_rows(dir: &Path) -> Result<ReproduceRows, ReadError> {
        let d = ReproduceDir::read(dir)?;
        let mut learning = Vec::with_capacity(d.learning.moves as usize);
        d.learning_moves(|m| learning.push(*m))?;
        Ok(ReproduceRows {
            findings: read_json(&dir.join(FINDINGS))?,
            runs: read_runs(&dir.join(RUNS))?,
            trajectories: d.trajectories.into_iter().flat_map(|(_, v)| v).collect(),
            manifest: d.manifest,
            policies: d.policies,
            learning,
            summary: d.summary,
        })
    }

    /// Streams every move of `learning.csv`, in order, to `each`, checking the file again
    /// as [`ReproduceDir::read`] did (it may have changed since).
    pub fn learning_moves(&self, mut each: impl FnMut(&Move)) -> Result<(), ReadError> {
        let path = self.dir.join(LEARNING);
        let n = stream_learning(&path, &self.policies, history(&self.manifest), |m| each(m))?;
        if n != self.learning.moves {
            return Err(ReadError::new(
                &path,
                None,
                ReadProblem::Inconsistent(format!(
                    "changed while it was read ({n} moves, {} before)",
                    self.learning.moves
                )),
            ));
        }
        Ok(())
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
        self.learning.state_counts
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

/// Whether the policies of `policies.csv` are the learning history (then `learning.csv`'s
/// policy column numbers them); with `evaluation.policies = "checkpoints"` they are the
/// checkpoints, and `learning.csv` numbers the history's policies, which the directory does
/// not list.
fn history(manifest: &ReproduceManifest) -> bool {
    manifest.config.evaluation.policies == EvaluatedPolicies::History
}

/// `manifest.json`: a reproduction's (a study's or sweep's is refused with where its pages
/// are), its configuration one that `--config` accepts, its seed that configuration's.
fn read_manifest(path: &Path) -> Result<ReproduceManifest, ReadError> {
    // A study's or sweep's manifest (`kind`): its directory has pages of its own.
    let head: serde_json::Value = read_json(path)?;
    let other = match head.get("kind").and_then(|k| k.as_str()) {
        Some("study") => {
            Some("this is a study directory: its page is study.html (written by entrobot study)")
        }
        Some("sweep") => Some(
            "this is a sweep directory: its results are points.csv, summary.txt and figures/sweep.svg (written by entrobot sweep)",
        ),
        _ => None,
    };
    if let Some(what) = other {
        return Err(ReadError::new(path, None, ReadProblem::OtherKind(what)));
    }
    let manifest: ReproduceManifest = serde_json::from_value(head)
        .map_err(|e| ReadError::new(path, None, ReadProblem::Json(e.to_string())))?;
    if let Err(e) = manifest.config.clone().validate() {
        let key = e.key().map(|k| format!("config.{k}"));
        let line = match &key {
            Some(k) => key_line(&read_text(path)?, k),
            None => None,
        };
        let message = match e {
            ConfigError::Range { param, .. } => param.to_string(),
            e => e.to_string(),
        };
        return Err(ReadError::new(path, line, ReadProblem::Config(message)));
    }
    if manifest.seed != manifest.config.seed {
        return Err(inconsistent(
            path,
            key_line(&read_text(path)?, "seed"),
            format!(
                "seed {} differs from the configuration's seed {}",
                manifest.seed, manifest.config.seed
            ),
        ));
    }
    Ok(manifest)
}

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
        let row = PolicyRow {
            number,
            first_move: t.parse(*line, rec, cf, "first_move")?,
            moves: t.parse(*line, rec, ct, "T")?,
            actions,
        };
        // Each policy takes effect where the one before it ends; the first at move 0.
        let starts = out
            .last()
            .map_or(Some(0), |p: &PolicyRow| p.first_move.checked_add(p.moves));
        if starts != Some(row.first_move) {
            return Err(t.err(
                *line,
                ReadProblem::Inconsistent(format!(
                    "column `first_move`: {} where the policy before it ends at move {}",
                    row.first_move,
                    starts.map_or("past 2^64".to_string(), |s| s.to_string())
                )),
            ));
        }
        out.push(row);
    }
    if out.is_empty() {
        return Err(ReadError::new(path, None, ReadProblem::NoRows("policies")));
    }
    Ok(out)
}

/// Whether a table has the sequence measures' columns.
fn has_sequence_columns(t: &Table, suffix: &str) -> bool {
    let first = format!("{}{suffix}", SequenceMeasure::ALL[0].key());
    t.header().contains(&first)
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
