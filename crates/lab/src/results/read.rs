//! Reading a reproduction's directory back and checking it: every file of
//! [`super::reproduce`], each error naming its file and line.

use std::path::{Path, PathBuf};

use entrobot_sim::{Action, SensorState};

use super::common::MANIFEST;
use super::reproduce::{
    FINDINGS, FindingsFile, LEARNING, MeasureSummary, Move, POLICIES, PolicyRow, RUNS,
    ReproduceManifest, ReproduceRows, RunRow, SUFFIXES, SUMMARY, SummaryRow, TRAJECTORIES,
};
use super::table::{ReadError, ReadProblem, Table, read_json};
use crate::comparison::Comparison;
use crate::findings::Finding;
use crate::measures::{Measure, SequenceMeasure};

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
    /// `findings.json`'s findings.
    pub findings: Vec<Finding>,
    /// `findings.json`'s trial index.
    pub trial: u64,
    /// `findings.json`'s comparison with the paper's trial (`None` in directories written
    /// before it existed).
    pub comparison: Option<Comparison>,
}

impl ReproduceDir {
    /// Reads every file that the report uses from `dir`, refusing the first problem with its
    /// file and line.
    pub fn read(dir: &Path) -> Result<ReproduceDir, ReadError> {
        let manifest_path = dir.join(MANIFEST);
        // A study's or sweep's manifest (`kind`): its directory has pages of its own.
        let head: serde_json::Value = read_json(&manifest_path)?;
        let other = match head.get("kind").and_then(|k| k.as_str()) {
            Some("study") => Some(
                "this is a study directory: its page is study.html (written by entrobot study)",
            ),
            Some("sweep") => Some(
                "this is a sweep directory: its results are points.csv, summary.txt and figures/sweep.svg (written by entrobot sweep)",
            ),
            _ => None,
        };
        if let Some(what) = other {
            return Err(ReadError::new(
                &manifest_path,
                None,
                ReadProblem::OtherKind(what),
            ));
        }
        let manifest: ReproduceManifest = serde_json::from_value(head)
            .map_err(|e| ReadError::new(&manifest_path, None, ReadProblem::Json(e.to_string())))?;
        let policies = read_policies(&dir.join(POLICIES))?;
        let learning = read_moves(&dir.join(LEARNING), true)?;
        let traj = read_moves(&dir.join(TRAJECTORIES), false)?;
        let summary = read_summary(&dir.join(SUMMARY))?;
        let FindingsFile {
            findings,
            trial,
            comparison,
            ..
        } = read_json(&dir.join(FINDINGS))?;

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
            trial,
            comparison,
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
