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
