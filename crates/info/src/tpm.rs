//! Transition probability matrices of series (Inform's `inform_tpm`).
//!
//! A transition probability matrix (TPM) of `n` states is `n` rows of `n` probabilities:
//! `tpm[i][j] = P(x_{t+1} = j | x_t = i)`; [`crate::effective_information`] measures one.

use crate::error::{InfoError, Result};
use crate::symbol::{Runs, Symbol, infer_alphabet};

/// The largest alphabet [`transition_matrix`] accepts (the matrix has its square of entries).
pub const TPM_MAX_STATES: u64 = 1 << 12;

/// The empirical transition probability matrix of a series or ensemble: row `i` is the
/// distribution of the symbol after each occurrence of `i` (transitions within runs only, all
/// runs pooled), over the alphabet `0..b` (declared with [`crate::Ensemble::with_alphabet`], else
/// `max(2, max + 1)`).
///
/// A state that is never followed by another (it occurs only at the ends of runs, or not at
/// all) has a row of zeros: the matrix is then not stochastic, and [`crate::effective_information`]
/// refuses it (Inform returns the same matrix with its `INFORM_ETPMROW` error).
///
/// # Errors
/// [`InfoError::EmptySeries`] without a symbol; [`InfoError::WindowTooLong`] if no run has two
/// symbols; [`InfoError::InvalidParameter`] if the alphabet exceeds [`TPM_MAX_STATES`].
///
/// ```
/// use entrobot_info::transition_matrix;
/// let tpm = transition_matrix(&[0u8, 0, 1, 1, 0, 1, 0, 1, 1, 1])?;
/// assert_eq!(tpm, [[0.25, 0.75], [0.4, 0.6]]);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn transition_matrix<R: Runs + ?Sized>(series: &R) -> Result<Vec<Vec<f64>>> {
    let b = infer_alphabet(series)?;
    if b > TPM_MAX_STATES {
        return Err(InfoError::InvalidParameter {
            name: "alphabet",
            value: b,
            reason: "a transition matrix is limited to 4096 states",
        });
    }
    let runs = series.run_slices();
    let longest = runs.iter().map(|r| r.len()).max().unwrap_or(0);
    if longest < 2 {
        return Err(InfoError::WindowTooLong { window: 2, longest });
    }
    let b = b as usize;
    let mut counts = vec![vec![0u64; b]; b];
    for r in &runs {
        for w in r.windows(2) {
            counts[w[0].to_u64() as usize][w[1].to_u64() as usize] += 1;
        }
    }
    Ok(counts
        .into_iter()
        .map(|row| {
            let n: u64 = row.iter().sum();
            row.iter()
                .map(|&c| if n == 0 { 0.0 } else { c as f64 / n as f64 })
                .collect()
        })
        .collect())
}
