//! SIGINT and SIGTERM (issue 13, item 4): a command that writes removes its staging
//! directory, leaves the earlier result intact, and exits 130 on SIGINT, 143 on SIGTERM.

use std::path::Path;

use crate::path_str as s;
use crate::safety::{lock_pid, ok, record_lines, signal, snapshot, spawn, wait_until};

/// The entries of `dir` (hidden ones too), sorted.
pub(crate) fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Whether `dir` holds an entry whose name starts with `prefix`.
fn holds(dir: &Path, prefix: &str) -> bool {
    std::fs::read_dir(dir)
        .map(|d| {
            d.flatten()
                .any(|e| e.file_name().to_string_lossy().starts_with(prefix))
        })
        .unwrap_or(false)
}

#[test]
fn reproduce_and_report_stopped_by_a_signal_while_writing_leave_the_old_result_and_no_staging() {
    let tmp = tempfile::tempdir().unwrap();
    let res = tmp.path().join("res");
    ok(&["reproduce", "--runs", "1", "--out", s(&res)]);
    // A learning trial of a million moves: seconds of writing learning.csv and drawing the
    // report from it, long after the staging directory appears.
    let big = tmp.path().join("big.toml");
    std::fs::write(&big, "[learning]\nmoves = 1000000\n").unwrap();
    let before = snapshot(tmp.path());
    let args = [
        "reproduce",
        "--runs",
        "1",
        "--config",
        s(&big),
        "--out",
        s(&res),
    ];
    for (sig, code) in [("INT", 130), ("TERM", 143)] {
        let mut child = spawn(&args);
        wait_until(&mut child, "reproduce staged its files", || {
            holds(tmp.path(), ".res.entrobot-staging-")
        });
        assert_eq!(signal(child, sig), Some(code), "reproduce after SIG{sig}");
        assert_eq!(names(tmp.path()), ["big.toml", "res"], "after SIG{sig}");
        assert!(
            before == snapshot(tmp.path()),
            "SIG{sig} changed the earlier result"
        );
    }
    // `report DIR` draws for seconds from a million-move learning.csv, then stages into DIR:
    // stopped, it leaves DIR as it was.
    ok(&args);
    let before = snapshot(&res);
    for (sig, code) in [("TERM", 143), ("INT", 130)] {
        let mut child = spawn(&["report", s(&res)]);
        let t0 = std::time::Instant::now();
        wait_until(&mut child, "report ran for half a second", || {
            t0.elapsed() > std::time::Duration::from_millis(500)
        });
        assert_eq!(signal(child, sig), Some(code), "report after SIG{sig}");
        assert!(!holds(&res, ".entrobot-"), "a staging directory is left");
        assert!(before == snapshot(&res), "SIG{sig} changed the results");
    }
}

#[test]
fn a_study_stopped_by_sigterm_exits_143_and_resumes() {
    let tmp = tempfile::tempdir().unwrap();
    let part = tmp.path().join("part");
    let args = ["--trials", "3000", "--runs", "1", "--seed", "5"];
    let mut child = spawn(
        &[
            &["study"][..],
            &args,
            &["--threads", "1", "--out", s(&part)],
        ]
        .concat(),
    );
    let pid = child.id();
    wait_until(&mut child, "trials recorded", || {
        lock_pid(&part) == Some(pid) && record_lines(&part) >= 3
    });
    assert_eq!(signal(child, "TERM"), Some(143));
    assert_eq!(names(&part), [".lock", "records.jsonl"]);
    ok(&["study", "--resume", s(&part)]);
    assert_eq!(record_lines(&part), 3001);
}
