use crate::{entrobot, json, ok};

#[test]
fn learn_json_shape() {
    let v = json(&["learn", "--seed", "1", "--json"]);
    assert_eq!(v["seed"], 1);
    assert_eq!(v["moves"], 502);
    let visited = v["visited_states"].as_array().unwrap();
    assert!(visited.iter().all(|s| s.as_u64().unwrap() < 16));
    let policies = v["policies"].as_array().unwrap();
    assert_eq!(policies[0]["number"], 1);
    assert_eq!(policies[0]["first_move"], 0);
    let total: u64 = policies.iter().map(|p| p["moves"].as_u64().unwrap()).sum();
    assert_eq!(total, 502);
    for p in policies {
        let actions = p["actions"].as_object().unwrap();
        assert_eq!(actions.len(), 16);
        assert!(actions.contains_key("none") && actions.contains_key("FL+FR+RL+RR"));
        for a in actions.values() {
            assert!(["F", "L", "R", "A", "N", "RAND"].contains(&a.as_str().unwrap()));
        }
    }
    assert!(
        policies[0]["actions"]
            .as_object()
            .unwrap()
            .values()
            .all(|a| a == "RAND")
    );
}

#[test]
fn learn_moves_flag_and_table() {
    let v = json(&["learn", "--moves", "40", "--json"]);
    assert_eq!(v["moves"], 40);
    let text = ok(&["learn", "--seed", "2"]);
    assert!(text.contains("policy") && text.contains("RAND"));
}

#[test]
fn evaluate_json_shape() {
    let v = json(&[
        "evaluate",
        "--policy",
        "0=F,1=R,2=L,3=A,FR+RR=L",
        "--runs",
        "20",
        "--moves",
        "100",
        "--json",
    ]);
    assert_eq!(v["policy"], "0=F,1=R,2=L,3=A,10=L");
    assert_eq!(v["runs"], 20);
    assert_eq!(v["moves"], 100);
    assert_eq!(v["seed"], 1);
    for key in [
        "total_reward",
        "H_state",
        "H_action",
        "H_R0",
        "H_R1",
        "H_R2",
    ] {
        assert!(v["mean"][key].is_f64(), "{key}");
        assert!(v["ci95"][key].is_f64(), "{key}");
    }
    let freq = v["state_frequency"].as_object().unwrap();
    assert_eq!(freq.len(), 16);
    let sum: f64 = freq.values().map(|x| x.as_f64().unwrap()).sum();
    assert!((sum - 1.0).abs() < 1e-12);
    // One run: no interval.
    let v = json(&["evaluate", "--policy", "rand", "--runs", "1", "--json"]);
    assert!(v["ci95"]["H_action"].is_null());
}

#[test]
fn config_prints_a_file_that_reads_back() {
    let text = ok(&["config"]);
    assert!(text.contains("[world]") && text.contains("arena_height = 126.3"));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.toml");
    std::fs::write(&path, text.replace("runs = 100", "runs = 3")).unwrap();
    let v = json(&[
        "evaluate",
        "--config",
        path.to_str().unwrap(),
        "--policy",
        "rand",
        "--json",
    ]);
    assert_eq!(v["runs"], 3);
    // A flag overrides the file.
    let v = json(&[
        "evaluate",
        "--config",
        path.to_str().unwrap(),
        "--policy",
        "rand",
        "--runs",
        "2",
        "--json",
    ]);
    assert_eq!(v["runs"], 2);
    assert_eq!(
        ok(&["config", "--config", path.to_str().unwrap()])
            .matches("runs = 3")
            .count(),
        1
    );
}

#[test]
fn bench_json_shape() {
    let v = json(&[
        "bench",
        "--moves",
        "20000",
        "--json",
        "--learner",
        "q-learning",
    ]);
    assert!(v["random_moves_per_s"].as_f64().unwrap() > 0.0);
    assert_eq!(v["learner"], "q-learning");
    assert!(v["learning_moves_per_s"].as_f64().unwrap() > 0.0);
    assert!(v["learned_moves_per_s"].as_f64().unwrap() > 0.0);
    // 20 000 moves in learning trials of the default 10^6 moves: one trial of 10^6.
    assert_eq!(v["learning_trials"], 1);
    assert_eq!(v["learning_trial_moves"], 1_000_000);
    assert!(v["learning_over_random_evaluation"].as_f64().unwrap() > 0.0);
}

#[test]
fn every_command_has_help() {
    for cmd in ["reproduce", "learn", "evaluate", "config", "bench"] {
        entrobot().args([cmd, "--help"]).assert().success();
    }
    entrobot().arg("--help").assert().success();
}

#[test]
fn every_learner_runs_from_the_command_line() {
    for name in [
        "paper",
        "monte-carlo",
        "q-learning",
        "sarsa",
        "expected-sarsa",
    ] {
        let v = json(&["learn", "--learner", name, "--moves", "300", "--json"]);
        let total: u64 = v["policies"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["moves"].as_u64().unwrap())
            .sum();
        assert_eq!(total, 300, "{name}");
        let section = ok(&["config", "--learner", name]);
        assert!(
            section.starts_with("[learner]") && section.contains(name),
            "{section}"
        );
    }
    let q = ok(&["config", "--learner", "q-learning"]);
    for key in ["alpha = 0.1", "gamma = 0.9", "epsilon", "initial_value"] {
        assert!(q.contains(key), "{key} missing: {q}");
    }
    // The section reads back as a configuration.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("q.toml");
    std::fs::write(&path, &q).unwrap();
    let v = json(&[
        "learn",
        "--config",
        path.to_str().unwrap(),
        "--moves",
        "100",
        "--json",
    ]);
    assert_eq!(v["moves"], 100);
    entrobot()
        .args(["learn", "--learner", "dqn"])
        .assert()
        .code(2);
}

#[test]
fn the_manifest_records_the_learner_with_every_key() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("q");
    ok(&[
        "reproduce",
        "--learner",
        "sarsa",
        "--runs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    let l = &m["config"]["learner"];
    assert_eq!(l["kind"], "sarsa");
    assert_eq!(l["alpha"], 0.1);
    assert_eq!(l["gamma"], 0.9);
    assert_eq!(l["exploration"], "paper");
}

#[test]
fn study_and_sweep_take_the_learner() {
    let dir = tempfile::tempdir().unwrap();
    let base = dir.path().join("base.toml");
    std::fs::write(
        &base,
        "[evaluation]\nruns = 2\npolicies = \"checkpoints\"\n",
    )
    .unwrap();
    let out = dir.path().join("q");
    ok(&[
        "study",
        "--config",
        base.to_str().unwrap(),
        "--learner",
        "q-learning",
        "--trials",
        "4",
        "--out",
        out.to_str().unwrap(),
    ]);
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    let text = m.to_string();
    assert!(text.contains("\"q-learning\""), "{text}");
    assert!(text.contains("\"checkpoints\""));
    // The learner comparison plan runs (with few trials) and reports every learner.
    let plan =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/learners.toml");
    let sw = dir.path().join("sw");
    ok(&[
        "sweep",
        plan.to_str().unwrap(),
        "--trials",
        "3",
        "--out",
        sw.to_str().unwrap(),
    ]);
    let points = std::fs::read_to_string(sw.join("points.csv")).unwrap();
    for kind in [
        "paper",
        "monte-carlo",
        "q-learning",
        "sarsa",
        "expected-sarsa",
    ] {
        assert!(points.contains(&format!(",{kind},")), "{points}");
    }
}
