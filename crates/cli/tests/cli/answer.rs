//! The answer of a study (model §10): the power ladder equals studies at those runs, the
//! default runs per policy is the configuration's, the effects and the stated answer exist.

use std::path::Path;

use crate::entrobot;

fn ok(args: &[&str]) -> String {
    let out = entrobot()
        .env_remove("SLURM_ARRAY_TASK_ID")
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "entrobot {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn rows(path: &Path) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    csv::Reader::from_reader(text.as_bytes())
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect()
}

fn header(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut r = csv::Reader::from_reader(text.as_bytes());
    r.headers().unwrap().iter().map(String::from).collect()
}

fn study(dir: &Path, runs: &str) {
    let d = dir.to_str().unwrap();
    ok(&[
        "study", "--trials", "30", "--runs", runs, "--seed", "9", "--out", d,
    ]);
}

#[test]
fn power_rows_equal_studies_at_those_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let big = tmp.path().join("r50");
    study(&big, "50");
    let power = rows(&big.join("power.csv"));
    assert_eq!(
        header(&big.join("power.csv")),
        [
            "runs", "finding", "holds", "trials", "fraction", "ci_low", "ci_high"
        ]
    );
    let rungs: Vec<&str> = power.iter().step_by(7).map(|r| r[0].as_str()).collect();
    assert_eq!(rungs, ["1", "2", "5", "10", "20", "50"]);
    for r in ["5", "20", "50"] {
        let dir = if r == "50" {
            big.clone()
        } else {
            let d = tmp.path().join(format!("r{r}"));
            study(&d, r);
            d
        };
        let findings = rows(&dir.join("findings.csv"));
        let at: Vec<Vec<String>> = power
            .iter()
            .filter(|row| row[0] == r)
            .map(|row| row[1..].to_vec())
            .collect();
        // findings.csv: the same six columns, then the runs per policy.
        let decided: Vec<Vec<String>> = findings
            .iter()
            .map(|row| {
                assert_eq!(row[6], r);
                row[..6].to_vec()
            })
            .collect();
        assert_eq!(at, decided, "power.csv at r = {r}");
    }
    // C6 counts only the trials it applies to, at every rung alike.
    let c6: Vec<&str> = power
        .iter()
        .filter(|r| r[1] == "C6")
        .map(|r| r[3].as_str())
        .collect();
    assert!(
        c6.windows(2).all(|w| w[0] == w[1]) && c6[0] != "30",
        "{c6:?}"
    );
}

#[test]
fn effects_and_the_answer_are_written() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("st");
    study(&dir, "4");
    // The power figure: one line per finding over the rungs 1, 2, 4 on a log axis.
    let power = std::fs::read_to_string(dir.join("figures/power.svg")).unwrap();
    assert!(
        power.contains("frozen runs per policy (log scale)"),
        "{power}"
    );
    for label in [">1<", ">2<", ">4<", ">C1<", ">C6<"] {
        assert!(power.contains(label), "power.svg lacks {label}");
    }
    let png = std::fs::read(dir.join("figures/power.png")).unwrap();
    assert!(
        png.starts_with(b"\x89PNG"),
        "figures/power.png is not a PNG"
    );
    let h = header(&dir.join("effects.csv"));
    assert_eq!(h[0], "trial");
    for col in [
        "learning_H_state",
        "learning_H_action_se",
        "learning_total_reward",
        "rebound_H_state",
        "rebound_H_action_se",
        "reward_dip",
        "rebound_H_state_same_runs",
        "reward_dip_same_runs_se",
    ] {
        assert!(h.iter().any(|c| c == col), "effects.csv lacks {col}: {h:?}");
    }
    let effects = rows(&dir.join("effects.csv"));
    let trials: Vec<String> = effects.iter().map(|r| r[0].clone()).collect();
    assert_eq!(trials, (0..30).map(|i| i.to_string()).collect::<Vec<_>>());
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(j["runs"], 4);
    let a = &j["answer"];
    assert_eq!(
        (a["trials"].as_u64(), a["runs"].as_u64()),
        (Some(30), Some(4))
    );
    assert_eq!(a["learning"].as_array().unwrap().len(), 5);
    assert_eq!(a["rebound"].as_array().unwrap().len(), 2);
    assert!(a["reward_dip"]["effect"]["mean"].is_number());
    assert_eq!(a["fr_switch"]["finding"], "C6");
    assert_eq!(a["power"].as_array().unwrap().len(), 3); // 1, 2, 4
    // Every learning line's verb follows its interval.
    for l in a["learning"].as_array().unwrap() {
        let (lo, hi) = (
            l["effect"]["ci_low"].as_f64().unwrap(),
            l["effect"]["ci_high"].as_f64().unwrap(),
        );
        let verb = l["direction"].as_str().unwrap();
        let expected = if hi < 0.0 {
            "lowers"
        } else if lo > 0.0 {
            "raises"
        } else {
            "does not clearly change"
        };
        assert_eq!(verb, expected, "{l}");
    }
    // summary.txt opens with the answer, summary.json's text.
    let txt = std::fs::read_to_string(dir.join("summary.txt")).unwrap();
    let text: Vec<&str> = a["text"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_str().unwrap())
        .collect();
    assert!(txt.starts_with(&text.join("\n")), "{txt}");
    assert!(
        text[0].contains("30 learning trials (seed 9)"),
        "{}",
        text[0]
    );
    // study.html opens with the same answer.
    let html = std::fs::read_to_string(dir.join("study.html")).unwrap();
    let at = html
        .find("id=\"answer\"")
        .expect("study.html has the answer");
    assert!(at < html.find("Findings (SPEC").unwrap());
    assert!(html.contains("30 learning trials (seed 9)"));
    let f = header(&dir.join("findings_paper_like.csv"));
    assert_eq!(f.last().map(String::as_str), Some("runs"));
}

#[test]
fn the_default_runs_are_the_configurations() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("st");
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "study",
        "--trials",
        "2",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]))
    .unwrap();
    assert_eq!(j["runs"], 100);
    assert_eq!(j["answer"]["runs"], 100);
    let power = rows(&dir.join("power.csv"));
    let rungs: Vec<&str> = power.iter().step_by(7).map(|r| r[0].as_str()).collect();
    assert_eq!(rungs, ["1", "2", "5", "10", "20", "50", "100"]);
}

#[test]
fn a_ladder_above_the_runs_is_refused_before_any_work() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("st");
    let out = entrobot()
        .args([
            "study",
            "--trials",
            "2",
            "--runs",
            "20",
            "--power-ladder",
            "1,5,50",
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("50 runs is more than the 20 runs"), "{err}");
    assert!(!dir.exists());
    // A chosen ladder: its rungs and the runs per policy.
    ok(&[
        "study",
        "--trials",
        "2",
        "--runs",
        "6",
        "--power-ladder",
        "3,1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let power = rows(&dir.join("power.csv"));
    let rungs: Vec<&str> = power.iter().step_by(7).map(|r| r[0].as_str()).collect();
    assert_eq!(rungs, ["1", "3", "6"]);
}

#[test]
fn reproduce_names_the_first_paper_like_trial_and_records_its_build() {
    let tmp = tempfile::tempdir().unwrap();
    let rep = tmp.path().join("rep");
    let printed = ok(&[
        "reproduce",
        "--seed",
        "7",
        "--runs",
        "2",
        "--out",
        rep.to_str().unwrap(),
    ]);
    let last = printed.trim_end().lines().last().unwrap();
    let prefix = "first paper-like trial of seed 7: entrobot reproduce --seed 7 --trial ";
    assert!(last.starts_with(prefix), "{printed}");
    let t: usize = last[prefix.len()..].parse().unwrap();
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(rep.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["trial"], 0);
    assert!(
        manifest["git_describe"]
            .as_str()
            .is_some_and(|s| !s.is_empty())
    );
    assert!(manifest["rustc"].as_str().unwrap().starts_with("rustc "));
    assert!(manifest["target"].as_str().unwrap().contains('-'));
    let findings: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(rep.join("findings.json")).unwrap()).unwrap();
    assert_eq!(findings["comparison"]["first_paper_like_trial"], t);
    // The report says the same, and its title and heading name seed and trial.
    let html = std::fs::read_to_string(rep.join("report.html")).unwrap();
    assert!(html.contains("<title>entrobot report — seed 7 · trial 0</title>"));
    assert!(html.contains("(seed 7 · trial 0)</h1>"));
    assert!(html.contains(&format!("entrobot reproduce --seed 7 --trial {t}</p>")));
    // The study of that seed marks it paper-like, and no trial before it.
    let st = tmp.path().join("st");
    let trials = (t + 1).to_string();
    ok(&[
        "study",
        "--trials",
        &trials,
        "--runs",
        "1",
        "--seed",
        "7",
        "--out",
        st.to_str().unwrap(),
    ]);
    let h = header(&st.join("trials.csv"));
    let col = h.iter().position(|c| c == "paper_like").unwrap();
    let marks: Vec<String> = rows(&st.join("trials.csv"))
        .iter()
        .map(|r| r[col].clone())
        .collect();
    assert_eq!(marks.last().map(String::as_str), Some("1"));
    assert!(marks[..t].iter().all(|m| m == "0"), "{marks:?}");
    // Replaying it says it is like the paper's, and names itself.
    let again = ok(&[
        "reproduce",
        "--seed",
        "7",
        "--runs",
        "2",
        "--trial",
        &t.to_string(),
        "--out",
        tmp.path().join("rep2").to_str().unwrap(),
    ]);
    assert!(again.contains("This trial is like the paper's"), "{again}");
    assert!(again.trim_end().ends_with(&format!("--trial {t}")));
}
