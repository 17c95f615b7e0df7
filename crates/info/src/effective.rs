//! Effective information of a transition probability matrix (Inform's `inform_effective_info`;
//! Hoel, Albantakis & Tononi, PNAS 2013; Hoel, "When the map is better than the territory",
//! 2017), in bits.

use crate::entropy::clean;
use crate::error::{InfoError, Result};

/// `Ok` if `p` is a probability vector: finite, non-negative entries summing to 1 within 1e-6.
fn check_distribution(p: &[f64], what: &'static str, index: usize) -> Result<()> {
    let bad = |reason: String| InfoError::InvalidDistribution {
        what,
        index,
        reason,
    };
    if let Some((j, &v)) = p
        .iter()
        .enumerate()
        .find(|(_, v)| !v.is_finite() || **v < 0.0)
    {
        return Err(bad(format!(
            "entry {j} is {v}: probabilities must be finite and non-negative"
        )));
    }
    let sum: f64 = p.iter().sum();
    if (sum - 1.0).abs() > 1e-6 {
        return Err(bad(format!("entries sum to {sum}, not 1")));
    }
    Ok(())
}

/// Effective information of a transition probability matrix under an intervention
/// distribution (uniform if `None`), in bits: `EI = Σ_i p_i · D(tpm_i ‖ e)`, the mean
/// Kullback–Leibler divergence of the rows from the effect distribution `e = Σ_i p_i · tpm_i`
/// (Inform's `inform_effective_info`; Hoel et al.). It is the mutual information between the
/// state set with distribution `p` and the state that follows.
///
/// # Errors
/// [`InfoError::InvalidParameter`] for an empty matrix; [`InfoError::MismatchedLengths`] if it
/// is not square or the intervention has another size; [`InfoError::InvalidDistribution`] if a
/// row or the intervention is not a probability vector (finite, non-negative, summing to 1
/// within 1e-6).
///
/// ```
/// use entrobot_info::effective_information;
/// // A permutation of 4 states: every cause has its own effect, 2 bits.
/// let perm = [[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0]];
/// assert_eq!(effective_information(&perm, None)?, 2.0);
/// let noisy = [[0.2, 0.8], [0.75, 0.25]];
/// let ei = effective_information(&noisy, Some(&[0.25, 0.75]))?;
/// assert!((ei - 0.174227).abs() < 1e-6);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn effective_information<Row: AsRef<[f64]>>(
    tpm: &[Row],
    intervention: Option<&[f64]>,
) -> Result<f64> {
    let n = tpm.len();
    if n == 0 {
        return Err(InfoError::InvalidParameter {
            name: "tpm size",
            value: 0,
            reason: "a transition matrix needs at least one state",
        });
    }
    for (i, row) in tpm.iter().enumerate() {
        let row = row.as_ref();
        if row.len() != n {
            return Err(InfoError::MismatchedLengths {
                left: n,
                right: row.len(),
            });
        }
        check_distribution(row, "TPM row", i)?;
    }
    let uniform;
    let p = match intervention {
        Some(p) => {
            if p.len() != n {
                return Err(InfoError::MismatchedLengths {
                    left: n,
                    right: p.len(),
                });
            }
            check_distribution(p, "intervention", 0)?;
            p
        }
        None => {
            uniform = vec![1.0 / n as f64; n];
            &uniform[..]
        }
    };
    let mut effect = vec![0.0; n];
    for (pi, row) in p.iter().zip(tpm) {
        for (e, &q) in effect.iter_mut().zip(row.as_ref()) {
            *e += pi * q;
        }
    }
    let mut ei = 0.0;
    for (pi, row) in p.iter().zip(tpm) {
        if *pi == 0.0 {
            continue;
        }
        let kl: f64 = row
            .as_ref()
            .iter()
            .zip(&effect)
            .filter(|(q, _)| **q > 0.0)
            .map(|(q, e)| q * (q / e).log2())
            .sum();
        ei += pi * kl;
    }
    Ok(clean(ei.max(0.0)))
}
