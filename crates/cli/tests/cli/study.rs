//! `entrobot study`, `sweep` and `merge`: determinism over threads and shards, interruption
//! and resumption, damaged records, merge refusals, sweep plans.

use std::path::{Path, PathBuf};
use std::process::{Command as StdCommand, Stdio};
use std::time::{Duration, Instant};

use crate::{SLURM, entrobot, path_str as s, refused_unsharded as refused, run_unsharded as run};

/// The files whose bytes must not depend on threads, shards or interruptions.
const STUDY_FILES: [&str; 12] = [
    "trials.csv",
    "power.csv",
    "effects.csv",
    "by_time.csv",
    "by_stage.csv",
    "findings.csv",
    "findings_paper_like.csv",
    "distributions.csv",
    "final_policies.csv",
    "summary.json",
    "summary.txt",
    "records.jsonl",
];

fn ok(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "entrobot {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn same_files(a: &Path, b: &Path, files: &[&str]) {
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

const SMALL: [&str; 6] = ["--trials", "24", "--runs", "3", "--seed", "7"];

fn study(dir: &Path, extra: &[&str]) -> String {
    let mut args = vec!["study"];
    args.extend(SMALL);
    args.extend(["--out", s(dir)]);
    args.extend(extra);
    ok(&args)
}

/// Three shards of the small study in `root/shard-I-of-3`.
fn shards(root: &Path) -> Vec<PathBuf> {
    (1..=3)
        .map(|i| {
            let shard = format!("{i}/3");
            study(root, &["--shard", &shard]);
            root.join(format!("shard-{i}-of-3"))
        })
        .collect()
}

#[test]
fn identical_for_any_thread_count_and_after_a_merge() {
    let tmp = tempfile::tempdir().unwrap();
    let one = tmp.path().join("t1");
    let printed = study(&one, &["--threads", "1"]);
    assert!(
        printed.contains("Study: 24 learning trials (seed 7)"),
        "{printed}"
    );
    for id in ["C1", "C2s", "C2a", "C3", "C4", "C5", "C6"] {
        assert!(printed.contains(id), "{id} missing");
    }
    for t in ["2", "4"] {
        let dir = tmp.path().join(format!("t{t}"));
        assert_eq!(
            study(&dir, &["--threads", t]),
            printed.replace("t1/", &format!("t{t}/"))
        );
        same_files(&one, &dir, &STUDY_FILES);
    }
    let dirs = shards(&tmp.path().join("sh"));
    let merged = tmp.path().join("merged");
    let mut args = vec!["merge"];
    args.extend(dirs.iter().map(|d| s(d)));
    args.extend(["--out", s(&merged)]);
    let m = ok(&args);
    same_files(&one, &merged, &STUDY_FILES);
    assert_eq!(m, printed.replace("t1/", "merged/"));
    // Shards given in any order.
    let merged2 = tmp.path().join("merged2");
    ok(&[
        "merge",
        s(&dirs[2]),
        s(&dirs[0]),
        s(&dirs[1]),
        "--out",
        s(&merged2),
    ]);
    same_files(&one, &merged2, &STUDY_FILES);

    // trials.csv: one row per trial in index order; findings.csv as specified.
    // The study page and its figures (crates/report).
    let page = std::fs::read_to_string(one.join("study.html")).unwrap();
    assert!(page.contains("<svg") && page.contains("C6") && page.contains("Wilson"));
    for f in ["figures/study_entropy.svg", "figures/study_reward.svg"] {
        assert!(
            std::fs::read_to_string(one.join(f))
                .unwrap()
                .contains("<svg"),
            "{f}"
        );
    }

    let trials = std::fs::read_to_string(one.join("trials.csv")).unwrap();
    let mut lines = trials.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("trial,n_policies,settle_move,final_policy,C1,C2s,C2a,C3,C4,C5,C6")
    );
    let idx: Vec<u64> = lines
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(idx, (0..24).collect::<Vec<_>>());
    let findings = std::fs::read_to_string(one.join("findings.csv")).unwrap();
    assert!(findings.starts_with("finding,holds,trials,fraction,ci_low,ci_high,runs\nC1,"));
    assert_eq!(findings.lines().count(), 8);
    // by_time: checkpoints 0, 10, ..., 500 and final, six measures each.
    let by_time = std::fs::read_to_string(one.join("by_time.csv")).unwrap();
    assert_eq!(by_time.lines().count(), 1 + 52 * 6);
    assert!(by_time.contains("\n500,H_state,24,") && by_time.contains("\nfinal,total_reward,24,"));

    // --json prints the findings.
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "study",
        "--trials",
        "24",
        "--runs",
        "3",
        "--seed",
        "7",
        "--out",
        s(&tmp.path().join("json")),
        "--json",
    ]))
    .unwrap();
    assert_eq!(j["findings"].as_array().unwrap().len(), 7);
    assert_eq!(j["findings"][0]["finding"], "C1");
    assert_eq!(j["trials"], 24);
}

#[test]
fn a_study_trial_is_reproduce_with_that_trial() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("st");
    study(&dir, &[]);
    let trials = std::fs::read_to_string(dir.join("trials.csv")).unwrap();
    let mut r = csv::Reader::from_reader(trials.as_bytes());
    let row = r.records().nth(5).unwrap().unwrap();
    let rep = tmp.path().join("rep");
    let printed = ok(&[
        "reproduce",
        "--seed",
        "7",
        "--runs",
        "3",
        "--trial",
        "5",
        "--out",
        s(&rep),
    ]);
    assert!(
        printed.contains(&format!("trial 5, 502 moves): {} policies", &row[1])),
        "{printed}"
    );
    let findings: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(rep.join("findings.json")).unwrap()).unwrap();
    assert_eq!(findings["trial"], 5);
    for (i, f) in findings["findings"].as_array().unwrap().iter().enumerate() {
        let cell = match f["holds"].as_bool() {
            Some(true) => "1",
            Some(false) => "0",
            None => "",
        };
        assert_eq!(&row[4 + i], cell, "{}", f["id"]);
    }
}

#[test]
fn the_manifest_counts_every_simulated_move() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("st");
    study(&dir, &[]);
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    let config = &manifest["job"]["points"][0]["config"];
    let (learning, runs, moves) = (
        config["learning"]["moves"].as_u64().unwrap(),
        config["evaluation"]["runs"].as_u64().unwrap(),
        config["evaluation"]["moves"].as_u64().unwrap(),
    );
    let trials = std::fs::read_to_string(dir.join("trials.csv")).unwrap();
    let expected: u64 = csv::Reader::from_reader(trials.as_bytes())
        .records()
        .map(|r| learning + r.unwrap()[1].parse::<u64>().unwrap() * runs * moves)
        .sum();
    assert!(expected > 0);
    assert_eq!(manifest["simulated_moves"], expected);
}

#[test]
fn a_study_is_not_resumed_as_a_sweep() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("st");
    study(&dir, &[]);
    refused(
        &["sweep", "--resume", s(&dir)],
        &["holds a study", "entrobot study --resume"],
    );
}

fn record_lines(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("records.jsonl"))
        .map(|t| t.matches('\n').count())
        .unwrap_or(0)
}

#[test]
fn an_interrupted_study_resumes_to_the_same_result() {
    let tmp = tempfile::tempdir().unwrap();
    let args = ["--trials", "3000", "--runs", "1", "--seed", "3"];
    let full = tmp.path().join("full");
    let part = tmp.path().join("part");
    let bin = assert_cmd::cargo::cargo_bin("entrobot");
    let child = StdCommand::new(&bin)
        .arg("study")
        .args(args)
        .args(["--threads", "1", "--out", s(&part)])
        .envs(SLURM.map(|v| (v, "")))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    // Wait for a few recorded trials (the header is line 1), then interrupt.
    while record_lines(&part) < 3 {
        assert!(t0.elapsed() < Duration::from_secs(60), "no trial recorded");
        std::thread::sleep(Duration::from_millis(2));
    }
    let status = StdCommand::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(
        err.contains("interrupted") && err.contains("--resume"),
        "{err}"
    );
    let recorded = record_lines(&part) - 1;
    assert!(recorded > 0 && recorded < 3000, "{recorded}");
    // Nothing but the records yet.
    assert!(!part.join("trials.csv").exists());
    let resumed = ok(&["study", "--resume", s(&part), "--threads", "2"]);
    let fresh = ok(&[&["study"][..], &args[..], &["--out", s(&full)]].concat());
    assert_eq!(resumed.replace("part/", "full/"), fresh);
    same_files(&full, &part, &STUDY_FILES);
    // A finished study resumes to itself.
    ok(&["study", "--resume", s(&part)]);
    same_files(&full, &part, &STUDY_FILES);
}

#[test]
fn damaged_records_are_named_never_used() {
    let tmp = tempfile::tempdir().unwrap();
    let good = tmp.path().join("good");
    study(&good, &[]);
    let text = std::fs::read_to_string(good.join("records.jsonl")).unwrap();
    let damage = |name: &str, f: &dyn Fn(&str) -> String| {
        let dir = tmp.path().join(name);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("records.jsonl"), f(&text)).unwrap();
        dir
    };
    // A changed digit on line 5.
    let corrupt = damage("corrupt", &|t| {
        let mut lines: Vec<String> = t.lines().map(String::from).collect();
        lines[4] = lines[4].replacen("\"settle_move\":", "\"settle_move\":1", 1);
        lines.join("\n") + "\n"
    });
    // Cut in the middle of the last line.
    let truncated = damage("truncated", &|t| t[..t.len() - 30].to_string());
    let records = |d: &Path| d.join("records.jsonl").display().to_string();
    refused(
        &["study", "--resume", s(&corrupt)],
        &[&format!("{}:5", records(&corrupt)), "corrupted"],
    );
    // (A cut last line is a torn tail `--resume` drops: safety::a_torn_last_line_…)
    let out = tmp.path().join("m");
    refused(
        &["merge", s(&corrupt), "--out", s(&out)],
        &["corrupted", &records(&corrupt)],
    );
    refused(&["merge", s(&truncated), "--out", s(&out)], &["truncated"]);
    assert!(!out.exists(), "a refused merge wrote {}", out.display());
    assert!(!corrupt.join("trials.csv").exists());
}

#[test]
fn merge_refuses_missing_duplicate_and_mismatched_shards() {
    let tmp = tempfile::tempdir().unwrap();
    let d = shards(&tmp.path().join("sh"));
    let out = tmp.path().join("out");
    let o = s(&out);
    refused(
        &["merge", s(&d[0]), s(&d[2]), "--out", o],
        &["shard 2/3 missing", "units 8..16"],
    );
    refused(
        &["merge", s(&d[0]), s(&d[1]), "--out", o],
        &["shard 3/3 missing"],
    );
    refused(
        &["merge", s(&d[0]), s(&d[1]), s(&d[1]), s(&d[2]), "--out", o],
        &["are both shard 2/3"],
    );
    // A shard of another seed.
    let other = tmp.path().join("other");
    ok(&[
        "study",
        "--trials",
        "24",
        "--runs",
        "3",
        "--seed",
        "8",
        "--out",
        s(&other),
        "--shard",
        "2/3",
    ]);
    refused(
        &[
            "merge",
            s(&d[0]),
            s(&other.join("shard-2-of-3")),
            s(&d[2]),
            "--out",
            o,
        ],
        &["different job"],
    );
    // An interrupted (incomplete) shard.
    let text = std::fs::read_to_string(d[1].join("records.jsonl")).unwrap();
    let cut: Vec<&str> = text.lines().take(3).collect();
    let part = tmp.path().join("part");
    std::fs::create_dir_all(&part).unwrap();
    std::fs::write(part.join("records.jsonl"), cut.join("\n") + "\n").unwrap();
    refused(
        &["merge", s(&d[0]), s(&part), s(&d[2]), "--out", o],
        &["incomplete", "--resume"],
    );
    refused(
        &["merge", s(&tmp.path().join("nope")), "--out", o],
        &["nope"],
    );
    assert!(!out.exists());
}

#[test]
fn slurm_variables_choose_the_shard() {
    let tmp = tempfile::tempdir().unwrap();
    let out = entrobot()
        .args([
            "study", "--trials", "24", "--runs", "3", "--seed", "7", "--out",
        ])
        .arg(tmp.path())
        .env("SLURM_ARRAY_TASK_ID", "5")
        .env("SLURM_ARRAY_TASK_MIN", "4")
        .env("SLURM_ARRAY_TASK_COUNT", "3")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dir = tmp.path().join("shard-2-of-3");
    assert_eq!(record_lines(&dir), 1 + 8);
    let explicit = tmp.path().join("x");
    study(&explicit, &["--shard", "2/3"]);
    same_files(
        &dir,
        &explicit.join("shard-2-of-3"),
        &["records.jsonl", "trials.csv"],
    );
}

#[test]
fn sweeps_run_shard_and_refuse_bad_plans_before_any_work() {
    let tmp = tempfile::tempdir().unwrap();
    let plan = tmp.path().join("plan.toml");
    std::fs::write(
        &plan,
        "trials = 4\n[config]\nevaluation.runs = 2\n[grid]\n\"world.turn_noise_max\" = [0.0, 0.06, 0.12]\n[figure]\nx = \"world.turn_noise_max\"\nmeasure = \"final_H_state\"\n",
    )
    .unwrap();
    let whole = tmp.path().join("sw");
    let printed = ok(&["sweep", s(&plan), "--out", s(&whole), "--threads", "2"]);
    assert!(
        printed.contains("point 2 (world.turn_noise_max = 0.12)"),
        "{printed}"
    );
    let rows = std::fs::read_to_string(whole.join("sweep_trials.csv")).unwrap();
    assert!(rows.starts_with("point,world.turn_noise_max,trial,n_policies,"));
    assert_eq!(rows.lines().count(), 1 + 12);
    assert!(rows.contains("\n1,0.06,3,"));
    assert!(whole.join("figures/sweep.svg").is_file());
    let points = std::fs::read_to_string(whole.join("points.csv")).unwrap();
    assert_eq!(points.lines().count(), 1 + 3);
    assert!(points.starts_with("point,world.turn_noise_max,trials,"));
    // Point 1 (default noise) trial t is study trial t.
    let st = tmp.path().join("st");
    ok(&["study", "--trials", "4", "--runs", "2", "--out", s(&st)]);
    let study_rows = std::fs::read_to_string(st.join("trials.csv")).unwrap();
    for l in study_rows.lines().skip(1) {
        assert!(rows.contains(&format!("\n1,0.06,{l}\n")), "{l}");
    }
    // Sharded and merged.
    for i in 1..=2 {
        ok(&[
            "sweep",
            s(&plan),
            "--out",
            s(&tmp.path().join("shards")),
            "--shard",
            &format!("{i}/2"),
        ]);
    }
    let merged = tmp.path().join("merged");
    ok(&[
        "merge",
        s(&tmp.path().join("shards/shard-1-of-2")),
        s(&tmp.path().join("shards/shard-2-of-2")),
        "--out",
        s(&merged),
    ]);
    same_files(
        &whole,
        &merged,
        &[
            "sweep_trials.csv",
            "points.csv",
            "point_findings.csv",
            "summary.txt",
            "records.jsonl",
        ],
    );

    let bad = [
        ("[grid]\n\"world.no_such_key\" = [1.0]\n", "no_such_key"),
        (
            "[grid]\n\"world.turn_noise_max\" = []\n",
            "grid.world.turn_noise_max",
        ),
        (
            "[grid]\n\"world.turn_noise_max\" = [0.1, -1.0]\n",
            "world.turn_noise_max",
        ),
        (
            "[grid]\n\"learning.episode_length\" = [0, 5]\n",
            "learning.episode_length",
        ),
        ("[grid]\n", "empty grid"),
    ];
    for (i, (text, key)) in bad.iter().enumerate() {
        let p = tmp.path().join(format!("bad{i}.toml"));
        std::fs::write(&p, text).unwrap();
        let out = tmp.path().join(format!("bad{i}"));
        refused(&["sweep", s(&p), "--out", s(&out)], &[key]);
        assert!(!out.exists(), "a refused plan wrote {}", out.display());
    }
    // The shipped example plan is valid.
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/noise.toml");
    let out = tmp.path().join("ex");
    ok(&["sweep", s(&example), "--trials", "1", "--out", s(&out)]);
}
