//! Sizes checked before anything is allocated (issue 13, item 7): a request over 10^10
//! simulated moves (unless `--force`), over the memory (the smaller of `ulimit -v` and the
//! available memory) or over the free disk of `--out` is refused up front with its estimate,
//! exit 2, nothing written; `learn` and `evaluate` stream, so their memory stays bounded.

use std::path::Path;
use std::process::Output;

use crate::{path_str, refused_unsharded};

/// Runs `entrobot ARGS` under an address-space limit of `kb` KiB (`ulimit -v`).
fn under_ulimit(kb: u64, args: &[&str]) -> Output {
    let bin = assert_cmd::cargo::cargo_bin("entrobot");
    std::process::Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {kb} && exec \"$0\" \"$@\""))
        .arg(bin)
        .args(args)
        .output()
        .unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn requests_over_ten_billion_moves_are_refused_unless_forced() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    let e = refused_unsharded(
        &["learn", "--moves", "20000000000"],
        &[
            "learn: learning.moves = 20000000000 is 20000000000 simulated moves",
            "10^10",
            "--force",
        ],
    );
    assert!(e.starts_with("error: "), "{e}");
    // Ran for ever on the base (2·10^10 moves).
    refused_unsharded(
        &["evaluate", "--policy", "rand", "--runs", "100000000"],
        &[
            "evaluate: evaluation.runs = 100000000 × evaluation.moves = 200",
            "20000000000 simulated moves",
        ],
    );
    refused_unsharded(
        &["reproduce", "--runs", "100000000", "--out", path_str(&out)],
        &[
            "reproduce: learning.moves = 502 + at least 1 policy × evaluation.runs = 100000000",
            "--force",
        ],
    );
    let c = write(d.path(), "e.toml", "[evaluation]\nmoves = 100000000000\n");
    refused_unsharded(
        &["reproduce", "--config", &c, "--out", path_str(&out)],
        &["evaluation.moves = 100000000000", "simulated moves"],
    );
    refused_unsharded(
        &["evaluate", "--policy", "rand", "--config", &c],
        &["evaluation.moves = 100000000000"],
    );
    refused_unsharded(
        &["study", "--trials", "1000000", "--out", path_str(&out)],
        &[
            "study: 1000000 trials × (learning.moves = 502",
            "simulated moves",
            "--force",
        ],
    );
    // bench times 4 evaluation loops and the learning loop of --moves each.
    refused_unsharded(
        &["bench", "--moves", "3000000000"],
        &["bench: --moves 3000000000 (--learning-moves 1000000) is 15000000502 simulated moves"],
    );
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn force_lifts_only_the_bound_on_moves() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    let c = write(d.path(), "l.toml", "[learning]\nmoves = 20000000000\n");
    // Forced past 10^10 moves, a reproduction that keeps every move is still refused for
    // its memory (2·10^10 moves of learning.csv), before anything is allocated.
    refused_unsharded(
        &[
            "reproduce",
            "--config",
            &c,
            "--force",
            "--out",
            path_str(&out),
        ],
        &[
            "reproduce: learning.moves = 20000000000",
            "TB of memory, more than the",
        ],
    );
    assert!(!out.exists());
    // --force is accepted by every command that runs trials.
    for cmd in ["learn", "evaluate", "reproduce", "study", "sweep", "bench"] {
        let help = crate::ok(&[cmd, "--help"]);
        assert!(help.contains("--force"), "{cmd}: {help}");
    }
}

#[test]
fn an_integer_no_file_can_hold_is_refused_with_its_key() {
    let d = tempfile::tempdir().unwrap();
    let c = write(
        d.path(),
        "m.toml",
        "[learning]\nmoves = 18446744073709551615\n",
    );
    refused_unsharded(&["learn", "--config", &c], &["m.toml:2: learning.moves: "]);
    let c = write(d.path(), "n.toml", "[learning]\nmoves = 9007199254740993\n");
    refused_unsharded(
        &["learn", "--config", &c],
        &["learning.moves = 9007199254740993: must lie in [1, 2^53"],
    );
}

#[test]
fn memory_over_the_address_space_limit_is_refused_up_front() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    let c = write(d.path(), "big.toml", "[learning]\nmoves = 50000000\n");
    // 5·10^7 learning moves kept for learning.csv: about 8 GB; aborted on the base.
    let r = under_ulimit(
        2_000_000,
        &["reproduce", "--config", &c, "--out", path_str(&out)],
    );
    let e = stderr(&r);
    assert_eq!(r.status.code(), Some(2), "{e}");
    assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    assert!(
        e.contains("reproduce: learning.moves = 50000000")
            && e.contains(
                "GB of memory, more than the 2.0 GB of the address-space limit (ulimit -v)"
            ),
        "{e}"
    );
    assert!(!out.exists());
}

#[test]
fn learn_streams_its_moves_in_bounded_memory() {
    // 2·10^7 moves held 1.4 GB of move history on the base (aborted under 400 MB); learn
    // prints the policy history only, so it keeps no move.
    let r = under_ulimit(400_000, &["learn", "--moves", "20000000", "--json"]);
    let e = stderr(&r);
    assert!(r.status.success(), "{e}");
    let doc: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(doc["moves"], 20_000_000);
    let policies = doc["policies"].as_array().unwrap();
    let total: u64 = policies.iter().map(|p| p["moves"].as_u64().unwrap()).sum();
    assert_eq!(total, 20_000_000, "the history covers every move");
}

#[test]
fn evaluate_aggregates_runs_as_they_finish() {
    // 2·10^6 runs held about 1.8 GB of per-run counts on the base; their aggregates take a
    // block of runs at a time.
    let args = [
        "evaluate", "--policy", "rand", "--runs", "2000000", "--moves", "1", "--json",
    ];
    let r = under_ulimit(500_000, &args);
    assert!(r.status.success(), "{}", stderr(&r));
    let doc: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(doc["runs"], 2_000_000);
    assert!(doc["mean"]["H_action"].as_f64().unwrap().is_finite());
}

#[test]
fn a_grid_of_ten_billion_points_is_refused_before_it_is_built() {
    let d = tempfile::tempdir().unwrap();
    let list: Vec<String> = (0..100_000).map(|i| i.to_string()).collect();
    let list = list.join(", ");
    let plan = write(
        d.path(),
        "p.toml",
        &format!("[grid]\nseed = [{list}]\n\"learning.episode_length\" = [{list}]\n"),
    );
    let out = d.path().join("out");
    let started = std::time::Instant::now();
    refused_unsharded(
        &["sweep", &plan, "--out", path_str(&out)],
        &[
            "grid: 10000000000 points",
            "of memory to plan",
            "at most 100000 points",
        ],
    );
    assert!(started.elapsed().as_secs() < 20, "{:?}", started.elapsed());
    assert!(!out.exists());
}

#[test]
fn output_over_the_free_disk_is_refused_up_front() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out");
    // 10^9 tiny trials: 2·10^9 moves, a few KB of records each — terabytes.
    let plan = write(
        d.path(),
        "p.toml",
        "trials = 1000000000\n[config]\n\"learning.moves\" = 1\n\"evaluation.runs\" = 1\n\"evaluation.moves\" = 1\n[grid]\nseed = [1, 2]\n",
    );
    refused_unsharded(
        &["sweep", &plan, "--out", path_str(&out)],
        &[
            "sweep: 2 points × 1000000000 trials would write about",
            "TB into --out",
            "free there",
        ],
    );
    assert!(!out.exists());
}
