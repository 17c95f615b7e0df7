//! `entrobot analyze`'s measures on request (`--divergence`, `--condition`, `--past`/`--future`,
//! `--integration`), against values derived by hand for tiny files.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::{entrobot, json, ok, path_str, refused_unsharded};

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn close(got: &Value, want: f64) {
    let g = got
        .as_f64()
        .unwrap_or_else(|| panic!("{got} is not a number"));
    assert!((g - want).abs() <= 1e-12, "{g} vs {want}");
}

/// Columns `p` (x x x y), `q` (y y y x: its labels first seen in the other order) and `r`
/// (x x x x).
fn divergence_file(dir: &Path) -> PathBuf {
    write(dir, "d.csv", "p,q,r\nx,y,x\nx,y,x\nx,y,x\ny,x,x\n")
}

#[test]
fn divergence_of_label_distributions_matches_by_label() {
    let dir = tempfile::tempdir().unwrap();
    let f = divergence_file(dir.path());
    let out = json(&[
        "analyze",
        path_str(&f),
        "--divergence",
        "--block",
        "1",
        "--json",
    ]);
    let pairs = &out["pairs"];
    let l3 = 3f64.log2();
    // P = p: x 3/4, y 1/4; Q = q: x 1/4, y 3/4 (by label, not by order of appearance, which
    // would make them equal): D = 3/4 log2 3 − 1/4 log2 3, H(P,Q) = 3/4·2 + 1/4·(2 − log2 3).
    close(&pairs["p->q"]["relative_entropy"], 0.5 * l3);
    close(&pairs["p->q"]["cross_entropy"], 2.0 - 0.25 * l3);
    close(&pairs["q->p"]["relative_entropy"], 0.5 * l3);
    // P = r (x only), Q = p: D = log2 (1 / (3/4)) = H(P,Q).
    close(&pairs["r->p"]["relative_entropy"], 2.0 - l3);
    close(&pairs["r->p"]["cross_entropy"], 2.0 - l3);
    // r never shows p's y: unbounded (JSON null).
    assert_eq!(pairs["p->r"]["relative_entropy"], Value::Null);
    assert_eq!(pairs["p->r"]["cross_entropy"], Value::Null);
    let text = ok(&["analyze", path_str(&f), "--divergence", "--block", "1"]);
    assert!(
        text.contains("divergence of the label distributions (P: a's, Q: b's"),
        "{text}"
    );
    assert!(text.contains("D(P||Q)   H(P,Q)"), "{text}");
    assert!(text.contains("p->r        inf       inf"), "{text}");
    assert!(text.contains("p->q        0.7925    1.6038"), "{text}");
}

#[test]
fn measures_on_request_are_absent_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let f = divergence_file(dir.path());
    let out = json(&["analyze", path_str(&f), "--block", "1", "--json"]);
    let pair = out["pairs"]["p->q"].as_object().unwrap();
    for key in [
        "relative_entropy",
        "cross_entropy",
        "conditional_transfer_entropy",
    ] {
        assert!(!pair.contains_key(key), "{key} in {pair:?}");
    }
    assert!(
        !out["columns"]["p"]
            .as_object()
            .unwrap()
            .contains_key("predictive_information")
    );
    assert!(out.get("integration").is_none() && out.get("conditions").is_none());
    let text = ok(&["analyze", path_str(&f), "--block", "1"]);
    assert!(
        !text.contains("D(P||Q)") && !text.contains("TE(a->b|c)"),
        "{text}"
    );
}

#[test]
fn transfer_entropy_given_a_condition_column() {
    // b_t = a_{t-1} XOR c_{t-1}, and the 8 windows hold every (a, b, c) at t − 1 once: alone,
    // a says nothing of b's next state (TE 0); given c it says all of it (1 bit).
    let (a, c) = ("000011110", "001101100");
    let b = "100111001";
    let mut text = String::from("a,b,c\n");
    for ((x, y), z) in a.chars().zip(b.chars()).zip(c.chars()) {
        text.push_str(&format!("{x},{y},{z}\n"));
    }
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "xor.csv", &text);
    let args = [
        "analyze",
        path_str(&f),
        "--column",
        "a",
        "--column",
        "b",
        "--condition",
        "c",
        "--block",
        "1",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let out = json(&with_json);
    let p = &out["pairs"]["a->b"];
    close(&p["transfer_entropy"], 0.0);
    close(&p["conditional_transfer_entropy"], 1.0);
    // 2^(k+1) · 2 · 2 = 16 joint states for 8 windows.
    assert_eq!(
        p["undersampled"]["conditional_transfer_entropy"],
        serde_json::json!({"joint_states": 16, "observations": 8})
    );
    assert_eq!(out["conditions"], serde_json::json!(["c"]));
    // Only the pairs of the analysed columns; c itself is no pair's column.
    assert!(out["pairs"].get("a->c").is_none());
    let text = ok(&args);
    assert!(text.contains("TE(a->b|c): given `c`"), "{text}");
    assert!(text.contains("TE(a->b)  TE(a->b|c)"), "{text}");
    assert!(text.contains("   1.0000*"), "{text}");
}

#[test]
fn predictive_information_with_its_own_past_and_future() {
    // Windows of 3 of 1 1 0 0 1 0 0 1: (past, future) = (11,0) (10,0) (00,1) (01,0) (10,0)
    // (00,1): the past determines the future, whose ones are 2 of 6, so I = h(1/3) (Inform's
    // unit-test value 0.918296).
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "pi.csv", "x\n1\n1\n0\n0\n1\n0\n0\n1\n");
    let base = ["analyze", path_str(&f), "--block", "1"];
    let mut args = base.to_vec();
    args.extend(["--past", "2", "--future", "1", "--json"]);
    let out = json(&args);
    let p = &out["columns"]["x"]["predictive_information"];
    let h = -(1.0 / 3.0) * (1.0f64 / 3.0).log2() - (2.0 / 3.0) * (2.0f64 / 3.0).log2();
    close(&p["value"], h);
    assert_eq!(
        (p["past"].as_u64(), p["future"].as_u64()),
        (Some(2), Some(1))
    );
    // --past alone: the future is --history (2 here), the excess entropy's windows.
    let mut args = base.to_vec();
    args.extend(["--past", "2", "--history", "2", "--json"]);
    let out = json(&args);
    let c = &out["columns"]["x"];
    assert_eq!(c["predictive_information"]["future"], 2);
    close(
        &c["predictive_information"]["value"],
        c["excess_entropy"].as_f64().unwrap(),
    );
    let mut args = base.to_vec();
    args.extend(["--past", "2", "--future", "1"]);
    let text = ok(&args);
    assert!(
        text.contains("  predictive   0.9183 (past 2, future 1)"),
        "{text}"
    );
}

#[test]
fn integration_of_the_analysed_columns() {
    // Three copies of a fair bit: 3·1 − 1 = 2 bits; each row's evidence for a cut into m parts
    // is log2 (1/2) − m·log2 (1/2) = m − 1: least 1 (two parts), greatest 2 (three).
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "copies.csv",
        "x,y,z\na,a,a\nb,b,b\nb,b,b\na,a,a\n",
    );
    let out = json(&[
        "analyze",
        path_str(&f),
        "--integration",
        "--block",
        "1",
        "--json",
    ]);
    let g = &out["integration"];
    close(&g["integration"], 2.0);
    assert_eq!(g["partitionings"], 4); // Bell(3) − 1
    close(&g["evidence_min_mean"], 1.0);
    close(&g["evidence_max_mean"], 2.0);
    close(&g["integrated_fraction"], 1.0);
    assert_eq!(g["columns"], serde_json::json!(["x", "y", "z"]));
    // Independent columns (every pair of labels once): nothing integrated.
    let f = write(dir.path(), "indep.csv", "x,y\n0,0\n0,1\n1,0\n1,1\n");
    let out = json(&[
        "analyze",
        path_str(&f),
        "--integration",
        "--block",
        "1",
        "--json",
    ]);
    close(&out["integration"]["integration"], 0.0);
    close(&out["integration"]["evidence_max_mean"], 0.0);
    close(&out["integration"]["integrated_fraction"], 0.0);
    let text = ok(&["analyze", path_str(&f), "--integration", "--block", "1"]);
    assert!(text.contains("integration of `x`, `y`: 0.0000"), "{text}");
    assert!(
        text.contains(
            "evidence over 1 partitioning: mean minimum 0.0000, mean maximum 0.0000; 0.0% of rows"
        ),
        "{text}"
    );
}

#[test]
fn bad_requests_are_refused_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = divergence_file(dir.path());
    let f = path_str(&f);
    refused_unsharded(
        &["analyze", f, "--condition", "zz"],
        &["no column `zz`", "p, q, r"],
    );
    refused_unsharded(
        &["analyze", f, "--column", "p", "--integration"],
        &["--integration takes 2 to 12 columns", "there are 1"],
    );
    refused_unsharded(
        &[
            "analyze",
            f,
            "--column",
            "p",
            "--column",
            "q",
            "--condition",
            "q",
        ],
        &["--condition needs two analysed columns besides the conditions"],
    );
    // Clap's refusals (with its usage lines).
    for (flag, value) in [("--past", "0"), ("--future", "-1"), ("--past", "64")] {
        let out = entrobot()
            .args(["analyze", f, flag, value])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains(flag));
    }
    // A counter named as a condition is refused as --column refuses it.
    let mut text = String::from("t,s,u\n");
    for i in 0..100 {
        text.push_str(&format!("{i},{},{}\n", i % 3, i % 2));
    }
    let g = write(dir.path(), "counter.csv", &text);
    refused_unsharded(
        &["analyze", path_str(&g), "--condition", "t"],
        &["column `t`", "continuous"],
    );
}
