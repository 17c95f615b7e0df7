//! Inform's own unit-test values (ELIFE-ASU/Inform `test/unittests`), ported as data under
//! `tests/inform_values/`: the Shannon functions on distributions, relative and cross entropy
//! of series, and conditional transfer entropy.

use entrobot_info::{self as info, Dist, shannon};
use serde_json::Value;

fn load(name: &str) -> Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/inform_values")
        .join(name);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    serde_json::from_str(&text).expect("valid JSON")
}

/// Inform's expectation: a number within 1e-6, or "nan", "inf" (either sign), "-inf", "finite",
/// "not_nan".
#[track_caller]
fn check(got: f64, want: &Value, what: &str) {
    let ok = match want {
        Value::String(s) => match s.as_str() {
            "nan" => got.is_nan(),
            "inf" => got.is_infinite(),
            "-inf" => got == f64::NEG_INFINITY,
            "finite" => got.is_finite(),
            "not_nan" => !got.is_nan(),
            other => panic!("unknown expectation {other}"),
        },
        v => (got - v.as_f64().expect("number")).abs() <= 1e-6,
    };
    assert!(ok, "{what}: got {got}, want {want}");
}

/// A distribution from its counts; Inform's NULL distribution becomes one with no observation
/// (invalid, like NULL).
fn dist(v: &Value) -> Dist {
    match v {
        Value::Null => Dist::new(1).unwrap(),
        v => Dist::from_counts(series(v).iter().map(|&c| c as u64).collect()).unwrap(),
    }
}

fn series(v: &Value) -> Vec<u32> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_u64().expect("non-negative integer") as u32)
        .collect()
}

#[test]
fn shannon_functions_match_inform() {
    let data = load("shannon.json");
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 95);
    for c in cases {
        let a = c["args"].as_array().unwrap();
        let d = |i: usize| dist(&a[i]["dist"]);
        let n = |i: usize| a[i].as_f64().unwrap();
        let e = |i: usize| n(i) as usize;
        let got = match c["fn"].as_str().unwrap() {
            "entropy" => shannon::entropy(&d(0), n(1)),
            "si" => shannon::self_information(&d(0), e(1), n(2)),
            "mi" => shannon::mutual_info(&d(0), &d(1), &d(2), n(3)),
            "pmi" => shannon::pointwise_mutual_info(&d(0), &d(1), &d(2), e(3), e(4), e(5), n(6)),
            "re" => shannon::relative_entropy(&d(0), &d(1), n(2)),
            "cross" => shannon::cross_entropy(&d(0), &d(1), n(2)),
            "multi_mi" | "multi_pmi" => {
                let ms: Vec<Dist> = a[1]["dists"].as_array().unwrap().iter().map(dist).collect();
                let refs: Vec<&Dist> = ms.iter().take(e(2)).collect();
                if c["fn"] == "multi_mi" {
                    shannon::multi_mutual_info(&d(0), &refs, n(3))
                } else {
                    let events: Vec<usize> = a[4]["events"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|x| x.as_u64().unwrap() as usize)
                        .collect();
                    shannon::multi_pointwise_mutual_info(&d(0), &refs, e(3), &events, n(5))
                }
            }
            other => panic!("no port of inform_shannon_{other}"),
        };
        check(got, &c["want"], &format!("{} {}", c["unit"], c["fn"]));
    }
}

/// Inform's `ShannonUniRelativeEntropyDefined`, which loops over bases: closed forms in any base.
#[test]
fn relative_entropy_in_any_base_matches_inform_closed_forms() {
    let d = |c: &[u64]| Dist::from_counts(c.to_vec()).unwrap();
    let l2 = f64::log2;
    let cases: [(&[u64], &[u64], f64); 5] = [
        (&[1, 0, 0], &[1, 1, 1], l2(3.0)),
        (&[1, 1, 0], &[1, 1, 1], l2(1.5)),
        (
            &[2, 2, 1],
            &[1, 1, 1],
            (4.0 * l2(6.0 / 5.0) + l2(3.0 / 5.0)) / 5.0,
        ),
        (&[2, 2, 1], &[1, 2, 2], 1.0 / 5.0),
        (&[1, 0, 1], &[2, 1, 2], l2(5.0 / 4.0)),
    ];
    for (p, q, bits) in cases {
        for base in [0.5, 1.5, 2.0, 3.0, 4.0, std::f64::consts::E] {
            let got = shannon::relative_entropy(&d(p), &d(q), base);
            assert!(
                (got - bits / l2(base)).abs() < 1e-14,
                "{p:?} {q:?} base {base}: {got}"
            );
        }
    }
}

#[test]
fn relative_and_cross_entropy_of_series_match_inform() {
    let data = load("divergence.json");
    for c in data["relative_entropy"].as_array().unwrap() {
        let (x, y) = (series(&c["xs"]), series(&c["ys"]));
        check(
            info::relative_entropy(&x, &y).unwrap(),
            &c["want"],
            &format!("D({x:?}‖{y:?})"),
        );
    }
    for c in data["local_relative_entropy"].as_array().unwrap() {
        let (x, y) = (series(&c["xs"]), series(&c["ys"]));
        let b = c["b"].as_u64().unwrap() as usize;
        let want = c["want"].as_array().unwrap();
        let mut got = info::local_relative_entropy(&x, &y).unwrap();
        // Inform sizes the output by the declared base, at least the inferred alphabet.
        got.resize(b.max(got.len()), f64::NAN);
        for (i, w) in want.iter().enumerate() {
            check(got[i], w, &format!("local D({x:?}‖{y:?})[{i}]"));
        }
    }
    for c in data["cross_entropy"].as_array().unwrap() {
        let (p, q) = (series(&c["ps"]), series(&c["qs"]));
        check(
            info::cross_entropy(&p, &q).unwrap(),
            &c["want"],
            &format!("H({p:?}, {q:?})"),
        );
    }
}

#[test]
fn conditional_transfer_entropy_matches_inform() {
    let data = load("transfer_entropy.json");
    for c in data["conditional"].as_array().unwrap() {
        let runs =
            |v: &Value| -> Vec<Vec<u32>> { v.as_array().unwrap().iter().map(series).collect() };
        let (s, t) = (runs(&c["source"]), runs(&c["target"]));
        let conds: Vec<Vec<Vec<u32>>> = c["conditions"]
            .as_array()
            .unwrap()
            .iter()
            .map(runs)
            .collect();
        let refs: Vec<&Vec<Vec<u32>>> = conds.iter().collect();
        let k = c["k"].as_u64().unwrap() as usize;
        let got = info::transfer_entropy_given(&s, &t, &refs, k).unwrap();
        check(
            got,
            &c["want"],
            &format!("TE {s:?} -> {t:?} | {conds:?}, k = {k}"),
        );
        let local = info::local_transfer_entropy_given(&s, &t, &refs, k).unwrap();
        let mean = local.iter().sum::<f64>() / local.len() as f64;
        assert!((mean - got).abs() < 1e-12, "local mean {mean} vs {got}");
    }
}

#[test]
fn predictive_information_and_excess_entropy_match_inform() {
    let data = load("predictive_info.json");
    let runs = |v: &Value| -> Vec<Vec<u32>> { v.as_array().unwrap().iter().map(series).collect() };
    let pis = data["predictive_info"].as_array().unwrap();
    assert!(pis.len() >= 70);
    for c in pis {
        let x = runs(&c["runs"]);
        let (p, f) = (
            c["past"].as_u64().unwrap() as usize,
            c["future"].as_u64().unwrap() as usize,
        );
        let what = format!("{} PI({p}, {f}) of {x:?}", c["unit"]);
        let got = info::predictive_information_past_future(&x, p, f).unwrap();
        check(got, &c["want"], &what);
        // Inform's local tests check the mean of the local values against the same numbers.
        let local = info::local_predictive_information(&x, p, f).unwrap();
        let mean = local.iter().sum::<f64>() / local.len() as f64;
        check(mean, &c["want"], &format!("mean local {what}"));
    }
    for c in data["excess_entropy"].as_array().unwrap() {
        let x = runs(&c["runs"]);
        let k = c["k"].as_u64().unwrap() as usize;
        let what = format!("{} E({k}) of {x:?}", c["unit"]);
        check(info::excess_entropy(&x, k).unwrap(), &c["want"], &what);
        let local = info::local_excess_entropy(&x, k).unwrap();
        let mean = local.iter().sum::<f64>() / local.len() as f64;
        check(mean, &c["want"], &format!("mean local {what}"));
    }
}

/// Issue 15 item 4: local values of a constant series are +0.0, never −0.0.
#[test]
fn local_values_of_a_constant_series_are_positive_zero() {
    let x = [2u8; 12];
    let all = [
        info::local_active_information(&x, 2).unwrap(),
        info::local_mutual_information(&x, &x).unwrap(),
        info::local_transfer_entropy(&x, &x, 1).unwrap(),
        info::local_transfer_entropy_given(&x, &x, &[&x[..]], 1).unwrap(),
        info::local_predictive_information(&x, 2, 3).unwrap(),
        info::local_excess_entropy(&x, 2).unwrap(),
        info::local_block_entropy(&x, 3).unwrap(),
        info::local_entropy_rate(&x, 2).unwrap(),
        info::local_conditional_entropy(&x, &x).unwrap(),
    ];
    for (i, values) in all.iter().enumerate() {
        assert!(!values.is_empty());
        for v in values {
            assert!(*v == 0.0 && v.is_sign_positive(), "measure {i}: {v:?}");
        }
    }
}
