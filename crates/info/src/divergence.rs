//! Relative entropy and cross entropy between the symbol distributions of two series or
//! ensembles (Inform's `inform_relative_entropy`, `inform_local_relative_entropy` and
//! `inform_cross_entropy`; PyInform's `relativeentropy`), in bits.
//!
//! Each input is reduced to the histogram of its symbols (runs pooled, order ignored) over the
//! common alphabet `b = max(2, max symbol of either + 1)`, or the larger declared alphabet. The
//! two inputs need not have the same length (PyInform requires equal shapes).

use crate::dist::Dist;
use crate::error::Result;
use crate::measures::histogram;
use crate::shannon;
use crate::symbol::Runs;

/// The symbol distributions of `xs` and `ys` over their common alphabet.
fn pair<R1: Runs + ?Sized, R2: Runs + ?Sized>(xs: &R1, ys: &R2) -> Result<(Dist, Dist)> {
    let (mut p, mut q) = (histogram(xs)?, histogram(ys)?);
    let b = p.len().max(q.len());
    p.resize(b, 0);
    q.resize(b, 0);
    Ok((Dist::from_counts(p)?, Dist::from_counts(q)?))
}

/// Relative entropy `D(p_xs ‖ p_ys) = Σ p log2 (p / q)` of the symbol distribution of `xs`
/// (the posterior) from that of `ys` (the prior), in bits; NaN when `ys` never shows a symbol
/// `xs` shows (unbounded; Inform's convention).
///
/// ```
/// let xs = [0u8, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1];
/// let ys = [0u8, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2];
/// let d = entrobot_info::relative_entropy(&xs, &ys)?;
/// assert!((d - 1.5f64.log2()).abs() < 1e-15);
/// assert!(entrobot_info::relative_entropy(&ys, &xs)?.is_nan());
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
///
/// # Errors
/// [`crate::InfoError::EmptySeries`] if either input has no symbol.
pub fn relative_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(xs: &R1, ys: &R2) -> Result<f64> {
    let (p, q) = pair(xs, ys)?;
    Ok(shannon::relative_entropy(&p, &q, 2.0))
}

/// Local relative entropy `log2 (p(s) / q(s))` for every symbol `s` of the common alphabet
/// (one value per **symbol**, as Inform, not per time step): `−∞` for a symbol only `ys` shows,
/// `+∞` for one only `xs` shows, NaN for one neither shows. The `p`-weighted mean of the
/// finite values is [`relative_entropy`].
///
/// # Errors
/// [`crate::InfoError::EmptySeries`] if either input has no symbol.
pub fn local_relative_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    xs: &R1,
    ys: &R2,
) -> Result<Vec<f64>> {
    let (p, q) = pair(xs, ys)?;
    Ok((0..p.len())
        .map(|s| shannon::pointwise_relative_entropy(&p, &q, s, 2.0))
        .collect())
}

/// Cross entropy `H(p_ps, p_qs) = −Σ p log2 q` of the symbol distribution of `ps` against that
/// of `qs`, in bits; `+∞` when `qs` never shows a symbol `ps` shows.
///
/// ```
/// // H(p, q) = H(p) + D(p ‖ q).
/// let (ps, qs) = ([0u8, 0, 1, 1, 1, 1, 0, 0, 0], [1u8, 0, 0, 1, 0, 0, 1, 0, 0]);
/// let h = entrobot_info::cross_entropy(&ps, &qs)?;
/// assert!((h - (3f64.log2() - 5.0 / 9.0)).abs() < 1e-15);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
///
/// # Errors
/// [`crate::InfoError::EmptySeries`] if either input has no symbol.
pub fn cross_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(ps: &R1, qs: &R2) -> Result<f64> {
    let (p, q) = pair(ps, qs)?;
    Ok(shannon::cross_entropy(&p, &q, 2.0))
}
