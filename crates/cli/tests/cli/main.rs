//! End-to-end tests of the `entrobot` binary.

mod analyze;
mod answer;
mod bad_input;
mod commands;
mod config;
mod messages;
mod reproduce;
mod rough_edges;
mod safety;
mod study;

use assert_cmd::Command;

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
