//! `entrobot report` and `entrobot replay` end to end, and the report files that
//! `reproduce` writes.

use std::path::Path;

use assert_cmd::Command;

fn entrobot() -> Command {
    Command::cargo_bin("entrobot").unwrap()
}

fn reproduce(dir: &Path, extra: &[&str]) {
    let out = entrobot()
        .args(["reproduce", "--seed", "1", "--runs", "3", "--out"])
        .arg(dir)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

const DERIVED: [&str; 14] = [
    "figures/arena.svg",
    "figures/states.svg",
    "figures/entropy.svg",
    "figures/reward-entropy.svg",
    "figures/total-reward.svg",
    "figures/predicted.svg",
    "figures/arena.png",
    "figures/states.png",
    "figures/entropy.png",
    "figures/reward-entropy.png",
    "figures/total-reward.png",
    "figures/predicted.png",
    "report.html",
    "replay.html",
];

/// Every file in `dir`, recursively, relative.
fn listing(dir: &Path) -> Vec<String> {
    let mut v = Vec::new();
    fn walk(base: &Path, d: &Path, v: &mut Vec<String>) {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, v);
            } else {
                v.push(p.strip_prefix(base).unwrap().display().to_string());
            }
        }
    }
    walk(dir, dir, &mut v);
    v.sort();
    v
}

#[test]
fn reproduce_writes_the_report_and_report_redraws_it_identically() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("r");
    reproduce(&dir, &[]);
    for f in DERIVED {
        assert!(dir.join(f).is_file(), "{f} missing");
    }
    let before: Vec<Vec<u8>> = DERIVED
        .iter()
        .map(|f| std::fs::read(dir.join(f)).unwrap())
        .collect();
    std::fs::remove_dir_all(dir.join("figures")).unwrap();
    std::fs::remove_file(dir.join("report.html")).unwrap();
    let out = entrobot().arg("report").arg(&dir).output().unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("14 files written"));
    for (f, b) in DERIVED.iter().zip(before) {
        assert_eq!(std::fs::read(dir.join(f)).unwrap(), b, "{f} differs");
    }
    // No temporary files left behind.
    assert!(listing(&dir).iter().all(|f| !f.contains(".tmp")));
}

#[test]
fn a_single_run_is_a_normal_run() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("r");
    let out = entrobot()
        .args(["reproduce", "--runs", "1", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success());
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    // One run has no interval: bare values (issue 14 item 5), never `3.125 ± –`.
    assert!(!html.contains("± –"));
    assert!(!html.contains("as mean ± 95% half-width"));
}

#[test]
fn replay_of_a_policy_and_of_the_learning_trial() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("r");
    reproduce(&dir, &[]);
    let out = entrobot()
        .args(["replay", "--policy", "3"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let p3 = std::fs::read_to_string(dir.join("replay-policy-3.html")).unwrap();
    assert!(p3.contains("\"n\":200") && p3.contains("Policy 3"));
    let file = tmp.path().join("learn.html");
    let out = entrobot()
        .args(["replay", "--learning", "--out"])
        .arg(&file)
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(
        std::fs::read(&file).unwrap(),
        std::fs::read(dir.join("replay.html")).unwrap()
    );
    // A policy that does not exist: one line, exit 2, nothing written.
    let out = entrobot()
        .args(["replay", "--policy", "99"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("--policy 99"), "{err}");
    assert!(!dir.join("replay-policy-99.html").exists());
    // --policy and --learning conflict.
    let out = entrobot()
        .args(["replay", "--policy", "1", "--learning"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Copies the lab's files of `src` into a fresh directory, with `edit` applied to `file`.
fn broken_copy(src: &Path, file: &str, edit: impl Fn(&str) -> Option<String>) -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    for f in [
        "manifest.json",
        "policies.csv",
        "learning.csv",
        "trajectories.csv",
        "runs.csv",
        "summary.csv",
        "findings.json",
    ] {
        let text = std::fs::read_to_string(src.join(f)).unwrap();
        let text = if f == file { edit(&text) } else { Some(text) };
        if let Some(t) = text {
            std::fs::write(tmp.path().join(f), t).unwrap();
        }
    }
    tmp
}

fn report_fails(dir: &Path) -> String {
    let before = listing(dir);
    let out = entrobot().arg("report").arg(dir).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert_eq!(listing(dir), before, "report wrote something");
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    err
}

#[test]
fn report_refuses_a_broken_directory_naming_file_and_line_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let src = tmp.path().join("r");
    reproduce(&src, &[]);

    let d = broken_copy(&src, "trajectories.csv", |t| {
        let mut lines: Vec<&str> = t.lines().collect();
        lines[7] = "1,6,50,63.15";
        Some(lines.join("\n") + "\n")
    });
    let err = report_fails(d.path());
    assert!(err.contains("trajectories.csv: line 8"), "{err}");

    let d = broken_copy(&src, "learning.csv", |t| {
        Some(t.replacen(",R,0,1\n", ",Q,0,1\n", 1))
    });
    let err = report_fails(d.path());
    assert!(
        err.contains("learning.csv: line 2") && err.contains("`Q`"),
        "{err}"
    );

    let d = broken_copy(&src, "summary.csv", |_| None);
    let err = report_fails(d.path());
    assert!(err.contains("summary.csv: cannot read"), "{err}");

    let d = broken_copy(&src, "manifest.json", |t| {
        Some(t[..t.len() / 2].to_string())
    });
    let err = report_fails(d.path());
    assert!(err.contains("manifest.json: line"), "{err}");

    // Not a directory at all.
    let out = entrobot()
        .arg("report")
        .arg(tmp.path().join("nowhere"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
