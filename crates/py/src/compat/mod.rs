//! Backs `entrobot.compat.pyinform`: the data path of the PyInform layer, on PyInform's own
//! `int32` arrays (no conversion in Python).
//!
//! - [`pi_narrow`]: one pass giving the smallest and largest state and the symbols as `uint8`
//!   (or `uint32`), the arrays the measures of `entrobot-info` and the functions below read.
//! - `pi_local_*`, [`pi_conditional_entropy`], [`pi_transfer_entropy`],
//!   [`pi_relative_entropy`]: Inform 1.0.1's formulas, operation for operation (so the same
//!   bits, including the sign of zero: Inform's local block entropy `−log2(s/N)` of a certain
//!   window is `−0.0`), as numpy arrays built here. Every local value of these measures is a
//!   function of the window's joint state, so each distinct joint state is evaluated once and
//!   the windows gather their value ([`kernel`]).
//!
//! The callers (the Python modules) have made Inform's checks first: every state is in `0..b`.
//! The `pi_*` functions take `uint8`, `uint32` or `int32` arrays, all of one dtype.

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

mod kernel;

use entrobot_info::JointCounts;
use kernel::{
    Digit, Layout, Pass, Sink, Sym, byte_counts, byte_pair_counts, dense_pass, guarded_counts,
    guarded_counts_by_pairs, local_values, narrow, range,
};

/// `int32` symbols: `(min, max, symbols)`, the symbols (flat, in order) as `uint8` when every
/// state is in `0..=255`, else `uint32`; `None` when a state is negative. An empty array gives
/// `(0, 0, empty uint8)`.
#[pyfunction]
fn pi_narrow<'py>(
    py: Python<'py>,
    a: PyReadonlyArrayDyn<'py, i32>,
) -> PyResult<(i64, i64, Option<Bound<'py, PyAny>>)> {
    let s = a
        .as_slice()
        .map_err(|_| PyValueError::new_err("the series must be a contiguous array"))?;
    let (out, lo, hi) = narrow(s);
    if s.is_empty() {
        return Ok((0, 0, Some(PyArray1::from_vec(py, out).into_any())));
    }
    if lo < 0 {
        return Ok((lo.into(), hi.into(), None));
    }
    if hi > 255 {
        let wide: Vec<u32> = s.iter().map(|&v| v as u32).collect();
        return Ok((
            lo.into(),
            hi.into(),
            Some(PyArray1::from_vec(py, wide).into_any()),
        ));
    }
    Ok((
        lo.into(),
        hi.into(),
        Some(PyArray1::from_vec(py, out).into_any()),
    ))
}

/// `(min, max)` of an `int32` array in one pass, without a copy (`(0, 0)` when empty): the
/// Inform checks of the `pi_*` functions, which read PyInform's `int32` arrays as they are.
#[pyfunction]
fn pi_range(a: PyReadonlyArrayDyn<'_, i32>) -> PyResult<(i64, i64)> {
    let s = a
        .as_slice()
        .map_err(|_| PyValueError::new_err("the series must be a contiguous array"))?;
    if s.is_empty() {
        return Ok((0, 0));
    }
    let (lo, hi) = range(s);
    Ok((lo.into(), hi.into()))
}

/// The local values of every window, as a numpy array.
fn locals<'py>(
    py: Python<'py>,
    arrays: &[Bound<'py, PyAny>],
    l: &Layout<'_>,
    f: impl Fn(&[f64], f64) -> f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    local_array(py, arrays, l, false, f)?.ok_or_else(unguarded)
}

/// The local values of every window written into a numpy array in place (numpy's
/// allocator: the pages come cheaper than a vector's); `None` when a guess of the base
/// fails (see [`values`]).
fn local_array<'py>(
    py: Python<'py>,
    arrays: &[Bound<'py, PyAny>],
    l: &Layout<'_>,
    guess: bool,
    f: impl Fn(&[f64], f64) -> f64,
) -> PyResult<Option<Bound<'py, PyArray1<f64>>>> {
    let out = PyArray1::zeros(py, windows(l), false);
    let done = values(
        arrays,
        l,
        Sink::Each(out.readwrite().as_slice_mut()?),
        guess,
        f,
    )?;
    Ok(done.then_some(out))
}

/// The number of windows of `l`.
fn windows(l: &Layout<'_>) -> usize {
    l.n * (l.m + 1).saturating_sub(l.span)
}

/// The local values as a numpy array, or (`local = false`) their mean as a float; `None`
/// when a guess of the base fails (see [`values`]).
fn local_or_mean<'py>(
    py: Python<'py>,
    arrays: &[Bound<'py, PyAny>],
    l: &Layout<'_>,
    local: bool,
    guess: bool,
    f: impl Fn(&[f64], f64) -> f64,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    if local {
        return Ok(local_array(py, arrays, l, guess, f)?.map(Bound::into_any));
    }
    let mut mean = 0.0;
    let done = values(arrays, l, Sink::Mean(&mut mean), guess, f)?;
    done.then(|| mean.into_pyobject(py).map(|m| m.into_any()))
        .transpose()
        .map_err(Into::into)
}

/// An unguarded [`local_values`] gives values (this is never called).
fn unguarded() -> PyErr {
    PyValueError::new_err("no local values without a guessed base")
}

/// Symbols of each variable from which [`values`] guesses the base.
const GUESS_PREFIX: usize = 1 << 16;

/// PyInform's base guessed from the first [`GUESS_PREFIX`] symbols of every variable: one
/// more than the largest, at least 2; `None` for a negative state.
fn guess_base<S: Sym>(s: &[&[S]]) -> Option<u64> {
    let top = s
        .iter()
        .map(|v| {
            v[..v.len().min(GUESS_PREFIX)]
                .iter()
                .fold(0u32, |m, &x| m.max(x.code()))
        })
        .max()
        .unwrap_or(0);
    (top <= i32::MAX as u32).then(|| (u64::from(top) + 1).max(2))
}

/// [`local_values`] over PyInform's `int32` arrays (flat, `n · m` symbols each, every state
/// in `0..b`: the caller has checked) into `sink`.
///
/// With `guess`, unchecked arrays and no `l.b`: the base is guessed as PyInform's from the
/// first [`GUESS_PREFIX`] symbols of every variable and checked against all of them while the
/// windows are counted (`local_values`' `guard`); `false` when the guess fails (a larger or a
/// negative state later on), and the caller checks and calls again with the base.
fn values<'py>(
    arrays: &[Bound<'py, PyAny>],
    l: &Layout<'_>,
    sink: Sink<'_>,
    guess: bool,
    f: impl Fn(&[f64], f64) -> f64,
) -> PyResult<bool> {
    with_slices!(arrays, Some(l.n * l.m), |s| {
        if !guess {
            return local_values(&s, l, sink, false, &f);
        }
        let Some(b) = guess_base(&s) else {
            return Ok(false); // a negative state: the caller's checks say so
        };
        let guessed = Layout {
            b,
            n: l.n,
            m: l.m,
            span: l.span,
            digits: l.digits,
            groups: l.groups,
        };
        local_values(&s, &guessed, sink, true, &f)
    })
}

/// Arrays of one dtype, borrowed from Python.
enum Held<'py> {
    U8(Vec<PyReadonlyArrayDyn<'py, u8>>),
    U32(Vec<PyReadonlyArrayDyn<'py, u32>>),
    I32(Vec<PyReadonlyArrayDyn<'py, i32>>),
}

fn held<'py>(arrays: &[Bound<'py, PyAny>]) -> PyResult<Held<'py>> {
    if let Ok(v) = arrays.iter().map(|a| a.extract()).collect() {
        return Ok(Held::U8(v));
    }
    if let Ok(v) = arrays.iter().map(|a| a.extract()).collect() {
        return Ok(Held::U32(v));
    }
    if let Ok(v) = arrays.iter().map(|a| a.extract()).collect() {
        return Ok(Held::I32(v));
    }
    Err(PyTypeError::new_err(
        "expected numpy arrays of one dtype: uint8, uint32 or int32",
    ))
}

/// The arrays as flat slices, each of `need` symbols if given.
fn slices<'a, T: numpy::Element>(
    held: &'a [PyReadonlyArrayDyn<'_, T>],
    need: Option<usize>,
) -> PyResult<Vec<&'a [T]>> {
    held.iter()
        .map(|a| {
            let x = a
                .as_slice()
                .map_err(|_| PyValueError::new_err("the series must be a contiguous array"))?;
            match need {
                Some(n) if x.len() != n => Err(PyValueError::new_err(format!(
                    "a series has {} symbols, expected {n}",
                    x.len()
                ))),
                _ => Ok(x),
            }
        })
        .collect()
}

/// Runs `$body` with `$s` the arrays as slices of their own symbol type.
macro_rules! with_slices {
    ($arrays:expr, $need:expr, |$s:ident| $body:expr) => {
        match held($arrays)? {
            Held::U8(h) => {
                let $s = slices(&h, $need)?;
                $body
            }
            Held::U32(h) => {
                let $s = slices(&h, $need)?;
                $body
            }
            Held::I32(h) => {
                let $s = slices(&h, $need)?;
                $body
            }
        }
    };
}
use with_slices;

/// `k` consecutive digits of variable `var` from `offset`.
fn run_of(var: usize, offset: usize, k: usize) -> impl Iterator<Item = Digit> {
    (offset..offset + k).map(move |o| Digit { var, offset: o })
}

/// Inform's `inform_local_block_entropy`: `−log2(s/N)`.
#[pyfunction]
fn pi_local_block_entropy<'py>(
    py: Python<'py>,
    x: Bound<'py, PyAny>,
    n: usize,
    m: usize,
    b: u64,
    k: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let digits: Vec<Digit> = run_of(0, 0, k).collect();
    let l = Layout {
        n,
        m,
        span: k,
        b,
        digits: &digits,
        groups: &[],
    };
    locals(py, &[x], &l, |c, big_n| -(c[0] / big_n).log2())
}

/// Inform's `inform_local_active_info`: `log2((r·N)/(s·t))`, `r` the count of the window,
/// `s` of its history, `t` of its next state.
#[pyfunction]
fn pi_local_active_info<'py>(
    py: Python<'py>,
    x: Bound<'py, PyAny>,
    n: usize,
    m: usize,
    b: u64,
    k: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let digits: Vec<Digit> = run_of(0, 0, k + 1).collect();
    let history: Vec<usize> = (0..k).collect();
    let groups: [&[usize]; 2] = [&history, &[k]];
    let l = Layout {
        n,
        m,
        span: k + 1,
        b,
        digits: &digits,
        groups: &groups,
    };
    locals(py, &[x], &l, |c, big_n| {
        ((c[0] * big_n) / (c[1] * c[2])).log2()
    })
}

/// Inform's `inform_local_entropy_rate`: `log2(h/s)`, `h` the count of the history, `s` of the
/// window.
#[pyfunction]
fn pi_local_entropy_rate<'py>(
    py: Python<'py>,
    x: Bound<'py, PyAny>,
    n: usize,
    m: usize,
    b: u64,
    k: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let digits: Vec<Digit> = run_of(0, 0, k + 1).collect();
    let history: Vec<usize> = (0..k).collect();
    let groups: [&[usize]; 1] = [&history];
    let l = Layout {
        n,
        m,
        span: k + 1,
        b,
        digits: &digits,
        groups: &groups,
    };
    locals(py, &[x], &l, |c, _| (c[1] / c[0]).log2())
}

/// The global entropy rate (`entrobot.entropy_rate` of the series as `n` runs of `m`, the
/// same bits) straight from PyInform's `int32` array (flat, `n · m` symbols; `m > k ≥ 1`): one
/// pass that counts the windows of `k + 1` symbols with PyInform's base guessed and checked
/// on the way, no copy. `None` when the guess fails (a larger or a negative state later on)
/// or the table would not be dense: the caller then narrows, checks and calls the measure.
///
/// The value is `entrobot-info`'s: `H(window) − H(history)` from the same counts in the same
/// (code) order, whatever the table, and the base (every base above the largest state
/// orders the joint states alike).
#[pyfunction]
fn pi_entropy_rate(
    x: PyReadonlyArrayDyn<'_, i32>,
    n: usize,
    m: usize,
    k: usize,
) -> PyResult<Option<f64>> {
    if k == 0 || m <= k || n == 0 {
        return Err(PyValueError::new_err(
            "the series must have runs longer than k ≥ 1",
        ));
    }
    let s = slices(std::slice::from_ref(&x), Some(n * m))?;
    let Some(b) = guess_base(&s) else {
        return Ok(None);
    };
    let digits: Vec<Digit> = run_of(0, 0, k + 1).collect();
    let l = Layout {
        n,
        m,
        span: k + 1,
        b,
        digits: &digits,
        groups: &[],
    };
    let Some(counts) = guarded_counts_by_pairs(s[0], &l).or_else(|| guarded_counts(&s, &l)) else {
        return Ok(None);
    };
    // The dense table has b^(k+1) entries, so b^k does not overflow.
    let history = b.pow(k as u32);
    let counts = counts.into_iter().map(u64::from).collect();
    let info_error = |e: entrobot_info::InfoError| PyValueError::new_err(e.to_string());
    let j = JointCounts::from_dense(vec![history, b], counts).map_err(info_error)?;
    let past = j.marginal(&[0]).map_err(info_error)?;
    // entrobot-info's clean-up of a difference of entropies: below 1e-13 in size is 0.
    let h = j.entropy() - past.entropy();
    Ok(Some(if h.abs() < 1e-13 { 0.0 } else { h }))
}

/// Inform's `inform_local_mutual_info` of two series: `log2((j·norm)/m)`, `norm = N·N/N`,
/// `m` the product of the marginal counts.
#[pyfunction]
fn pi_local_mutual_info<'py>(
    py: Python<'py>,
    x: Bound<'py, PyAny>,
    y: Bound<'py, PyAny>,
    size: usize,
    b: u64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let digits = [Digit { var: 0, offset: 0 }, Digit { var: 1, offset: 0 }];
    let groups: [&[usize]; 2] = [&[0], &[1]];
    let l = Layout {
        n: 1,
        m: size,
        span: 1,
        b,
        digits: &digits,
        groups: &groups,
    };
    locals(py, &[x, y], &l, |c, big_n| {
        let norm = ((1.0 * big_n) * big_n) / big_n;
        let m = (1.0 * c[1]) * c[2];
        ((c[0] * norm) / m).log2()
    })
}

/// Inform's `inform_local_conditional_entropy(xs, ys)` (`h(ys | xs)`): `log2(m/s)`, `m` the
/// count of `x`, `s` of `(x, y)`; with `local = False` their mean (a float).
///
/// `b = 0`: the arrays are unchecked; the base is guessed and checked as they are counted
/// (as [`pi_transfer_entropy`]'s), `None` when that fails: the caller then checks and calls
/// again with the base.
#[pyfunction]
fn pi_conditional_entropy<'py>(
    py: Python<'py>,
    x: Bound<'py, PyAny>,
    y: Bound<'py, PyAny>,
    size: usize,
    b: u64,
    local: bool,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let digits = [Digit { var: 0, offset: 0 }, Digit { var: 1, offset: 0 }];
    let groups: [&[usize]; 1] = [&[0]];
    let l = Layout {
        n: 1,
        m: size,
        span: 1,
        b,
        digits: &digits,
        groups: &groups,
    };
    local_or_mean(py, &[x, y], &l, local, b == 0, |c, _| (c[1] / c[0]).log2())
}

/// Inform's `inform_local_transfer_entropy` `source → target` with history `k` and any
/// number of background series (each `n × m`, taken one step back): `log2((s·v)/(t·u))`, `s`
/// the count of (history, next, source), `v` of the history (background and target), `t` of
/// (history, source), `u` of (history, next). With `local = False`, Inform's global value
/// `Σ s·log2((s·v)/(t·u)) / N` instead (a float).
///
/// `b = 0`: the arrays are unchecked; the base is guessed and checked as they are counted (one
/// pass over them instead of two), `None` when that fails (a state outside the guess, a
/// negative one, or a table too large to be dense): the caller then checks and calls again.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn pi_transfer_entropy<'py>(
    py: Python<'py>,
    source: Bound<'py, PyAny>,
    target: Bound<'py, PyAny>,
    background: Vec<Bound<'py, PyAny>>,
    n: usize,
    m: usize,
    b: u64,
    k: usize,
    local: bool,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    if k == 0 {
        return Err(PyValueError::new_err(
            "k = 0: the history must be at least 1",
        ));
    }
    let nb = background.len();
    // Digits: background at t + k − 1, the target's k past states, its next state, the source.
    let mut digits: Vec<Digit> = (0..nb)
        .map(|u| Digit {
            var: 2 + u,
            offset: k - 1,
        })
        .collect();
    digits.extend(run_of(1, 0, k + 1));
    digits.push(Digit {
        var: 0,
        offset: k - 1,
    });
    let history: Vec<usize> = (0..nb + k).collect();
    let source_g: Vec<usize> = history.iter().copied().chain([nb + k + 1]).collect();
    let predicate: Vec<usize> = (0..nb + k + 1).collect();
    let groups: [&[usize]; 3] = [&history, &source_g, &predicate];
    let l = Layout {
        n,
        m,
        span: k + 1,
        b,
        digits: &digits,
        groups: &groups,
    };
    let mut arrays = vec![source, target];
    arrays.extend(background);
    local_or_mean(py, &arrays, &l, local, b == 0, |c, _| {
        ((c[0] * c[1]) / (c[2] * c[3])).log2()
    })
}

/// Inform's relative entropy of the state distributions of two `int32` series (every state in
/// `0..b`, checked by the caller): `Σ u·log2(u/v)` over the states (NaN if `ys` never takes a
/// state `xs` takes), or with `local`, `log2(p/q)` of the counts of every state `0..b`.
#[pyfunction]
fn pi_relative_entropy<'py>(
    py: Python<'py>,
    x: Bound<'py, PyAny>,
    y: Bound<'py, PyAny>,
    b: u64,
    local: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let hist = |a: &Bound<'py, PyAny>| -> PyResult<(Vec<u32>, usize)> {
        let digits = [Digit { var: 0, offset: 0 }];
        let mut counts = vec![0u32; b as usize];
        let len = with_slices!(std::slice::from_ref(a), None, |s| {
            let l = Layout {
                n: 1,
                m: s[0].len(),
                span: 1,
                b,
                digits: &digits,
                groups: &[],
            };
            dense_pass(&s, &l, s[0].len(), Pass::Count(&mut counts));
            s[0].len()
        });
        Ok((counts, len))
    };
    let ((p, np), (q, nq)) = (hist(&x)?, hist(&y)?);
    let (p, q): (Vec<u64>, Vec<u64>) = (
        p.into_iter().map(u64::from).collect(),
        q.into_iter().map(u64::from).collect(),
    );
    relative_entropy_of(py, &p, &q, np, nq, local)
}

/// Inform's relative entropy (or its local values) from the counts of the states `0..b`.
fn relative_entropy_of<'py>(
    py: Python<'py>,
    p: &[u64],
    q: &[u64],
    np: usize,
    nq: usize,
    local: bool,
) -> PyResult<Bound<'py, PyAny>> {
    if local {
        let v: Vec<f64> = p
            .iter()
            .zip(q)
            .map(|(&p, &q)| (p as f64 / q as f64).log2())
            .collect();
        return Ok(PyArray1::from_vec(py, v).into_any());
    }
    let mut re = 0.0;
    if np == 0 || nq == 0 {
        re = f64::NAN;
    }
    for (&u, &v) in p.iter().zip(q) {
        if u != 0 && v != 0 {
            let (u, v) = (u as f64 / np as f64, v as f64 / nq as f64);
            re += u * (u / v).log2();
        } else if u != 0 {
            re = f64::NAN;
            break;
        }
    }
    Ok(re.into_pyobject(py)?.into_any())
}

/// The largest state with a count, or 0.
fn top(counts: &[u64]) -> usize {
    counts.iter().rposition(|&c| c != 0).unwrap_or(0)
}

/// [`pi_relative_entropy`] straight from two `int32` arrays whose states are all in
/// `0..=255` (one pass each, no copy); `None` when a state is outside that range (the caller
/// then narrows and checks).
#[pyfunction]
fn pi_relative_entropy_bytes<'py>(
    py: Python<'py>,
    x: PyReadonlyArrayDyn<'py, i32>,
    y: PyReadonlyArrayDyn<'py, i32>,
    local: bool,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let contiguous = |_| PyValueError::new_err("the series must be a contiguous array");
    let (xs, ys) = (
        x.as_slice().map_err(contiguous)?,
        y.as_slice().map_err(contiguous)?,
    );
    let (Some(p), Some(q)) = (byte_counts(xs), byte_counts(ys)) else {
        return Ok(None);
    };
    // PyInform's b: one more than the largest state of either, at least 2.
    let b = (top(&p).max(top(&q)) + 1).max(2);
    relative_entropy_of(py, &p[..b], &q[..b], xs.len(), ys.len(), local).map(Some)
}

/// The mean of [`pi_conditional_entropy`]'s local values (`H(ys | xs)`) straight from two
/// `int32` arrays of one length whose states are all in `0..=255` (one pass, no copy); `None`
/// when a state is outside that range.
#[pyfunction]
fn pi_conditional_entropy_bytes(
    x: PyReadonlyArrayDyn<'_, i32>,
    y: PyReadonlyArrayDyn<'_, i32>,
) -> PyResult<Option<f64>> {
    let contiguous = |_| PyValueError::new_err("the series must be a contiguous array");
    let (xs, ys) = (
        x.as_slice().map_err(contiguous)?,
        y.as_slice().map_err(contiguous)?,
    );
    if xs.len() != ys.len() || xs.is_empty() {
        return Err(PyValueError::new_err(
            "the two series must have the same, non-zero length",
        ));
    }
    let Some(joint) = byte_pair_counts(xs, ys) else {
        return Ok(None);
    };
    // As the dense kernel: joint states in code order (x-major), log2(count(x) / count(x, y)).
    let mut sum = 0.0;
    for row in joint.chunks(256) {
        let m = row.iter().sum::<u64>() as f64;
        for &c in row.iter().filter(|&&c| c != 0) {
            sum += c as f64 * (m / c as f64).log2();
        }
    }
    Ok(Some(sum / xs.len() as f64))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(pi_narrow, m)?)?;
    m.add_function(wrap_pyfunction!(pi_range, m)?)?;
    m.add_function(wrap_pyfunction!(pi_local_block_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(pi_local_active_info, m)?)?;
    m.add_function(wrap_pyfunction!(pi_local_entropy_rate, m)?)?;
    m.add_function(wrap_pyfunction!(pi_entropy_rate, m)?)?;
    m.add_function(wrap_pyfunction!(pi_local_mutual_info, m)?)?;
    m.add_function(wrap_pyfunction!(pi_conditional_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(pi_relative_entropy, m)?)?;
    m.add_function(wrap_pyfunction!(pi_relative_entropy_bytes, m)?)?;
    m.add_function(wrap_pyfunction!(pi_conditional_entropy_bytes, m)?)?;
    m.add_function(wrap_pyfunction!(pi_transfer_entropy, m)?)?;
    Ok(())
}
