//! The files of a checkpoints result ([`crate::checkpoints`]), the tidy files of a study of
//! one trial: `checkpoints.csv` (checkpoint, step, spec — the `policies.csv` of a training
//! run), `runs.csv`, `summary.csv`, `effects.csv`, `findings.json` and `manifest.json` with
//! `"kind": "checkpoints"`. All are staged and renamed into place together (nothing is
//! written on an error). [`read_checkpoints`] reads a directory back and validates it: the
//! manifest's kind and shape, every run, and that `summary.csv`, `effects.csv` and
//! `findings.json` are exactly what the runs give.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::{Invocation, Transaction};
use crate::checkpoints::{Analysis, CheckpointRuns, Checkpoints, KIND, analyse};
use crate::effects::EFFECTS;
use crate::measures::Measure;

/// `manifest.json` of a checkpoints result.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Manifest {
    kind: String,
    tool: String,
    version: String,
    #[serde(default)]
    git_describe: String,
    #[serde(default)]
    rustc: String,
    #[serde(default)]
    target: String,
    seed: u64,
    trial: u64,
    checkpoints: u64,
    runs: u64,
    moves: u64,
    env: String,
    binnings: std::collections::BTreeMap<String, String>,
    states_met: u64,
    #[serde(default)]
    invocation: Option<serde_json::Value>,
}

/// The columns of `effects.csv` after `trial` (as a study's): each effect, then `<key>_se`.
fn effect_columns() -> Vec<String> {
    EFFECTS
        .iter()
        .flat_map(|k| [k.key(), format!("{}_se", k.key())])
        .collect()
}

/// The files derived from the runs (every file but the manifest), by name.
const DERIVED: [&str; 3] = ["summary.csv", "effects.csv", "findings.json"];

fn cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

fn csv_bytes(rows: impl IntoIterator<Item = Vec<String>>) -> Vec<u8> {
    let mut buf = Vec::new();
    {
        let mut w = csv::Writer::from_writer(&mut buf);
        for row in rows {
            w.write_record(&row).expect("writing to memory");
        }
        w.flush().expect("writing to memory");
    }
    buf
}

/// Every file of `c` but the manifest, as `(name, bytes)`.
fn render(c: &Checkpoints, a: &Analysis) -> Vec<(&'static str, Vec<u8>)> {
    let mut out = Vec::new();
    let mut rows = vec![vec!["checkpoint".to_string(), "step".into(), "spec".into()]];
    rows.extend(c.checkpoints.iter().map(|cp| {
        vec![
            cp.checkpoint.to_string(),
            cp.step.to_string(),
            cp.spec.clone().unwrap_or_default(),
        ]
    }));
    out.push(("checkpoints.csv", csv_bytes(rows)));

    let mut header = vec!["checkpoint".to_string(), "run".into()];
    header.extend(Measure::ALL.iter().map(|m| m.key().to_string()));
    let mut rows = vec![header];
    for cp in &c.checkpoints {
        for (i, r) in cp.runs.iter().enumerate() {
            let mut row = vec![cp.checkpoint.to_string(), i.to_string()];
            row.extend(r.iter().map(|&v| cell(v)));
            rows.push(row);
        }
    }
    out.push(("runs.csv", csv_bytes(rows)));

    let mut header = vec!["checkpoint".to_string(), "step".into(), "runs".into()];
    for m in Measure::ALL {
        for suffix in ["first", "mean", "ci95"] {
            header.push(format!("{}_{suffix}", m.key()));
        }
    }
    header.extend(["predicted_H_action".into(), "predicted_H_state".into()]);
    let mut rows = vec![header];
    for (cp, p) in c.checkpoints.iter().zip(&a.points) {
        let mut row = vec![
            cp.checkpoint.to_string(),
            cp.step.to_string(),
            cp.runs.len().to_string(),
        ];
        for m in Measure::ALL {
            if a.measured[m.index()] {
                let e = &p.measures[m.index()];
                row.push(cell(cp.runs[0][m.index()]));
                row.push(e.mean.to_string());
                row.push(cell(e.half_width()));
            } else {
                row.extend([String::new(), String::new(), String::new()]);
            }
        }
        row.push(cp.predicted_h_action.to_string());
        row.push(cp.predicted_h_state.to_string());
        rows.push(row);
    }
    out.push(("summary.csv", csv_bytes(rows)));

    let mut header = vec!["trial".to_string()];
    header.extend(effect_columns());
    let mut row = vec![c.trial.to_string()];
    row.extend(a.effects.iter().flat_map(|e| [cell(e.value), cell(e.se)]));
    out.push(("effects.csv", csv_bytes([header, row])));

    #[derive(Serialize)]
    struct FindingsFile<'a> {
        kind: &'static str,
        seed: u64,
        trial: u64,
        checkpoints: usize,
        runs: u64,
        findings: &'a [crate::findings::Finding],
    }
    let mut s = serde_json::to_string_pretty(&FindingsFile {
        kind: KIND,
        seed: c.seed,
        trial: c.trial,
        checkpoints: c.checkpoints.len(),
        runs: c.runs,
        findings: &a.findings,
    })
    .expect("findings serialise");
    s.push('\n');
    out.push(("findings.json", s.into_bytes()));
    out
}

/// A checkpoints result that cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The result itself is invalid.
    #[error(transparent)]
    Invalid(#[from] crate::checkpoints::CheckpointsError),
    /// A file could not be written.
    #[error(transparent)]
    Output(#[from] super::WriteError),
}

/// Writes every file of `c` into `dir` (created if missing), all or nothing; returns the
/// analysis.
pub fn write_checkpoints(
    dir: &Path,
    c: &Checkpoints,
    invocation: Option<Invocation>,
) -> Result<Analysis, WriteError> {
    let a = analyse(c)?;
    let b = crate::provenance::BUILD;
    let manifest = Manifest {
        kind: KIND.into(),
        tool: "entrobot".into(),
        version: crate::provenance::VERSION.into(),
        git_describe: b.git_describe.into(),
        rustc: b.rustc.into(),
        target: b.target.into(),
        seed: c.seed,
        trial: c.trial,
        checkpoints: c.checkpoints.len() as u64,
        runs: c.runs,
        moves: c.moves,
        env: c.env.clone(),
        binnings: c.binnings.clone(),
        states_met: c.states_met,
        invocation: invocation.map(|i| serde_json::to_value(i).expect("serialisable")),
    };
    // An earlier checkpoints result in `dir` is replaced as a whole; anything else there is
    // left untouched (the commit refuses a non-empty directory it may not replace).
    let replace = holds_checkpoints(dir);
    let mut tx = Transaction::whole(dir, replace)?;
    tx.json("manifest.json", &manifest)?;
    for (name, bytes) in render(c, &a) {
        tx.bytes(name, &bytes)?;
    }
    tx.commit()?;
    Ok(a)
}

/// Whether `dir` holds a checkpoints result (its manifest says so).
fn holds_checkpoints(dir: &Path) -> bool {
    std::fs::read_to_string(dir.join("manifest.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .is_some_and(|v| v.get("kind").and_then(|k| k.as_str()) == Some(KIND))
}

/// A checkpoints directory that cannot be read, or is not consistent.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ReadError(pub String);

fn read(dir: &Path, name: &str) -> Result<Vec<u8>, ReadError> {
    let path = dir.join(name);
    std::fs::read(&path).map_err(|e| ReadError(format!("{}: {e}", path.display())))
}

fn records(dir: &Path, name: &str, header: &[String]) -> Result<Vec<Vec<String>>, ReadError> {
    let path = dir.join(name).display().to_string();
    let bytes = read(dir, name)?;
    let mut r = csv::Reader::from_reader(bytes.as_slice());
    let found: Vec<String> = r
        .headers()
        .map_err(|e| ReadError(format!("{path}: {e}")))?
        .iter()
        .map(str::to_string)
        .collect();
    if found != header {
        return Err(ReadError(format!(
            "{path}: header {found:?}, expected {header:?}"
        )));
    }
    let mut out = Vec::new();
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| ReadError(format!("{path}: {e}")))?;
        if rec.len() != header.len() {
            return Err(ReadError(format!(
                "{path}: row {} has {} cells",
                i + 2,
                rec.len()
            )));
        }
        out.push(rec.iter().map(str::to_string).collect());
    }
    Ok(out)
}

fn number<T: std::str::FromStr>(
    path: &str,
    row: usize,
    col: &str,
    s: &str,
) -> Result<T, ReadError> {
    s.parse()
        .map_err(|_| ReadError(format!("{path}: row {row}, {col} = {s:?} is not a number")))
}

/// Reads and validates the checkpoints result in `dir`.
pub fn read_checkpoints(dir: &Path) -> Result<Checkpoints, ReadError> {
    let mpath = dir.join("manifest.json").display().to_string();
    let m: serde_json::Value = serde_json::from_slice(&read(dir, "manifest.json")?)
        .map_err(|e| ReadError(format!("{mpath}: {e}")))?;
    if m.get("kind").and_then(|k| k.as_str()) != Some(KIND) {
        return Err(ReadError(format!(
            "{mpath}: kind is {}, not \"{KIND}\" (not a checkpoints result)",
            m.get("kind").map_or("missing".into(), |k| k.to_string())
        )));
    }
    let m: Manifest = serde_json::from_value(m).map_err(|e| ReadError(format!("{mpath}: {e}")))?;

    let cpath = dir.join("checkpoints.csv").display().to_string();
    let head = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let cps = records(
        dir,
        "checkpoints.csv",
        &head(&["checkpoint", "step", "spec"]),
    )?;
    if cps.len() as u64 != m.checkpoints {
        return Err(ReadError(format!(
            "{cpath}: {} checkpoints, the manifest says {}",
            cps.len(),
            m.checkpoints
        )));
    }
    let mut checkpoints = Vec::new();
    for (i, row) in cps.iter().enumerate() {
        checkpoints.push(CheckpointRuns {
            checkpoint: number(&cpath, i + 2, "checkpoint", &row[0])?,
            step: number(&cpath, i + 2, "step", &row[1])?,
            spec: (!row[2].is_empty()).then(|| row[2].clone()),
            predicted_h_action: 0.0,
            predicted_h_state: 0.0,
            runs: Vec::new(),
        });
    }

    let rpath = dir.join("runs.csv").display().to_string();
    let mut header = head(&["checkpoint", "run"]);
    header.extend(Measure::ALL.iter().map(|m| m.key().to_string()));
    for (i, row) in records(dir, "runs.csv", &header)?.iter().enumerate() {
        let c: u64 = number(&rpath, i + 2, "checkpoint", &row[0])?;
        let run: usize = number(&rpath, i + 2, "run", &row[1])?;
        let Some(cp) = checkpoints.iter_mut().find(|x| x.checkpoint == c) else {
            return Err(ReadError(format!(
                "{rpath}: row {}: checkpoint {c} is not in checkpoints.csv",
                i + 2
            )));
        };
        if run != cp.runs.len() {
            return Err(ReadError(format!(
                "{rpath}: row {}: run {run} of checkpoint {c}, expected run {}",
                i + 2,
                cp.runs.len()
            )));
        }
        let mut values = [None; Measure::COUNT];
        for (j, m) in Measure::ALL.iter().enumerate() {
            let s = &row[2 + j];
            if !s.is_empty() {
                values[j] = Some(number(&rpath, i + 2, m.key(), s)?);
            }
        }
        cp.runs.push(values);
    }

    // The predictions are inputs (they need the policies); the rest of summary.csv is derived.
    let spath = dir.join("summary.csv").display().to_string();
    let summary = csv::Reader::from_reader(read(dir, "summary.csv")?.as_slice())
        .into_records()
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| ReadError(format!("{spath}: {e}")))?;
    if summary.len() != checkpoints.len() {
        return Err(ReadError(format!(
            "{spath}: {} rows, expected one per checkpoint ({})",
            summary.len(),
            checkpoints.len()
        )));
    }
    for (i, (row, cp)) in summary.iter().zip(&mut checkpoints).enumerate() {
        let n = row.len();
        if n < 2 {
            return Err(ReadError(format!("{spath}: row {} is too short", i + 2)));
        }
        cp.predicted_h_action = number(&spath, i + 2, "predicted_H_action", &row[n - 2])?;
        cp.predicted_h_state = number(&spath, i + 2, "predicted_H_state", &row[n - 1])?;
    }

    let c = Checkpoints {
        seed: m.seed,
        trial: m.trial,
        runs: m.runs,
        moves: m.moves,
        env: m.env,
        binnings: m.binnings,
        states_met: m.states_met,
        checkpoints,
    };
    let a = analyse(&c).map_err(|e| ReadError(format!("{}: {e}", dir.display())))?;
    for (name, bytes) in render(&c, &a) {
        if DERIVED.contains(&name) && read(dir, name)? != bytes {
            return Err(ReadError(format!(
                "{}: does not match the runs in runs.csv (edited, or written by another version)",
                dir.join(name).display()
            )));
        }
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::checkpoints::CheckpointRuns;

    fn result() -> Checkpoints {
        let run = |h: f64| [Some(-h), Some(h), Some(h / 2.0), Some(0.0), None, Some(h)];
        Checkpoints {
            seed: 3,
            trial: 0,
            runs: 2,
            moves: 10,
            env: "test".into(),
            binnings: [("R0".to_string(), "sign".to_string())].into(),
            states_met: 4,
            checkpoints: (1..=3)
                .map(|c| CheckpointRuns {
                    checkpoint: c,
                    step: 10 * (c - 1),
                    spec: None,
                    predicted_h_action: 0.25 * c as f64,
                    predicted_h_state: 2.0,
                    runs: vec![run(c as f64 / 3.0), run(1.0 / c as f64)],
                })
                .collect(),
        }
    }

    #[test]
    fn written_files_read_back_and_edits_are_caught() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r");
        let c = result();
        write_checkpoints(&out, &c, None).unwrap();
        assert_eq!(read_checkpoints(&out).unwrap(), c);
        let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
        assert!(runs.starts_with("checkpoint,run,total_reward,H_state,H_action,H_R0,H_R1,H_R2\n"));
        assert!(runs.contains("\n1,0,-0.3333333333333333,0.3333333333333333,0.16666666666666666,0,,0.3333333333333333\n"));
        let effects = std::fs::read_to_string(out.join("effects.csv")).unwrap();
        assert!(effects.starts_with("trial,learning_H_state,learning_H_state_se,"));

        // A summary that does not follow from the runs.
        let s = out.join("summary.csv");
        let text = std::fs::read_to_string(&s).unwrap();
        std::fs::write(&s, text.replacen("0.6666666666666666", "0.7", 1)).unwrap();
        let e = read_checkpoints(&out).unwrap_err().0;
        assert!(
            e.contains("summary.csv") && e.contains("does not match"),
            "{e}"
        );
        std::fs::write(&s, text).unwrap();
        // A run out of order, and a result of another kind.
        let r = out.join("runs.csv");
        std::fs::write(&r, runs.replacen("\n1,1,", "\n1,4,", 1)).unwrap();
        assert!(
            read_checkpoints(&out)
                .unwrap_err()
                .0
                .contains("run 4 of checkpoint 1")
        );
        std::fs::write(&r, &runs).unwrap();
        let m = out.join("manifest.json");
        let text = std::fs::read_to_string(&m).unwrap();
        std::fs::write(&m, text.replace("\"checkpoints\",", "\"study\",")).unwrap();
        assert!(
            read_checkpoints(&out)
                .unwrap_err()
                .0
                .contains("not \"checkpoints\"")
        );
    }

    #[test]
    fn nothing_is_written_for_an_invalid_result() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r");
        let mut c = result();
        c.checkpoints[2].runs.pop();
        assert!(matches!(
            write_checkpoints(&out, &c, None),
            Err(WriteError::Invalid(_))
        ));
        assert!(!out.exists());
    }
}
