//! Integration measures over several variables (Inform's `inform_integration_evidence` and
//! `inform_integration_evidence_part`; Biehl, Ikegami & Polani 2016): how much the joint state
//! of a system says beyond its parts, at each time step.
//!
//! For a partitioning of the variables into parts `P_1 … P_m`, the *evidence of integration* at
//! time `t` is the local multi-information of the parts,
//! `log2 p(x_t) / Π_j p(x_t^{P_j})`, with the probabilities estimated from all time steps of
//! all runs (pooled). It is positive where the whole is more likely than its parts taken
//! independently. Its mean over the finest partitioning is the multi-information (total
//! correlation) of the variables, [`integration`].

use crate::blackbox::box_parts;
use crate::columns::{Column, columns, histogram, joint_codes};
use crate::entropy::clean;
use crate::error::{InfoError, Result};
use crate::partition::{check_parts, partitions};
use crate::symbol::Runs;

/// The most variables [`integration_evidence`] accepts: it visits every partitioning, and
/// there are Bell(n) of them.
pub const INTEGRATION_MAX_VARIABLES: usize = 12;

/// Local evidence of integration of `cols` for the partitioning `parts`, one value per time step.
fn evidence_of(cols: &[Column], parts: &[usize]) -> Result<Vec<f64>> {
    let boxed = box_parts(cols, parts)?;
    let flat: Vec<Vec<u64>> = cols.iter().map(Column::flat).collect();
    let len = flat[0].len();
    let refs: Vec<&[u64]> = flat.iter().map(Vec::as_slice).collect();
    let (joint, k) = joint_codes(&refs, len);
    let joint_counts = histogram(&joint, k);
    let part_counts: Vec<(Vec<u64>, Vec<u64>)> = boxed
        .iter()
        .map(|b| {
            let f: Vec<u64> = b.runs.iter().flatten().copied().collect();
            let (codes, k) = joint_codes(&[&f], len);
            let h = histogram(&codes, k);
            (codes, h)
        })
        .collect();
    let n = len as f64;
    Ok((0..len)
        .map(|t| {
            let mut e = (joint_counts[joint[t] as usize] as f64 / n).log2();
            for (codes, h) in &part_counts {
                e -= (h[codes[t] as usize] as f64 / n).log2();
            }
            clean(e)
        })
        .collect())
}

/// The minimum and maximum, at each time step, of the evidence of integration over every
/// partitioning of the variables into at least two parts.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegrationEvidence {
    /// The least evidence at each time step (all runs in order), in bits.
    pub min: Vec<f64>,
    /// The greatest evidence at each time step, in bits.
    pub max: Vec<f64>,
}

/// Local evidence of integration of `vars` for one partitioning (`parts[i]` is the part of
/// variable `i`, labels `0..k`, see [`crate::partitions`]; `None` is the finest, every
/// variable its own part), in bits, one value per time step (all runs in order).
///
/// # Errors
/// [`InfoError::TooFewVariables`] for fewer than two variables; [`InfoError::EmptySeries`],
/// [`InfoError::MismatchedLengths`] if the variables' runs differ or `parts` has another
/// length; [`InfoError::InvalidPartition`]; [`InfoError::StateSpaceTooLarge`] if a part's
/// joint alphabet exceeds `u64`.
///
/// ```
/// use entrobot_info::integration_evidence_part;
/// let (x, y, z) = ([1u8, 1, 0], [1u8, 0, 1], [0u8, 1, 1]);
/// let e = integration_evidence_part(&[&x, &y, &z], Some(&[0, 1, 1]))?;
/// // p(xyz) = 1/3 and p(x) p(yz) = 2/3 · 1/3 at the first step: log2 1.5.
/// assert!((e[0] - 1.5f64.log2()).abs() < 1e-12);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn integration_evidence_part<R: Runs + ?Sized>(
    vars: &[&R],
    parts: Option<&[usize]>,
) -> Result<Vec<f64>> {
    let cols = columns(vars, "variables", 2)?;
    let finest: Vec<usize> = (0..cols.len()).collect();
    let parts = parts.unwrap_or(&finest);
    check_parts(parts, cols.len())?;
    evidence_of(&cols, parts)
}

/// Minimum and maximum local evidence of integration of `vars` over all their partitionings
/// into two or more parts (Inform's `inform_integration_evidence`), in bits, one value per time
/// step. A positive minimum at `t` means that no way of cutting the system explains that step
/// as well as the whole does.
///
/// The number of partitionings is the Bell number of the number of variables (52 for 5, 4 140
/// for 8): the cost grows accordingly, and at most [`INTEGRATION_MAX_VARIABLES`] are accepted.
///
/// # Errors
/// As [`integration_evidence_part`]; [`InfoError::InvalidParameter`] for more than
/// [`INTEGRATION_MAX_VARIABLES`] variables.
///
/// ```
/// use entrobot_info::integration_evidence;
/// let x = [0u8, 1, 1, 0, 1, 0];
/// // Three copies of one series: every cut loses information at every step.
/// let ev = integration_evidence(&[&x, &x, &x])?;
/// assert!(ev.min.iter().all(|&e| e > 0.0));
/// assert!(ev.min.iter().zip(&ev.max).all(|(lo, hi)| lo <= hi));
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn integration_evidence<R: Runs + ?Sized>(vars: &[&R]) -> Result<IntegrationEvidence> {
    let cols = columns(vars, "variables", 2)?;
    if cols.len() > INTEGRATION_MAX_VARIABLES {
        return Err(InfoError::InvalidParameter {
            name: "variables",
            value: cols.len() as u64,
            reason: "at most 12 variables (Bell(12) = 4 213 597 partitionings)",
        });
    }
    let len: usize = cols[0].runs.iter().map(Vec::len).sum();
    let mut ev = IntegrationEvidence {
        min: vec![f64::INFINITY; len],
        max: vec![f64::NEG_INFINITY; len],
    };
    for parts in partitions(cols.len()).skip(1) {
        let e = evidence_of(&cols, &parts)?;
        for ((lo, hi), v) in ev.min.iter_mut().zip(ev.max.iter_mut()).zip(e) {
            *lo = lo.min(v);
            *hi = hi.max(v);
        }
    }
    Ok(ev)
}

/// Integration (multi-information, total correlation) of `vars`, in bits:
/// `Σ_i H(X_i) − H(X_1, …, X_n)`, the mean of the finest [`integration_evidence_part`]. Zero
/// exactly when the variables are independent (in the sample).
///
/// # Errors
/// As [`integration_evidence_part`].
///
/// ```
/// use entrobot_info::integration;
/// let x = [0u8, 1, 1, 0];
/// let y = [0u8, 1, 0, 1];
/// assert_eq!(integration(&[&x, &y])?, 0.0); // independent
/// assert_eq!(integration(&[&x, &x, &x])?, 2.0); // 3·H(x) − H(x)
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn integration<R: Runs + ?Sized>(vars: &[&R]) -> Result<f64> {
    let e = integration_evidence_part(vars, None)?;
    let mean = e.iter().sum::<f64>() / e.len().max(1) as f64;
    Ok(clean(mean.max(0.0)))
}
