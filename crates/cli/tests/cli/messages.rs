//! Messages: user input echoed with its control characters escaped, estimator names spelled
//! one way, thread counts bounded.

use crate::entrobot;

fn stderr_of(args: &[&str]) -> (Option<i32>, String) {
    let dir = tempfile::tempdir().unwrap();
    let out = entrobot()
        .current_dir(dir.path())
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn control_characters_of_user_input_are_escaped() {
    for args in [
        &["evaluate", "--policy", "0=\u{1b}[31mF"][..],
        &["reproduce", "--seed", "\u{1b}[2J"],
        &["reproduce", "--config", "a\u{7}b\u{1b}.toml"],
    ] {
        let (code, e) = stderr_of(args);
        assert_eq!(code, Some(2), "{args:?}: {e}");
        assert!(
            !e.chars().any(|c| c.is_control() && c != '\n'),
            "{args:?}: raw control characters in {e:?}"
        );
        // Clap drops escape sequences from what it echoes; our own messages escape them.
        if args[1] != "--seed" {
            assert!(e.contains("\\u{1b}"), "{args:?}: {e}");
        }
    }
}

#[test]
fn estimator_names_are_spelled_one_way() {
    let help = crate::ok(&["analyze", "--help"]);
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("d.csv");
    std::fs::write(&f, "a\n".to_string() + &"x\ny\nx\nx\ny\n".repeat(4)).unwrap();
    let (code, e) = stderr_of(&["analyze", f.to_str().unwrap(), "--estimator", "nope"]);
    assert_eq!(code, Some(2));
    let doc = crate::json(&["analyze", f.to_str().unwrap(), "--json"]);
    for e_ in entrobot_info::Estimator::ALL {
        let name = entrobot_lab::analysis::estimator_name(e_);
        assert!(help.contains(name), "--help lacks {name}");
        assert!(e.contains(name), "the error lacks {name}: {e}");
        assert!(
            doc["columns"]["a"]["entropy"].get(name).is_some(),
            "JSON lacks {name}"
        );
    }
    for other in ["miller-madow", "chao-shen"] {
        assert!(
            !help.contains(other) && !e.contains(other),
            "{other} spelled twice"
        );
    }
    // The other spelling is still understood.
    crate::ok(&[
        "analyze",
        f.to_str().unwrap(),
        "--estimator",
        "miller-madow",
    ]);
}

#[test]
fn thread_counts_are_bounded() {
    let (code, e) = stderr_of(&["study", "--threads", "100000", "--trials", "4"]);
    assert_eq!(code, Some(2), "{e}");
    assert!(e.contains("--threads"), "{e}");
    // Within the bound, no more threads than trials are started.
    let dir = tempfile::tempdir().unwrap();
    let out = entrobot()
        .current_dir(dir.path())
        .args([
            "study",
            "--trials",
            "2",
            "--runs",
            "1",
            "--threads",
            "1024",
            "--out",
            "s",
        ])
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{e}");
    assert!(e.contains("on 2 threads"), "{e}");
}
