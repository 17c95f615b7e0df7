//! Every reference value of `tests/vectors` that entrobot-info's definitions share.

use entrobot_info as info;
use info::Estimator;
use sha2::{Digest, Sha256};

use crate::common::{assert_close, load_json, series_1e5, series_u8};

const CASES: [&str; 5] = [
    "s1_binary9",
    "s2_binary10",
    "s3_period2_len12",
    "s4_ternary12",
    "s5_constant6",
];

fn num(v: &serde_json::Value) -> Option<f64> {
    v.as_f64()
}

#[test]
fn small_cases_block_measures_all_libraries() {
    let d = load_json("small_cases.json");
    let mut checked = 0;
    for case in CASES {
        let c = &d[case];
        let x = series_u8(&c["series"]);
        assert_eq!(
            info::infer_alphabet(&x).unwrap(),
            c["alphabet_b"].as_u64().unwrap()
        );
        let ours = |key: &str| -> Option<f64> {
            Some(match key {
                "H1" => info::block_entropy(&x, 1).unwrap(),
                "H2" => info::block_entropy(&x, 2).unwrap(),
                "H3" => info::block_entropy(&x, 3).unwrap(),
                "AIS1" => info::active_information(&x, 1).unwrap(),
                "AIS2" => info::active_information(&x, 2).unwrap(),
                "h1" => info::entropy_rate(&x, 1).unwrap(),
                "h2" => info::entropy_rate(&x, 2).unwrap(),
                "E1" => info::excess_entropy(&x, 1).unwrap(),
                "E2" => info::excess_entropy(&x, 2).unwrap(),
                "H2_minus_H1" => info::block_entropy_rate(&x, 2).unwrap(),
                "H3_minus_H2" => info::block_entropy_rate(&x, 3).unwrap(),
                _ => return None,
            })
        };
        for lib in ["numpy", "pyinform", "jidt", "dit"] {
            for (key, want) in c["values"][lib].as_object().unwrap() {
                if key.ends_with("_raw_log_base_b") {
                    // JIDT's excess entropy in log base b: ours / log2(b).
                    let k = &key[..2];
                    let b = c["alphabet_b"].as_f64().unwrap();
                    let got = ours(k).unwrap() / b.log2();
                    assert_close(got, num(want).unwrap(), &format!("{case} {lib} {key}"));
                    checked += 1;
                    continue;
                }
                let got = ours(key).unwrap_or_else(|| panic!("unmapped key {key}"));
                assert_close(got, num(want).unwrap(), &format!("{case} {lib} {key}"));
                checked += 1;
            }
        }
        // Block counts listed in the file.
        for l in 1..=3usize {
            let counts = info::block_counts(&x, l).unwrap();
            let b = c["alphabet_b"].as_u64().unwrap();
            for (word, n) in c["block_counts"][l.to_string()].as_object().unwrap() {
                let code = word.bytes().fold(0u64, |a, ch| a * b + (ch - b'0') as u64);
                assert_eq!(
                    counts.count(code),
                    n.as_u64().unwrap(),
                    "{case} L={l} {word}"
                );
            }
            let listed: u64 = c["block_counts"][l.to_string()]
                .as_object()
                .unwrap()
                .values()
                .map(|v| v.as_u64().unwrap())
                .sum();
            assert_eq!(counts.total(), listed);
        }
    }
    assert!(checked > 150, "only {checked} values checked");
}

#[test]
fn constant_series_is_exactly_zero() {
    let d = load_json("small_cases.json");
    let x = series_u8(&d["s5_constant6"]["series"]);
    let vals = [
        info::block_entropy(&x, 1).unwrap(),
        info::block_entropy(&x, 3).unwrap(),
        info::entropy_rate(&x, 2).unwrap(),
        info::active_information(&x, 2).unwrap(),
        info::excess_entropy(&x, 2).unwrap(),
        info::plugin_entropy(&info::histogram(&x).unwrap()),
        info::miller_madow_entropy(&info::histogram(&x).unwrap()),
    ];
    for v in vals {
        assert_eq!(v.to_bits(), 0f64.to_bits(), "{v} is not +0.0");
        assert_eq!(format!("{v}"), "0");
    }
    for e in Estimator::ALL {
        if e != Estimator::Nsb {
            let v = info::entropy_with(&x, e).unwrap();
            assert_eq!(v.to_bits(), 0f64.to_bits(), "{e:?} gives {v}");
        }
    }
}

#[test]
fn small_cases_bias_corrected() {
    let d = load_json("small_cases.json");
    for case in CASES {
        let c = &d[case];
        let x = series_u8(&c["series"]);
        let counts = info::histogram(&x).unwrap();
        let bc = &c["values"]["bias_corrected_H1"];
        let constant = case == "s5_constant6";
        let f = |key: &str| num(&bc[key]).unwrap_or_else(|| panic!("{case} {key}"));
        assert_close(
            info::plugin_entropy(&counts),
            f("infomeasure_discrete"),
            "discrete",
        );
        assert_close(
            info::miller_madow_entropy(&counts),
            f("infomeasure_miller_madow"),
            "mm",
        );
        assert_close(
            info::miller_madow_entropy(&counts),
            f("formula_miller_madow_K_observed"),
            "mm formula",
        );
        assert_close(
            info::chao_shen_entropy(&counts),
            f("infomeasure_chao_shen"),
            "chao-shen",
        );
        assert_close(
            info::zhang_entropy(&counts),
            f("infomeasure_zhang"),
            "zhang",
        );
        assert_close(
            info::zhang_entropy(&counts),
            f("dit_entropy_1"),
            "zhang (dit)",
        );
        assert_close(
            info::shrinkage_entropy(&counts),
            f("infomeasure_shrink"),
            "shrink",
        );
        if constant {
            // Peers report negative Grassberger values here; ours is clamped to exactly 0.
            assert!(f("infomeasure_grassberger") < 0.0 && f("dit_entropy_2") < 0.0);
            assert_eq!(info::grassberger_entropy(&counts).to_bits(), 0);
            assert_eq!(info::grassberger1988_entropy(&counts).to_bits(), 0);
        } else {
            assert_close(
                info::grassberger1988_entropy(&counts),
                f("infomeasure_grassberger"),
                "grassberger 1988",
            );
            assert_close(
                info::grassberger_entropy(&counts),
                f("dit_entropy_2"),
                "grassberger 2003",
            );
        }
        // NSB with K = alphabet (ndd's `k`): same definition, ndd's quadrature is coarser on
        // tiny samples (≈2e-5 relative on the binary cases), so a looser check here; the
        // precise check is against our own high-precision SciPy quadrature in estimators.rs.
        let ndd = bc
            .as_object()
            .unwrap()
            .iter()
            .find(|(k, _)| k.starts_with("ndd_nsb_k"))
            .unwrap();
        let got = info::nsb_entropy(&counts);
        assert!(
            (got - ndd.1.as_f64().unwrap()).abs() < 5e-5,
            "{case} NSB {got} vs ndd {}",
            ndd.1
        );
    }
}

#[test]
fn ensemble_pooled_convention() {
    let d = load_json("small_cases.json");
    let e = &d["ensemble_2x9"];
    let runs: Vec<Vec<u8>> = e["series"]
        .as_array()
        .unwrap()
        .iter()
        .map(series_u8)
        .collect();
    let v = &e["values"];
    for lib in [
        "pyinform_pooled_2d",
        "jidt_2d_columns_pooled",
        "jidt_repeated_addObservations",
    ] {
        for (key, want) in v[lib].as_object().unwrap() {
            let got = match key.as_str() {
                "H2" => info::block_entropy(&runs, 2).unwrap(),
                "AIS2" => info::active_information(&runs, 2).unwrap(),
                "h2" => info::entropy_rate(&runs, 2).unwrap(),
                "E2" => info::excess_entropy(&runs, 2).unwrap(),
                k => panic!("unmapped {k}"),
            };
            assert_close(got, want.as_f64().unwrap(), &format!("{lib} {key}"));
        }
    }
    // Same through the Ensemble type and slices of slices.
    let refs: Vec<&[u8]> = runs.iter().map(Vec::as_slice).collect();
    let ens = info::Ensemble::with_alphabet(refs.clone(), 2).unwrap();
    assert_close(
        info::block_entropy(&ens, 2).unwrap(),
        v["pyinform_pooled_2d"]["H2"].as_f64().unwrap(),
        "Ensemble H2",
    );
    assert_close(
        info::active_information(&refs[..], 2).unwrap(),
        v["pyinform_pooled_2d"]["AIS2"].as_f64().unwrap(),
        "slices AIS2",
    );
    // What goes wrong when runs are concatenated, and the per-run mean, as documented.
    let cat: Vec<u8> = runs.concat();
    assert_close(
        info::block_entropy(&cat, 2).unwrap(),
        v["pyinform_concatenated_1d"]["H2"].as_f64().unwrap(),
        "concat H2",
    );
    assert_close(
        info::active_information(&cat, 2).unwrap(),
        v["pyinform_concatenated_1d"]["AIS2"].as_f64().unwrap(),
        "concat AIS2",
    );
    assert_close(
        info::block_entropy(&cat, 2).unwrap(),
        v["dit_concatenated_1d"]["H2"].as_f64().unwrap(),
        "dit H2",
    );
    let mean =
        |f: &dyn Fn(&[u8]) -> f64| runs.iter().map(|r| f(r)).sum::<f64>() / runs.len() as f64;
    assert_close(
        mean(&|r| info::block_entropy(r, 2).unwrap()),
        v["pyinform_mean_of_each"]["H2"].as_f64().unwrap(),
        "mean H2",
    );
    assert_close(
        mean(&|r| info::active_information(r, 2).unwrap()),
        v["pyinform_mean_of_each"]["AIS2"].as_f64().unwrap(),
        "mean AIS2",
    );
    // Streaming with ensemble semantics.
    let mut acc = info::BlockAccumulator::new(2, 4).unwrap();
    for r in &runs {
        acc.extend(r).unwrap();
        acc.end_run();
    }
    assert_close(
        acc.block_entropy(2).unwrap(),
        v["pyinform_pooled_2d"]["H2"].as_f64().unwrap(),
        "acc H2",
    );
    assert_close(
        acc.active_information(2).unwrap(),
        v["pyinform_pooled_2d"]["AIS2"].as_f64().unwrap(),
        "acc AIS2",
    );
    assert_close(
        acc.entropy_rate(2).unwrap(),
        v["pyinform_pooled_2d"]["h2"].as_f64().unwrap(),
        "acc h2",
    );
    assert_close(
        acc.excess_entropy(2).unwrap(),
        v["pyinform_pooled_2d"]["E2"].as_f64().unwrap(),
        "acc E2",
    );
}

#[test]
fn mi_pair_20() {
    let d = load_json("small_cases.json");
    let p = &d["mi_pair_20"];
    let xs = series_u8(&p["xs"]);
    let ys = series_u8(&p["ys"]);
    for (lib, vals) in p["values"].as_object().unwrap() {
        for (key, want) in vals.as_object().unwrap() {
            let got = match key.as_str() {
                "MI" => info::mutual_information(&xs, &ys).unwrap(),
                "H_y_given_x" => info::conditional_entropy(&ys, &xs).unwrap(),
                "TE_x_to_y_k1" => info::transfer_entropy(&xs, &ys, 1).unwrap(),
                k => panic!("unmapped {k}"),
            };
            assert_close(got, want.as_f64().unwrap(), &format!("{lib} {key}"));
        }
    }
    assert_close(
        info::mutual_information(&ys, &xs).unwrap(),
        p["values"]["pyinform"]["MI"].as_f64().unwrap(),
        "MI sym",
    );
}

#[test]
fn series_1e5_all_values() {
    let d = load_json("series_1e5.json");
    let (x, y) = series_1e5();
    assert_eq!(x.len() as u64, d["series"]["n"].as_u64().unwrap());
    let hex = |b: &[u8]| {
        Sha256::digest(b)
            .iter()
            .map(|v| format!("{v:02x}"))
            .collect::<String>()
    };
    assert_eq!(hex(&x), d["series"]["sha256_x_u8"].as_str().unwrap());
    assert_eq!(hex(&y), d["series"]["sha256_y_u8"].as_str().unwrap());
    let cx = info::histogram(&x).unwrap();
    let cy = info::histogram(&y).unwrap();
    let want_cx: Vec<u64> = d["series"]["counts_x"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .collect();
    let want_cy: Vec<u64> = d["series"]["counts_y"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .collect();
    assert_eq!(cx, want_cx);
    assert_eq!(cy, want_cy);

    let h = info::plugin_entropy(&cx);
    for (lib, want) in d["a_entropy_plugin_bits"].as_object().unwrap() {
        assert_close(h, want.as_f64().unwrap(), lib);
        assert_close(
            info::block_entropy(&x, 1).unwrap(),
            want.as_f64().unwrap(),
            lib,
        );
    }
    let bc = &d["a2_entropy_bias_corrected_bits"];
    assert_close(
        info::miller_madow_entropy(&cx),
        bc["infomeasure_miller_madow"].as_f64().unwrap(),
        "mm",
    );
    assert_close(
        info::grassberger1988_entropy(&cx),
        bc["infomeasure_grassberger"].as_f64().unwrap(),
        "grassberger",
    );
    assert_close(
        info::chao_shen_entropy(&cx),
        bc["infomeasure_chao_shen"].as_f64().unwrap(),
        "chao-shen",
    );
    assert_close(
        info::zhang_entropy(&cx),
        bc["dit_entropy_1"].as_f64().unwrap(),
        "zhang (dit_entropy_1)",
    );
    assert_eq!(
        bc["infomeasure_nsb"].as_str(),
        Some("nan"),
        "infomeasure's NSB is NaN here: not matched"
    );
    let nsb = info::nsb_entropy(&cx);
    assert!(
        (nsb - bc["ndd_nsb_k5"].as_f64().unwrap()).abs() < 1e-7,
        "nsb {nsb}"
    );

    let hs = info::block_entropies(&x, 8).unwrap();
    for (lib, want) in d["b_block_entropy_bits_k1..8"].as_object().unwrap() {
        for (l, w) in want.as_array().unwrap().iter().enumerate() {
            assert_close(hs[l], w.as_f64().unwrap(), &format!("{lib} H({})", l + 1));
            if l == 7 {
                assert_close(
                    info::block_entropy(&x, 8).unwrap(),
                    w.as_f64().unwrap(),
                    "single H8",
                );
            }
        }
    }
    let ais = info::active_information(&x, 3).unwrap();
    for (lib, want) in d["c_active_info_k3_bits"].as_object().unwrap() {
        assert_close(ais, want.as_f64().unwrap(), lib);
    }
    let hr = info::entropy_rate(&x, 3).unwrap();
    for (lib, want) in d["c2_entropy_rate_k3_bits"].as_object().unwrap() {
        assert_close(hr, want.as_f64().unwrap(), lib);
    }
    let ee = info::excess_entropy(&x, 3).unwrap();
    for (lib, want) in d["c3_excess_entropy_k3_bits"].as_object().unwrap() {
        assert_close(ee, want.as_f64().unwrap(), lib);
    }
    let mi = info::mutual_information(&x, &y).unwrap();
    for (lib, want) in d["d_mutual_info_bits"].as_object().unwrap() {
        if lib == "ndd_nsb_mi" {
            continue; // a Bayesian MI estimate, not plug-in
        }
        assert_close(mi, want.as_f64().unwrap(), lib);
    }
    let te = info::transfer_entropy(&x, &y, 1).unwrap();
    for (lib, want) in d["d2_transfer_entropy_x_to_y_k1_bits"].as_object().unwrap() {
        assert_close(te, want.as_f64().unwrap(), lib);
    }
    // Wider integer types give identical values.
    let x32: Vec<u32> = x.iter().map(|&v| v as u32).collect();
    let y32: Vec<u32> = y.iter().map(|&v| v as u32).collect();
    assert_eq!(info::transfer_entropy(&x32, &y32, 1).unwrap(), te);
    assert_eq!(info::block_entropies(&x32, 8).unwrap(), hs);
    // Streaming gives the same block entropies.
    let mut acc = info::BlockAccumulator::new(5, 8).unwrap();
    acc.extend(&x).unwrap();
    for (l, h) in hs.iter().enumerate() {
        assert_close(acc.block_entropy(l + 1).unwrap(), *h, "streaming");
    }
    assert_close(acc.active_information(3).unwrap(), ais, "streaming AIS");
    assert_close(acc.excess_entropy(3).unwrap(), ee, "streaming E");
}
