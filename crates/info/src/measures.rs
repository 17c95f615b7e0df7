//! Information measures on series and ensembles (plug-in estimates, bits), with PyInform's and
//! JIDT's definitions.
//!
//! Every function takes [`Runs`]: a single series (`&[u8]`, `&Vec<u32>`, …) or an ensemble of
//! runs (`&[&[u8]]`, `&Vec<Vec<u8>>`, [`crate::Ensemble`]). Counts pool over runs; windows never
//! cross from one run into the next; runs too short for a window contribute nothing. Joint
//! measures need aligned inputs (same number of runs, same run lengths). Alphabets are inferred
//! as `max(2, max + 1)` (PyInform) unless declared with [`crate::Ensemble::with_alphabet`];
//! plug-in values do not depend on them.

use crate::counts::{JointCounts, block_counts_upto, tabulate};
use crate::entropy::{Estimator, clean};
#[cfg(doc)]
use crate::error::InfoError;
use crate::error::{Result, positive};
use crate::kernel::{Comp, Var, check_aligned, check_window};
use crate::symbol::Runs;

pub(crate) fn vars1<R: Runs + ?Sized>(x: &R) -> Result<Vec<Var<'_>>> {
    Ok(vec![Var::new(x)?])
}

/// Histogram of the windows of length `span` made of `comps`, after checking one fits.
pub(crate) fn windows(vars: &[Var<'_>], comps: &[Comp], span: usize) -> Result<JointCounts> {
    check_aligned(vars)?;
    check_window(&vars[0], span)?;
    tabulate(vars, comps, span)
}

/// `H(a) + H(b) − H(a, b)` on a two-variable histogram.
pub(crate) fn mi2(j: &JointCounts) -> Result<f64> {
    let h = j.marginal(&[0])?.entropy() + j.marginal(&[1])?.entropy() - j.entropy();
    Ok(clean(h))
}

/// `I(v0; v1 | v2) = H(v0,v2) + H(v1,v2) − H(v0,v1,v2) − H(v2)` on a three-variable histogram.
pub(crate) fn cmi3(j: &JointCounts) -> Result<f64> {
    let h = j.marginal(&[0, 2])?.entropy() + j.marginal(&[1, 2])?.entropy()
        - j.entropy()
        - j.marginal(&[2])?.entropy();
    Ok(clean(h))
}

// --- single-variable entropies ------------------------------------------------------------

/// Plug-in Shannon entropy `H(X)` of the symbols of `x` (all runs pooled), in bits; equal to
/// [`block_entropy`]`(x, 1)`. Exactly `0.0` for a constant series.
///
/// # Errors
/// [`InfoError::EmptySeries`] if there is no symbol.
///
/// ```
/// assert_eq!(entrobot_info::measures::entropy(&[0u8, 1, 2, 3])?, 2.0);
/// assert_eq!(entrobot_info::measures::entropy(&[5u8; 9])?, 0.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn entropy<R: Runs + ?Sized>(x: &R) -> Result<f64> {
    let v = vars1(x)?;
    Ok(windows(
        &v,
        &[Comp {
            var: 0,
            offset: 0,
            len: 1,
        }],
        1,
    )?
    .entropy())
}

/// Entropy of the symbols of `x` with any [`Estimator`], in bits. NSB takes `K` = the alphabet
/// (`max(2, max + 1)` or the declared one); Miller–Madow uses the observed `K_obs`.
///
/// # Errors
/// [`InfoError::EmptySeries`] if there is no symbol.
pub fn entropy_with<R: Runs + ?Sized>(x: &R, estimator: Estimator) -> Result<f64> {
    let v = vars1(x)?;
    Ok(windows(
        &v,
        &[Comp {
            var: 0,
            offset: 0,
            len: 1,
        }],
        1,
    )?
    .entropy_with(estimator))
}

/// Histogram of the symbols of `x` (length = alphabet), pooled over runs.
///
/// # Errors
/// [`InfoError::EmptySeries`] if there is no symbol.
pub fn histogram<R: Runs + ?Sized>(x: &R) -> Result<Vec<u64>> {
    let v = vars1(x)?;
    let j = windows(
        &v,
        &[Comp {
            var: 0,
            offset: 0,
            len: 1,
        }],
        1,
    )?;
    Ok(j.dense().map(<[u64]>::to_vec).unwrap_or_else(|| {
        let mut out = vec![0u64; j.space() as usize];
        for (c, n) in j.nonzero() {
            out[c as usize] = n;
        }
        out
    }))
}

/// Counts of the overlapping blocks of length `l` of `x`: one count per window
/// `x[t..t+l]`, `t = 0..=n−l` in each run, coded `Σ x[t+j] b^(l−1−j)`.
///
/// # Errors
/// [`InfoError::InvalidParameter`] if `l == 0`; [`InfoError::EmptySeries`];
/// [`InfoError::WindowTooLong`] if no run has `l` symbols.
pub fn block_counts<R: Runs + ?Sized>(x: &R, l: usize) -> Result<JointCounts> {
    positive("l", l as u64)?;
    let v = vars1(x)?;
    windows(
        &v,
        &[Comp {
            var: 0,
            offset: 0,
            len: l,
        }],
        l,
    )
}

/// Block entropy `H(L)`, in bits: plug-in entropy of the `n − L + 1` overlapping windows of
/// length `L` (per run, pooled).
///
/// # Errors
/// As [`block_counts`].
///
/// ```
/// // Windows 00, 01, 11: three equally likely blocks.
/// let h2 = entrobot_info::block_entropy(&[0u8, 0, 1, 1], 2)?;
/// assert_eq!(h2, 3f64.log2());
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn block_entropy<R: Runs + ?Sized>(x: &R, l: usize) -> Result<f64> {
    Ok(block_counts(x, l)?.entropy())
}

/// Block entropies `[H(1), …, H(max_len)]`, in bits, each over its own `n − L + 1` windows, in
/// one pass over the data (the longest blocks are counted; shorter ones are marginals plus the
/// windows at the end of each run).
///
/// # Errors
/// [`InfoError::InvalidParameter`] if `max_len == 0`; [`InfoError::EmptySeries`];
/// [`InfoError::WindowTooLong`] if no run has `max_len` symbols.
///
/// ```
/// let h = entrobot_info::block_entropies(&[0u8, 0, 1, 1], 2)?;
/// assert_eq!(h, vec![1.0, 3f64.log2()]);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn block_entropies<R: Runs + ?Sized>(x: &R, max_len: usize) -> Result<Vec<f64>> {
    positive("max_len", max_len as u64)?;
    let v = Var::new(x)?;
    check_window(&v, max_len)?;
    Ok(block_counts_upto(&v, max_len)?
        .iter()
        .map(JointCounts::entropy)
        .collect())
}

/// Block entropy rate `H(L) − H(L − 1)`, in bits, each block entropy over its own windows
/// (`H(0) = 0`). On finite data this differs from [`entropy_rate`] with `k = L − 1`.
///
/// # Errors
/// As [`block_entropies`] with `max_len = l`.
pub fn block_entropy_rate<R: Runs + ?Sized>(x: &R, l: usize) -> Result<f64> {
    let h = block_entropies(x, l)?;
    Ok(if l == 1 { h[0] } else { h[l - 1] - h[l - 2] })
}

/// Histogram of the `n − k` windows of length `k + 1` as two variables: past `x^(k)_{t−1}`
/// (radix `b^k`) and next `x_t` (radix `b`).
fn past_next<R: Runs + ?Sized>(x: &R, k: usize) -> Result<JointCounts> {
    positive("k", k as u64)?;
    let v = vars1(x)?;
    windows(
        &v,
        &[
            Comp {
                var: 0,
                offset: 0,
                len: k,
            },
            Comp {
                var: 0,
                offset: k,
                len: 1,
            },
        ],
        k + 1,
    )
}

/// Entropy rate with history `k`, in bits: `H(x_t | x^(k)_{t−1}) = H(k+1 window) − H(its first k
/// symbols)`, over the `n − k` windows of length `k + 1` (PyInform `entropy_rate`, JIDT
/// `EntropyRateCalculatorDiscrete`). Not `H(k+1) − H(k)` (see [`block_entropy_rate`]).
///
/// # Errors
/// [`InfoError::InvalidParameter`] if `k == 0`; [`InfoError::EmptySeries`];
/// [`InfoError::WindowTooLong`] if no run has `k + 1` symbols.
///
/// ```
/// // A period-2 series is fully predictable from one past symbol.
/// assert_eq!(entrobot_info::entropy_rate(&[0u8, 1, 0, 1, 0, 1], 1)?, 0.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn entropy_rate<R: Runs + ?Sized>(x: &R, k: usize) -> Result<f64> {
    let j = past_next(x, k)?;
    Ok(clean(j.entropy() - j.marginal(&[0])?.entropy()))
}

/// Active information storage with history `k`, in bits: `I(x^(k)_{t−1}; x_t)` over the `n − k`
/// windows of length `k + 1`, marginals taken from those same windows (PyInform `active_info`,
/// JIDT `ActiveInformationCalculatorDiscrete`).
///
/// # Errors
/// As [`entropy_rate`].
///
/// ```
/// use entrobot_info as info;
/// // 0101 0101: the past symbol determines the next, so AIS = H(next) over the 7 windows.
/// let a = info::active_information(&[0u8, 1, 0, 1, 0, 1, 0, 1], 1)?;
/// assert!((a - info::plugin_entropy(&[3, 4])).abs() < 1e-12);
/// # Ok::<(), info::InfoError>(())
/// ```
pub fn active_information<R: Runs + ?Sized>(x: &R, k: usize) -> Result<f64> {
    mi2(&past_next(x, k)?)
}

/// Excess entropy with history `k`, in bits: `I(x^(k) past; x^(k) future)` over the `n − 2k + 1`
/// windows of length `2k` (PyInform, JIDT `PredictiveInformationCalculatorDiscrete` — JIDT
/// reports log base b; this is bits).
///
/// # Errors
/// [`InfoError::InvalidParameter`] if `k == 0`; [`InfoError::EmptySeries`];
/// [`InfoError::WindowTooLong`] if no run has `2k` symbols.
///
/// ```
/// // Runs pool: two runs of a period-2 process carry one bit of past–future information.
/// let runs: Vec<&[u8]> = vec![&[0, 1, 0, 1, 0], &[1, 0, 1, 0, 1]];
/// let e = entrobot_info::excess_entropy(&runs, 1)?;
/// assert!((e - 1.0).abs() < 1e-12);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn excess_entropy<R: Runs + ?Sized>(x: &R, k: usize) -> Result<f64> {
    positive("k", k as u64)?;
    let v = vars1(x)?;
    let j = windows(
        &v,
        &[
            Comp {
                var: 0,
                offset: 0,
                len: k,
            },
            Comp {
                var: 0,
                offset: k,
                len: k,
            },
        ],
        2 * k,
    )?;
    mi2(&j)
}

/// Alias of [`excess_entropy`] (JIDT's name: predictive information).
///
/// # Errors
/// As [`excess_entropy`].
pub fn predictive_information<R: Runs + ?Sized>(x: &R, k: usize) -> Result<f64> {
    excess_entropy(x, k)
}

/// The window components of the predictive information: `past` symbols, then `future`.
pub(crate) fn past_future(past: usize, future: usize) -> Result<[Comp; 2]> {
    positive("past", past as u64)?;
    positive("future", future as u64)?;
    Ok([
        Comp {
            var: 0,
            offset: 0,
            len: past,
        },
        Comp {
            var: 0,
            offset: past,
            len: future,
        },
    ])
}

/// Predictive information with independent lengths, in bits: `I(x^(past); x^(future))` between
/// the `past` symbols of each window and the `future` symbols that follow them, over the
/// `n − past − future + 1` windows of length `past + future` (Inform's
/// `inform_predictive_info(…, kpast, kfuture)`); `past = future = k` is [`excess_entropy`].
///
/// ```
/// use entrobot_info as info;
/// let x = [1u8, 1, 0, 0, 1, 0, 0, 1];
/// let pi = info::predictive_information_past_future(&x, 2, 1)?;
/// assert!((pi - 0.918296).abs() < 1e-6); // Inform's unit-test value
/// assert_eq!(info::predictive_information_past_future(&x, 2, 2)?, info::excess_entropy(&x, 2)?);
/// # Ok::<(), info::InfoError>(())
/// ```
///
/// # Errors
/// [`InfoError::InvalidParameter`] if `past` or `future` is 0; [`InfoError::EmptySeries`];
/// [`InfoError::WindowTooLong`] if no run has `past + future` symbols.
pub fn predictive_information_past_future<R: Runs + ?Sized>(
    x: &R,
    past: usize,
    future: usize,
) -> Result<f64> {
    let comps = past_future(past, future)?;
    let v = vars1(x)?;
    mi2(&windows(&v, &comps, past + future)?)
}

// --- two or more variables ----------------------------------------------------------------

fn pair<R1: Runs + ?Sized, R2: Runs + ?Sized>(x: &R1, y: &R2) -> Result<JointCounts> {
    let v = vec![Var::new(x)?, Var::new(y)?];
    windows(
        &v,
        &[
            Comp {
                var: 0,
                offset: 0,
                len: 1,
            },
            Comp {
                var: 1,
                offset: 0,
                len: 1,
            },
        ],
        1,
    )
}

/// Joint entropy `H(X, Y)` of aligned series, in bits (one observation `(x_t, y_t)` per step).
///
/// # Errors
/// [`InfoError::EmptySeries`]; [`InfoError::MismatchedLengths`].
///
/// ```
/// assert_eq!(entrobot_info::joint_entropy(&[0u8, 0, 1, 1], &[0u8, 1, 0, 1])?, 2.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn joint_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(x: &R1, y: &R2) -> Result<f64> {
    Ok(pair(x, y)?.entropy())
}

/// Conditional entropy `H(X | Y) = H(X, Y) − H(Y)` of aligned series, in bits (PyInform
/// `conditional_entropy(xs=Y, ys=X)`: note PyInform's argument order is condition first).
///
/// # Errors
/// [`InfoError::EmptySeries`]; [`InfoError::MismatchedLengths`].
///
/// ```
/// let x = [0u8, 1, 2, 3];
/// let parity = [0u8, 1, 0, 1];
/// // Knowing the parity leaves one bit of x; x determines its parity.
/// assert_eq!(entrobot_info::conditional_entropy(&x, &parity)?, 1.0);
/// assert_eq!(entrobot_info::conditional_entropy(&parity, &x)?, 0.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn conditional_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    x: &R1,
    given: &R2,
) -> Result<f64> {
    let j = pair(x, given)?;
    Ok(clean(j.entropy() - j.marginal(&[1])?.entropy()))
}

/// Mutual information `I(X; Y) = H(X) + H(Y) − H(X, Y)` of aligned series, in bits.
///
/// # Errors
/// [`InfoError::EmptySeries`]; [`InfoError::MismatchedLengths`].
///
/// ```
/// let x = [0u8, 1, 2, 3];
/// assert_eq!(entrobot_info::mutual_information(&x, &[0u8, 1, 0, 1])?, 1.0);
/// assert_eq!(entrobot_info::mutual_information(&x, &[0u8, 0, 0, 0])?, 0.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn mutual_information<R1: Runs + ?Sized, R2: Runs + ?Sized>(x: &R1, y: &R2) -> Result<f64> {
    mi2(&pair(x, y)?)
}

/// Conditional mutual information `I(X; Y | Z) = H(X,Z) + H(Y,Z) − H(X,Y,Z) − H(Z)` of aligned
/// series, in bits.
///
/// # Errors
/// [`InfoError::EmptySeries`]; [`InfoError::MismatchedLengths`].
///
/// ```
/// // y copies x; given z = x, nothing is left to share.
/// let x = [0u8, 1, 0, 1, 1, 0];
/// assert_eq!(entrobot_info::conditional_mutual_information(&x, &x, &x)?, 0.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn conditional_mutual_information<R1, R2, R3>(x: &R1, y: &R2, z: &R3) -> Result<f64>
where
    R1: Runs + ?Sized,
    R2: Runs + ?Sized,
    R3: Runs + ?Sized,
{
    let v = vec![Var::new(x)?, Var::new(y)?, Var::new(z)?];
    let comps = [
        Comp {
            var: 0,
            offset: 0,
            len: 1,
        },
        Comp {
            var: 1,
            offset: 0,
            len: 1,
        },
        Comp {
            var: 2,
            offset: 0,
            len: 1,
        },
    ];
    cmi3(&windows(&v, &comps, 1)?)
}

/// Components of the transfer-entropy windows: `[source history (l), target next, target
/// history (k), condition (1 each)]`, with span `max(k, l) + 1`.
pub(crate) fn te_layout(k: usize, l: usize, n_cond: usize) -> (Vec<Comp>, usize) {
    let span = k.max(l) + 1;
    let mut comps = vec![
        Comp {
            var: 0,
            offset: span - 1 - l,
            len: l,
        },
        Comp {
            var: 1,
            offset: span - 1,
            len: 1,
        },
        Comp {
            var: 1,
            offset: span - 1 - k,
            len: k,
        },
    ];
    for c in 0..n_cond {
        comps.push(Comp {
            var: 2 + c,
            offset: span - 2,
            len: 1,
        });
    }
    (comps, span)
}

/// Merges trailing condition groups (indices ≥ 2) of a histogram into one variable.
fn te_value(j: &JointCounts) -> Result<f64> {
    let nv = j.radices().len();
    if nv == 3 {
        return cmi3(j);
    }
    // I(src; next | hist, conds…) = H(src,C) + H(next,C) − H(src,next,C) − H(C), C = rest.
    let rest: Vec<usize> = (2..nv).collect();
    let with = |first: &[usize]| -> Result<f64> {
        let mut keep = first.to_vec();
        keep.extend_from_slice(&rest);
        Ok(j.marginal(&keep)?.entropy())
    };
    Ok(clean(with(&[0])? + with(&[1])? - j.entropy() - with(&[])?))
}

/// Transfer entropy `source → target` with target history `k` and source history 1, in bits:
/// `I(source_{t−1}; target_t | target^(k)_{t−1})` over the `n − k` windows (PyInform
/// `transfer_entropy(source, target, k)`, JIDT `TransferEntropyCalculatorDiscrete(b, k)`).
///
/// # Errors
/// [`InfoError::InvalidParameter`] if `k == 0`; [`InfoError::EmptySeries`];
/// [`InfoError::MismatchedLengths`]; [`InfoError::WindowTooLong`] if no run has `k + 1` symbols.
///
/// ```
/// // The target copies the source one step later.
/// let source = [0u8, 1, 1, 0, 1, 0, 0, 1, 1, 1, 0, 0];
/// let mut target = vec![0u8];
/// target.extend_from_slice(&source[..11]);
/// let te = entrobot_info::transfer_entropy(&source, &target, 1)?;
/// let back = entrobot_info::transfer_entropy(&target, &source, 1)?;
/// assert!(te > 0.5 && te > back);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn transfer_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    source: &R1,
    target: &R2,
    k: usize,
) -> Result<f64> {
    transfer_entropy_with_source_history(source, target, k, 1)
}

/// Transfer entropy with target history `k` and source history `l` (source delay 1), in bits:
/// `I(source^(l)_{t−1}; target_t | target^(k)_{t−1})` over the `n − max(k, l)` windows (JIDT's
/// `TransferEntropyCalculatorDiscrete(b, k, 1, l, 1, 1)` convention).
///
/// # Errors
/// As [`transfer_entropy`]; also `l == 0`.
pub fn transfer_entropy_with_source_history<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    source: &R1,
    target: &R2,
    k: usize,
    l: usize,
) -> Result<f64> {
    positive("k", k as u64)?;
    positive("l", l as u64)?;
    let v = vec![Var::new(source)?, Var::new(target)?];
    let (comps, span) = te_layout(k, l, 0);
    te_value(&windows(&v, &comps, span)?)
}

/// Conditional transfer entropy `source → target | condition`, target history `k`, source and
/// condition taken at `t − 1` (PyInform `transfer_entropy(…, condition=…)`): `I(source_{t−1};
/// target_t | target^(k)_{t−1}, condition_{t−1})`, in bits, over the `n − k` windows.
///
/// # Errors
/// As [`transfer_entropy`].
///
/// ```
/// let source = [0u8, 1, 1, 0, 1, 0, 0, 1, 1, 1, 0, 0];
/// let mut target = vec![0u8];
/// target.extend_from_slice(&source[..11]);
/// // Conditioning on the source itself explains the transfer away.
/// let te = entrobot_info::conditional_transfer_entropy(&source, &target, &source, 1)?;
/// assert_eq!(te, 0.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn conditional_transfer_entropy<R1, R2, R3>(
    source: &R1,
    target: &R2,
    condition: &R3,
    k: usize,
) -> Result<f64>
where
    R1: Runs + ?Sized,
    R2: Runs + ?Sized,
    R3: Runs + ?Sized,
{
    transfer_entropy_given(source, target, &[condition], k)
}

/// Transfer entropy `source → target` with target history `k`, given any number of condition
/// series (PyInform `transfer_entropy(source, target, k, condition=…)` with a 2-D condition):
/// `I(source_{t−1}; target_t | target^(k)_{t−1}, c1_{t−1}, c2_{t−1}, …)`, in bits, over the
/// `n − k` windows. No condition is [`transfer_entropy`].
///
/// ```
/// use entrobot_info as info;
/// let source = [0u8, 1, 1, 0, 1, 0, 0, 1, 1, 1, 0, 0];
/// let noise = [1u8, 1, 0, 0, 1, 0, 1, 1, 0, 1, 0, 1];
/// let mut target = vec![0u8];
/// target.extend_from_slice(&source[..11]);
/// let plain = info::transfer_entropy(&source, &target, 1)?;
/// assert_eq!(info::transfer_entropy_given(&source, &target, &[] as &[&[u8]], 1)?, plain);
/// let given = info::transfer_entropy_given(&source, &target, &[&noise[..], &source[..]], 1)?;
/// assert_eq!(given, 0.0);
/// # Ok::<(), info::InfoError>(())
/// ```
///
/// # Errors
/// As [`transfer_entropy`]; every condition must be aligned with the source and target.
pub fn transfer_entropy_given<R1, R2, R3>(
    source: &R1,
    target: &R2,
    conditions: &[&R3],
    k: usize,
) -> Result<f64>
where
    R1: Runs + ?Sized,
    R2: Runs + ?Sized,
    R3: Runs + ?Sized,
{
    positive("k", k as u64)?;
    let mut v = vec![Var::new(source)?, Var::new(target)?];
    for c in conditions {
        v.push(Var::new(*c)?);
    }
    let (comps, span) = te_layout(k, 1, conditions.len());
    te_value(&windows(&v, &comps, span)?)
}
