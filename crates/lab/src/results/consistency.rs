//! The checks across a reproduction's files that the writer guarantees: `summary.csv`
//! against `policies.csv` and the manifest, `runs.csv` (streamed) against `summary.csv`,
//! `findings.json` against the manifest; and where a JSON key is, for messages.

use std::path::Path;

use entrobot_sim::{Policy, SensorState};

use super::reproduce::{FindingsFile, PolicyRow, ReproduceManifest, RunRow, SummaryRow};
use super::table::{ReadError, ReadProblem, Table, read_text};

/// An inconsistency in `path` (at `line`), in words.
pub(super) fn inconsistent(path: &Path, line: Option<u64>, what: String) -> ReadError {
    ReadError::new(path, line, ReadProblem::Inconsistent(what))
}

/// The 1-based line of `"leaf":` inside the object `"section":` of a JSON text (the first
/// one, else the line of `"leaf":` anywhere), for messages about a manifest's key.
pub(super) fn key_line(text: &str, key: &str) -> Option<u64> {
    let parts: Vec<&str> = key.split('.').collect();
    let mut from = 0usize;
    let mut found = None;
    for part in &parts {
        let needle = format!("\"{part}\":");
        let at = text[from..].find(&needle)? + from;
        found = Some(at);
        from = at + needle.len();
    }
    found.map(|at| text[..at].matches('\n').count() as u64 + 1)
}

/// `summary.csv` against `policies.csv` and the manifest: the same policies in the same
/// order with the same `first_move` and `T`, and `runs` the configuration's runs.
pub(super) fn check_summary(
    path: &Path,
    summary: &[SummaryRow],
    policies: &[PolicyRow],
    manifest: &ReproduceManifest,
) -> Result<(), ReadError> {
    let found: Vec<u32> = summary.iter().map(|s| s.policy).collect();
    let expected: Vec<u32> = policies.iter().map(|p| p.number).collect();
    if found != expected {
        return Err(ReadError::new(
            path,
            None,
            ReadProblem::PolicySets { found, expected },
        ));
    }
    let runs = manifest.config.evaluation.runs;
    for (i, (s, p)) in summary.iter().zip(policies).enumerate() {
        let line = Some(i as u64 + 2);
        let differs = |column: &str, found: u64, expected: u64, of: &str| {
            inconsistent(
                path,
                line,
                format!("column `{column}`: {found} where {of} has {expected}"),
            )
        };
        if s.first_move != p.first_move {
            return Err(differs(
                "first_move",
                s.first_move,
                p.first_move,
                "policies.csv",
            ));
        }
        if s.moves != p.moves {
            return Err(differs("T", s.moves, p.moves, "policies.csv"));
        }
        // The spec is the policy of policies.csv's row, in its `STATE=ACTION` form.
        let same = Policy::parse_robot(&s.spec).is_ok_and(|q| {
            SensorState::all()
                .zip(&p.actions)
                .all(|(st, a)| q.robot_label(st) == a)
        });
        if !same {
            return Err(inconsistent(
                path,
                line,
                format!(
                    "column `spec`: `{}` is not policy {} of policies.csv",
                    s.spec, p.number
                ),
            ));
        }
        if s.runs != runs {
            return Err(differs(
                "runs",
                s.runs,
                runs,
                "the manifest's evaluation.runs",
            ));
        }
        let single = runs == 1;
        if let Some(e) = s
            .measures
            .iter()
            .chain(&s.sequences)
            .position(|e| e.ci95.is_some() == single)
        {
            let keys = SummaryRow::measure_keys(!s.sequences.is_empty());
            return Err(inconsistent(
                path,
                line,
                format!(
                    "column `{}_ci95`: {} with {runs} run(s) per policy",
                    keys[e],
                    if single { "a value" } else { "empty" }
                ),
            ));
        }
    }
    Ok(())
}

/// `runs.csv`, streamed, against `summary.csv`: the header this version writes (with the
/// sequence measures exactly when the summary has them), for each policy in order its runs
/// 0, 1, …, `runs − 1`, and its run 0 the values of the summary's `_first` columns.
pub(super) fn check_runs(path: &Path, summary: &[SummaryRow]) -> Result<(), ReadError> {
    let mut rows = Table::stream(path)?;
    let sequences = summary.first().is_some_and(|s| !s.sequences.is_empty());
    rows.table.expect_header(&RunRow::header(sequences))?;
    let (mut at, mut run) = (0usize, 0u64);
    let mut last_line = 1u64;
    while let Some((line, t, rec)) = rows.next()? {
        last_line = line;
        let h = t.header();
        if at < summary.len() && run == summary[at].runs {
            (at, run) = (at + 1, 0);
        }
        let policy: u32 = t.parse(line, rec, 0, "policy")?;
        let r: u64 = t.parse(line, rec, 1, "run")?;
        let Some(s) = summary.get(at) else {
            return Err(t.err(
                line,
                ReadProblem::Inconsistent(format!(
                    "a run past the last policy's: summary.csv has {} policies",
                    summary.len()
                )),
            ));
        };
        if policy != s.policy || r != run {
            return Err(t.err(
                line,
                ReadProblem::Inconsistent(format!(
                    "policy {policy} run {r} where policy {} run {run} was expected (summary.csv: {} runs per policy)",
                    s.policy, s.runs
                )),
            ));
        }
        let firsts = s.measures.iter().chain(&s.sequences);
        for (c, e) in (2..h.len()).zip(firsts) {
            let v = t.f64(line, rec, c, &h[c])?;
            if r == 0 && v != e.first {
                return Err(t.err(
                    line,
                    ReadProblem::Inconsistent(format!(
                        "column `{}`: {v} where summary.csv's {}_first is {}",
                        h[c], h[c], e.first
                    )),
                ));
            }
        }
        run += 1;
    }
    let complete = summary.is_empty() || (at == summary.len() - 1 && run == summary[at].runs);
    if !complete {
        return Err(inconsistent(
            path,
            Some(last_line + 1),
            format!(
                "ends before every run of summary.csv's policies ({} runs per policy)",
                summary[0].runs
            ),
        ));
    }
    Ok(())
}

/// `findings.json` against the manifest and `policies.csv`: the same seed, trial, number
/// of policies and runs.
pub(super) fn check_findings(
    path: &Path,
    f: &FindingsFile,
    manifest: &ReproduceManifest,
    policies: usize,
) -> Result<(), ReadError> {
    let pairs = [
        ("seed", f.seed, manifest.seed, "the manifest"),
        ("trial", f.trial, manifest.trial, "the manifest"),
        (
            "runs",
            f.runs,
            manifest.config.evaluation.runs,
            "the manifest's evaluation.runs",
        ),
        (
            "policies",
            f.policies as u64,
            policies as u64,
            "policies.csv",
        ),
    ];
    for (key, found, expected, of) in pairs {
        if found != expected {
            let line = read_text(path).ok().and_then(|t| key_line(&t, key));
            return Err(inconsistent(
                path,
                line,
                format!("`{key}`: {found} where {of} has {expected}"),
            ));
        }
    }
    Ok(())
}
