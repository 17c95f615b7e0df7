//! Plumbing for the measures over several aligned variables (black-boxing, information flow,
//! integration, partial information decomposition): each variable's runs as `u64` symbols with
//! its alphabet, shape checks, dense codes of joint states and plug-in entropies of codes.
//!
//! Every variable is a [`Runs`]: one series or an ensemble. Variables measured together must
//! have the same runs (number and lengths); same-time measures pool all time steps of all runs.

use std::collections::HashMap;

use crate::entropy::plugin_entropy;
use crate::error::{InfoError, Result};
use crate::symbol::{Runs, Symbol, infer_alphabet};

/// One variable: its runs as `u64` symbols and its alphabet (declared, or PyInform's
/// `max(2, max + 1)`).
#[derive(Debug, Clone)]
pub(crate) struct Column {
    pub runs: Vec<Vec<u64>>,
    pub alphabet: u64,
}

impl Column {
    /// All time steps of all runs, in order.
    pub fn flat(&self) -> Vec<u64> {
        self.runs.iter().flatten().copied().collect()
    }
}

/// The column of one variable.
///
/// # Errors
/// [`InfoError::EmptySeries`] if it has no symbol.
pub(crate) fn column<R: Runs + ?Sized>(x: &R) -> Result<Column> {
    let alphabet = infer_alphabet(x)?;
    let runs = x
        .run_slices()
        .iter()
        .map(|r| r.iter().map(|s| s.to_u64()).collect())
        .collect();
    Ok(Column { runs, alphabet })
}

/// `Ok` if `b` has the runs of `a` (same number, same lengths).
pub(crate) fn check_same_shape(a: &Column, b: &Column) -> Result<()> {
    if a.runs.len() != b.runs.len() {
        return Err(InfoError::MismatchedLengths {
            left: a.runs.len(),
            right: b.runs.len(),
        });
    }
    for (x, y) in a.runs.iter().zip(&b.runs) {
        if x.len() != y.len() {
            return Err(InfoError::MismatchedLengths {
                left: x.len(),
                right: y.len(),
            });
        }
    }
    Ok(())
}

/// The columns of `vars`, at least `need` of them (`what` names them in the error), all with
/// the runs of the first.
pub(crate) fn columns<R: Runs + ?Sized>(
    vars: &[&R],
    what: &'static str,
    need: usize,
) -> Result<Vec<Column>> {
    if vars.len() < need {
        return Err(InfoError::TooFewVariables {
            what,
            need,
            got: vars.len(),
        });
    }
    let cols = vars
        .iter()
        .map(|v| column(*v))
        .collect::<Result<Vec<_>>>()?;
    for c in cols.iter().skip(1) {
        check_same_shape(&cols[0], c)?;
    }
    Ok(cols)
}

/// Dense codes `0..k` of the joint states of equally long flat columns (first-seen order), and
/// `k`. No column: every step is the one state 0.
pub(crate) fn joint_codes(cols: &[&[u64]], len: usize) -> (Vec<u64>, usize) {
    let mut codes = vec![0u64; len];
    let mut k = 1usize;
    for col in cols {
        let mut ids: HashMap<(u64, u64), u64> = HashMap::new();
        for (c, &s) in codes.iter_mut().zip(col.iter()) {
            let next = ids.len() as u64;
            *c = *ids.entry((*c, s)).or_insert(next);
        }
        k = ids.len();
    }
    (codes, k)
}

/// The histogram of dense codes `0..k`.
pub(crate) fn histogram(codes: &[u64], k: usize) -> Vec<u64> {
    let mut h = vec![0u64; k];
    for &c in codes {
        h[c as usize] += 1;
    }
    h
}

/// Plug-in entropy in bits of the joint state of `cols` (flat, `len` steps each).
pub(crate) fn joint_entropy(cols: &[&[u64]], len: usize) -> f64 {
    let (codes, k) = joint_codes(cols, len);
    plugin_entropy(&histogram(&codes, k))
}
