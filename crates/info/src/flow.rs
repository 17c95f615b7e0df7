//! Information flow between groups of variables (Inform's `inform_information_flow`; Ay &
//! Polani 2008), in its observational form: computed from the observed joint states, without
//! interventions.

use crate::columns::{Column, check_same_shape, columns, joint_entropy};
use crate::entropy::clean;
#[cfg(doc)]
use crate::error::InfoError;
use crate::error::Result;
use crate::symbol::Runs;

/// Information flow from the variables `source` to the variables `target` given the
/// `background` variables, in bits: the same-time conditional mutual information
/// `I(A; B | S)` of the joint state `A` of the sources, `B` of the targets and `S` of the
/// background, all time steps of all runs pooled; without background, the mutual information
/// `I(A; B)`. This is what Inform's `inform_information_flow` computes from observations (it
/// does not intervene on the system).
///
/// # Errors
/// [`InfoError::TooFewVariables`] without a source or without a target;
/// [`InfoError::EmptySeries`] for a variable without a symbol;
/// [`InfoError::MismatchedLengths`] if the variables' runs differ.
///
/// ```
/// use entrobot_info::information_flow;
/// let a = [1u8, 1, 1, 0, 0, 0];
/// let b = [0u8, 0, 0, 1, 1, 1];
/// let s = [0u8, 0, 1, 1, 0, 0];
/// assert!((information_flow(&[&a], &[&b], &[])? - 1.0).abs() < 1e-12);
/// assert!((information_flow(&[&a], &[&b], &[&s])? - 1.0).abs() < 1e-12);
/// assert_eq!(information_flow(&[&s], &[&a], &[&b])?, 0.0); // b already tells a
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn information_flow<R: Runs + ?Sized>(
    source: &[&R],
    target: &[&R],
    background: &[&R],
) -> Result<f64> {
    let a = columns(source, "source variables", 1)?;
    let b = columns(target, "target variables", 1)?;
    let s = columns(background, "background variables", 0)?;
    check_same_shape(&a[0], &b[0])?;
    if let Some(s0) = s.first() {
        check_same_shape(&a[0], s0)?;
    }
    let flat = |cols: &[Column]| cols.iter().map(Column::flat).collect::<Vec<_>>();
    let (fa, fb, fs) = (flat(&a), flat(&b), flat(&s));
    let len = fa[0].len();
    let h = |groups: &[&Vec<Vec<u64>>]| {
        let cols: Vec<&[u64]> = groups
            .iter()
            .flat_map(|g| g.iter().map(Vec::as_slice))
            .collect();
        joint_entropy(&cols, len)
    };
    // I(A; B | S) = H(A, S) + H(B, S) − H(A, B, S) − H(S); H(∅) = 0.
    let flow = h(&[&fa, &fs]) + h(&[&fb, &fs]) - h(&[&fa, &fb, &fs]) - h(&[&fs]);
    Ok(clean(flow.max(0.0)))
}
