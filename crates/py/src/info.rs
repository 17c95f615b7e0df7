//! Backs `entrobot.info`: the measures of `entrobot-info` on 2-D numpy arrays of symbols (one
//! run per row, an ensemble).

use entrobot_info::{self as info, Ensemble, Estimator, Symbol};
use entrobot_lab::analysis::{estimator_name, parse_estimator};
use numpy::{PyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::errors::value_error;

/// A 2-D C-contiguous array of symbols (one run per row), of one of three widths.
enum Data<'py> {
    U8(PyReadonlyArray2<'py, u8>),
    U32(PyReadonlyArray2<'py, u32>),
    U64(PyReadonlyArray2<'py, u64>),
}

fn data<'py>(a: &Bound<'py, PyAny>, what: &str) -> PyResult<Data<'py>> {
    if let Ok(x) = a.extract::<PyReadonlyArray2<'py, u8>>() {
        return Ok(Data::U8(x));
    }
    if let Ok(x) = a.extract::<PyReadonlyArray2<'py, u32>>() {
        return Ok(Data::U32(x));
    }
    if let Ok(x) = a.extract::<PyReadonlyArray2<'py, u64>>() {
        return Ok(Data::U64(x));
    }
    Err(PyTypeError::new_err(format!(
        "{what}: expected a 2-D uint8, uint32 or uint64 numpy array"
    )))
}

fn rows<'a, S: Symbol + numpy::Element>(a: &'a PyReadonlyArray2<'_, S>) -> PyResult<Vec<&'a [S]>> {
    let shape = a.shape();
    let (r, c) = (shape[0], shape[1]);
    let s = a
        .as_slice()
        .map_err(|_| PyValueError::new_err("the series must be a contiguous array"))?;
    if c == 0 {
        return Ok(vec![&s[..0]; r.max(1)]);
    }
    Ok(s.chunks(c).collect())
}

macro_rules! with_one {
    ($d:expr, |$e:ident| $body:expr) => {
        match &$d {
            Data::U8(a) => {
                let $e = Ensemble::new(rows(a)?);
                $body
            }
            Data::U32(a) => {
                let $e = Ensemble::new(rows(a)?);
                $body
            }
            Data::U64(a) => {
                let $e = Ensemble::new(rows(a)?);
                $body
            }
        }
    };
}

macro_rules! with_two {
    ($d1:expr, $d2:expr, |$e1:ident, $e2:ident| $body:expr) => {
        match (&$d1, &$d2) {
            (Data::U8(a), Data::U8(b)) => {
                let ($e1, $e2) = (Ensemble::new(rows(a)?), Ensemble::new(rows(b)?));
                $body
            }
            (Data::U32(a), Data::U32(b)) => {
                let ($e1, $e2) = (Ensemble::new(rows(a)?), Ensemble::new(rows(b)?));
                $body
            }
            (Data::U64(a), Data::U64(b)) => {
                let ($e1, $e2) = (Ensemble::new(rows(a)?), Ensemble::new(rows(b)?));
                $body
            }
            _ => Err(PyTypeError::new_err(
                "the two series must have the same dtype",
            )),
        }
    };
}

fn estimator(name: &str) -> PyResult<Estimator> {
    parse_estimator(name).ok_or_else(|| {
        let names: Vec<&str> = Estimator::ALL.iter().map(|&e| estimator_name(e)).collect();
        PyValueError::new_err(format!(
            "unknown estimator {name:?}: one of {}",
            names.join(", ")
        ))
    })
}

/// The names of the entropy estimators.
#[pyfunction]
fn estimators() -> Vec<&'static str> {
    Estimator::ALL.iter().map(|&e| estimator_name(e)).collect()
}

#[pyfunction]
fn entropy(x: &Bound<'_, PyAny>, estimator_name: &str) -> PyResult<f64> {
    let e = estimator(estimator_name)?;
    let d = data(x, "series")?;
    with_one!(d, |r| info::entropy_with(&r, e).map_err(value_error))
}

#[pyfunction]
fn block_entropy(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::block_entropy(&r, k).map_err(value_error))
}

#[pyfunction]
fn block_entropies(x: &Bound<'_, PyAny>, k: usize) -> PyResult<Vec<f64>> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::block_entropies(&r, k).map_err(value_error))
}

#[pyfunction]
fn block_entropy_rate(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::block_entropy_rate(&r, k).map_err(value_error))
}

#[pyfunction]
fn entropy_rate(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::entropy_rate(&r, k).map_err(value_error))
}

#[pyfunction]
fn active_info(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::active_information(&r, k).map_err(value_error))
}

#[pyfunction]
fn local_active_info<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    k: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let d = data(x, "series")?;
    let v = with_one!(d, |r| info::local_active_information(&r, k)
        .map_err(value_error))?;
    Ok(PyArray1::from_vec(py, v))
}

#[pyfunction]
fn excess_entropy(x: &Bound<'_, PyAny>, k: usize) -> PyResult<f64> {
    let d = data(x, "series")?;
    with_one!(d, |r| info::excess_entropy(&r, k).map_err(value_error))
}

#[pyfunction]
fn mutual_info(x: &Bound<'_, PyAny>, y: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (a, b) = (data(x, "xs")?, data(y, "ys")?);
    with_two!(a, b, |p, q| info::mutual_information(&p, &q)
        .map_err(value_error))
}

#[pyfunction]
fn local_mutual_info<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (a, b) = (data(x, "xs")?, data(y, "ys")?);
    let v = with_two!(a, b, |p, q| info::local_mutual_information(&p, &q)
        .map_err(value_error))?;
    Ok(PyArray1::from_vec(py, v))
}

/// `H(x | y)`.
#[pyfunction]
fn conditional_entropy(x: &Bound<'_, PyAny>, y: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (a, b) = (data(x, "xs")?, data(y, "ys")?);
    with_two!(a, b, |p, q| info::conditional_entropy(&p, &q)
        .map_err(value_error))
}

#[pyfunction]
fn transfer_entropy(
    source: &Bound<'_, PyAny>,
    target: &Bound<'_, PyAny>,
    k: usize,
) -> PyResult<f64> {
    let (a, b) = (data(source, "source")?, data(target, "target")?);
    with_two!(a, b, |p, q| info::transfer_entropy(&p, &q, k)
        .map_err(value_error))
}

#[pyfunction]
fn local_transfer_entropy<'py>(
    py: Python<'py>,
    source: &Bound<'py, PyAny>,
    target: &Bound<'py, PyAny>,
    k: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (a, b) = (data(source, "source")?, data(target, "target")?);
    let v = with_two!(a, b, |p, q| info::local_transfer_entropy(&p, &q, k)
        .map_err(value_error))?;
    Ok(PyArray1::from_vec(py, v))
}

macro_rules! with_three {
    ($d1:expr, $d2:expr, $d3:expr, |$e1:ident, $e2:ident, $e3:ident| $body:expr) => {
        match (&$d1, &$d2, &$d3) {
            (Data::U8(a), Data::U8(b), Data::U8(c)) => {
                let ($e1, $e2, $e3) = (
                    Ensemble::new(rows(a)?),
                    Ensemble::new(rows(b)?),
                    Ensemble::new(rows(c)?),
                );
                $body
            }
            (Data::U32(a), Data::U32(b), Data::U32(c)) => {
                let ($e1, $e2, $e3) = (
                    Ensemble::new(rows(a)?),
                    Ensemble::new(rows(b)?),
                    Ensemble::new(rows(c)?),
                );
                $body
            }
            (Data::U64(a), Data::U64(b), Data::U64(c)) => {
                let ($e1, $e2, $e3) = (
                    Ensemble::new(rows(a)?),
                    Ensemble::new(rows(b)?),
                    Ensemble::new(rows(c)?),
                );
                $body
            }
            _ => Err(PyTypeError::new_err(
                "the three series must have the same dtype",
            )),
        }
    };
}

/// `I(X; Y | Z)`.
#[pyfunction]
fn conditional_mutual_info(
    x: &Bound<'_, PyAny>,
    y: &Bound<'_, PyAny>,
    z: &Bound<'_, PyAny>,
) -> PyResult<f64> {
    let (a, b, c) = (data(x, "x")?, data(y, "y")?, data(z, "given")?);
    with_three!(a, b, c, |p, q, r| info::conditional_mutual_information(
        &p, &q, &r
    )
    .map_err(value_error))
}

/// `source → target | condition` with target history `k`.
#[pyfunction]
fn conditional_transfer_entropy(
    source: &Bound<'_, PyAny>,
    target: &Bound<'_, PyAny>,
    condition: &Bound<'_, PyAny>,
    k: usize,
) -> PyResult<f64> {
    let (a, b, c) = (
        data(source, "source")?,
        data(target, "target")?,
        data(condition, "given")?,
    );
    with_three!(a, b, c, |p, q, r| info::conditional_transfer_entropy(
        &p, &q, &r, k
    )
    .map_err(value_error))
}

/// Plug-in entropy in bits of a histogram (event counts).
#[pyfunction]
fn plugin_entropy_counts(counts: Vec<u64>) -> f64 {
    info::plugin_entropy(&counts)
}

// Relative entropy as Inform defines it (`inform_shannon_re`), until `entrobot-info` has its
// own: NaN for an empty histogram, histograms of different sizes, or an event of `p` that `q`
// never saw.
/// `D(p || q)` in bits of two histograms of the same events.
#[pyfunction]
fn relative_entropy_counts(p: Vec<u64>, q: Vec<u64>) -> f64 {
    let (np, nq) = (p.iter().sum::<u64>(), q.iter().sum::<u64>());
    if np == 0 || nq == 0 || p.len() != q.len() {
        return f64::NAN;
    }
    let mut re = 0.0;
    for (&a, &b) in p.iter().zip(&q) {
        if a != 0 && b == 0 {
            return f64::NAN;
        }
        if a != 0 {
            let (u, v) = (a as f64 / np as f64, b as f64 / nq as f64);
            re += u * (u / v).log2();
        }
    }
    re
}

/// The histograms of the states `0..b` of two series.
fn state_histograms(
    x: &Bound<'_, PyAny>,
    y: &Bound<'_, PyAny>,
    b: usize,
) -> PyResult<[Vec<u64>; 2]> {
    let (a, c) = (data(x, "xs")?, data(y, "ys")?);
    let mut h = with_two!(a, c, |p, q| Ok::<_, PyErr>([
        info::histogram(&p).map_err(value_error)?,
        info::histogram(&q).map_err(value_error)?,
    ]))?;
    for v in &mut h {
        v.resize(b.max(v.len()), 0);
        v.truncate(b);
    }
    Ok(h)
}

/// `D(p_x || p_y)` in bits of the state distributions of two series, states `0..b`.
#[pyfunction]
fn relative_entropy(x: &Bound<'_, PyAny>, y: &Bound<'_, PyAny>, b: usize) -> PyResult<f64> {
    let [p, q] = state_histograms(x, y, b)?;
    Ok(relative_entropy_counts(p, q))
}

/// `log2 p_x(s) / p_y(s)` for each state `s` of `0..b` (Inform's local relative entropy: ±∞
/// or NaN where a count is zero).
#[pyfunction]
fn local_relative_entropy(
    x: &Bound<'_, PyAny>,
    y: &Bound<'_, PyAny>,
    b: usize,
) -> PyResult<Vec<f64>> {
    let [p, q] = state_histograms(x, y, b)?;
    // Both series have the same length, so the ratio of counts is the ratio of probabilities.
    Ok(p.iter()
        .zip(&q)
        .map(|(&u, &v)| (u as f64 / v as f64).log2())
        .collect())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(estimators, m)?)?;
    m.add_function(wrap_pyfunction!(entropy, m)?)?;
    m.add_function(wrap_pyfunction!(block_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(block_entropies, m)?)?;
    m.add_function(wrap_pyfunction!(block_entropy_rate, m)?)?;
    m.add_function(wrap_pyfunction!(entropy_rate, m)?)?;
    m.add_function(wrap_pyfunction!(active_info, m)?)?;
    m.add_function(wrap_pyfunction!(local_active_info, m)?)?;
    m.add_function(wrap_pyfunction!(excess_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(mutual_info, m)?)?;
    m.add_function(wrap_pyfunction!(local_mutual_info, m)?)?;
    m.add_function(wrap_pyfunction!(conditional_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(transfer_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(local_transfer_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(conditional_mutual_info, m)?)?;
    m.add_function(wrap_pyfunction!(conditional_transfer_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(plugin_entropy_counts, m)?)?;
    m.add_function(wrap_pyfunction!(relative_entropy_counts, m)?)?;
    m.add_function(wrap_pyfunction!(relative_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(local_relative_entropy, m)?)?;
    Ok(())
}
