//! Inform's unit-test values for its measures over several variables, ported as data under
//! `tests/inform_values/`: separable information, information flow, integration evidence,
//! partial information decomposition, black-boxing and partitions, transition matrices and
//! effective information.

use entrobot_info::{self as info, Ensemble, InfoError};
use serde_json::Value;

fn load(name: &str) -> Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/inform_values")
        .join(name);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    serde_json::from_str(&text).expect("valid JSON")
}

#[track_caller]
fn near(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() <= 1e-6, "{what}: got {got}, want {want}");
}

fn series(v: &Value) -> Vec<u32> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_u64().expect("non-negative integer") as u32)
        .collect()
}

fn runs(v: &Value) -> Vec<Vec<u32>> {
    v.as_array().expect("runs").iter().map(series).collect()
}

fn vars(v: &Value) -> Vec<Vec<Vec<u32>>> {
    v.as_array().expect("variables").iter().map(runs).collect()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn usizes(v: &Value) -> Vec<usize> {
    series(v).into_iter().map(|x| x as usize).collect()
}

#[test]
fn separable_information_matches_inform() {
    let data = load("separable_info.json");
    let cases = data["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 38);
    for c in cases {
        let sources = vars(&c["sources"]);
        let target = runs(&c["target"]);
        let k = c["k"].as_u64().unwrap() as usize;
        let want = c["want"].as_f64().unwrap();
        let refs: Vec<&Vec<Vec<u32>>> = sources.iter().collect();
        let what = format!("S({sources:?} -> {target:?}, k = {k})");
        near(
            info::separable_information(&refs, &target, k).unwrap(),
            want,
            &what,
        );
        let local = info::local_separable_information(&refs, &target, k).unwrap();
        let windows: usize = target.iter().map(|r| r.len() - k).sum();
        assert_eq!(local.len(), windows, "{what}");
        near(
            local.iter().sum::<f64>() / local.len() as f64,
            want,
            &format!("mean local {what}"),
        );
    }
}

#[test]
fn separable_information_refuses_what_inform_refuses() {
    let x = vec![vec![0u32, 1, 1, 0, 1, 0, 0, 1]];
    let none: [&Vec<Vec<u32>>; 0] = [];
    assert!(matches!(
        info::separable_information(&none, &x, 2),
        Err(InfoError::TooFewVariables {
            need: 1,
            got: 0,
            ..
        })
    ));
    assert!(info::separable_information(&[&x], &x, 0).is_err());
    assert!(info::separable_information(&[&x], &x, 8).is_err());
    let short = vec![vec![0u32, 1, 1, 0]];
    assert!(info::local_separable_information(&[&short], &x, 2).is_err());
}

#[test]
fn information_flow_matches_inform() {
    let data = load("information_flow.json");
    let cases = data["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 33);
    for c in cases {
        let (a, b, s) = (vars(&c["src"]), vars(&c["dst"]), vars(&c["back"]));
        let refs = |v: &[Vec<Vec<u32>>]| -> Vec<Vec<Vec<u32>>> { v.to_vec() };
        let (a, b, s) = (refs(&a), refs(&b), refs(&s));
        let (ra, rb, rs): (Vec<_>, Vec<_>, Vec<_>) =
            (a.iter().collect(), b.iter().collect(), s.iter().collect());
        near(
            info::information_flow(&ra, &rb, &rs).unwrap(),
            c["want"].as_f64().unwrap(),
            &format!("flow {a:?} -> {b:?} | {s:?}"),
        );
    }
}

#[test]
fn information_flow_refuses_bad_input() {
    let x = vec![0u32, 1, 1, 0];
    let none: [&Vec<u32>; 0] = [];
    assert!(matches!(
        info::information_flow(&none, &[&x], &[]),
        Err(InfoError::TooFewVariables { .. })
    ));
    assert!(info::information_flow(&[&x], &none, &[]).is_err());
    let short = vec![0u32, 1, 1];
    assert!(matches!(
        info::information_flow(&[&x], &[&short], &[]),
        Err(InfoError::MismatchedLengths { .. })
    ));
    assert!(info::information_flow(&[&x], &[&x], &[&short]).is_err());
}

#[test]
fn integration_evidence_matches_inform() {
    let data = load("integration.json");
    let evidence = data["evidence"].as_array().unwrap();
    assert_eq!(evidence.len(), 9);
    for c in evidence {
        let x = runs(&c["series"]);
        let refs: Vec<&Vec<u32>> = x.iter().collect();
        let ev = info::integration_evidence(&refs).unwrap();
        for (got, want, which) in [
            (&ev.min, floats(&c["min"]), "min"),
            (&ev.max, floats(&c["max"]), "max"),
        ] {
            assert_eq!(got.len(), want.len());
            for (t, (g, w)) in got.iter().zip(&want).enumerate() {
                near(*g, *w, &format!("{which} evidence of {x:?} at {t}"));
            }
        }
    }
    let parts = data["evidence_part"].as_array().unwrap();
    assert_eq!(parts.len(), 12);
    for c in parts {
        let x = runs(&c["series"]);
        let refs: Vec<&Vec<u32>> = x.iter().collect();
        let p = (!c["parts"].is_null()).then(|| usizes(&c["parts"]));
        let got = info::integration_evidence_part(&refs, p.as_deref()).unwrap();
        let want = floats(&c["want"]);
        assert_eq!(got.len(), want.len());
        for (t, (g, w)) in got.iter().zip(&want).enumerate() {
            near(*g, *w, &format!("evidence of {x:?} for {p:?} at {t}"));
        }
        if p.is_none() {
            let mean = got.iter().sum::<f64>() / got.len() as f64;
            near(info::integration(&refs).unwrap(), mean, "integration");
        }
    }
}

#[test]
fn integration_refuses_bad_input() {
    let x = vec![0u32, 1, 1];
    assert!(matches!(
        info::integration_evidence(&[&x]),
        Err(InfoError::TooFewVariables {
            need: 2,
            got: 1,
            ..
        })
    ));
    assert!(matches!(
        info::integration_evidence_part(&[&x, &x], Some(&[1, 1])),
        Err(InfoError::InvalidPartition { .. })
    ));
    assert!(info::integration_evidence_part(&[&x, &x], Some(&[0])).is_err());
    let short = vec![0u32, 1];
    assert!(info::integration_evidence(&[&x, &short]).is_err());
}

/// Inform's `IntegrationEvidenceSynchronized`: identical (or complemented) series have positive
/// evidence of integration at every step, for every partitioning.
#[test]
fn synchronized_series_have_positive_evidence() {
    let mut state = 1879u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) as u32
    };
    for round in 0..20 {
        let row: Vec<u32> = (0..100).map(|_| next() % 4).collect();
        let vars: Vec<Vec<u32>> = (0..5)
            .map(|_| {
                let flip = round >= 10 && next() % 2 == 1;
                row.iter()
                    .map(|&v| if flip { (v + 1) % 2 } else { v })
                    .collect()
            })
            .collect();
        let refs: Vec<&Vec<u32>> = vars.iter().collect();
        let ev = info::integration_evidence(&refs).unwrap();
        assert!(ev.min.iter().all(|&e| e > 0.0), "round {round}");
        for parts in [None, Some(&[0usize, 1, 1, 0, 2][..])] {
            let e = info::integration_evidence_part(&refs, parts).unwrap();
            assert!(e.iter().all(|&v| v > 0.0), "round {round} {parts:?}");
        }
    }
}

fn masks_to_sets(v: &Value) -> Vec<Vec<usize>> {
    series(v)
        .iter()
        .map(|&m| (0..32).filter(|i| m & (1 << i) != 0).collect())
        .collect()
}

#[test]
fn pid_lattice_matches_inform() {
    let data = load("pid.json");
    for (n, h) in data["hasse"].as_object().unwrap() {
        let n: usize = n.parse().unwrap();
        let stimulus = vec![1u32; 10];
        let sources: Vec<Vec<u32>> = vec![vec![1u32; 10]; n];
        let refs: Vec<&Vec<u32>> = sources.iter().collect();
        let lattice = info::pid(&stimulus, &refs).unwrap();
        assert_eq!(lattice.nodes.len() as u64, h["size"].as_u64().unwrap());
        let covers: usize = lattice.nodes.iter().map(|n| n.above.len()).sum();
        assert_eq!(covers as u64, h["covers"].as_u64().unwrap(), "{n} sources");
        let mut want: Vec<Vec<Vec<usize>>> = h["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .map(masks_to_sets)
            .collect();
        let mut got: Vec<Vec<Vec<usize>>> =
            lattice.nodes.iter().map(|n| n.sources.clone()).collect();
        for v in want.iter_mut().chain(got.iter_mut()) {
            v.sort();
        }
        want.sort();
        got.sort();
        assert_eq!(got, want, "{n} sources");
        // Topological order: everything below a node comes before it.
        for (i, node) in lattice.nodes.iter().enumerate() {
            assert!(node.below.iter().all(|&b| b < i));
        }
        assert_eq!(lattice.bottom().sources.len(), n);
        assert_eq!(lattice.top().sources, [(0..n).collect::<Vec<_>>()]);
    }
}

#[test]
fn pid_values_match_inform() {
    let data = load("pid.json");
    let cases = data["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 6);
    for c in cases {
        let name = c["name"].as_str().unwrap();
        let stimulus = series(&c["stimulus"]);
        let sources = runs(&c["responses"]);
        let refs: Vec<&Vec<u32>> = sources.iter().collect();
        let lattice = info::pid(&stimulus, &refs).unwrap();
        let nodes = c["nodes"].as_array().unwrap();
        let (imin, pi) = (floats(&c["imin"]), floats(&c["pi"]));
        for (i, mask) in nodes.iter().enumerate() {
            let sets = masks_to_sets(mask);
            let refs: Vec<&[usize]> = sets.iter().map(Vec::as_slice).collect();
            let node = lattice.node(&refs).expect("node of the lattice");
            near(node.imin, imin[i], &format!("{name} I_min {sets:?}"));
            near(node.pi, pi[i], &format!("{name} pi {sets:?}"));
        }
    }
    for c in data["sum_rule"].as_array().unwrap() {
        let stimulus = series(&c["stimulus"]);
        let sources = runs(&c["responses"]);
        let refs: Vec<&Vec<u32>> = sources.iter().collect();
        let lattice = info::pid(&stimulus, &refs).unwrap();
        let total: f64 = lattice.nodes.iter().map(|n| n.pi).sum();
        near(total, lattice.top().imin, "sum of the partial information");
        let all: Vec<&Vec<u32>> = sources.iter().collect();
        let joint = info::black_box(&all, None, None).unwrap();
        let mi = info::mutual_information(&stimulus, &joint.runs[0]).unwrap();
        near(lattice.top().imin, mi, "I_min of the top is I(S; all)");
        for n in &lattice.nodes {
            assert!(n.pi <= n.imin + 1e-12);
        }
    }
}

#[test]
fn pid_refuses_bad_input() {
    let x = vec![0u32, 1, 1, 0];
    let none: [&Vec<u32>; 0] = [];
    assert!(matches!(
        info::pid(&x, &none),
        Err(InfoError::TooFewVariables { .. })
    ));
    let five = [&x, &x, &x, &x, &x];
    assert!(matches!(
        info::pid(&x, &five),
        Err(InfoError::InvalidParameter { .. })
    ));
    let short = vec![0u32, 1];
    assert!(info::pid(&x, &[&short]).is_err());
    assert!(info::pid(&short, &[&x]).is_err());
}

fn ensemble<'a>(runs: &'a [Vec<u32>], base: u64) -> Ensemble<'a, u32> {
    Ensemble::with_alphabet(runs.iter().map(Vec::as_slice).collect(), base).unwrap()
}

#[test]
fn black_box_matches_inform() {
    let data = load("black_box.json");
    let cases = data["black_box"].as_array().unwrap();
    assert_eq!(cases.len(), 44);
    for c in cases {
        let vs = vars(&c["series"]);
        let bases: Vec<u64> = series(&c["bases"]).iter().map(|&b| b as u64).collect();
        let ens: Vec<Ensemble<'_, u32>> = vs
            .iter()
            .zip(&bases)
            .map(|(r, &b)| ensemble(r, b))
            .collect();
        let refs: Vec<&Ensemble<'_, u32>> = ens.iter().collect();
        let opt = |v: &Value| (!v.is_null()).then(|| usizes(v));
        let (r, s) = (opt(&c["history"]), opt(&c["future"]));
        let got = info::black_box(&refs, r.as_deref(), s.as_deref()).unwrap();
        let want: Vec<Vec<u64>> = runs(&c["want"])
            .into_iter()
            .map(|r| r.into_iter().map(u64::from).collect())
            .collect();
        assert_eq!(got.runs, want, "{vs:?} bases {bases:?} r {r:?} s {s:?}");
        let (r, s) = (
            r.unwrap_or(vec![1; vs.len()]),
            s.unwrap_or(vec![0; vs.len()]),
        );
        let alphabet: u64 = (0..vs.len())
            .map(|i| bases[i].pow((r[i] + s[i]) as u32))
            .product();
        assert_eq!(got.alphabet, alphabet);
    }
}

#[test]
fn black_box_parts_and_partitions_match_inform() {
    let data = load("black_box.json");
    for c in data["black_box_parts"].as_array().unwrap() {
        let x = runs(&c["series"]);
        let refs: Vec<&Vec<u32>> = x.iter().collect();
        let parts = usizes(&c["parts"]);
        let got = info::black_box_parts(&refs, &parts).unwrap();
        let want = runs(&c["want"]);
        let bases = series(&c["bases"]);
        assert_eq!(got.len(), want.len());
        for (i, b) in got.iter().enumerate() {
            let w: Vec<u64> = want[i].iter().map(|&v| u64::from(v)).collect();
            assert_eq!(b.runs, [w], "{x:?} parts {parts:?}: part {i}");
            assert_eq!(b.alphabet, u64::from(bases[i]));
        }
    }
    for c in data["black_box_parts_invalid"].as_array().unwrap() {
        let x = runs(&c["series"]);
        let refs: Vec<&Vec<u32>> = x.iter().collect();
        assert!(info::black_box_parts(&refs, &usizes(&c["parts"])).is_err());
    }
    for (n, p) in data["partitions"].as_object().unwrap() {
        let n: usize = n.parse().unwrap();
        let all: Vec<Vec<usize>> = info::partitions(n).collect();
        assert_eq!(all[0], vec![0; n], "the coarsest comes first");
        let want: Vec<Vec<usize>> = p["parts"].as_array().unwrap().iter().map(usizes).collect();
        assert_eq!(&all[1..], &want[..], "{n} variables");
        let sizes: Vec<usize> = all[1..].iter().map(|p| info::part_count(p)).collect();
        assert_eq!(sizes, usizes(&p["sizes"]));
    }
    assert_eq!(info::partitions(1).collect::<Vec<_>>(), [[0]]);
    for (i, bell) in data["bell_numbers"].as_array().unwrap().iter().enumerate() {
        assert_eq!(
            info::partitions(i + 1).count() as u64,
            bell.as_u64().unwrap()
        );
    }
}

#[test]
fn black_box_refuses_what_inform_refuses() {
    let x = vec![0u32, 1, 1, 0, 1, 0];
    let none: [&Vec<u32>; 0] = [];
    assert!(matches!(
        info::black_box(&none, None, None),
        Err(InfoError::TooFewVariables { .. })
    ));
    assert!(info::black_box(&[&x], Some(&[0]), None).is_err());
    assert!(info::black_box(&[&x], Some(&[0]), Some(&[0])).is_err());
    assert!(matches!(
        info::black_box(&[&x], Some(&[4]), Some(&[3])),
        Err(InfoError::WindowTooLong { window: 7, .. })
    ));
    assert!(info::black_box(&[&x], Some(&[1, 1]), None).is_err());
    let short = vec![0u32, 1];
    assert!(info::black_box(&[&x, &short], None, None).is_err());
    // Inform stops at 2^30 states; the limit here is 2^64.
    let long: Vec<u32> = (0..70).map(|t| (t % 2) as u32).collect();
    assert!(info::black_box(&[&long], Some(&[31]), None).is_ok());
    assert!(matches!(
        info::black_box(&[&long], Some(&[65]), None),
        Err(InfoError::StateSpaceTooLarge)
    ));
}

#[test]
fn transition_matrices_match_inform() {
    let data = load("tpm.json");
    for c in data["cases"].as_array().unwrap() {
        let x = runs(&c["runs"]);
        let got = info::transition_matrix(&x).unwrap();
        let want: Vec<Vec<f64>> = c["want"].as_array().unwrap().iter().map(floats).collect();
        assert_eq!(got.len(), want.len());
        for (i, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g.len(), w.len());
            for (j, (a, b)) in g.iter().zip(w).enumerate() {
                near(*a, *b, &format!("tpm of {x:?} [{i}][{j}]"));
            }
        }
        let zero_rows = usizes(&c["zero_rows"]);
        for (i, row) in got.iter().enumerate() {
            assert_eq!(row.iter().all(|&p| p == 0.0), zero_rows.contains(&i));
        }
        assert_eq!(
            info::effective_information(&got, None).is_ok(),
            zero_rows.is_empty()
        );
    }
    assert!(matches!(
        info::transition_matrix(&[0u8]),
        Err(InfoError::WindowTooLong { window: 2, .. })
    ));
    assert!(info::transition_matrix(&[] as &[u8]).is_err());
    // A declared alphabet sizes the matrix.
    let e = Ensemble::with_alphabet(vec![&[0u8, 1, 0][..]], 3).unwrap();
    assert_eq!(info::transition_matrix(&e).unwrap().len(), 3);
}

#[test]
fn effective_information_matches_inform() {
    let data = load("effective_info.json");
    let cases = data["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 10);
    for c in cases {
        let tpm: Vec<Vec<f64>> = c["tpm"].as_array().unwrap().iter().map(floats).collect();
        let p = (!c["intervention"].is_null()).then(|| floats(&c["intervention"]));
        near(
            info::effective_information(&tpm, p.as_deref()).unwrap(),
            c["want"].as_f64().unwrap(),
            &format!("EI of {tpm:?} under {p:?}"),
        );
    }
    for c in data["invalid"].as_array().unwrap() {
        let tpm: Vec<Vec<f64>> = c["tpm"].as_array().unwrap().iter().map(floats).collect();
        let p = (!c["intervention"].is_null()).then(|| floats(&c["intervention"]));
        let what = if c["error"] == "tpm" {
            "TPM row"
        } else {
            "intervention"
        };
        match info::effective_information(&tpm, p.as_deref()) {
            Err(InfoError::InvalidDistribution { what: w, .. }) => assert_eq!(w, what),
            other => panic!("{tpm:?} {p:?}: {other:?}"),
        }
    }
    let empty: [Vec<f64>; 0] = [];
    assert!(info::effective_information(&empty, None).is_err());
    assert!(matches!(
        info::effective_information(&[vec![1.0, 0.0]], None),
        Err(InfoError::MismatchedLengths { .. })
    ));
    let id = [[1.0, 0.0], [0.0, 1.0]];
    assert!(info::effective_information(&id, Some(&[1.0])).is_err());
    assert!(info::effective_information(&id, Some(&[f64::NAN, 1.0])).is_err());
}

#[test]
fn integration_evidence_is_limited_to_twelve_variables() {
    let x = vec![0u32, 1];
    let many = vec![&x; info::INTEGRATION_MAX_VARIABLES + 1];
    assert!(matches!(
        info::integration_evidence(&many),
        Err(InfoError::InvalidParameter { .. })
    ));
    // the evidence for one partitioning has no such limit
    assert!(info::integration_evidence_part(&many, None).is_ok());
}
