//! `entrobot analyze` end to end, against the reference vectors of established libraries.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::{entrobot, json};

fn vectors() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/vectors/small_cases.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn close(got: &Value, want: &Value) {
    let (g, w) = (got.as_f64().unwrap(), want.as_f64().unwrap());
    assert!((g - w).abs() <= 1e-12_f64.max(1e-9 * w.abs()), "{g} vs {w}");
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn pair_measures_match_pyinform() {
    let v = vectors();
    let case = &v["mi_pair_20"];
    let mut text = String::from("x,y\n");
    for (x, y) in case["xs"]
        .as_array()
        .unwrap()
        .iter()
        .zip(case["ys"].as_array().unwrap())
    {
        text.push_str(&format!("{x},{y}\n"));
    }
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "pair.csv", &text);
    let out = json(&["analyze", f.to_str().unwrap(), "--json"]);
    let p = &out["pairs"]["x->y"];
    let r = &case["values"]["pyinform"];
    close(&p["mutual_information"], &r["MI"]);
    close(&p["conditional_entropy"], &r["H_y_given_x"]);
    close(&p["transfer_entropy"], &r["TE_x_to_y_k1"]);
    assert_eq!(out["rows"], 20);
    assert_eq!(out["columns"]["x"]["alphabet"], 2);
}

#[test]
fn labels_of_any_kind_and_tsv() {
    let v = vectors();
    let case = &v["s4_ternary12"];
    let names = ["north", "east", "south"];
    let mut text = String::from("heading\tother\n");
    for s in case["series"].as_array().unwrap() {
        text.push_str(&format!("{}\tq\n", names[s.as_u64().unwrap() as usize]));
    }
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "labels.tsv", &text);
    let out = json(&[
        "analyze",
        f.to_str().unwrap(),
        "--column",
        "heading",
        "--block",
        "1..3",
        "--json",
    ]);
    let c = &out["columns"]["heading"];
    let r = &case["values"]["pyinform"];
    for (i, key) in ["H1", "H2", "H3"].iter().enumerate() {
        close(&c["block_entropy"][i], &r[key]);
    }
    close(&c["entropy_rate"], &r["h1"]);
    close(&c["active_information"], &r["AIS1"]);
    close(&c["excess_entropy"], &r["E1"]);
    close(&c["entropy"]["plugin"], &r["H1"]);
    close(
        &c["entropy"]["miller_madow"],
        &case["values"]["bias_corrected_H1"]["infomeasure_miller_madow"],
    );
}

#[test]
fn a_run_column_makes_a_pooled_ensemble() {
    let v = vectors();
    let case = &v["ensemble_2x9"];
    let mut text = String::from("animal,move\n");
    for (i, run) in case["series"].as_array().unwrap().iter().enumerate() {
        for s in run.as_array().unwrap() {
            text.push_str(&format!("rat{i},{s}\n"));
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "runs.csv", &text);
    let out = json(&[
        "analyze",
        f.to_str().unwrap(),
        "--run-column",
        "animal",
        "--block",
        "2",
        "--history",
        "2",
        "--json",
    ]);
    let c = &out["columns"]["move"];
    let r = &case["values"]["pyinform_pooled_2d"];
    close(&c["block_entropy"][1], &r["H2"]);
    close(&c["active_information"], &r["AIS2"]);
    close(&c["entropy_rate"], &r["h2"]);
    close(&c["excess_entropy"], &r["E2"]);
    assert_eq!(out["runs"], 2);
    assert!(out["columns"].get("animal").is_none());
}

#[test]
fn works_on_entrobots_own_learning_csv() {
    let dir = tempfile::tempdir().unwrap();
    let res = dir.path().join("r");
    crate::ok(&["reproduce", "--runs", "1", "--out", res.to_str().unwrap()]);
    let f = res.join("learning.csv");
    let out = json(&[
        "analyze",
        f.to_str().unwrap(),
        "--column",
        "state",
        "--column",
        "action",
        "--json",
    ]);
    let h_a = out["columns"]["action"]["entropy"]["plugin"]
        .as_f64()
        .unwrap();
    assert!(h_a > 0.0 && h_a <= 5f64.log2());
    assert!(
        out["pairs"]["state->action"]["mutual_information"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    let text = crate::ok(&["analyze", f.to_str().unwrap()]);
    assert!(
        text.contains("state_name (") && text.contains("TE(a->b)"),
        "{text}"
    );
}

#[test]
fn bad_files_get_one_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mut many = String::from("x\n");
    for i in 0..3000 {
        many.push_str(&format!("{}.25\n", i));
    }
    let cases: Vec<(PathBuf, Vec<&str>, &str)> = vec![
        (write(d, "empty.csv", ""), vec![], "empty"),
        (write(d, "header.csv", "a,b\n"), vec![], "no data rows"),
        (
            write(d, "ragged.csv", "a,b\n1,2\n3\n"),
            vec![],
            "ragged.csv:3",
        ),
        (
            write(d, "ok.csv", "a,b\n1,2\n"),
            vec!["--column", "c"],
            "no column `c`",
        ),
        (
            write(d, "cont.csv", &many),
            vec!["--column", "x"],
            "continuous",
        ),
        (d.join("missing.csv"), vec![], "missing.csv"),
    ];
    std::fs::write(d.join("bytes.csv"), b"a\nok\n\xff\xfe\n").unwrap();
    let mut cases = cases;
    cases.push((d.join("bytes.csv"), vec![], "UTF-8"));
    for (file, extra, needle) in cases {
        let mut args = vec!["analyze", file.to_str().unwrap()];
        args.extend(extra);
        let out = entrobot().args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(
            err.contains(needle),
            "{args:?}: expected {needle:?} in {err}"
        );
    }
    entrobot()
        .args(["analyze", "x.csv", "--estimator", "magic"])
        .assert()
        .code(2);
    entrobot()
        .args(["analyze", "x.csv", "--block", "1..0"])
        .assert()
        .code(2);
}
