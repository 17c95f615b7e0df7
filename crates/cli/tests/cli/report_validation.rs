//! `report DIR` and `replay DIR` check a reproduction's files with the rules that wrote
//! them (issue 13, item 11): a fresh `reproduce` result damaged one way at a time — a
//! configuration `--config` would refuse, a `state_name` that contradicts `state`, a `t`
//! that jumps, a `learning.csv` longer or shorter than the sum of `policies.csv`'s `T`, a
//! recorded run shorter than `evaluation.moves`, files whose policies, specs, runs or counts
//! disagree — is refused with exit 2, one line naming the file,
//! the line and the column, and nothing written.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use super::entrobot;

/// The files `reproduce` writes that `report` reads.
const INPUTS: [&str; 7] = [
    "manifest.json",
    "policies.csv",
    "learning.csv",
    "trajectories.csv",
    "runs.csv",
    "summary.csv",
    "findings.json",
];

/// One fresh `reproduce --seed 1 --runs 3` result, shared by the tests (never modified).
fn fresh() -> &'static Path {
    static DIR: OnceLock<(tempfile::TempDir, PathBuf)> = OnceLock::new();
    let (_, dir) = DIR.get_or_init(|| {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("r");
        let out = entrobot()
            .args(["reproduce", "--seed", "1", "--runs", "3", "--out"])
            .arg(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        (tmp, dir)
    });
    dir
}

/// A copy of the fresh result's inputs with `edit` applied to `file`'s text.
fn damaged(file: &str, edit: impl Fn(String) -> String) -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    for f in INPUTS {
        let text = std::fs::read_to_string(fresh().join(f)).unwrap();
        let text = if f == file {
            let t = edit(text.clone());
            assert_ne!(t, text, "the edit of {file} changed nothing");
            t
        } else {
            text
        };
        std::fs::write(tmp.path().join(f), text).unwrap();
    }
    tmp
}

/// Replaces line `n` (1-based) of `text` with `f` of it.
fn line(text: String, n: usize, f: impl Fn(&str) -> String) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    lines[n - 1] = f(&lines[n - 1]);
    lines.join("\n") + "\n"
}

/// Sets field `i` (0-based) of a CSV line.
fn field(l: &str, i: usize, v: &str) -> String {
    let mut f: Vec<&str> = l.split(',').collect();
    f[i] = v;
    f.join(",")
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Runs `entrobot ARGS DIR`, expecting exit 2, one line on stderr containing every needle,
/// nothing on stdout and nothing written into `dir`.
fn refused(args: &[&str], dir: &Path, needles: &[&str]) {
    let before = names(dir);
    let out = entrobot().args(args).arg(dir).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err:?} lacks {n:?}");
    }
    assert_eq!(names(dir), before, "{args:?} wrote something");
}

fn report_refuses(file: &str, edit: impl Fn(String) -> String, needles: &[&str]) {
    let d = damaged(file, edit);
    refused(&["report"], d.path(), needles);
}

#[test]
fn an_undamaged_copy_is_accepted() {
    // The copy itself is fine: every refusal below is the damage's.
    let d = damaged("manifest.json", |t| t.replace("\"tool\"", "\"tool\" "));
    let out = entrobot().arg("report").arg(d.path()).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_checkpoints_evaluation_is_reported() {
    // The shipped learners' base: the policies are checkpoints (the last with T = 0), and
    // learning.csv numbers the history's policies.
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("ck");
    let config = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/learners-base.toml");
    let out = entrobot()
        .args(["reproduce", "--runs", "2", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = entrobot().arg("report").arg(&dir).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_manifest_whose_configuration_config_would_refuse_is_refused() {
    report_refuses(
        "manifest.json",
        |t| t.replacen("\"robot_width\": 12.0", "\"robot_width\": 200.0", 1),
        &["manifest.json: line 14: ", "world.robot_width"],
    );
    report_refuses(
        "manifest.json",
        |t| t.replacen("\"runs\": 3", "\"runs\": 0", 1),
        &["manifest.json: line ", "evaluation.runs"],
    );
    // The manifest's seed is its configuration's.
    report_refuses(
        "manifest.json",
        |t| t.replacen("\"seed\": 1,", "\"seed\": 2,", 1),
        &["manifest.json: line 7: ", "seed 2"],
    );
}

#[test]
fn a_state_name_that_contradicts_its_state_is_refused() {
    report_refuses(
        "learning.csv",
        |t| line(t, 2, |l| field(l, 5, "FL")),
        &["learning.csv: line 2: ", "column `state_name`", "`FL`"],
    );
    report_refuses(
        "trajectories.csv",
        |t| line(t, 5, |l| field(l, 6, "RR")),
        &["trajectories.csv: line 5: ", "column `state_name`"],
    );
}

#[test]
fn a_learning_time_that_jumps_is_refused() {
    report_refuses(
        "learning.csv",
        |t| line(t, 4, |l| field(l, 0, "7")),
        &["learning.csv: line 4: ", "column `t`: 7 where move 2"],
    );
    report_refuses(
        "trajectories.csv",
        |t| line(t, 10, |l| field(l, 1, "100")),
        &["trajectories.csv: line 10: ", "column `t`"],
    );
}

#[test]
fn a_learning_csv_whose_length_is_not_the_sum_of_t_is_refused() {
    // One move short (the last line cut off)…
    report_refuses(
        "learning.csv",
        |t| {
            let mut lines: Vec<&str> = t.lines().collect();
            lines.pop();
            lines.join("\n") + "\n"
        },
        &[
            "learning.csv: line 503: ",
            "ends after 501 moves",
            "sum to 502",
        ],
    );
    // …or one move too many.
    report_refuses(
        "learning.csv",
        |t| {
            let last = t.lines().last().unwrap().to_string();
            t + &field(&last, 0, "502") + "\n"
        },
        &["learning.csv: line 504: ", "move 502 is past", "502 moves"],
    );
    // A T of policies.csv changed (and the next first_move with it): the learning trial no
    // longer matches.
    report_refuses(
        "policies.csv",
        |t| line(t, 10, |l| field(l, 2, "413")),
        &["learning.csv: line 504: ", "sum to 503"],
    );
}

#[test]
fn a_recorded_run_shorter_than_evaluation_moves_is_refused() {
    // The last move of policy 1's run (line 201) removed: policy 2's run starts on line 201.
    report_refuses(
        "trajectories.csv",
        |t| {
            let mut lines: Vec<&str> = t.lines().collect();
            lines.remove(200);
            lines.join("\n") + "\n"
        },
        &[
            "trajectories.csv: line 201: ",
            "policy 1's run ends after 199 moves",
            "evaluation.moves is 200",
        ],
    );
}

#[test]
fn a_move_under_the_wrong_policy_is_refused() {
    report_refuses(
        "learning.csv",
        |t| line(t, 5, |l| field(l, 9, "1")),
        &[
            "learning.csv: line 5: ",
            "column `policy`: 1 where policies.csv has policy 2 in effect at move 3",
        ],
    );
}

#[test]
fn policies_that_do_not_follow_each_other_are_refused() {
    report_refuses(
        "policies.csv",
        |t| line(t, 4, |l| field(l, 1, "5")),
        &[
            "policies.csv: line 4: ",
            "column `first_move`: 5",
            "ends at move 6",
        ],
    );
}

#[test]
fn summary_rows_that_disagree_with_policies_or_runs_are_refused() {
    report_refuses(
        "summary.csv",
        |t| line(t, 3, |l| field(l, 2, "4")),
        &[
            "summary.csv: line 3: ",
            "column `T`: 4 where policies.csv has 3",
        ],
    );
    report_refuses(
        "summary.csv",
        |t| line(t, 2, |l| field(l, 3, "5")),
        &["summary.csv: line 2: ", "column `runs`: 5"],
    );
    // The spec is the policy of policies.csv's row.
    report_refuses(
        "summary.csv",
        |t| line(t, 3, |l| l.replacen(",0=F", ",0=L", 1)),
        &[
            "summary.csv: line 3: ",
            "column `spec`: `0=L` is not policy 2",
        ],
    );
    // A policy's first run in runs.csv is the summary's `_first` value.
    report_refuses(
        "runs.csv",
        |t| line(t, 5, |l| field(l, 2, "1.5")),
        &[
            "runs.csv: line 5: ",
            "column `total_reward`: 1.5",
            "total_reward_first",
        ],
    );
    // A run missing from runs.csv.
    report_refuses(
        "runs.csv",
        |t| line(t, 3, |l| field(l, 1, "2")),
        &["runs.csv: line 3: ", "policy 1 run 2 where policy 1 run 1"],
    );
}

#[test]
fn findings_of_another_trial_are_refused() {
    report_refuses(
        "findings.json",
        |t| t.replacen("\"trial\": 0", "\"trial\": 4", 1),
        &["findings.json: line 3: ", "`trial`: 4"],
    );
}

#[test]
fn replay_checks_the_same_rules() {
    let d = damaged("learning.csv", |t| line(t, 4, |l| field(l, 0, "7")));
    refused(
        &["replay"],
        d.path(),
        &["learning.csv: line 4: ", "column `t`"],
    );
    let d = damaged("trajectories.csv", |t| line(t, 5, |l| field(l, 6, "RR")));
    refused(
        &["replay", "--policy", "1"],
        d.path(),
        &["trajectories.csv: line 5: ", "column `state_name`"],
    );
}
