use std::path::Path;

use crate::entrobot;

/// Runs `entrobot ARGS` in a fresh directory: expects exit 2, a one-line message containing
/// `needle`, no panic and no file written.
fn refused(args: &[&str], config: Option<&str>, needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let mut full: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    if let Some(text) = config {
        let path = dir.path().join("bad.toml");
        std::fs::write(&path, text).unwrap();
        full.push("--config".into());
        full.push(path.display().to_string());
    }
    let before = listing(dir.path());
    let out = entrobot()
        .current_dir(dir.path())
        .args(&full)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{full:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        stderr.contains(needle),
        "{full:?}: expected `{needle}` in: {stderr}"
    );
    if config.is_some() || !stderr.starts_with("error: unexpected") {
        let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
        if !needle.starts_with("Usage") {
            assert!(
                lines.len() <= 4,
                "{full:?}: more than a short message: {stderr}"
            );
        }
    }
    assert_eq!(listing(dir.path()), before, "{full:?} wrote files");
}

fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn bad_configurations_are_refused_with_the_key() {
    let r = ["reproduce", "--out", "res"];
    refused(
        &r,
        Some("[world]\nrobot_width = 120.0\n"),
        "world.robot_width",
    );
    refused(
        &r,
        Some("[world]\nturn_noise_max = -0.1\n"),
        "world.turn_noise_max",
    );
    refused(
        &r,
        Some("[world]\nforward_noise_max = nan\n"),
        "world.forward_noise_max",
    );
    refused(&r, Some("[learning]\nmoves = 0\n"), "learning.moves");
    refused(&r, Some("[evaluation]\nruns = 0\n"), "evaluation.runs");
    refused(&r, Some("[world]\nbogus = 1\n"), "bogus");
    refused(&r, Some("[wrld]\n"), "wrld");
    refused(
        &r,
        Some("[world]\narena_width = \"wide\"\n"),
        "world.arena_width",
    );
    refused(&r, Some("seed = [\n"), "bad.toml:1");
    refused(&r, Some("[learner]\nkind = \"dqn\"\n"), "learner.kind");
    refused(&r, Some("[learner]\nalpha = 0.5\n"), "learner.alpha");
    let q = "[learner]\nkind = \"q-learning\"\n";
    refused(&r, Some(&format!("{q}alpha = 0.0\n")), "learner.alpha");
    refused(&r, Some(&format!("{q}alpha = 1.5\n")), "learner.alpha");
    refused(&r, Some(&format!("{q}gamma = -0.1\n")), "learner.gamma");
    refused(&r, Some(&format!("{q}gamma = 1.01\n")), "learner.gamma");
    refused(&r, Some(&format!("{q}epsilon = 2.0\n")), "learner.epsilon");
    refused(
        &r,
        Some(&format!("{q}epsilon_decay = 0.0\n")),
        "learner.epsilon_decay",
    );
    refused(
        &r,
        Some(&format!("{q}update = \"on-reward\"\n")),
        "learner.update",
    );
    refused(
        &r,
        Some("[learner]\nkind = \"monte-carlo\"\nreturns = \"all\"\n"),
        "learner.returns",
    );
    refused(
        &r,
        Some("[world]\nforward_stop = \"middle\"\n"),
        "world.forward_stop",
    );
    refused(
        &r,
        Some("[world]\nsensor_inset = 7.0\n"),
        "world.sensor_inset",
    );
    refused(&r, Some("[world]\nstart_x = 150.0\n"), "world.start_x");
}

#[test]
fn every_error_is_a_single_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.toml");
    std::fs::write(&path, "[world]\nrobot_width = 120.0\n").unwrap();
    let out = entrobot()
        .args(["learn", "--config", path.to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("error: "));
}

#[test]
fn bad_flags_and_files_are_refused() {
    refused(&["reproduce", "--runs", "0"], None, "--runs");
    refused(&["reproduce", "--seed", "-3"], None, "-3");
    refused(&["reproduce", "--frobnicate"], None, "frobnicate");
    refused(&["learn", "--moves", "0"], None, "--moves");
    refused(&["evaluate", "--policy", "0=Q"], None, "unknown action");
    refused(&["evaluate", "--policy", "17=F"], None, "unknown state");
    refused(&["evaluate", "--policy", "0F"], None, "STATE=ACTION");
    refused(&["evaluate"], None, "--policy");
    refused(
        &["reproduce", "--config", "missing.toml"],
        None,
        "missing.toml",
    );
    refused(&["bench", "--moves", "0"], None, "--moves");
    refused(
        &["bench", "--learning-moves", "0"],
        None,
        "--learning-moves",
    );
}

#[test]
fn an_output_path_that_is_a_file_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("taken"), "x").unwrap();
    let out = entrobot()
        .current_dir(dir.path())
        .args(["reproduce", "--out", "taken"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(dir.path().join("taken")).unwrap(),
        "x"
    );
}
