//! Fuzzing of the report's readers end to end (issue 13, "A fuzz target"): a fresh
//! reproduction and a fresh checkpoints result, one file mutated (byte flips, truncations,
//! inserted fragments, deleted bytes, repeated lines), read and rendered as `entrobot report`
//! does — `render` (figures, PNGs, `report.html`, `replay.html`), `replay_html` of a policy,
//! `render_checkpoints`. Each must refuse with an error or render; never a panic.
//!
//! Rendering draws PNGs, so `cargo test` runs few cases (seconds); a longer run sets the
//! case count with `ENTROBOT_FUZZ_CASES` (new inputs each run; `ENTROBOT_FUZZ_SEED=N`
//! repeats one):
//!
//! ```text
//! ENTROBOT_FUZZ_CASES=2000 cargo test --release -p entrobot-report --test fuzz_report
//! ```
//!
//! The lab's `fuzz_parsers` target runs the readers alone, many more cases.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::OnceLock;

use entrobot_fuzz_support::{Edit, cases};
use entrobot_lab::ExperimentConfig;
use entrobot_lab::checkpoints::{CheckpointRuns, Checkpoints};
use entrobot_lab::experiment::reproduce;
use entrobot_lab::results::Invocation;
use entrobot_lab::results::checkpoints::write_checkpoints;
use entrobot_lab::results::reproduce::write_reproduction;
use entrobot_report::{ReplaySource, Results};
use proptest::prelude::*;

/// Fragments inserted by [`mutate`].
const FRAGMENTS: &[&str] = &[
    ",",
    "\n",
    "\"",
    "0",
    "-1",
    "1e308",
    "1e309",
    "NaN",
    "inf",
    "18446744073709551616",
    "-0",
    "null",
    "true",
    "{",
    "]",
    "\u{0}",
    "é",
    ",,",
    "999999999",
];

/// One to three edits inserting [`FRAGMENTS`].
fn edits() -> impl Strategy<Value = Vec<Edit>> {
    entrobot_fuzz_support::edits(FRAGMENTS.len(), 3)
}

/// `bytes` with `edits` applied, inserting [`FRAGMENTS`].
fn mutate(bytes: &[u8], edits: &[Edit]) -> Vec<u8> {
    entrobot_fuzz_support::mutate(bytes, edits, FRAGMENTS)
}

const REPRODUCE_FILES: [&str; 7] = [
    "manifest.json",
    "policies.csv",
    "learning.csv",
    "trajectories.csv",
    "runs.csv",
    "summary.csv",
    "findings.json",
];

/// A small checkpoints result: three checkpoints of two runs.
fn checkpoints() -> Checkpoints {
    let run = |h: f64| [Some(-h), Some(h), Some(h / 2.0), Some(0.0), None, Some(h)];
    Checkpoints {
        seed: 3,
        trial: 0,
        runs: 2,
        moves: 10,
        env: "fuzz".into(),
        binnings: BTreeMap::from([("R0".to_string(), "sign".to_string())]),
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

/// A fresh reproduction (`rep`) and checkpoints result (`ck`), made once.
fn fixtures() -> &'static tempfile::TempDir {
    static F: OnceLock<tempfile::TempDir> = OnceLock::new();
    F.get_or_init(|| {
        let tmp = tempfile::tempdir().unwrap();
        let mut c = ExperimentConfig {
            seed: 11,
            ..Default::default()
        };
        c.evaluation.runs = 2;
        c.evaluation.moves = 50;
        c.learning.moves = 150;
        let invocation = Invocation {
            command_line: vec![],
            wall_time_s: 0.0,
        };
        write_reproduction(&tmp.path().join("rep"), &reproduce(&c, 0), invocation).unwrap();
        write_checkpoints(&tmp.path().join("ck"), &checkpoints(), None).unwrap();
        tmp
    })
}

/// Copies the fixture `name` into `to` with `file` replaced by `bytes`.
fn damaged_copy(name: &str, to: &Path, file: &str, bytes: &[u8]) {
    let from = fixtures().path().join(name);
    for e in std::fs::read_dir(&from).unwrap() {
        let e = e.unwrap();
        if e.path().is_file() {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
    std::fs::write(to.join(file), bytes).unwrap();
}

fn message(e: impl std::fmt::Display) {
    assert!(!e.to_string().trim().is_empty(), "an empty error message");
}

fn check_report(dir: &Path) {
    match Results::read(dir) {
        Ok(r) => {
            match entrobot_report::render_results(&r) {
                Ok(out) => assert!(!out.files.is_empty()),
                Err(e) => message(e),
            }
            let k = r.policies.len() as u32;
            if let Err(e) = entrobot_report::replay::replay_html(&r, ReplaySource::Policy(k)) {
                message(e);
            }
        }
        Err(e) => message(e),
    }
}

/// The files of the checkpoints fixture.
fn checkpoint_files() -> &'static [String] {
    static N: OnceLock<Vec<String>> = OnceLock::new();
    N.get_or_init(|| {
        let mut v: Vec<String> = std::fs::read_dir(fixtures().path().join("ck"))
            .unwrap()
            .map(|e| e.unwrap())
            .filter(|e| e.path().is_file())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    })
}

proptest! {
    #![proptest_config(cases(12))]

    #[test]
    fn mutated_reproductions_are_refused_or_rendered(file in 0..REPRODUCE_FILES.len(), e in edits()) {
        let name = REPRODUCE_FILES[file];
        let valid = std::fs::read(fixtures().path().join("rep").join(name)).unwrap();
        let tmp = tempfile::tempdir().unwrap();
        damaged_copy("rep", tmp.path(), name, &mutate(&valid, &e));
        check_report(tmp.path());
    }

    #[test]
    fn mutated_checkpoints_results_are_refused_or_rendered(file in any::<prop::sample::Index>(), e in edits()) {
        let files = checkpoint_files();
        let name = &files[file.index(files.len())];
        let valid = std::fs::read(fixtures().path().join("ck").join(name)).unwrap();
        let tmp = tempfile::tempdir().unwrap();
        damaged_copy("ck", tmp.path(), name, &mutate(&valid, &e));
        match entrobot_report::checkpoints::render_checkpoints(tmp.path()) {
            Ok(files) => assert!(!files.is_empty()),
            Err(e) => message(e),
        }
    }
}

#[test]
fn the_fixtures_render() {
    let r = Results::read(&fixtures().path().join("rep")).unwrap();
    assert_eq!(r.learning.moves, 150);
    entrobot_report::render_results(&r).unwrap();
    entrobot_report::checkpoints::render_checkpoints(&fixtures().path().join("ck")).unwrap();
}
