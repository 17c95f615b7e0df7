//! Black-boxing (Inform's `inform_black_box` and `inform_black_box_parts`): several variables,
//! each with its own history and future length, merged into one variable whose state at time
//! `t` is the joint state of all their blocks.
//!
//! **Alignment.** With `r_i` history and `s_i` future symbols for variable `i`, time `t` runs
//! over `R ≤ t ≤ n − S` in each run, with `R = max(1, max r_i)` and `S = max s_i`: the block
//! of variable `i` at `t` is `x_i[t − r_i .. t + s_i]` (the `r_i` symbols before `t` and the
//! `s_i` from `t` on). Each run of length `n` gives `n − R − S + 1` boxed states (none if it is
//! shorter than `R + S`).
//!
//! **Encoding** (Inform's, so the codes are the same): a block is read base `b_i` (the
//! variable's alphabet), oldest symbol most significant, into a digit of radix
//! `b_i^(r_i + s_i)`; the boxed state is those digits in variable order, the first variable
//! most significant. The boxed alphabet is the product of the radices; it must fit in `u64`
//! (Inform stops at 2^30).

use crate::columns::{Column, columns};
use crate::error::{InfoError, Result};
use crate::partition::{check_parts, members};
use crate::symbol::Runs;

/// A black-boxed variable: its runs of codes and its alphabet (codes are `0..alphabet`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Boxed {
    /// One run of codes per input run.
    pub runs: Vec<Vec<u64>>,
    /// The number of possible codes.
    pub alphabet: u64,
}

/// Black-boxes `vars` (aligned series or ensembles) into one variable, with history lengths
/// `history` (default 1 each) and future lengths `future` (default 0 each); see the
/// [module](self) docs for the alignment and the encoding. Alphabets are the variables'
/// (declared with [`crate::Ensemble::with_alphabet`], else `max(2, max + 1)`).
///
/// # Errors
/// [`InfoError::TooFewVariables`] without a variable; [`InfoError::MismatchedLengths`] if the
/// variables' runs differ or `history`/`future` do not have one length per variable;
/// [`InfoError::InvalidParameter`] if a variable has `r_i + s_i = 0`;
/// [`InfoError::WindowTooLong`] if no run holds `R + S` symbols;
/// [`InfoError::StateSpaceTooLarge`] if the boxed alphabet exceeds `u64`.
///
/// ```
/// use entrobot_info::black_box;
/// let x = [0u8, 1, 1, 0, 1];
/// let y = [1u8, 1, 0, 0, 1];
/// // Joint states of x and y: 2·x + y.
/// assert_eq!(black_box(&[&x, &y], None, None)?.runs, [vec![1, 3, 2, 0, 3]]);
/// // Two symbols of history of x: the blocks 01, 11, 10, 01.
/// let b = black_box(&[&x], Some(&[2]), None)?;
/// assert_eq!((b.runs[0].as_slice(), b.alphabet), (&[1, 3, 2, 1][..], 4));
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn black_box<R: Runs + ?Sized>(
    vars: &[&R],
    history: Option<&[usize]>,
    future: Option<&[usize]>,
) -> Result<Boxed> {
    let cols = columns(vars, "variables", 1)?;
    let lengths = |given: Option<&[usize]>, default: usize| -> Result<Vec<usize>> {
        match given {
            None => Ok(vec![default; cols.len()]),
            Some(v) if v.len() == cols.len() => Ok(v.to_vec()),
            Some(v) => Err(InfoError::MismatchedLengths {
                left: cols.len(),
                right: v.len(),
            }),
        }
    };
    let (r, s) = (lengths(history, 1)?, lengths(future, 0)?);
    let refs: Vec<&Column> = cols.iter().collect();
    box_columns(&refs, &r, &s)
}

/// Black-boxes columns with history `r` and future `s` (one per column).
pub(crate) fn box_columns(cols: &[&Column], r: &[usize], s: &[usize]) -> Result<Boxed> {
    let mut radices = Vec::with_capacity(cols.len());
    let mut alphabet: u64 = 1;
    for (i, c) in cols.iter().enumerate() {
        let len = r[i] + s[i];
        if len == 0 {
            return Err(InfoError::InvalidParameter {
                name: "history + future",
                value: 0,
                reason: "every variable needs at least one symbol in its block",
            });
        }
        let q = u32::try_from(len)
            .ok()
            .and_then(|l| c.alphabet.checked_pow(l))
            .ok_or(InfoError::StateSpaceTooLarge)?;
        alphabet = alphabet
            .checked_mul(q)
            .ok_or(InfoError::StateSpaceTooLarge)?;
        radices.push(q);
    }
    let big_r = r.iter().copied().max().unwrap_or(1).max(1);
    let big_s = s.iter().copied().max().unwrap_or(0);
    let longest = cols[0].runs.iter().map(Vec::len).max().unwrap_or(0);
    if big_r + big_s > longest {
        return Err(InfoError::WindowTooLong {
            window: big_r + big_s,
            longest,
        });
    }
    let n_runs = cols[0].runs.len();
    let mut runs = Vec::with_capacity(n_runs);
    for j in 0..n_runs {
        let n = cols[0].runs[j].len();
        let mut codes = Vec::new();
        if n >= big_r + big_s {
            for t in big_r..=n - big_s {
                let mut code = 0u64;
                for (i, c) in cols.iter().enumerate() {
                    let mut state = 0u64;
                    for &x in &c.runs[j][t - r[i]..t + s[i]] {
                        state = state * c.alphabet + x;
                    }
                    code = code * radices[i] + state;
                }
                codes.push(code);
            }
        }
        runs.push(codes);
    }
    Ok(Boxed { runs, alphabet })
}

/// Black-boxes the variables of each part of a partitioning (Inform's
/// `inform_black_box_parts`): `parts[i]` is the part of variable `i`, labels `0..k` (see
/// [`crate::partitions`]). Part `p` becomes one variable: a lone member is kept as it is; the
/// joint state of several is coded as by [`black_box`] (history 1, no future), members in
/// increasing order, the first most significant. Returns the `k` boxed variables in label order.
///
/// # Errors
/// As [`black_box`]; [`InfoError::MismatchedLengths`] if `parts` does not have one label per
/// variable; [`InfoError::InvalidPartition`] if a label of `0..k` is unused.
///
/// ```
/// use entrobot_info::{Boxed, black_box_parts};
/// let (x, y, z) = ([0u8, 1, 1], [1u8, 0, 1], [0u8, 0, 1]);
/// let boxed = black_box_parts(&[&x, &y, &z], &[0, 1, 0])?;
/// assert_eq!(boxed[0], Boxed { runs: vec![vec![0, 2, 3]], alphabet: 4 }); // 2·x + z
/// assert_eq!(boxed[1], Boxed { runs: vec![vec![1, 0, 1]], alphabet: 2 }); // y alone
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn black_box_parts<R: Runs + ?Sized>(vars: &[&R], parts: &[usize]) -> Result<Vec<Boxed>> {
    let cols = columns(vars, "variables", 1)?;
    box_parts(&cols, parts)
}

/// [`black_box_parts`] on columns.
pub(crate) fn box_parts(cols: &[Column], parts: &[usize]) -> Result<Vec<Boxed>> {
    let k = check_parts(parts, cols.len())?;
    members(parts, k)
        .iter()
        .map(|m| {
            if let [only] = m.as_slice() {
                Ok(Boxed {
                    runs: cols[*only].runs.clone(),
                    alphabet: cols[*only].alphabet,
                })
            } else {
                let sub: Vec<&Column> = m.iter().map(|&i| &cols[i]).collect();
                box_columns(&sub, &vec![1; m.len()], &vec![0; m.len()])
            }
        })
        .collect()
}
