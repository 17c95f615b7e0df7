//! Reading a results directory: the CSV tables and JSON files that `entrobot reproduce`
//! writes, checked column by column, with every error naming its file and line.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use entrobot_sim::{SensorState, WorldParams};
use serde::Deserialize;

/// A results directory that cannot be read: which file, which line (when known), and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{}: {message}", file.display(), line.map_or(String::new(), |l| format!(": line {l}")))]
pub struct ReadError {
    /// The file.
    pub file: PathBuf,
    /// The 1-based line of the file, when the error is on one line.
    pub line: Option<u64>,
    /// What is wrong.
    pub message: String,
}

impl ReadError {
    fn new(file: &Path, line: Option<u64>, message: impl Into<String>) -> ReadError {
        ReadError {
            file: file.to_path_buf(),
            line,
            message: message.into(),
        }
    }
}

/// The action letters, in the order of the simulator (`F L R A N`).
pub const ACTION_LETTERS: [&str; 5] = ["F", "L", "R", "A", "N"];

/// One row of `policies.csv` (the paper's Table 1).
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyRow {
    /// The policy number, from 1.
    pub number: u32,
    /// The move at which it took effect.
    pub first_move: u64,
    /// How many moves it was in effect.
    pub moves: u64,
    /// Its action in each of the 16 states, by bitmask: a letter of [`ACTION_LETTERS`] or
    /// `RAND`.
    pub actions: Vec<String>,
}

/// One move of a recorded trajectory (`learning.csv` or `trajectories.csv`): the pose before
/// the move, the state there, the action taken and its reward.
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
    /// Index of the action in [`ACTION_LETTERS`].
    pub action: u8,
    /// The reward of the move (points).
    pub reward: f64,
    /// Whether the move explored (learning trial only; `false` otherwise).
    pub explore: bool,
    /// The policy in effect (learning trial) or replayed (evaluation run).
    pub policy: u32,
}

/// A measure with its paper-style single-run value, its mean over runs and its 95%
/// half-width (absent when `runs = 1`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The first run's value (the paper's protocol).
    pub first: f64,
    /// The mean over runs.
    pub mean: f64,
    /// The 95% confidence half-width; `None` when there is a single run.
    pub ci95: Option<f64>,
}

/// The measures of `summary.csv`, by their column key.
pub const MEASURE_KEYS: [&str; 6] = [
    "total_reward",
    "H_state",
    "H_action",
    "H_R0",
    "H_R1",
    "H_R2",
];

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
    /// One estimate per entry of [`MEASURE_KEYS`], in that order.
    pub measures: Vec<Estimate>,
    /// Predicted action entropy under uniformly met states (bits).
    pub predicted_h_action: f64,
    /// Predicted state entropy under uniformly met states (bits).
    pub predicted_h_state: f64,
    /// The policy as a `STATE=ACTION` spec.
    pub spec: String,
}

impl SummaryRow {
    /// The estimate of the measure named `key` (one of [`MEASURE_KEYS`]).
    pub fn get(&self, key: &str) -> Estimate {
        let i = MEASURE_KEYS
            .iter()
            .position(|k| *k == key)
            .expect("a key of MEASURE_KEYS");
        self.measures[i]
    }
}

/// One finding of `findings.json` (SPEC §9), as the lab decided it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Finding {
    /// `C1`, `C2s`, …
    pub id: String,
    /// The claim.
    pub claim: String,
    /// Whether it applies to this trial.
    pub applies: bool,
    /// Whether it holds (`None` when it does not apply).
    pub holds: Option<bool>,
    /// The numbers that decide it.
    pub evidence: String,
}

#[derive(Deserialize)]
struct FindingsFile {
    findings: Vec<Finding>,
}

/// What `manifest.json` records.
#[derive(Debug, Clone, PartialEq)]
pub struct Manifest {
    /// The entrobot version that wrote the directory.
    pub version: String,
    /// The master seed.
    pub seed: u64,
    /// The world parameters of the configuration.
    pub world: WorldParams,
    /// Moves of the learning trial.
    pub learning_moves: u64,
    /// Frozen runs per policy.
    pub runs: u64,
    /// Moves per frozen run.
    pub evaluation_moves: u64,
    /// The full configuration, as written.
    pub config: serde_json::Value,
    /// The command line that wrote the directory.
    pub command_line: Vec<String>,
}

/// A results directory, read and checked.
#[derive(Debug, Clone)]
pub struct Results {
    /// The directory.
    pub dir: PathBuf,
    /// `manifest.json`.
    pub manifest: Manifest,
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

impl Results {
    /// Reads every file that the report uses from `dir`, refusing the first problem with its
    /// file and line.
    pub fn read(dir: &Path) -> Result<Results, ReadError> {
        let manifest = read_manifest(&dir.join("manifest.json"))?;
        let policies = read_policies(&dir.join("policies.csv"))?;
        let learning = read_moves(&dir.join("learning.csv"), true)?;
        let traj = read_moves(&dir.join("trajectories.csv"), false)?;
        let summary = read_summary(&dir.join("summary.csv"))?;
        let findings = read_findings(&dir.join("findings.json"))?;

        let numbers: Vec<u32> = policies.iter().map(|p| p.number).collect();
        let known = |n: u32| numbers.contains(&n);
        let path = dir.join("learning.csv");
        for (i, m) in learning.iter().enumerate() {
            if !known(m.policy) {
                return Err(ReadError::new(
                    &path,
                    Some(i as u64 + 2),
                    format!("policy {} is not in policies.csv", m.policy),
                ));
            }
        }
        let path = dir.join("summary.csv");
        let snum: Vec<u32> = summary.iter().map(|s| s.policy).collect();
        if snum != numbers {
            return Err(ReadError::new(
                &path,
                None,
                format!("policies {snum:?} differ from those of policies.csv {numbers:?}"),
            ));
        }
        let path = dir.join("trajectories.csv");
        let mut trajectories: Vec<(u32, Vec<Move>)> = Vec::new();
        for (i, m) in traj.into_iter().enumerate() {
            if !known(m.policy) {
                return Err(ReadError::new(
                    &path,
                    Some(i as u64 + 2),
                    format!("policy {} is not in policies.csv", m.policy),
                ));
            }
            match trajectories.last_mut() {
                Some((p, v)) if *p == m.policy => v.push(m),
                _ => trajectories.push((m.policy, vec![m])),
            }
        }
        Ok(Results {
            dir: dir.to_path_buf(),
            manifest,
            policies,
            learning,
            trajectories,
            summary,
            findings,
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

fn read_text(path: &Path) -> Result<String, ReadError> {
    std::fs::read_to_string(path)
        .map_err(|e| ReadError::new(path, None, format!("cannot read: {e}")))
}

/// A CSV table read whole, with its header index and the file line of every record.
struct Table {
    path: PathBuf,
    index: HashMap<String, usize>,
    rows: Vec<(u64, csv::StringRecord)>,
}

impl Table {
    fn read(path: &Path) -> Result<Table, ReadError> {
        let text = read_text(path)?;
        let mut r = csv::ReaderBuilder::new().from_reader(text.as_bytes());
        let line_of = |e: &csv::Error| e.position().map(|p| p.line());
        let headers = r
            .headers()
            .map_err(|e| ReadError::new(path, line_of(&e).or(Some(1)), e.to_string()))?
            .clone();
        if headers.is_empty() || (headers.len() == 1 && headers[0].is_empty()) {
            return Err(ReadError::new(path, Some(1), "empty file: no header"));
        }
        let index = headers
            .iter()
            .enumerate()
            .map(|(i, h)| (h.to_string(), i))
            .collect();
        let mut rows = Vec::new();
        for rec in r.records() {
            let rec = rec.map_err(|e| {
                let msg = match e.kind() {
                    csv::ErrorKind::UnequalLengths {
                        expected_len, len, ..
                    } => format!("{len} fields where the header has {expected_len}"),
                    _ => e.to_string(),
                };
                ReadError::new(path, line_of(&e), msg)
            })?;
            let line = rec.position().map_or(0, |p| p.line());
            rows.push((line, rec));
        }
        Ok(Table {
            path: path.to_path_buf(),
            index,
            rows,
        })
    }

    fn col(&self, name: &str) -> Result<usize, ReadError> {
        self.index
            .get(name)
            .copied()
            .ok_or_else(|| ReadError::new(&self.path, Some(1), format!("no column `{name}`")))
    }

    fn err(&self, line: u64, msg: impl Into<String>) -> ReadError {
        ReadError::new(&self.path, Some(line), msg)
    }

    fn parse<T: std::str::FromStr>(
        &self,
        line: u64,
        rec: &csv::StringRecord,
        col: usize,
        what: &str,
    ) -> Result<T, ReadError> {
        let s = rec.get(col).unwrap_or("");
        s.trim()
            .parse()
            .map_err(|_| self.err(line, format!("column `{what}`: `{s}` is not a valid value")))
    }

    fn f64(
        &self,
        line: u64,
        rec: &csv::StringRecord,
        col: usize,
        what: &str,
    ) -> Result<f64, ReadError> {
        let v: f64 = self.parse(line, rec, col, what)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(line, format!("column `{what}`: {v} is not finite")))
        }
    }
}

fn read_policies(path: &Path) -> Result<Vec<PolicyRow>, ReadError> {
    let t = Table::read(path)?;
    let (cn, cf, ct) = (t.col("policy")?, t.col("first_move")?, t.col("T")?);
    let scol: Vec<usize> = SensorState::all()
        .map(|s| t.col(&s.name()))
        .collect::<Result<_, _>>()?;
    let mut out = Vec::new();
    for (line, rec) in &t.rows {
        let mut actions = Vec::with_capacity(16);
        for (s, &c) in SensorState::all().zip(&scol) {
            let a = rec.get(c).unwrap_or("");
            if a != "RAND" && !ACTION_LETTERS.contains(&a) {
                return Err(t.err(
                    *line,
                    format!(
                        "column `{}`: `{a}` is not an action (F L R A N RAND)",
                        s.name()
                    ),
                ));
            }
            actions.push(a.to_string());
        }
        let number: u32 = t.parse(*line, rec, cn, "policy")?;
        if number as usize != out.len() + 1 {
            return Err(t.err(
                *line,
                format!("policy {number} where {} was expected", out.len() + 1),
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
        return Err(ReadError::new(path, None, "no policies"));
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
    let mut out = Vec::with_capacity(t.rows.len());
    for (line, rec) in &t.rows {
        let line = *line;
        let state: u8 = t.parse(line, rec, cs, "state")?;
        if state >= 16 {
            return Err(t.err(
                line,
                format!("column `state`: {state} is not a state (0-15)"),
            ));
        }
        let a = rec.get(ca).unwrap_or("");
        let action = ACTION_LETTERS
            .iter()
            .position(|l| *l == a)
            .ok_or_else(|| t.err(line, format!("column `action`: `{a}` is not F L R A or N")))?;
        let explore = match ce {
            None => false,
            Some(ce) => match rec.get(ce).unwrap_or("") {
                "0" => false,
                "1" => true,
                e => return Err(t.err(line, format!("column `explore`: `{e}` is not 0 or 1"))),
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
        return Err(ReadError::new(path, None, "no moves"));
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
    let mut mcols = Vec::new();
    for k in MEASURE_KEYS {
        mcols.push((
            t.col(&format!("{k}_first"))?,
            t.col(&format!("{k}_mean"))?,
            t.col(&format!("{k}_ci95"))?,
        ));
    }
    let (cpa, cps, csp) = (
        t.col("predicted_H_action")?,
        t.col("predicted_H_state")?,
        t.col("spec")?,
    );
    let mut out = Vec::new();
    for (line, rec) in &t.rows {
        let line = *line;
        let mut measures = Vec::new();
        for (k, &(a, b, c)) in MEASURE_KEYS.iter().zip(&mcols) {
            let ci_name = format!("{k}_ci95");
            let ci = match rec.get(c).unwrap_or("").trim() {
                "" => None,
                _ => Some(t.f64(line, rec, c, &ci_name)?),
            };
            measures.push(Estimate {
                first: t.f64(line, rec, a, &format!("{k}_first"))?,
                mean: t.f64(line, rec, b, &format!("{k}_mean"))?,
                ci95: ci,
            });
        }
        out.push(SummaryRow {
            policy: t.parse(line, rec, cp, "policy")?,
            first_move: t.parse(line, rec, cf, "first_move")?,
            moves: t.parse(line, rec, ct, "T")?,
            runs: t.parse(line, rec, cr, "runs")?,
            measures,
            predicted_h_action: t.f64(line, rec, cpa, "predicted_H_action")?,
            predicted_h_state: t.f64(line, rec, cps, "predicted_H_state")?,
            spec: rec.get(csp).unwrap_or("").to_string(),
        });
    }
    if out.is_empty() {
        return Err(ReadError::new(path, None, "no policies"));
    }
    Ok(out)
}

fn json_err(path: &Path, e: serde_json::Error) -> ReadError {
    ReadError::new(path, Some(e.line() as u64), e.to_string())
}

fn read_findings(path: &Path) -> Result<Vec<Finding>, ReadError> {
    let text = read_text(path)?;
    let f: FindingsFile = serde_json::from_str(&text).map_err(|e| json_err(path, e))?;
    Ok(f.findings)
}

fn read_manifest(path: &Path) -> Result<Manifest, ReadError> {
    let text = read_text(path)?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| json_err(path, e))?;
    let missing = |what: &str| ReadError::new(path, None, format!("no `{what}`"));
    // A study's or sweep's manifest (`kind`, `job`): its directory has pages of its own.
    match v.get("kind").and_then(|k| k.as_str()) {
        Some("study") => {
            return Err(ReadError::new(
                path,
                None,
                "this is a study directory: its page is study.html (written by entrobot study)",
            ));
        }
        Some("sweep") => {
            return Err(ReadError::new(
                path,
                None,
                "this is a sweep directory: its results are points.csv, summary.txt and figures/sweep.svg (written by entrobot sweep)",
            ));
        }
        _ => {}
    }
    let config = v.get("config").ok_or_else(|| missing("config"))?.clone();
    let world: WorldParams = serde_json::from_value(
        config
            .get("world")
            .cloned()
            .ok_or_else(|| missing("config.world"))?,
    )
    .map_err(|e| ReadError::new(path, None, format!("config.world: {e}")))?;
    let num = |a: &str, b: &str| {
        config
            .get(a)
            .and_then(|x| x.get(b))
            .and_then(|x| x.as_u64())
            .ok_or_else(|| missing(&format!("config.{a}.{b}")))
    };
    Ok(Manifest {
        version: v
            .get("version")
            .and_then(|x| x.as_str())
            .unwrap_or("?")
            .to_string(),
        seed: v
            .get("seed")
            .and_then(|x| x.as_u64())
            .ok_or_else(|| missing("seed"))?,
        learning_moves: num("learning", "moves")?,
        runs: num("evaluation", "runs")?,
        evaluation_moves: num("evaluation", "moves")?,
        world,
        command_line: v
            .pointer("/invocation/command_line")
            .and_then(|x| x.as_array())
            .map(|a| {
                a.iter()
                    .map(|s| s.as_str().unwrap_or("").to_string())
                    .collect()
            })
            .unwrap_or_default(),
        config,
    })
}
