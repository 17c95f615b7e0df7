//! No data lost (issue 13): `merge` refuses an `--out` that holds anything, one writer per
//! study directory (`DIR/.lock`), no output path that is an input, and a torn last line of
//! `records.jsonl` dropped by `--resume`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command as StdCommand, Stdio};
use std::time::{Duration, Instant};

use crate::{SLURM, path_str as s, refused_unsharded as refused, run_unsharded as run};

pub(crate) const SMALL: [&str; 6] = ["--trials", "24", "--runs", "3", "--seed", "7"];

/// The files whose bytes a resumed study must share with an uninterrupted one.
pub(crate) const STUDY_FILES: [&str; 6] = [
    "records.jsonl",
    "trials.csv",
    "by_time.csv",
    "findings.csv",
    "summary.json",
    "summary.txt",
];

pub(crate) fn ok(args: &[&str]) -> (String, String) {
    let out = run(args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "entrobot {args:?} failed: {err}");
    (String::from_utf8(out.stdout).unwrap(), err)
}

/// Every file under `dir` (hidden ones too) with its bytes.
pub(crate) fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut all = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                all.insert(p.clone(), std::fs::read(&p).unwrap());
            }
        }
    }
    all
}

pub(crate) fn same_files(a: &Path, b: &Path, files: &[&str]) {
    for f in files {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap_or_else(|e| panic!("{}: {e}", a.join(f).display())),
            std::fs::read(b.join(f)).unwrap_or_else(|e| panic!("{}: {e}", b.join(f).display())),
        );
        assert!(
            x == y,
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

pub(crate) fn study(dir: &Path, extra: &[&str]) {
    let mut args = vec!["study"];
    args.extend(SMALL);
    args.extend(["--out", s(dir)]);
    args.extend(extra);
    ok(&args);
}

#[test]
fn merge_refuses_an_out_that_holds_a_run_shards_or_anything_else() {
    let tmp = tempfile::tempdir().unwrap();
    let sh = tmp.path().join("sh");
    study(&sh, &["--shard", "1/2"]);
    study(&sh, &["--shard", "2/2"]);
    // An interrupted study's records: the hours of work a merge must not replace.
    let run_dir = tmp.path().join("run");
    study(&run_dir, &[]);
    let user = tmp.path().join("user");
    std::fs::create_dir_all(&user).unwrap();
    std::fs::write(user.join("notes.txt"), "mine\n").unwrap();
    let other_shards = tmp.path().join("other");
    study(&other_shards, &["--shard", "1/2"]);
    for (out, what) in [
        (&run_dir, "a study or sweep (records.jsonl)"),
        (&other_shards, "shard directories of a study or sweep"),
        (&user, "1 entries (such as `notes.txt`)"),
        (&sh, "shard directories of a study or sweep"),
    ] {
        let before = snapshot(tmp.path());
        refused(&["merge", s(&sh), "--out", s(out)], &[s(out), what]);
        assert_eq!(
            before,
            snapshot(tmp.path()),
            "merge over {} touched files",
            out.display()
        );
    }
    // A missing or empty --out is written.
    let empty = tmp.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    ok(&["merge", s(&sh), "--out", s(&empty)]);
    same_files(&run_dir, &empty, &STUDY_FILES);
}

pub(crate) fn lock_pid(dir: &Path) -> Option<u32> {
    std::fs::read_to_string(dir.join(".lock"))
        .ok()?
        .trim()
        .parse()
        .ok()
}

pub(crate) fn record_lines(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("records.jsonl"))
        .map(|t| t.matches('\n').count())
        .unwrap_or(0)
}

#[test]
fn a_second_writer_of_a_study_directory_is_refused_with_the_holders_pid() {
    let tmp = tempfile::tempdir().unwrap();
    let args = ["--trials", "3000", "--runs", "1", "--seed", "5"];
    let part = tmp.path().join("part");
    let bin = assert_cmd::cargo::cargo_bin("entrobot");
    let spawn = |a: &[&str]| {
        StdCommand::new(&bin)
            .args(a)
            .envs(SLURM.map(|v| (v, "")))
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    // A study interrupted early, so that a resume has most of its trials to run.
    let first = spawn(
        &[
            &["study"][..],
            &args,
            &["--threads", "1", "--out", s(&part)],
        ]
        .concat(),
    );
    let t0 = Instant::now();
    while record_lines(&part) < 3 {
        assert!(t0.elapsed() < Duration::from_secs(60), "no trial recorded");
        std::thread::sleep(Duration::from_millis(2));
    }
    let status = StdCommand::new("kill")
        .args(["-INT", &first.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    assert_eq!(first.wait_with_output().unwrap().status.code(), Some(130));
    // Two resumes at once: the first takes the lock, the second is refused.
    let mut resume = spawn(&["study", "--resume", s(&part), "--threads", "1"]);
    let pid = resume.id();
    let t0 = Instant::now();
    while lock_pid(&part) != Some(pid) {
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "the resume never took {}/.lock",
            part.display()
        );
        assert!(
            resume.try_wait().unwrap().is_none(),
            "the resume ended early"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    let err = refused(
        &["study", "--resume", s(&part), "--threads", "1"],
        &[s(&part), &format!("PID {pid}")],
    );
    assert!(
        resume.try_wait().unwrap().is_none(),
        "the first resume finished before the second was refused: make the study bigger ({err})"
    );
    // Nor may a new study or a shard be started in it.
    refused(
        &[&["study"][..], &args, &["--out", s(&part)]].concat(),
        &[s(&part)],
    );
    let out = resume.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(record_lines(&part), 3001, "every trial recorded once");
    // The directory resumes (complete: a no-op) and equals an uninterrupted run.
    ok(&["study", "--resume", s(&part)]);
    let full = tmp.path().join("full");
    ok(&[&["study"][..], &args, &["--out", s(&full)]].concat());
    same_files(&full, &part, &STUDY_FILES);
}

#[test]
fn replay_refuses_an_out_that_is_one_of_its_inputs() {
    let tmp = tempfile::tempdir().unwrap();
    let res = tmp.path().join("res");
    ok(&["reproduce", "--runs", "1", "--out", s(&res)]);
    let before = snapshot(&res);
    let dotted = res.join("figures").join("..").join("policies.csv");
    for file in [res.join("learning.csv"), res.join("manifest.json"), dotted] {
        refused(
            &["replay", s(&res), "--out", s(&file)],
            &[s(&file), "inputs of replay"],
        );
        assert_eq!(
            before,
            snapshot(&res),
            "replay --out {} touched files",
            file.display()
        );
    }
    // Its own pages, and new files, are written.
    ok(&["replay", s(&res), "--out", s(&res.join("replay.html"))]);
    ok(&["replay", s(&res), "--out", s(&tmp.path().join("r.html"))]);
    // reproduce refuses a --config inside the --out it replaces as a whole.
    let config = res.join("my.toml");
    std::fs::write(&config, "seed = 3\n").unwrap();
    let before = snapshot(&res);
    refused(
        &[
            "reproduce",
            "--runs",
            "1",
            "--config",
            s(&config),
            "--out",
            s(&res),
        ],
        &["--config", "inside --out"],
    );
    assert_eq!(before, snapshot(&res));
}

#[test]
fn a_torn_last_line_is_dropped_by_resume_and_damage_elsewhere_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let good = tmp.path().join("good");
    study(&good, &[]);
    let text = std::fs::read_to_string(good.join("records.jsonl")).unwrap();
    let last_line = text
        .trim_end_matches('\n')
        .rsplit('\n')
        .next()
        .unwrap()
        .len()
        + 1;
    let with_records = |name: &str, body: &str| {
        let dir = tmp.path().join(name);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("records.jsonl"), body).unwrap();
        dir
    };
    // A disk filled up in the middle of the last append: 30 bytes of it never written.
    let torn = with_records("torn", &text[..text.len() - 30]);
    let (_, err) = ok(&["study", "--resume", s(&torn)]);
    let dropped = last_line - 30;
    assert!(
        err.contains("warning")
            && err.contains("torn")
            && err.contains(&format!("{dropped} bytes")),
        "{err}"
    );
    same_files(&good, &torn, &STUDY_FILES);
    // A study's torn tail resumed as a sweep: refused, nothing touched.
    let cut = &text[..text.len() - 30];
    let kind = with_records("kind", cut);
    refused(&["sweep", "--resume", s(&kind)], &["holds a study"]);
    assert_eq!(
        std::fs::read_to_string(kind.join("records.jsonl")).unwrap(),
        cut
    );
    // A torn tail after a damaged line: refused, nothing touched.
    let mut lines: Vec<&str> = text.lines().collect();
    let changed = lines[4].replacen("\"settle_move\":", "\"settle_move\":1", 1);
    lines[4] = &changed;
    let body = lines.join("\n") + "\n";
    let cut = &body[..body.len() - 30];
    let bad = with_records("bad", cut);
    refused(
        &["study", "--resume", s(&bad)],
        &["records.jsonl:5", "corrupted"],
    );
    assert_eq!(
        std::fs::read_to_string(bad.join("records.jsonl")).unwrap(),
        cut
    );
    // A cut line that is not the last (an end of line after it) is damage, not a torn tail.
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let n = lines[6].len() - 10;
    lines[6].truncate(n);
    let body = lines.join("\n") + "\n";
    let mid = with_records("mid", &body);
    refused(&["study", "--resume", s(&mid)], &["records.jsonl:7"]);
    assert_eq!(
        std::fs::read_to_string(mid.join("records.jsonl")).unwrap(),
        body
    );
}

/// Starts `entrobot ARGS` in the background (Slurm's variables cleared, stdout discarded).
pub(crate) fn spawn(args: &[&str]) -> std::process::Child {
    StdCommand::new(assert_cmd::cargo::cargo_bin("entrobot"))
        .args(args)
        .envs(SLURM.map(|v| (v, "")))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits (at most a minute) until `ready`, while `child` runs.
pub(crate) fn wait_until(
    child: &mut std::process::Child,
    what: &str,
    mut ready: impl FnMut() -> bool,
) {
    let t0 = Instant::now();
    while !ready() {
        assert!(t0.elapsed() < Duration::from_secs(60), "never: {what}");
        assert!(
            child.try_wait().unwrap().is_none(),
            "the command ended before: {what}"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// Sends `signal` (`INT`, `TERM`) to `child` and returns its exit code.
pub(crate) fn signal(child: std::process::Child, signal: &str) -> Option<i32> {
    let status = StdCommand::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    child.wait_with_output().unwrap().status.code()
}

#[test]
fn merge_into_an_out_locked_by_a_live_writer_is_refused_with_the_holders_pid() {
    let tmp = tempfile::tempdir().unwrap();
    let sh = tmp.path().join("sh");
    study(&sh, &["--shard", "1/2"]);
    study(&sh, &["--shard", "2/2"]);
    let busy = tmp.path().join("busy");
    let mut writer = spawn(&[
        "study",
        "--trials",
        "100000",
        "--runs",
        "1",
        "--threads",
        "1",
        "--out",
        s(&busy),
    ]);
    let pid = writer.id();
    wait_until(&mut writer, "the study took its lock", || {
        lock_pid(&busy) == Some(pid) && record_lines(&busy) >= 2
    });
    let pid_text = format!("PID {pid}");
    refused(
        &["merge", s(&sh), "--out", s(&busy)],
        &[s(&busy), &pid_text],
    );
    // The lock rule wins over --force, for every command that may replace a directory.
    for args in [
        vec!["merge", s(&sh), "--out", s(&busy), "--force"],
        vec!["reproduce", "--runs", "1", "--out", s(&busy), "--force"],
        [&["study"][..], &SMALL, &["--out", s(&busy), "--force"]].concat(),
    ] {
        refused(&args, &[s(&busy), &pid_text]);
    }
    assert!(
        writer.try_wait().unwrap().is_none(),
        "the writer finished before the refusals: make its study bigger"
    );
    assert_eq!(
        lock_pid(&busy),
        Some(pid),
        "a refusal touched the lock file"
    );
    assert_eq!(signal(writer, "INT"), Some(130));
    // Nothing of the refused commands was left beside it.
    let mut names: Vec<String> = std::fs::read_dir(tmp.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["busy", "sh"]);
}
