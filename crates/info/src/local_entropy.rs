//! Local (pointwise) entropies: the information content `−log2 p` of each window, whose mean is
//! the plug-in entropy — local block entropy, entropy rate and conditional entropy (Inform's
//! `inform_local_block_entropy`, `inform_local_entropy_rate`,
//! `inform_local_conditional_entropy`).
//!
//! Values are per window, runs one after another (as [`crate::local`]), in bits, and never
//! `−0.0`: a window every window equals has local entropy `+0.0`.

use std::collections::HashMap;

use crate::error::{Result, positive};
use crate::kernel::{Comp, Var, check_aligned, check_window, window_codes};
use crate::symbol::Runs;

/// Per window, the count of its joint code among all windows.
fn counts_of(codes: &[u64]) -> Vec<f64> {
    let mut seen: HashMap<u64, u64> = HashMap::with_capacity(codes.len().min(1 << 16));
    for &c in codes {
        *seen.entry(c).or_insert(0) += 1;
    }
    codes.iter().map(|c| seen[c] as f64).collect()
}

/// `−log2 (num / den)` without a negative zero.
#[inline]
fn info_content(num: f64, den: f64) -> f64 {
    -(num / den).log2() + 0.0
}

/// Codes of the windows of length `span` for the component groups `groups` (each group one code,
/// first component most significant).
fn group_codes(vars: &[Var<'_>], groups: &[&[Comp]], span: usize) -> Result<Vec<Vec<u64>>> {
    check_aligned(vars)?;
    check_window(&vars[0], span)?;
    groups
        .iter()
        .map(|g| {
            let per = window_codes(vars, g, span)?;
            let radices = crate::kernel::comp_radices(vars, g)?;
            let mut out = per[0].clone();
            for (codes, &r) in per.iter().zip(&radices).skip(1) {
                for (o, &x) in out.iter_mut().zip(codes) {
                    *o = *o * r + x;
                }
            }
            Ok(out)
        })
        .collect()
}

/// Local block entropy `h_t = −log2 p(x_t … x_{t+L−1})`, in bits, one value per window of
/// length `l` (`n − l + 1` per run); the mean is [`crate::block_entropy`].
///
/// ```
/// let h = entrobot_info::local_block_entropy(&[0u8, 0, 1, 1], 1)?;
/// assert_eq!(h, vec![1.0; 4]);
/// let constant = entrobot_info::local_block_entropy(&[3u8; 5], 2)?;
/// assert!(constant.iter().all(|v| *v == 0.0 && v.is_sign_positive()));
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
///
/// # Errors
/// As [`crate::block_entropy`].
pub fn local_block_entropy<R: Runs + ?Sized>(x: &R, l: usize) -> Result<Vec<f64>> {
    positive("l", l as u64)?;
    let v = vec![Var::new(x)?];
    let block = [Comp {
        var: 0,
        offset: 0,
        len: l,
    }];
    let codes = group_codes(&v, &[&block], l)?;
    let n = codes[0].len() as f64;
    Ok(counts_of(&codes[0])
        .into_iter()
        .map(|c| info_content(c, n))
        .collect())
}

/// Local entropy rate with history `k`, `h_t = −log2 p(x_t | x^(k)_{t−1})`, in bits, one value
/// per window of length `k + 1` (`n − k` per run); the mean is [`crate::entropy_rate`].
///
/// ```
/// // A period-2 series: every next symbol is certain given the last one.
/// let h = entrobot_info::local_entropy_rate(&[0u8, 1, 0, 1, 0], 1)?;
/// assert_eq!(h, vec![0.0; 4]);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
///
/// # Errors
/// As [`crate::entropy_rate`].
pub fn local_entropy_rate<R: Runs + ?Sized>(x: &R, k: usize) -> Result<Vec<f64>> {
    positive("k", k as u64)?;
    let v = vec![Var::new(x)?];
    let window = [Comp {
        var: 0,
        offset: 0,
        len: k + 1,
    }];
    let past = [Comp {
        var: 0,
        offset: 0,
        len: k,
    }];
    let codes = group_codes(&v, &[&window, &past], k + 1)?;
    let (joint, hist) = (counts_of(&codes[0]), counts_of(&codes[1]));
    Ok(joint
        .into_iter()
        .zip(hist)
        .map(|(j, h)| info_content(j, h))
        .collect())
}

/// Local conditional entropy `h_t = −log2 p(x_t | y_t)`, in bits, one value per time step; the
/// mean is [`crate::conditional_entropy`]`(x, given)`.
///
/// ```
/// let x = [0u8, 1, 2, 3];
/// let parity = [0u8, 1, 0, 1];
/// assert_eq!(entrobot_info::local_conditional_entropy(&x, &parity)?, vec![1.0; 4]);
/// assert_eq!(entrobot_info::local_conditional_entropy(&parity, &x)?, vec![0.0; 4]);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
///
/// # Errors
/// As [`crate::conditional_entropy`].
pub fn local_conditional_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    x: &R1,
    given: &R2,
) -> Result<Vec<f64>> {
    let v = vec![Var::new(x)?, Var::new(given)?];
    let comp = |var| Comp {
        var,
        offset: 0,
        len: 1,
    };
    let codes = group_codes(&v, &[&[comp(0), comp(1)], &[comp(1)]], 1)?;
    let (joint, cond) = (counts_of(&codes[0]), counts_of(&codes[1]));
    Ok(joint
        .into_iter()
        .zip(cond)
        .map(|(j, c)| info_content(j, c))
        .collect())
}
