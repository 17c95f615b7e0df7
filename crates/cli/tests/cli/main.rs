//! End-to-end tests of the `entrobot` binary.

mod analyze;
mod analyze_more;
mod answer;
mod bad_input;
mod commands;
mod config;
mod force;
mod interrupts;
mod limits;
mod messages;
mod report_validation;
mod reproduce;
mod rough_edges;
mod safety;
mod study;

use std::path::Path;
use std::process::Output;

use assert_cmd::Command;

/// Slurm's array variables: a test that must not pick a shard from its environment removes
/// them (or sets them empty).
pub const SLURM: [&str; 3] = [
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_MIN",
    "SLURM_ARRAY_TASK_COUNT",
];

/// The `entrobot` binary.
pub fn entrobot() -> Command {
    Command::cargo_bin("entrobot").unwrap()
}

/// Runs `entrobot ARGS`, expecting success; returns stdout.
pub fn ok(args: &[&str]) -> String {
    let out = entrobot().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "entrobot {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Parses stdout of `entrobot ARGS` as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&ok(args)).unwrap()
}

/// Runs `entrobot ARGS` with Slurm's array variables removed.
pub fn run_unsharded(args: &[&str]) -> Output {
    let mut c = entrobot();
    for v in SLURM {
        c.env_remove(v);
    }
    c.args(args).output().unwrap()
}

/// Runs `args` ([`run_unsharded`]), expecting exit code 2 and a one-line error containing
/// every `needle`.
pub fn refused_unsharded(args: &[&str], needles: &[&str]) -> String {
    let out = run_unsharded(args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err:?} lacks {n:?}");
    }
    err
}

/// A path as an argument.
pub fn path_str(p: &Path) -> &str {
    p.to_str().unwrap()
}
