//! Backs the multivariable measures of `entrobot.info` (separable information, information
//! flow, integration, partial information decomposition, black-boxing, partitions, transition
//! matrices and effective information). Every variable arrives as a 2-D C-contiguous `uint64`
//! array, one run per row (the Python wrappers convert).

use entrobot_info::{self as info, Ensemble};
use numpy::{PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::value_error;

type Var<'py> = PyReadonlyArray2<'py, u64>;

fn rows<'a>(a: &'a Var<'_>) -> PyResult<Vec<&'a [u64]>> {
    let c = a.shape()[1];
    let s = a
        .as_slice()
        .map_err(|_| PyValueError::new_err("the series must be a contiguous array"))?;
    if c == 0 {
        return Ok(vec![&s[..0]; a.shape()[0].max(1)]);
    }
    Ok(s.chunks(c).collect())
}

/// The variables as ensembles, with their declared alphabets if `bases` is given.
fn ensembles<'a>(vars: &'a [Var<'_>], bases: Option<&[u64]>) -> PyResult<Vec<Ensemble<'a, u64>>> {
    if let Some(b) = bases
        && b.len() != vars.len()
    {
        return Err(PyValueError::new_err(format!(
            "bases: {} given for {} variables",
            b.len(),
            vars.len()
        )));
    }
    vars.iter()
        .enumerate()
        .map(|(i, v)| {
            let r = rows(v)?;
            match bases {
                Some(b) => Ensemble::with_alphabet(r, b[i])
                    .map_err(|e| PyValueError::new_err(format!("variable {i}: {e}"))),
                None => Ok(Ensemble::new(r)),
            }
        })
        .collect()
}

fn refs<'a, 'b>(e: &'a [Ensemble<'b, u64>]) -> Vec<&'a Ensemble<'b, u64>> {
    e.iter().collect()
}

/// `S(sources → target; k)`.
#[pyfunction]
fn separable_info(sources: Vec<Var<'_>>, target: Var<'_>, k: usize) -> PyResult<f64> {
    let s = ensembles(&sources, None)?;
    let t = Ensemble::new(rows(&target)?);
    info::separable_information(&refs(&s), &t, k).map_err(value_error)
}

/// Local separable information, `n − k` values per run.
#[pyfunction]
fn local_separable_info(sources: Vec<Var<'_>>, target: Var<'_>, k: usize) -> PyResult<Vec<f64>> {
    let s = ensembles(&sources, None)?;
    let t = Ensemble::new(rows(&target)?);
    info::local_separable_information(&refs(&s), &t, k).map_err(value_error)
}

/// `I(A; B | S)` of the joint states of three groups of variables.
#[pyfunction]
fn information_flow(
    source: Vec<Var<'_>>,
    target: Vec<Var<'_>>,
    background: Vec<Var<'_>>,
) -> PyResult<f64> {
    let (a, b, s) = (
        ensembles(&source, None)?,
        ensembles(&target, None)?,
        ensembles(&background, None)?,
    );
    info::information_flow(&refs(&a), &refs(&b), &refs(&s)).map_err(value_error)
}

/// Multi-information of the variables.
#[pyfunction]
fn integration(vars: Vec<Var<'_>>) -> PyResult<f64> {
    let v = ensembles(&vars, None)?;
    info::integration(&refs(&v)).map_err(value_error)
}

/// `(min, max)` local evidence of integration over the partitionings.
#[pyfunction]
fn integration_evidence(vars: Vec<Var<'_>>) -> PyResult<(Vec<f64>, Vec<f64>)> {
    let v = ensembles(&vars, None)?;
    let e = info::integration_evidence(&refs(&v)).map_err(value_error)?;
    Ok((e.min, e.max))
}

/// Local evidence of integration for one partitioning (`None`: the finest).
#[pyfunction]
#[pyo3(signature = (vars, parts=None))]
fn integration_evidence_part(vars: Vec<Var<'_>>, parts: Option<Vec<usize>>) -> PyResult<Vec<f64>> {
    let v = ensembles(&vars, None)?;
    info::integration_evidence_part(&refs(&v), parts.as_deref()).map_err(value_error)
}

/// The lattice nodes: `(sources, imin, pi, below, above)`, bottom first.
type Node = (Vec<Vec<usize>>, f64, f64, Vec<usize>, Vec<usize>);

#[pyfunction]
fn pid(stimulus: Var<'_>, sources: Vec<Var<'_>>) -> PyResult<Vec<Node>> {
    let s = Ensemble::new(rows(&stimulus)?);
    let r = ensembles(&sources, None)?;
    let lattice = info::pid(&s, &refs(&r)).map_err(value_error)?;
    Ok(lattice
        .nodes
        .into_iter()
        .map(|n| (n.sources, n.imin, n.pi, n.below, n.above))
        .collect())
}

/// The boxed runs and alphabet.
#[pyfunction]
#[pyo3(signature = (vars, history=None, future=None, bases=None))]
fn black_box(
    vars: Vec<Var<'_>>,
    history: Option<Vec<usize>>,
    future: Option<Vec<usize>>,
    bases: Option<Vec<u64>>,
) -> PyResult<(Vec<Vec<u64>>, u64)> {
    let v = ensembles(&vars, bases.as_deref())?;
    let b =
        info::black_box(&refs(&v), history.as_deref(), future.as_deref()).map_err(value_error)?;
    Ok((b.runs, b.alphabet))
}

/// One `(runs, alphabet)` per part.
#[pyfunction]
#[pyo3(signature = (vars, parts, bases=None))]
fn black_box_parts(
    vars: Vec<Var<'_>>,
    parts: Vec<usize>,
    bases: Option<Vec<u64>>,
) -> PyResult<Vec<(Vec<Vec<u64>>, u64)>> {
    let v = ensembles(&vars, bases.as_deref())?;
    let boxed = info::black_box_parts(&refs(&v), &parts).map_err(value_error)?;
    Ok(boxed.into_iter().map(|b| (b.runs, b.alphabet)).collect())
}

/// Every partitioning of `n` variables, coarsest first.
#[pyfunction]
fn partitions(n: usize) -> PyResult<Vec<Vec<usize>>> {
    if n > 12 {
        return Err(PyValueError::new_err(format!(
            "partitions: n = {n} has more than 4 million partitionings (at most 12)"
        )));
    }
    Ok(info::partitions(n).collect())
}

/// The transition probability matrix of a series or ensemble over `0..b`.
#[pyfunction]
#[pyo3(signature = (series, b=None))]
fn transition_matrix(series: Var<'_>, b: Option<u64>) -> PyResult<Vec<Vec<f64>>> {
    let r = rows(&series)?;
    let e = match b {
        Some(b) => Ensemble::with_alphabet(r, b).map_err(value_error)?,
        None => Ensemble::new(r),
    };
    info::transition_matrix(&e).map_err(value_error)
}

/// Effective information of a TPM under an intervention (uniform if `None`).
#[pyfunction]
#[pyo3(signature = (tpm, intervention=None))]
fn effective_info(tpm: Vec<Vec<f64>>, intervention: Option<Vec<f64>>) -> PyResult<f64> {
    info::effective_information(&tpm, intervention.as_deref()).map_err(value_error)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(separable_info, m)?)?;
    m.add_function(wrap_pyfunction!(local_separable_info, m)?)?;
    m.add_function(wrap_pyfunction!(information_flow, m)?)?;
    m.add_function(wrap_pyfunction!(integration, m)?)?;
    m.add_function(wrap_pyfunction!(integration_evidence, m)?)?;
    m.add_function(wrap_pyfunction!(integration_evidence_part, m)?)?;
    m.add_function(wrap_pyfunction!(pid, m)?)?;
    m.add_function(wrap_pyfunction!(black_box, m)?)?;
    m.add_function(wrap_pyfunction!(black_box_parts, m)?)?;
    m.add_function(wrap_pyfunction!(partitions, m)?)?;
    m.add_function(wrap_pyfunction!(transition_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(effective_info, m)?)?;
    Ok(())
}
