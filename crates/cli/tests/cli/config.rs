//! The configuration pipeline seen from the command line: layers (defaults < `--config` <
//! flags), the source each message names, messages printed once, the flags `--resume`
//! refuses.

use std::path::Path;

use crate::{entrobot, json};

/// Runs `entrobot ARGS` in `dir`, expecting exit 2; returns stderr.
fn refused_in(dir: &Path, args: &[&str]) -> String {
    let out = entrobot().current_dir(dir).args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    stderr
}

#[test]
fn a_refused_value_is_named_once_with_its_source() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("c.toml"), "[world]\nrobot_width = 200.0\n").unwrap();
    let e = refused_in(dir.path(), &["learn", "--config", "c.toml"]);
    assert!(
        e.starts_with("error: c.toml: world.robot_width = 200: "),
        "{e}"
    );
    // Once: the reason is not repeated by a chained cause.
    assert_eq!(e.matches("world.robot_width").count(), 1, "{e}");
    assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    // A key the file sets, made invalid by a flag, is blamed on the file that set it.
    std::fs::write(
        dir.path().join("q.toml"),
        "[learner]\nkind = \"paper\"\nupdate = \"on-reward\"\n",
    )
    .unwrap();
    let e = refused_in(
        dir.path(),
        &["learn", "--config", "q.toml", "--learner", "q-learning"],
    );
    assert!(e.contains("q.toml: learner.update"), "{e}");
}

#[test]
fn flags_override_the_file_which_overrides_the_defaults() {
    let dir = tempfile::tempdir().unwrap();
    let c = dir.path().join("c.toml");
    std::fs::write(&c, "seed = 4\n[learning]\nmoves = 40\n").unwrap();
    let c = c.to_str().unwrap();
    let from_file = json(&["learn", "--config", c, "--json"]);
    assert_eq!(
        (from_file["seed"].as_u64(), from_file["moves"].as_u64()),
        (Some(4), Some(40))
    );
    let flagged = json(&["learn", "--config", c, "--seed", "5", "--json"]);
    assert_eq!(
        (flagged["seed"].as_u64(), flagged["moves"].as_u64()),
        (Some(5), Some(40))
    );
    let plain = json(&["learn", "--moves", "30", "--json"]);
    assert_eq!(
        (plain["seed"].as_u64(), plain["moves"].as_u64()),
        (Some(1), Some(30))
    );
}

#[test]
fn a_seed_no_file_can_hold_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let e = refused_in(dir.path(), &["learn", "--seed", "9223372036854775808"]);
    assert!(e.contains("--seed"), "{e}");
    ok_in(
        dir.path(),
        &["learn", "--seed", "9223372036854775807", "--moves", "5"],
    );
}

fn ok_in(dir: &Path, args: &[&str]) {
    let out = entrobot().current_dir(dir).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn resume_refuses_the_settings_it_reads_from_its_directory() {
    let dir = tempfile::tempdir().unwrap();
    let common: [&[&str]; 6] = [
        &["--trials", "3"],
        &["--seed", "3"],
        &["--learner", "sarsa"],
        &["--config", "c.toml"],
        &["--out", "x"],
        &["--shard", "1/2"],
    ];
    for (command, own) in [("study", &["--runs", "3"][..]), ("sweep", &["plan.toml"])] {
        for flags in common.iter().copied().chain([own]) {
            let mut args = vec![command, "--resume", "s"];
            args.extend_from_slice(flags);
            let e = refused_in(dir.path(), &args);
            assert!(e.contains("cannot be used with"), "{args:?}: {e}");
        }
    }
    // Nothing was written.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn a_sweep_point_names_itself_and_the_base_file_its_keys() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("plan.toml"),
        "[grid]\n\"world.turn_noise_max\" = [0.0, -1.0]\n",
    )
    .unwrap();
    let e = refused_in(dir.path(), &["sweep", "plan.toml", "--out", "o"]);
    assert!(
        e.contains("plan.toml: point 1 (world.turn_noise_max = -1.0): world.turn_noise_max = -1"),
        "{e}"
    );
    std::fs::write(
        dir.path().join("base.toml"),
        "[world]\nforward_noise_max = -2.0\n",
    )
    .unwrap();
    std::fs::write(dir.path().join("p2.toml"), "[grid]\nseed = [1, 2]\n").unwrap();
    let e = refused_in(
        dir.path(),
        &["sweep", "p2.toml", "--config", "base.toml", "--out", "o"],
    );
    assert!(e.contains("base.toml: world.forward_noise_max = -2"), "{e}");
    assert!(!dir.path().join("o").exists());
}

/// Every numeric key has a range that keeps rewards, measures and outputs finite: a value
/// outside is refused with the key, the value and the range; `entrobot config` prints it.
#[test]
fn every_numeric_key_has_a_range_that_keeps_results_finite() {
    let dir = tempfile::tempdir().unwrap();
    for (text, needle) in [
        // Validated, then read back as `inf` from its own summary.csv (issue 13, item 9).
        (
            "[world]\nforward_noise_max = 1e308\n",
            "c.toml: world.forward_noise_max = 1e308: must lie in [0, 1e6] cm",
        ),
        (
            "[world]\narena_width = 1e300\narena_height = 1e300\n",
            "c.toml: world.arena_width = 1e300: must lie in (0, 1e6] cm",
        ),
        (
            "[world]\nmax_forward = 2e6\n",
            "c.toml: world.max_forward = 2000000: must lie in (0, 1e6] cm",
        ),
        (
            "[world]\nedge_margin = 1e7\n",
            "c.toml: world.edge_margin = 10000000: must lie in [0, 1e6] cm",
        ),
        (
            "[learner]\nkind = \"q-learning\"\ninitial_value = 1e300\n",
            "c.toml: learner.initial_value = 1e300: must lie in [-1e12, 1e12]",
        ),
        (
            "[learning]\nmoves = 9007199254740993\n",
            "c.toml: learning.moves = 9007199254740993: must lie in [1, 2^53",
        ),
        (
            "[learning]\nepisode_length = 9007199254740993\n",
            "c.toml: learning.episode_length = 9007199254740993: must lie in [1, 2^53",
        ),
        (
            "[evaluation]\nmoves = 9007199254740993\n",
            "c.toml: evaluation.moves = 9007199254740993: must lie in [1, 2^53",
        ),
        (
            "[evaluation]\nruns = 4294967296\nmoves = 4294967296\n",
            "c.toml: evaluation.runs = 4294967296: with evaluation.moves = 4294967296: runs × moves must be at most 2^53",
        ),
        // An integer no TOML table holds: the line and the key are named.
        (
            "[learning]\nmoves = 18446744073709551615\n",
            "c.toml:2: learning.moves: ",
        ),
    ] {
        std::fs::write(dir.path().join("c.toml"), text).unwrap();
        let e = refused_in(dir.path(), &["config", "--config", "c.toml"]);
        assert!(e.starts_with(&format!("error: {needle}")), "{text}: {e}");
        assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    }
    // The ends of the ranges are valid, and today's valid values stay valid.
    std::fs::write(
        dir.path().join("edge.toml"),
        "[world]\narena_width = 1e6\narena_height = 1e6\nmax_forward = 1e6\nedge_margin = 1e6\nforward_noise_max = 1e6\nturn_noise_max = 0.24\n[learning]\nmoves = 9007199254740992\n",
    )
    .unwrap();
    let text = crate::ok(&[
        "config",
        "--config",
        dir.path().join("edge.toml").to_str().unwrap(),
    ]);
    assert!(text.contains("moves = 9007199254740992"), "{text}");
    // `entrobot config` prints each numeric key's range in its comment.
    let text = crate::ok(&["config"]);
    assert!(text.contains("# Master seed: decides every random stream (docs/model.md §8). Range: 0 to 2^63 − 1.\nseed = 1\n"), "{text}");
    for (key, range) in [
        ("arena_width", "(0, 1e6]"),
        ("arena_height", "(0, 1e6]"),
        ("robot_width", "(0, smaller arena side)"),
        ("max_forward", "(0, 1e6]"),
        ("edge_margin", "[0, 1e6]"),
        ("forward_noise_max", "[0, 1e6]"),
        ("turn_noise_max", "[0, π/2]"),
        ("sensor_inset", "[0, robot_width/2)"),
        ("start_x", "0 to the arena side"),
        ("start_y", "0 to the arena side"),
        ("start_heading", "any finite number"),
        ("moves", "[1, 2^53]"),
        ("episode_length", "[1, 2^53]"),
        ("runs", "[1, 2^53]"),
        ("epsilon", "[0, 1]"),
        ("epsilon_decay", "(0, 1]"),
    ] {
        assert!(
            text.lines().any(
                |l| l.trim_start_matches("# ").starts_with(&format!("{key} ="))
                    && l.contains(range)
            ),
            "{key}: {range} not in\n{text}"
        );
    }
    for kind in ["monte-carlo", "q-learning"] {
        let text = crate::ok(&["config", "--learner", kind]);
        for (key, range) in [
            ("alpha", "(0, 1]"),
            ("gamma", "[0, 1]"),
            ("initial_value", "[-1e12, 1e12]"),
        ] {
            assert!(
                text.lines().any(
                    |l| l.trim_start_matches("# ").starts_with(&format!("{key} ="))
                        && l.contains(range)
                ),
                "{kind} {key}: {range} not in\n{text}"
            );
        }
    }
}

/// The shipped examples and every sweep in them stay valid under the ranges.
#[test]
fn the_shipped_examples_stay_valid() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let dir = tempfile::tempdir().unwrap();
    // Short trials under each plan (which keep their own keys).
    let tiny = dir.path().join("tiny.toml");
    std::fs::write(&tiny, "[learning]\nmoves = 30\n").unwrap();
    let mut n = 0;
    for entry in std::fs::read_dir(&root).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        n += 1;
        if text.contains("[grid]") || text.contains("[[points]]") {
            // Planning checks every point; a refused point fails here, before any trial.
            let out = entrobot()
                .current_dir(dir.path())
                .args(["sweep", path.to_str().unwrap(), "--trials", "1", "--out"])
                .arg(dir.path().join(format!("s{n}")))
                .args(["--config"])
                .arg(&tiny)
                .output()
                .unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(out.status.success(), "{}: {err}", path.display());
        } else {
            crate::ok(&["config", "--config", path.to_str().unwrap()]);
        }
    }
    assert!(n >= 3, "{n} examples");
}
