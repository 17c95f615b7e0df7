//! The measures `entrobot analyze` computes only on request, beyond its defaults: the
//! relative and cross entropy between the label distributions of two columns, the transfer
//! entropy given condition columns, the predictive information with separate past and future
//! lengths, and the integration of the analysed columns with its evidence over every
//! partitioning. Their joint spaces are checked before anything is counted, as the defaults'.

use entrobot_info::{self as info, Ensemble, InfoError, SymbolMap};
use serde::Serialize;

use super::sampling::{Column, Sampling, TooLarge};

/// The predictive information of one column.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Predictive {
    /// Symbols of the past block.
    pub past: usize,
    /// Symbols of the future block.
    pub future: usize,
    /// `I(x^(past); x^(future))` between each window's first `past` symbols and the `future`
    /// symbols that follow, in bits.
    pub value: f64,
}

/// The integration of the analysed columns (taken as the variables of one system, a row its
/// joint state).
#[derive(Debug, Clone, Serialize)]
pub struct IntegrationReport {
    /// The columns, in the order analysed.
    pub columns: Vec<String>,
    /// Multi-information `Σ H(X_i) − H(X_1, …, X_n)`, in bits.
    pub integration: f64,
    /// Partitionings of the columns into two or more parts the evidence was taken over.
    pub partitionings: u64,
    /// The mean over the rows of the least evidence of integration of each row over those
    /// partitionings, in bits.
    pub evidence_min_mean: f64,
    /// The mean over the rows of the greatest evidence of integration of each row.
    pub evidence_max_mean: f64,
    /// The fraction of rows whose least evidence is positive: rows that no cut of the columns
    /// explains as well as the whole does.
    pub integrated_fraction: f64,
    /// Set when fewer than [`super::MIN_OBSERVATIONS_PER_STATE`] rows per joint state.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub undersampled: Option<Sampling>,
}

/// Runs of symbols as an ensemble.
pub(crate) fn ensemble(runs: &[Vec<u32>]) -> Ensemble<'_, u32> {
    Ensemble::new(runs.iter().map(Vec::as_slice).collect())
}

/// `(D(P ‖ Q), H(P, Q))` of the label distributions of columns `p` and `q`, labels matched by
/// their text (a label only `q` has counts 0 in `P`): `+∞` where `q` never shows a label `p`
/// shows.
pub(crate) fn divergence(p: &Column, q: &Column) -> Result<(f64, f64), InfoError> {
    let mut map = SymbolMap::new();
    let ids_p: Vec<u32> = p.1.iter().map(|l| map.intern(l)).collect();
    let ids_q: Vec<u32> = q.1.iter().map(|l| map.intern(l)).collect();
    let remap = |runs: &[Vec<u32>], ids: &[u32]| -> Vec<Vec<u32>> {
        runs.iter()
            .map(|r| r.iter().map(|&s| ids[s as usize]).collect())
            .collect()
    };
    let (rp, rq) = (remap(&p.2, &ids_p), remap(&q.2, &ids_q));
    let (ep, eq) = (ensemble(&rp), ensemble(&rq));
    // The toolkit's NaN (Inform's convention for an unbounded divergence) is +∞ here.
    let d = info::relative_entropy(&ep, &eq)?;
    let d = if d.is_nan() { f64::INFINITY } else { d };
    Ok((d, info::cross_entropy(&ep, &eq)?))
}

/// The conditional transfer entropy `a → b` given the condition columns, target history `k`.
pub(crate) fn conditional_te(
    a: &Column,
    b: &Column,
    conditions: &[Column],
    k: usize,
) -> Result<f64, InfoError> {
    let cs: Vec<Ensemble<'_, u32>> = conditions.iter().map(|c| ensemble(&c.2)).collect();
    let refs: Vec<&Ensemble<'_, u32>> = cs.iter().collect();
    info::transfer_entropy_given(&ensemble(&a.2), &ensemble(&b.2), &refs, k)
}

/// Windows of `span` symbols over runs of these lengths.
fn windows(lengths: &[u64], span: usize) -> u64 {
    lengths
        .iter()
        .map(|&n| n.saturating_sub((span as u64).saturating_sub(1)))
        .sum()
}

/// The sampling of the conditional TE `a → b` (`K_b^(k+1) · K_a · Π K_c` joint states), or
/// which space is too large.
pub(crate) fn conditional_te_sampling(
    a: &Column,
    b: &Column,
    conditions: &[Column],
    k: usize,
    lengths: &[u64],
) -> Result<Sampling, TooLarge> {
    let too_large = || {
        TooLarge(format!(
            "columns `{}` -> `{}` given {}: conditional transfer entropy with history k = {k}",
            a.0,
            b.0,
            names(conditions)
        ))
    };
    let size = |c: &Column| c.1.len().max(1) as u64;
    let mut states = size(b).checked_pow(k as u32 + 1).ok_or_else(too_large)?;
    for c in std::iter::once(a).chain(conditions) {
        states = states.checked_mul(size(c)).ok_or_else(too_large)?;
    }
    Ok(Sampling {
        joint_states: states,
        observations: windows(lengths, k + 1),
    })
}

/// The predictive information of a column and its sampling (`K^(past + future)`).
pub(crate) fn predictive_sampling(
    c: &Column,
    past: usize,
    future: usize,
    lengths: &[u64],
) -> Result<Sampling, TooLarge> {
    let span = past + future;
    let states = (c.1.len().max(1) as u64)
        .checked_pow(span as u32)
        .ok_or_else(|| {
            TooLarge(format!(
                "column `{}` ({} labels): predictive information with past {past} and future {future}",
                c.0,
                c.1.len()
            ))
        })?;
    Ok(Sampling {
        joint_states: states,
        observations: windows(lengths, span),
    })
}

/// The predictive information of a column.
pub(crate) fn predictive(
    x: &Ensemble<'_, u32>,
    past: usize,
    future: usize,
) -> Result<Predictive, InfoError> {
    let value = info::predictive_information_past_future(x, past, future)?;
    Ok(Predictive {
        past,
        future,
        value,
    })
}

/// The sampling of the columns' joint state (`Π K_i` states, one observation per row).
pub(crate) fn integration_sampling(
    columns: &[Column],
    lengths: &[u64],
) -> Result<Sampling, TooLarge> {
    let mut states = 1u64;
    for c in columns {
        states = states
            .checked_mul(c.1.len().max(1) as u64)
            .ok_or_else(|| TooLarge(format!("columns {}: integration", names(columns))))?;
    }
    Ok(Sampling {
        joint_states: states,
        observations: windows(lengths, 1),
    })
}

/// Integration of the columns and the summary of their evidence of integration.
pub(crate) fn integration(
    columns: &[Column],
    sampling: Sampling,
) -> Result<IntegrationReport, InfoError> {
    let es: Vec<Ensemble<'_, u32>> = columns.iter().map(|c| ensemble(&c.2)).collect();
    let refs: Vec<&Ensemble<'_, u32>> = es.iter().collect();
    let total = info::integration(&refs)?;
    let ev = info::integration_evidence(&refs)?;
    let rows = ev.min.len().max(1) as f64;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / rows;
    Ok(IntegrationReport {
        columns: columns.iter().map(|c| c.0.clone()).collect(),
        integration: total,
        partitionings: info::partitions(columns.len()).count() as u64 - 1,
        evidence_min_mean: mean(&ev.min),
        evidence_max_mean: mean(&ev.max),
        integrated_fraction: ev.min.iter().filter(|&&e| e > 0.0).count() as f64 / rows,
        undersampled: sampling.is_undersampled().then_some(sampling),
    })
}

/// `` `a`, `b` `` of the columns.
pub(crate) fn names(columns: &[Column]) -> String {
    columns
        .iter()
        .map(|c| format!("`{}`", c.0))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A value with four decimals, `inf` when infinite.
pub(crate) fn bits(v: f64) -> String {
    if v.is_infinite() {
        "inf".to_string()
    } else {
        format!("{v:.4}")
    }
}
