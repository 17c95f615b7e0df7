//! The rule of `--out` and `--force` (issue 13, item 5): `--out` may be missing, empty or an
//! earlier result of the same command; a study, sweep or merge is never replaced implicitly
//! (a complete one resumes as a no-op); anything else is refused with what it holds unless
//! `--force`, which replaces it as a whole.

use crate::interrupts::names;
use crate::safety::{SMALL, STUDY_FILES, ok, same_files, snapshot, study};
use crate::{path_str as s, refused_unsharded as refused};

/// A sweep plan that ships (five points: the learners).
const PLAN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/learners.toml");

/// The files of `reproduce --runs 1` compared after a replacement (`manifest.json` and the
/// report show the command line).
const REPRODUCE_FILES: [&str; 6] = [
    "policies.csv",
    "learning.csv",
    "runs.csv",
    "summary.csv",
    "findings.json",
    "trajectories.csv",
];

fn small_study(out: &std::path::Path) -> Vec<&str> {
    [&["study"][..], &SMALL, &["--out", s(out)]].concat()
}

#[test]
fn without_force_a_study_another_result_or_a_folder_is_refused_and_a_complete_resume_is_a_no_op() {
    let tmp = tempfile::tempdir().unwrap();
    let st = tmp.path().join("st");
    study(&st, &[]);
    let res = tmp.path().join("res");
    ok(&["reproduce", "--runs", "1", "--out", s(&res)]);
    let user = tmp.path().join("user");
    std::fs::create_dir(&user).unwrap();
    std::fs::write(user.join("notes.txt"), "mine\n").unwrap();
    let before = snapshot(tmp.path());
    for (args, needles) in [
        (
            small_study(&st),
            vec![s(&st), "holds a study", "--resume", "--force"],
        ),
        (
            vec!["reproduce", "--runs", "1", "--out", s(&st)],
            vec![s(&st), "a study or sweep", "--force"],
        ),
        (
            vec!["reproduce", "--runs", "1", "--out", s(&user)],
            vec![s(&user), "notes.txt", "--force"],
        ),
        (
            small_study(&res),
            vec![s(&res), "entrobot reproduce", "--force"],
        ),
        (small_study(&user), vec![s(&user), "notes.txt", "--force"]),
        (
            vec!["sweep", PLAN, "--trials", "1", "--out", s(&st)],
            vec![
                s(&st),
                "holds a study",
                "entrobot study --resume",
                "--force",
            ],
        ),
        (
            vec!["merge", s(&st), "--out", s(&res)],
            vec![s(&res), "entrobot reproduce", "--force"],
        ),
    ] {
        refused(&args, &needles);
        assert!(before == snapshot(tmp.path()), "{args:?} touched files");
        assert_eq!(names(tmp.path()), ["res", "st", "user"], "{args:?}");
    }
    // A complete study given to --resume: exit 0, and every file as it was (its manifest's
    // time and command line too); only the lock file names the new holder.
    let lock = st.join(".lock");
    let mut before = snapshot(&st);
    ok(&["study", "--resume", s(&st)]);
    let mut after = snapshot(&st);
    before.remove(&lock);
    after.remove(&lock);
    assert!(before == after, "resuming a complete study rewrote files");
    // reproduce replaces its own earlier result without --force, and can run twice.
    ok(&["reproduce", "--runs", "1", "--seed", "3", "--out", s(&res)]);
    ok(&["reproduce", "--runs", "1", "--seed", "3", "--out", s(&res)]);
    assert_eq!(names(tmp.path()), ["res", "st", "user"]);
}

#[test]
fn force_replaces_a_study_a_folder_or_another_result_as_a_whole() {
    let tmp = tempfile::tempdir().unwrap();
    // The references: fresh runs in new directories.
    let refs = tempfile::tempdir().unwrap();
    let (ref_res, ref_st) = (refs.path().join("res"), refs.path().join("st"));
    ok(&[
        "reproduce",
        "--runs",
        "1",
        "--seed",
        "4",
        "--out",
        s(&ref_res),
    ]);
    study(&ref_st, &[]);
    let (st, user, res) = (
        tmp.path().join("st"),
        tmp.path().join("user"),
        tmp.path().join("res"),
    );
    // A study of another seed, replaced by a study: the new one alone is there.
    ok(&[
        "study",
        "--trials",
        "30",
        "--runs",
        "2",
        "--seed",
        "9",
        "--out",
        s(&st),
    ]);
    std::fs::write(st.join("extra.txt"), "x\n").unwrap();
    ok(&[&["study"][..], &SMALL, &["--out", s(&st), "--force"]].concat());
    same_files(&ref_st, &st, &STUDY_FILES);
    assert!(
        !st.join("extra.txt").exists(),
        "the old study was not replaced whole"
    );
    // A study replaced by a sweep, and back.
    let sweep = ["sweep", PLAN, "--trials", "1", "--out", s(&st), "--force"];
    ok(&sweep);
    assert!(st.join("points.csv").exists() && !st.join("trials.csv").exists());
    refused(
        &sweep[..6],
        &[s(&st), "holds a sweep", "entrobot sweep --resume"],
    );
    ok(&[&["study"][..], &SMALL, &["--out", s(&st), "--force"]].concat());
    same_files(&ref_st, &st, &STUDY_FILES);
    // A user's folder, replaced by reproduce.
    std::fs::create_dir(&user).unwrap();
    std::fs::write(user.join("notes.txt"), "mine\n").unwrap();
    let force_reproduce = |out: &std::path::Path| {
        ok(&[
            "reproduce",
            "--runs",
            "1",
            "--seed",
            "4",
            "--out",
            s(out),
            "--force",
        ])
    };
    force_reproduce(&user);
    same_files(&ref_res, &user, &REPRODUCE_FILES);
    assert!(!user.join("notes.txt").exists());
    // A study replaced by reproduce, and a reproduction replaced by a merge.
    force_reproduce(&st);
    same_files(&ref_res, &st, &REPRODUCE_FILES);
    assert!(!st.join("records.jsonl").exists() && !st.join(".lock").exists());
    ok(&["reproduce", "--runs", "1", "--out", s(&res)]);
    ok(&["merge", s(&ref_st), "--out", s(&res), "--force"]);
    same_files(&ref_st, &res, &STUDY_FILES);
    assert!(!res.join("learning.csv").exists());
    // Nothing moved aside or staged is left.
    assert_eq!(names(tmp.path()), ["res", "st", "user"]);
    // --force never replaces the shards a merge reads, nor the directory it runs in.
    let before = snapshot(tmp.path());
    refused(
        &["merge", s(&res), "--out", s(&res), "--force"],
        &[s(&res), "one of the shards"],
    );
    let out = crate::entrobot()
        .current_dir(&st)
        .args(["reproduce", "--runs", "1", "--out", s(&st), "--force"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("current directory"));
    assert!(before == snapshot(tmp.path()));
}

#[test]
fn shard_runs_share_one_out_and_another_folder_is_refused_unless_force() {
    let tmp = tempfile::tempdir().unwrap();
    let sh = tmp.path().join("sh");
    study(&sh, &["--shard", "1/2"]);
    // A run beside the shards (as `merge … --out sh/merged` writes) does not stop the others.
    study(&sh.join("merged"), &[]);
    study(&sh, &["--shard", "2/2"]);
    assert_eq!(names(&sh), ["merged", "shard-1-of-2", "shard-2-of-2"]);
    // A shard is a run like any other: never replaced implicitly.
    refused(
        &[&small_study(&sh)[..], &["--shard", "2/2"]].concat(),
        &["shard-2-of-2", "--resume", "--force"],
    );
    let user = tmp.path().join("user");
    std::fs::create_dir(&user).unwrap();
    std::fs::write(user.join("notes.txt"), "mine\n").unwrap();
    let shard = [&small_study(&user)[..], &["--shard", "1/2"]].concat();
    refused(&shard, &[s(&user), "notes.txt", "--force"]);
    assert_eq!(names(&user), ["notes.txt"]);
    ok(&[&shard[..], &["--force"]].concat());
    assert_eq!(names(&user), ["notes.txt", "shard-1-of-2"]);
    same_files(
        &sh.join("shard-1-of-2"),
        &user.join("shard-1-of-2"),
        &["records.jsonl"],
    );
}
