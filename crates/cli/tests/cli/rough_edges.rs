//! The command line's rough edges (issue 14 items 6 and 7, issue 13 items 10 and 12):
//! analyze's continuous columns and undersampled measures, count flags in words, defaults in
//! `--help`, `learn --trial`, `reproduce --json`, one frozen run, precision, bench parts,
//! `report` on a study, `merge DIR`, `sweep --json` and the rates of a resumed study.

use std::path::Path;
use std::process::Output;

use serde_json::Value;

use crate::entrobot;

const SLURM: [&str; 3] = [
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_MIN",
    "SLURM_ARRAY_TASK_COUNT",
];

fn run_in(dir: &Path, args: &[&str]) -> Output {
    let mut c = entrobot();
    for v in SLURM {
        c.env_remove(v);
    }
    c.current_dir(dir).args(args).output().unwrap()
}

fn ok_in(dir: &Path, args: &[&str]) -> (String, String) {
    let out = run_in(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "entrobot {args:?} failed: {err}");
    (String::from_utf8(out.stdout).unwrap(), err)
}

/// Exit code 2 and stderr.
fn refused_in(dir: &Path, args: &[&str]) -> String {
    let out = run_in(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

#[test]
fn analyze_skips_counters_and_measurements_and_marks_undersampled_measures() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    ok_in(d, &["reproduce", "--runs", "1", "--out", "r"]);
    let (text, _) = ok_in(d, &["analyze", "r/learning.csv", "--json"]);
    let doc: Value = serde_json::from_str(&text).unwrap();
    let skipped: Vec<&str> = doc["skipped"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    for col in ["t", "x", "y", "heading"] {
        assert!(skipped.contains(&col), "{col} not skipped: {skipped:?}");
        assert!(doc["columns"].get(col).is_none(), "{col} analysed");
    }
    for col in ["state", "action", "policy"] {
        assert!(doc["columns"].get(col).is_some(), "{col} not analysed");
    }
    // 502 rows: H(4) of 9 states (6561 joint states) is undersampled, H(1) is not; the
    // values keep their shapes beside the new key.
    let state = &doc["columns"]["state"];
    assert!(state["block_entropy"].as_array().unwrap()[3].is_f64());
    let flags = &state["undersampled"];
    assert!(flags.get("entropy").is_none(), "{flags}");
    let h4 = &flags["block_entropy"][3];
    assert_eq!(h4["observations"], 499, "{flags}");
    assert!(h4["joint_states"].as_u64().unwrap() > 4990, "{flags}");
    assert!(flags["block_entropy"][0].is_null(), "{flags}");
    let te = &doc["pairs"]["action->state"];
    assert!(te["transfer_entropy"].is_f64());
    assert!(te["undersampled"].get("transfer_entropy").is_some(), "{te}");
    let (text, _) = ok_in(d, &["analyze", "r/learning.csv"]);
    assert!(
        text.contains("skipped (continuous): heading, reward, t, x, y"),
        "{text}"
    );
    assert!(text.contains("* undersampled: fewer than 10"), "{text}");
    // Asked for by name, the move counter is refused, saying why.
    let e = refused_in(d, &["analyze", "r/learning.csv", "--column", "t"]);
    assert!(e.contains("502 distinct numbers in 502 rows"), "{e}");
}

#[test]
fn analyze_refuses_duplicate_names_and_impossible_spaces_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("dup.csv"), "a,b,a\n1,2,3\n4,5,6\n").unwrap();
    let e = refused_in(d, &["analyze", "dup.csv"]);
    assert_eq!(
        e.trim_end(),
        "error: dup.csv: the header names column `a` twice (fields 1 and 3)"
    );
    let mut text = String::from("id\n");
    for i in 0..100_000 {
        text.push_str(&format!("label{i}\n"));
    }
    std::fs::write(d.join("big.csv"), text).unwrap();
    let e = refused_in(d, &["analyze", "big.csv", "--block", "32"]);
    assert!(
        e.contains("column `id` (100000 labels): block entropy H(4): state space too large: more than 2^64 joint states"),
        "{e}"
    );
    // 100 000 labels seen once each, every estimator (zhang was quadratic: 54 s).
    let (out, _) = ok_in(
        d,
        &[
            "analyze",
            "big.csv",
            "--block",
            "1",
            "--estimator",
            "zhang,plugin",
            "--json",
        ],
    );
    let doc: Value = serde_json::from_str(&out).unwrap();
    let h = &doc["columns"]["id"]["entropy"];
    let harmonic: f64 = (1..100_000u64).rev().map(|j| 1.0 / j as f64).sum();
    let zhang = h["zhang"].as_f64().unwrap();
    assert!((zhang - harmonic / 2f64.ln()).abs() < 1e-9, "{h}");
}

#[test]
fn count_flags_say_must_be_at_least_1() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for args in [
        &["reproduce", "--runs", "0"][..],
        &["evaluate", "--policy", "rand", "--runs", "0"],
        &["evaluate", "--policy", "rand", "--moves", "0"],
        &["learn", "--moves", "0"],
        &["bench", "--moves", "0"],
        &["bench", "--learning-moves", "0"],
        &["study", "--trials", "0"],
        &["study", "--runs", "0"],
        &["study", "--threads", "0"],
        &["sweep", "plan.toml", "--trials", "0"],
        &["analyze", "x.csv", "--history", "0"],
        &["reproduce", "--runs", "-1"],
    ] {
        let e = refused_in(d, args);
        assert!(e.contains("must be at least 1"), "{args:?}: {e}");
        assert!(!e.contains("is not in"), "{args:?}: {e}");
    }
    let e = refused_in(d, &["study", "--threads", "100000"]);
    assert!(e.contains("must be at most 1024"), "{e}");
    let e = refused_in(d, &["reproduce", "--seed", "-3"]);
    assert!(
        e.contains("'-3'") && e.contains("must be at least 0"),
        "{e}"
    );
    let e = refused_in(d, &["reproduce", "--runs", "many"]);
    assert!(e.contains("not a whole number"), "{e}");
}

#[test]
fn study_help_shows_every_default() {
    let (help, _) = ok_in(Path::new("."), &["study", "--help"]);
    // clap wraps a long help line; join the lines of each option.
    let mut options: Vec<String> = Vec::new();
    for line in help.lines() {
        if line.trim_start().starts_with("--") || line.trim_start().starts_with("-h") {
            options.push(line.trim().to_string());
        } else if let Some(last) = options.last_mut() {
            last.push(' ');
            last.push_str(line.trim());
        }
    }
    for flag in [
        "--trials",
        "--runs",
        "--power-ladder",
        "--seed",
        "--learner",
        "--threads",
        "--out",
    ] {
        let line = options
            .iter()
            .find(|l| l.starts_with(&format!("{flag} ")))
            .unwrap_or_else(|| panic!("no {flag} in {help}"));
        assert!(line.contains("[default: "), "{flag}: {line}");
    }
}

#[test]
fn learn_trial_is_reproduce_trial_and_reproduce_prints_json() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let (learn, _) = ok_in(d, &["learn", "--trial", "3", "--json"]);
    let learn: Value = serde_json::from_str(&learn).unwrap();
    assert_eq!(learn["trial"], 3);
    let (zero, _) = ok_in(d, &["learn", "--json"]);
    let zero: Value = serde_json::from_str(&zero).unwrap();
    assert_ne!(learn["policies"], zero["policies"]);
    let (text, _) = ok_in(d, &["learn", "--trial", "3"]);
    assert!(
        text.starts_with("Learning trial (seed 1, trial 3, 502 moves)"),
        "{text}"
    );

    let (rep, _) = ok_in(
        d,
        &[
            "reproduce",
            "--trial",
            "3",
            "--runs",
            "2",
            "--out",
            "r",
            "--json",
        ],
    );
    let rep: Value = serde_json::from_str(&rep).unwrap();
    let policies = rep["policies"].as_array().unwrap();
    let learned = learn["policies"].as_array().unwrap();
    assert_eq!(policies.len(), learned.len());
    for (p, l) in policies.iter().zip(learned) {
        for key in ["number", "first_move", "moves", "actions"] {
            assert_eq!(p[key], l[key], "{key}");
        }
        assert!(p["mean"]["H_action"].is_f64(), "{p}");
        assert!(p["ci95"]["H_action"].is_f64(), "{p}");
    }
    assert_eq!(
        (rep["trial"].clone(), rep["runs"].clone()),
        (3.into(), 2.into())
    );
    assert_eq!(rep["findings"].as_array().unwrap().len(), 7);
    assert!(rep["comparison"]["lines"].is_array());
    // The files are written all the same; the JSON agrees with them.
    let findings: Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("r/findings.json")).unwrap()).unwrap();
    assert_eq!(findings["findings"], rep["findings"]);
    assert!(d.join("r/report.html").is_file());
}

#[test]
fn one_frozen_run_is_said_so_and_half_widths_show_their_digits() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let (text, _) = ok_in(d, &["reproduce", "--runs", "1", "--out", "r"]);
    assert!(
        text.contains("Measures over 1 frozen run of 200 moves per policy"),
        "{text}"
    );
    assert!(
        !text.contains("frozen runs") && !text.contains("half-width"),
        "{text}"
    );
    assert!(!text.contains('±'), "{text}");
    let (text, _) = ok_in(d, &["evaluate", "--policy", "rand", "--runs", "1"]);
    assert!(text.contains("over 1 frozen run of"), "{text}");
    assert!(
        !text.contains("half-width") && !text.contains('±'),
        "{text}"
    );
    // H(A) of the random policy over 30 runs: a half-width of a few thousandths, shown.
    let (text, _) = ok_in(d, &["evaluate", "--policy", "rand", "--runs", "30"]);
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("H(A)"))
        .unwrap();
    let (mean, h) = line
        .split_whitespace()
        .nth(1)
        .unwrap()
        .split_once('±')
        .unwrap();
    let h_value: f64 = h.parse().unwrap();
    assert!(h_value > 0.0, "{line}");
    assert_eq!(
        mean.split('.').nth(1).unwrap().len(),
        h.split('.').nth(1).unwrap().len()
    );
    // evaluate prints what reproduce's table prints: two decimals unless a half-width needs
    // more, one for the reward.
    let reward = text
        .lines()
        .find(|l| l.trim_start().starts_with("reward"))
        .unwrap();
    let cell = reward.split_whitespace().nth(1).unwrap();
    assert_eq!(
        cell.split('±')
            .next()
            .unwrap()
            .split('.')
            .nth(1)
            .unwrap()
            .len(),
        1,
        "{reward}"
    );
    let h_s = text
        .lines()
        .find(|l| l.trim_start().starts_with("H(S)"))
        .unwrap();
    let cell = h_s.split_whitespace().nth(1).unwrap();
    assert!(
        cell.split('±')
            .next()
            .unwrap()
            .split('.')
            .nth(1)
            .unwrap()
            .len()
            >= 2,
        "{h_s}"
    );
}

#[test]
fn bench_refuses_parts_too_small_to_time() {
    let dir = tempfile::tempdir().unwrap();
    let e = refused_in(dir.path(), &["bench", "--moves", "10"]);
    assert!(
        e.contains("--moves 10") && e.contains("at least 16000"),
        "{e}"
    );
    assert_eq!(e.trim_end().lines().count(), 1, "{e}");
}

#[test]
fn study_directories_report_merge_and_resume_in_words() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let study = ["study", "--trials", "4", "--runs", "1", "--threads", "2"];
    let mut whole = study.to_vec();
    whole.extend(["--out", "s"]);
    ok_in(d, &whole);
    let e = refused_in(d, &["report", "s"]);
    assert!(
        e.contains("this is a study directory: its page is study.html"),
        "{e}"
    );
    assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    // Resumed when complete: this process ran nothing, and its rate says so.
    let (_, err) = ok_in(d, &["study", "--resume", "s"]);
    assert!(
        err.contains("4 were recorded before") && err.contains("this run: 0 trials"),
        "{err}"
    );
    assert!(err.contains("0 moves/s"), "{err}");
    // Shards sharing one --out: merge takes the directory that holds them.
    for shard in ["1/2", "2/2"] {
        let mut args = study.to_vec();
        args.extend(["--shard", shard, "--out", "sh"]);
        ok_in(d, &args);
    }
    ok_in(d, &["merge", "sh", "--out", "m"]);
    for f in ["summary.json", "trials.csv", "records.jsonl"] {
        assert_eq!(
            std::fs::read(d.join("s").join(f)).unwrap(),
            std::fs::read(d.join("m").join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn sweep_json_prints_each_points_summary() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("plan.toml"),
        "trials = 2\n[config]\nevaluation.runs = 1\n[grid]\n\"world.turn_noise_max\" = [0.0, 0.06]\n",
    )
    .unwrap();
    let (out, _) = ok_in(d, &["sweep", "plan.toml", "--out", "w", "--json"]);
    let doc: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        (doc["points"].clone(), doc["trials_per_point"].clone()),
        (2.into(), 2.into())
    );
    let results = doc["results"].as_array().unwrap();
    assert_eq!(results.len(), 2);
    // Each point's entry is what `study --json` prints for that point's configuration.
    std::fs::write(
        d.join("point1.toml"),
        "[evaluation]\nruns = 1\n[world]\nturn_noise_max = 0.06\n",
    )
    .unwrap();
    let (study, _) = ok_in(
        d,
        &[
            "study",
            "--config",
            "point1.toml",
            "--trials",
            "2",
            "--out",
            "p1",
            "--json",
        ],
    );
    let study: Value = serde_json::from_str(&study).unwrap();
    let mut point = results[1].clone();
    assert_eq!(point["point"], 1);
    assert_eq!(point["params"]["world.turn_noise_max"], 0.06);
    let obj = point.as_object_mut().unwrap();
    obj.remove("point");
    obj.remove("params");
    assert_eq!(point, study);
}

#[test]
fn refused_values_are_echoed_once_and_short() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("huge.toml"), "[world]\nturn_noise_max = 1e308\n").unwrap();
    let e = refused_in(d, &["learn", "--config", "huge.toml"]);
    assert!(
        e.starts_with("error: huge.toml: world.turn_noise_max = 1e308: must be at most"),
        "{e}"
    );
    assert_eq!(e.matches("turn_noise_max").count(), 1, "{e}");
    assert!(e.len() < 200, "{e}");
    std::fs::write(d.join("tiny.toml"), "[world]\nturn_noise_max = -1e-300\n").unwrap();
    let e = refused_in(d, &["learn", "--config", "tiny.toml"]);
    assert!(e.contains("= -1e-300: "), "{e}");
    assert!(e.len() < 200, "{e}");
    // Control characters of a name given on the command line are escaped, once.
    std::fs::write(d.join("a.csv"), "a\nx\ny\nx\ny\nx\n").unwrap();
    let e = refused_in(d, &["analyze", "a.csv", "--column", "b\u{1b}[2J"]);
    assert!(!e.chars().any(|c| c.is_control() && c != '\n'), "{e:?}");
    assert_eq!(e.matches("b\\u{1b}[2J").count(), 1, "{e}");
}
