//! Separable information (Lizier, Prokopenko & Zomaya 2010; Inform's `inform_separable_info`):
//! how much of a target's next state its own past and each source, taken *separately*, account
//! for.

use crate::entropy::clean;
use crate::error::{InfoError, Result};
use crate::local::{local_active_information, local_transfer_entropy};
use crate::measures::{active_information, transfer_entropy};
use crate::symbol::Runs;

fn need_sources(n: usize) -> Result<()> {
    if n == 0 {
        Err(InfoError::TooFewVariables {
            what: "sources",
            need: 1,
            got: 0,
        })
    } else {
        Ok(())
    }
}

/// Separable information into `target` from `sources`, target history `k`, in bits: the
/// active information of the target plus the transfer entropy from each source,
/// `S = A(target; k) + Σ_i T(source_i → target; k)`, over the `n − k` windows of each run
/// (the definitions of [`active_information`] and [`transfer_entropy`]). Unlike either, it can
/// be larger than the target's entropy: the terms overlap.
///
/// # Errors
/// [`InfoError::TooFewVariables`] without a source; otherwise as [`active_information`] and
/// [`transfer_entropy`] (every source aligned with the target).
///
/// ```
/// use entrobot_info as info;
/// let source = [0u8, 1, 1, 0, 1, 0, 0, 1, 1, 1, 0, 0];
/// let mut target = vec![0u8];
/// target.extend_from_slice(&source[..11]); // the source, one step later
/// let s = info::separable_information(&[&source], &target, 1)?;
/// let parts = info::active_information(&target, 1)? + info::transfer_entropy(&source, &target, 1)?;
/// assert!((s - parts).abs() < 1e-12);
/// # Ok::<(), info::InfoError>(())
/// ```
pub fn separable_information<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    sources: &[&R1],
    target: &R2,
    k: usize,
) -> Result<f64> {
    need_sources(sources.len())?;
    let mut s = active_information(target, k)?;
    for src in sources {
        s += transfer_entropy(*src, target, k)?;
    }
    Ok(clean(s))
}

/// Local separable information into `target` from `sources`, target history `k`, in bits: one
/// value per window (`n − k` per run, runs in order), the local active information plus each
/// source's local transfer entropy. Their mean is [`separable_information`]. Local values can
/// be negative (misinformative).
///
/// # Errors
/// As [`separable_information`].
///
/// ```
/// use entrobot_info as info;
/// let (a, b) = ([0u8, 1, 1, 0, 1, 0, 0, 1], [1u8, 1, 0, 1, 0, 0, 1, 0]);
/// let target = [0u8, 0, 1, 1, 1, 0, 0, 1];
/// let local = info::local_separable_information(&[&a, &b], &target, 2)?;
/// let mean = local.iter().sum::<f64>() / local.len() as f64;
/// assert_eq!(local.len(), 6);
/// assert!((mean - info::separable_information(&[&a, &b], &target, 2)?).abs() < 1e-12);
/// # Ok::<(), info::InfoError>(())
/// ```
pub fn local_separable_information<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    sources: &[&R1],
    target: &R2,
    k: usize,
) -> Result<Vec<f64>> {
    need_sources(sources.len())?;
    let mut s = local_active_information(target, k)?;
    for src in sources {
        let te = local_transfer_entropy(*src, target, k)?;
        for (v, t) in s.iter_mut().zip(te) {
            *v += t;
        }
    }
    for v in &mut s {
        *v = clean(*v);
    }
    Ok(s)
}
