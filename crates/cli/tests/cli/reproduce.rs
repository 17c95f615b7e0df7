use std::collections::BTreeMap;
use std::path::Path;

use entrobot_sim::{
    Action, Environment, RobotWorld, StreamKind, StreamPath, WorldParams, stream_seed,
};

use crate::{entrobot, ok};

const FILES: [&str; 7] = [
    "manifest.json",
    "policies.csv",
    "learning.csv",
    "trajectories.csv",
    "runs.csv",
    "summary.csv",
    "findings.json",
];

fn read_csv(path: &Path) -> (Vec<String>, Vec<BTreeMap<String, String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| {
            let rec = rec.unwrap();
            header
                .iter()
                .cloned()
                .zip(rec.iter().map(String::from))
                .collect()
        })
        .collect();
    (header, rows)
}

#[test]
fn writes_every_file_and_prints_the_tables() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("res");
    let stdout = ok(&[
        "reproduce",
        "--runs",
        "20",
        "--wide",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(stdout.contains("H(A|S)") && stdout.contains("I(S;A)") && stdout.contains("H4(S)"));
    for f in FILES {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    assert!(stdout.contains("FL+FR") && stdout.contains("RAND"));
    for id in ["C1", "C2s", "C2a", "C3", "C4", "C5", "C6"] {
        assert!(stdout.contains(id), "{id} missing from the findings");
    }
    assert!(
        stdout.lines().all(|l| l.chars().count() <= 100),
        "wider than 100 columns"
    );

    // Table 1: T sums to the trial length; policy 1 is all RAND.
    let (_, policies) = read_csv(&out.join("policies.csv"));
    let t: u64 = policies
        .iter()
        .map(|r| r["T"].parse::<u64>().unwrap())
        .sum();
    assert_eq!(t, 502);
    assert!(
        policies[0]
            .iter()
            .filter(|(k, _)| k.contains(['F', 'R', 'n']))
            .all(|(k, v)| k == "first_move" || v == "RAND")
    );

    // Runs: one row per policy and run.
    let (header, runs) = read_csv(&out.join("runs.csv"));
    assert_eq!(runs.len(), policies.len() * 20);
    for key in [
        "total_reward",
        "H_state",
        "H_action",
        "H_R0",
        "H_R1",
        "H_R2",
    ] {
        assert!(header.contains(&key.to_string()));
    }
    // The measures beyond the paper, for every run, consistent with the plug-in ones.
    for key in [
        "H_state_miller_madow",
        "H_action_miller_madow",
        "H_R2_miller_madow",
        "H_action_given_state",
        "I_state_action",
        "H1_action",
        "H4_action",
        "H4_state",
        "entropy_rate_action_k1",
        "excess_entropy_action_k1",
    ] {
        assert!(header.contains(&key.to_string()), "{key}");
    }
    let f = |r: &BTreeMap<String, String>, k: &str| r[k].parse::<f64>().unwrap();
    for r in &runs {
        assert!(f(r, "H_action_miller_madow") >= f(r, "H_action"));
        assert!(f(r, "H_state_miller_madow") >= f(r, "H_state"));
        assert!(f(r, "H_action_given_state") <= f(r, "H_action") + 1e-12);
        let i = f(r, "I_state_action");
        assert!((f(r, "H_action") - f(r, "H_action_given_state") - i).abs() < 1e-9);
        assert_eq!(f(r, "H1_action"), f(r, "H_action"));
        assert_eq!(f(r, "H1_state"), f(r, "H_state"));
        assert!(f(r, "H4_action") >= f(r, "H3_action") - 1e-12 || f(r, "H4_action") > 0.0);
        assert!(f(r, "entropy_rate_action_k1") <= f(r, "H_action") + 1e-9);
    }
    // Summary: first-run, mean and half-width for every measure.
    let (header, summary) = read_csv(&out.join("summary.csv"));
    assert_eq!(summary.len(), policies.len());
    for col in [
        "H_state_first",
        "H_state_mean",
        "H_state_ci95",
        "predicted_H_action",
    ] {
        assert!(header.contains(&col.to_string()), "{col}");
    }
    // Manifest and findings.
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["seed"], 1);
    assert_eq!(manifest["config"]["evaluation"]["runs"], 20);
    assert_eq!(manifest["config"]["world"]["forward_stop"], "first");
    assert!(manifest["invocation"]["command_line"].is_array());
    let findings: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("findings.json")).unwrap()).unwrap();
    assert_eq!(findings["findings"].as_array().unwrap().len(), 7);
}

#[test]
fn same_seed_gives_byte_identical_files_whatever_the_threads() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, threads: &str| {
        let out = dir.path().join(name);
        entrobot()
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "reproduce",
                "--seed",
                "7",
                "--runs",
                "30",
                "--out",
                out.to_str().unwrap(),
            ])
            .assert()
            .success();
        out
    };
    let (a, b) = (run("a", "1"), run("b", "2"));
    for f in FILES.iter().filter(|f| **f != "manifest.json") {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f} differs"
        );
    }
    let c = run("c", "2");
    let other = dir.path().join("d");
    ok(&[
        "reproduce",
        "--seed",
        "8",
        "--runs",
        "30",
        "--out",
        other.to_str().unwrap(),
    ]);
    assert_eq!(
        std::fs::read(a.join("learning.csv")).unwrap(),
        std::fs::read(c.join("learning.csv")).unwrap()
    );
    assert_ne!(
        std::fs::read(a.join("learning.csv")).unwrap(),
        std::fs::read(other.join("learning.csv")).unwrap()
    );
}

#[test]
fn replaying_learning_csv_through_the_world_alone_reproduces_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    ok(&[
        "reproduce",
        "--seed",
        "3",
        "--runs",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let (_, rows) = read_csv(&out.join("learning.csv"));
    assert_eq!(rows.len(), 502);
    let mut world = RobotWorld::new(&WorldParams::default()).unwrap();
    let mut state = world.reset(stream_seed(
        3,
        StreamKind::World,
        StreamPath::Learning { trial: 0 },
    ));
    for row in &rows {
        let pose = world.pose();
        assert_eq!(row["state"], state.to_string(), "t = {}", row["t"]);
        assert_eq!(row["x"], pose.x.to_string());
        assert_eq!(row["y"], pose.y.to_string());
        assert_eq!(row["heading"], pose.heading.to_string());
        assert_eq!(
            row["explore"],
            ((row["t"].parse::<u64>().unwrap() % 5 == 0) as u8).to_string()
        );
        let action = Action::from_letter(&row["action"]).unwrap();
        let step = world.step_action(action);
        assert_eq!(row["reward"], step.reward.to_string(), "t = {}", row["t"]);
        state = step.state;
    }
}

#[test]
fn paper_protocol_with_one_run_leaves_interval_cells_empty() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("one");
    ok(&["reproduce", "--runs", "1", "--out", out.to_str().unwrap()]);
    let (_, summary) = read_csv(&out.join("summary.csv"));
    assert!(summary.iter().all(|r| r["H_state_ci95"].is_empty()));
    assert!(
        summary
            .iter()
            .all(|r| r["H_state_first"] == r["H_state_mean"])
    );
}
