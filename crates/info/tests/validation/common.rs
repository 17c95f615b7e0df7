//! Common helpers: locating the reference vectors, tolerant comparison.

use std::path::PathBuf;

/// The repository's `tests/vectors` (see its README): `../../tests/vectors` from `crates/info`.
pub fn vectors_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/vectors")
}

pub fn load_json(name: &str) -> serde_json::Value {
    let p = vectors_dir().join(name);
    let text =
        std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("reading {}: {e}", p.display()));
    serde_json::from_str(&text).expect("valid JSON")
}

/// 1e-9 relative or 1e-12 absolute, whichever is larger.
pub fn close(got: f64, want: f64) -> bool {
    (got - want).abs() <= (1e-9 * want.abs()).max(1e-12)
}

#[track_caller]
pub fn assert_close(got: f64, want: f64, what: &str) {
    assert!(
        close(got, want),
        "{what}: got {got:.15}, want {want:.15} (diff {:e})",
        got - want
    );
}

pub fn series_u8(v: &serde_json::Value) -> Vec<u8> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_u64().expect("int") as u8)
        .collect()
}

/// `x_1e5.u8` and `y[t] = min(x[t], x[t−1])`, `y[0] = x[0]`.
pub fn series_1e5() -> (Vec<u8>, Vec<u8>) {
    let x = std::fs::read(vectors_dir().join("x_1e5.u8")).expect("x_1e5.u8");
    let mut y = x.clone();
    for t in 1..x.len() {
        y[t] = x[t].min(x[t - 1]);
    }
    (x, y)
}
