//! The columns and joint spaces of `entrobot analyze`: which columns hold continuous numbers
//! rather than labels, and how well each measure is sampled — its joint alphabet against its
//! observations — decided before anything is counted.

use std::collections::BTreeMap;

use serde::Serialize;

/// A column with more distinct values than this, all numbers, is taken for a continuous
/// measurement rather than labels.
pub const MAX_LABELS: usize = 1000;

/// A column of numbers in which at least this fraction of the rows (within each run) holds a
/// value of its own is a counter or a measurement (`t`, an id), not labels.
pub const DISTINCT_FRACTION: f64 = 0.9;

/// … provided it has more distinct values than this (a tiny file of `1, 2, 3` is labels).
pub const MIN_DISTINCT_CONTINUOUS: usize = 20;

/// A measure is marked undersampled when it has fewer observations than this many per joint
/// state (its joint alphabet: the product of its variables' alphabets, a window of `L`
/// symbols counting `K^L` states).
pub const MIN_OBSERVATIONS_PER_STATE: u64 = 10;

/// How a measure was sampled: its joint alphabet against its observations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Sampling {
    /// Joint states the measure's histogram may hold.
    pub joint_states: u64,
    /// Observations (windows) it was estimated from.
    pub observations: u64,
}

impl Sampling {
    /// Fewer than [`MIN_OBSERVATIONS_PER_STATE`] observations per joint state.
    pub fn is_undersampled(&self) -> bool {
        (self.observations as u128)
            < (self.joint_states as u128) * MIN_OBSERVATIONS_PER_STATE as u128
    }
}

/// An undersampled measure: one value, or the block entropies (one entry per length).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(untagged)]
pub enum Undersampled {
    /// A single value.
    One(Sampling),
    /// `H(1) … H(L)`: `None` where a length has enough observations.
    Blocks(Vec<Option<Sampling>>),
}

/// A column to analyse: its name, its labels (in symbol order) and its symbols, per run.
pub(crate) type Column = (String, Vec<String>, Vec<Vec<u32>>);

/// A pair's key (`"a->b"`), its columns' indices and each measure's sampling.
pub(crate) type PairPlan = (String, (usize, usize), Vec<(&'static str, Sampling)>);

/// A joint space of more than 2^64 states: which columns and which measure, in words.
#[derive(Debug)]
pub(crate) struct TooLarge(pub(crate) String);

/// The joint spaces of one column's measures.
pub(crate) struct ColumnPlan {
    /// `H(X)`.
    entropy: Sampling,
    /// `H(1) … H(L)`.
    blocks: Vec<Sampling>,
    /// Entropy rate and active information (windows of `k + 1`).
    rate: Sampling,
    /// Excess entropy (windows of `2k`).
    excess: Sampling,
}

impl ColumnPlan {
    pub(crate) fn undersampled(&self) -> BTreeMap<&'static str, Undersampled> {
        let mut m = BTreeMap::new();
        for (key, s) in [
            ("entropy", self.entropy),
            ("entropy_rate", self.rate),
            ("active_information", self.rate),
            ("excess_entropy", self.excess),
        ] {
            if s.is_undersampled() {
                m.insert(key, Undersampled::One(s));
            }
        }
        if self.blocks.iter().any(Sampling::is_undersampled) {
            let blocks = self
                .blocks
                .iter()
                .map(|s| s.is_undersampled().then_some(*s))
                .collect();
            m.insert("block_entropy", Undersampled::Blocks(blocks));
        }
        m
    }
}

/// Every measure's joint space, per column and per ordered pair (`"a->b"`, the pair's column
/// indices, each measure's sampling).
pub(crate) struct Plans {
    pub(crate) columns: Vec<ColumnPlan>,
    pub(crate) pairs: Vec<PairPlan>,
}

/// The joint spaces of every measure, or the first that has more than 2^64 states (which
/// the toolkit would refuse only after counting the measures before it).
pub(crate) fn plan_spaces(
    symbols: &[Column],
    max_block: usize,
    k: usize,
    lengths: &[u64],
) -> Result<Plans, TooLarge> {
    // Windows of `span` symbols over the runs.
    let windows = |span: usize| -> u64 {
        lengths
            .iter()
            .map(|&n| n.saturating_sub((span as u64).saturating_sub(1)))
            .sum()
    };
    let too_large = TooLarge;
    let pow = |base: usize, exp: usize| (base.max(1) as u64).checked_pow(exp as u32);
    let mut columns = Vec::new();
    for (name, labels, _) in symbols {
        let kk = labels.len();
        let at = |what: String| too_large(format!("column `{name}` ({kk} labels): {what}"));
        let mut blocks = Vec::new();
        for l in 1..=max_block {
            let states = pow(kk, l).ok_or_else(|| at(format!("block entropy H({l})")))?;
            blocks.push(Sampling {
                joint_states: states,
                observations: windows(l),
            });
        }
        let rate =
            pow(kk, k + 1).ok_or_else(|| at(format!("entropy rate with history k = {k}")))?;
        let excess =
            pow(kk, 2 * k).ok_or_else(|| at(format!("excess entropy with history k = {k}")))?;
        columns.push(ColumnPlan {
            entropy: Sampling {
                joint_states: kk.max(1) as u64,
                observations: windows(1),
            },
            blocks,
            rate: Sampling {
                joint_states: rate,
                observations: windows(k + 1),
            },
            excess: Sampling {
                joint_states: excess,
                observations: windows(2 * k),
            },
        });
    }
    let mut pairs = Vec::new();
    for (a, (na, la, _)) in symbols.iter().enumerate() {
        for (b, (nb, lb, _)) in symbols.iter().enumerate() {
            if a == b {
                continue;
            }
            let at = |what: &str| {
                too_large(format!(
                    "columns `{na}` -> `{nb}` ({} and {} labels): {what}",
                    la.len(),
                    lb.len()
                ))
            };
            let (ka, kb) = (la.len().max(1) as u64, lb.len().max(1) as u64);
            let joint = ka.checked_mul(kb).ok_or_else(|| at("joint distribution"))?;
            let te = pow(lb.len(), k + 1)
                .and_then(|s| s.checked_mul(ka))
                .ok_or_else(|| at(&format!("transfer entropy with history k = {k}")))?;
            let one = Sampling {
                joint_states: joint,
                observations: windows(1),
            };
            let te = Sampling {
                joint_states: te,
                observations: windows(k + 1),
            };
            pairs.push((
                format!("{na}->{nb}"),
                (a, b),
                vec![
                    ("mutual_information", one),
                    ("conditional_entropy", one),
                    ("transfer_entropy", te),
                ],
            ));
        }
    }
    // The pairs' map is sorted by key: keep the order of the maps for the same results.
    Ok(Plans { columns, pairs })
}

/// Why a column of numbers looks like a continuous measurement rather than labels.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Continuity {
    /// Some of its numbers are not integers (a column of labels named by number holds
    /// integers).
    NonInteger,
    /// Nearly every row (within each run) has a value of its own, or more than
    /// [`MAX_LABELS`] values: a counter, an id or a measurement; why, in words.
    Distinct(String),
}

/// `Some` when every value of the column is a finite number and either some are not
/// integers, or more than [`MAX_LABELS`] values are distinct, or the values distinct within
/// each run of `groups` make up at least [`DISTINCT_FRACTION`] of the rows (and more than
/// [`MIN_DISTINCT_CONTINUOUS`] of them).
pub(crate) fn continuity(values: &[String], groups: &[Vec<usize>]) -> Option<Continuity> {
    let mut integers = true;
    for v in values {
        match v.parse::<f64>() {
            Ok(x) if x.is_finite() => integers &= x.fract() == 0.0,
            _ => return None,
        }
    }
    let distinct: std::collections::HashSet<&str> = values.iter().map(String::as_str).collect();
    if distinct.len() > MAX_LABELS {
        return Some(Continuity::Distinct(format!(
            "{} distinct numbers (over {MAX_LABELS})",
            distinct.len()
        )));
    }
    let within_runs: usize = groups
        .iter()
        .map(|g| {
            g.iter()
                .map(|&row| values[row].as_str())
                .collect::<std::collections::HashSet<_>>()
                .len()
        })
        .sum();
    let rows = values.len();
    if within_runs > MIN_DISTINCT_CONTINUOUS
        && within_runs as f64 >= DISTINCT_FRACTION * rows as f64
    {
        let runs = if groups.len() > 1 {
            " (within runs)"
        } else {
            ""
        };
        return Some(Continuity::Distinct(format!(
            "{within_runs} distinct numbers in {rows} rows{runs}"
        )));
    }
    (!integers).then_some(Continuity::NonInteger)
}
