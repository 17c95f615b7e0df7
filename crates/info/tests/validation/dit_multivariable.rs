//! Cross-checks against dit (`tests/vectors/multivariable_dit.json`, made by
//! `tests/vectors/regenerate_multivariable.py`): Williams–Beer PID, total correlation,
//! conditional mutual information of groups, effective information as a mutual information,
//! separable information from window MIs.

use entrobot_info as info;
use serde_json::Value;

use crate::common::load_json;

#[track_caller]
fn near(got: f64, want: &Value, what: &str) {
    let want = want.as_f64().expect("number");
    assert!((got - want).abs() <= 1e-9, "{what}: got {got}, dit {want}");
}

fn series(v: &Value) -> Vec<u32> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as u32)
        .collect()
}

fn many(v: &Value) -> Vec<Vec<u32>> {
    v.as_array().unwrap().iter().map(series).collect()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn pid_matches_dit_williams_beer() {
    let data = load_json("multivariable_dit.json");
    for c in data["pid"].as_array().unwrap() {
        let stimulus = series(&c["stimulus"]);
        let sources = many(&c["sources"]);
        let refs: Vec<&Vec<u32>> = sources.iter().collect();
        let lattice = info::pid(&stimulus, &refs).unwrap();
        let nodes = c["nodes"].as_array().unwrap();
        assert_eq!(nodes.len(), lattice.nodes.len());
        for n in nodes {
            let sets: Vec<Vec<usize>> = n["sources"]
                .as_array()
                .unwrap()
                .iter()
                .map(|s| series(s).into_iter().map(|i| i as usize).collect())
                .collect();
            let refs: Vec<&[usize]> = sets.iter().map(Vec::as_slice).collect();
            let node = lattice.node(&refs).expect("dit's node is in the lattice");
            near(node.imin, &n["imin"], &format!("I_min {sets:?}"));
            near(node.pi, &n["pi"], &format!("pi {sets:?}"));
        }
    }
}

#[test]
fn integration_flow_effective_and_separable_match_dit() {
    let data = load_json("multivariable_dit.json");
    for c in data["integration"].as_array().unwrap() {
        let v = many(&c["variables"]);
        let refs: Vec<&Vec<u32>> = v.iter().collect();
        near(
            info::integration(&refs).unwrap(),
            &c["integration"],
            "total correlation",
        );
    }
    for c in data["flow"].as_array().unwrap() {
        let (a, b, s) = (
            many(&c["source"]),
            many(&c["target"]),
            many(&c["background"]),
        );
        let r = |v: &[Vec<u32>]| -> Vec<Vec<u32>> { v.to_vec() };
        let (a, b, s) = (r(&a), r(&b), r(&s));
        let (ra, rb, rs): (Vec<_>, Vec<_>, Vec<_>) =
            (a.iter().collect(), b.iter().collect(), s.iter().collect());
        near(
            info::information_flow(&ra, &rb, &rs).unwrap(),
            &c["flow"],
            "flow",
        );
    }
    for c in data["effective_info"].as_array().unwrap() {
        let tpm: Vec<Vec<f64>> = c["tpm"].as_array().unwrap().iter().map(floats).collect();
        let p = (!c["intervention"].is_null()).then(|| floats(&c["intervention"]));
        near(
            info::effective_information(&tpm, p.as_deref()).unwrap(),
            &c["effective_info"],
            "effective information",
        );
    }
    for c in data["separable"].as_array().unwrap() {
        let sources = many(&c["sources"]);
        let target = series(&c["target"]);
        let refs: Vec<&Vec<u32>> = sources.iter().collect();
        let k = c["k"].as_u64().unwrap() as usize;
        near(
            info::separable_information(&refs, &target, k).unwrap(),
            &c["separable_info"],
            "separable information",
        );
    }
}
