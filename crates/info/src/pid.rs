//! Partial information decomposition (Williams & Beer 2010, "Nonnegative decomposition of
//! multivariate information"; Inform's `inform_pid`): the information that sources carry about
//! a stimulus, split over the redundancy lattice with the `I_min` redundancy measure.
//!
//! A lattice node is an *antichain* of source sets — sets of source indices none of which
//! contains another — such as `{0}{1}` (what sources 0 and 1 both carry: redundancy), `{0}`
//! (source 0), `{0,1}` (sources 0 and 1 jointly). Node `α` is below `β` when every set of `β`
//! contains a set of `α`. For each node, `I_min(α) = Σ_s p(s) min_{A∈α} I(S = s; A)` with the
//! specific information `I(S = s; A) = Σ_a p(a | s) log2 p(s | a) / p(s)`, and the partial
//! information `π(α) = I_min(α) − Σ_s p(s) max_{β ≺ α} min_{B∈β} I(S = s; B)` over the nodes
//! `β` directly below `α`. The `π` of all nodes sum to `I(S; all sources)`, the `I_min` of the
//! top node.

use crate::columns::{Column, check_same_shape, column, columns, histogram, joint_codes};
use crate::entropy::clean;
use crate::error::{InfoError, Result};
use crate::symbol::Runs;

/// The most sources [`pid`] accepts (4 sources give 166 lattice nodes, 5 would give 7 579).
pub const PID_MAX_SOURCES: usize = 4;

/// One node of the redundancy lattice.
#[derive(Debug, Clone, PartialEq)]
pub struct PidNode {
    /// The antichain: sets of source indices (each sorted), in increasing order of their bit
    /// masks (source `i` is bit `i`).
    pub sources: Vec<Vec<usize>>,
    /// `I_min` of the node, in bits.
    pub imin: f64,
    /// Partial information of the node, in bits.
    pub pi: f64,
    /// Indices (in [`PidLattice::nodes`]) of the nodes directly below.
    pub below: Vec<usize>,
    /// Indices of the nodes directly above.
    pub above: Vec<usize>,
}

/// The redundancy lattice of a decomposition, its nodes in a topological order: every node
/// after the nodes below it, the bottom (`{0}{1}…`, all sources' redundancy) first and the top
/// (`{0,1,…}`, all sources jointly) last.
#[derive(Debug, Clone, PartialEq)]
pub struct PidLattice {
    /// The nodes.
    pub nodes: Vec<PidNode>,
}

impl PidLattice {
    /// The bottom node: the redundancy of all sources.
    pub fn bottom(&self) -> &PidNode {
        &self.nodes[0]
    }

    /// The top node: its `I_min` is `I(S; all sources)`.
    pub fn top(&self) -> &PidNode {
        self.nodes.last().expect("a lattice has a node")
    }

    /// The node of an antichain given as sets of source indices, in any order.
    pub fn node(&self, sources: &[&[usize]]) -> Option<&PidNode> {
        let want = canonical(sources.iter().map(|s| s.to_vec()).collect());
        self.nodes.iter().find(|n| n.sources == want)
    }
}

fn mask_of(set: &[usize]) -> u32 {
    set.iter().fold(0, |m, &i| m | (1 << i))
}

fn set_of(mask: u32) -> Vec<usize> {
    (0..32).filter(|i| mask & (1 << i) != 0).collect()
}

/// Sets sorted inside and ordered by bit mask.
fn canonical(mut sets: Vec<Vec<usize>>) -> Vec<Vec<usize>> {
    for s in &mut sets {
        s.sort_unstable();
        s.dedup();
    }
    sets.sort_by_key(|s| mask_of(s));
    sets
}

/// All antichains of non-empty subsets of `n` sources, as bit masks in increasing order.
fn antichains(n: usize) -> Vec<Vec<u32>> {
    fn grow(start: u32, full: u32, chain: &mut Vec<u32>, out: &mut Vec<Vec<u32>>) {
        for m in start..=full {
            // Masks come in increasing order, so only an earlier subset of m can clash.
            if chain.iter().all(|&c| c & m != c) {
                chain.push(m);
                out.push(chain.clone());
                grow(m + 1, full, chain, out);
                chain.pop();
            }
        }
    }
    let mut out = Vec::new();
    grow(1, (1u32 << n) - 1, &mut Vec::new(), &mut out);
    out
}

/// `a ⊆ b` as bit masks.
fn is_subset(a: u32, b: u32) -> bool {
    a & b == a
}

/// `α ≤ β`: every set of `β` contains a set of `α`.
fn below(alpha: &[u32], beta: &[u32]) -> bool {
    beta.iter().all(|&b| alpha.iter().any(|&a| is_subset(a, b)))
}

/// The lattice of `n` sources: nodes in topological order and, for each, the nodes directly
/// below it.
fn lattice(n: usize) -> (Vec<Vec<u32>>, Vec<Vec<usize>>) {
    let mut nodes = antichains(n);
    let m = nodes.len();
    // The size of a node's down-set grows strictly along the order: a topological key.
    let downs: Vec<usize> = (0..m)
        .map(|i| (0..m).filter(|&j| below(&nodes[j], &nodes[i])).count())
        .collect();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by_key(|&i| (downs[i], i));
    nodes = order.iter().map(|&i| nodes[i].clone()).collect();
    let lt = |i: usize, j: usize| i != j && below(&nodes[i], &nodes[j]);
    let covers = (0..m)
        .map(|a| {
            let under: Vec<usize> = (0..a).filter(|&b| lt(b, a)).collect();
            under
                .iter()
                .copied()
                .filter(|&b| !under.iter().any(|&c| c != b && lt(b, c)))
                .collect()
        })
        .collect();
    (nodes, covers)
}

/// Specific information `I(S = s; A)` of every stimulus state `s` (dense codes), for the joint
/// state `a` (dense codes) of a source set.
fn specific_information(s: &[u64], ks: usize, a: &[u64], ka: usize) -> Vec<f64> {
    let n = s.len() as f64;
    let (hs, ha) = (histogram(s, ks), histogram(a, ka));
    let mut joint = std::collections::HashMap::new();
    for (&x, &y) in s.iter().zip(a) {
        *joint.entry((x, y)).or_insert(0u64) += 1;
    }
    let mut info = vec![0.0; ks];
    for (&(x, y), &c) in &joint {
        let c = c as f64;
        info[x as usize] += c * (n * c / (hs[x as usize] as f64 * ha[y as usize] as f64)).log2();
    }
    for (i, h) in info.iter_mut().zip(&hs) {
        *i /= *h as f64;
    }
    info
}

/// Partial information decomposition of what `sources` carry about `stimulus` (Williams–Beer
/// `I_min` lattice, Inform's `inform_pid`), in bits; all time steps of all runs pooled. See the
/// [module](self) docs for the definitions.
///
/// # Errors
/// [`InfoError::TooFewVariables`] without a source; [`InfoError::InvalidParameter`] for more than
/// [`PID_MAX_SOURCES`]; [`InfoError::EmptySeries`]; [`InfoError::MismatchedLengths`] if the
/// sources' runs differ from the stimulus's.
///
/// ```
/// use entrobot_info::pid;
/// // XOR: neither input alone says anything about the output; together they say 1 bit.
/// let (a, b) = ([0u8, 1, 0, 1], [0u8, 0, 1, 1]);
/// let xor = [0u8, 1, 1, 0];
/// let lattice = pid(&xor, &[&a, &b])?;
/// assert_eq!(lattice.nodes.len(), 4);
/// assert_eq!(lattice.node(&[&[0], &[1]]).unwrap().pi, 0.0); // redundancy
/// assert_eq!(lattice.node(&[&[0, 1]]).unwrap().pi, 1.0); // synergy
/// let total: f64 = lattice.nodes.iter().map(|n| n.pi).sum();
/// assert_eq!(total, lattice.top().imin);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn pid<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    stimulus: &R1,
    sources: &[&R2],
) -> Result<PidLattice> {
    let resp = columns(sources, "sources", 1)?;
    if resp.len() > PID_MAX_SOURCES {
        return Err(InfoError::InvalidParameter {
            name: "sources",
            value: resp.len() as u64,
            reason: "the redundancy lattice is built for at most 4 sources",
        });
    }
    let stim = column(stimulus)?;
    check_same_shape(&stim, &resp[0])?;
    let s_flat = stim.flat();
    let len = s_flat.len();
    let (s, ks) = joint_codes(&[&s_flat], len);
    let ps: Vec<f64> = histogram(&s, ks)
        .iter()
        .map(|&c| c as f64 / len as f64)
        .collect();
    let flat: Vec<Vec<u64>> = resp.iter().map(Column::flat).collect();
    // Specific information of every non-empty source set, indexed by its mask.
    let n = resp.len();
    let mut si = vec![Vec::new(); 1 << n];
    for (mask, slot) in si.iter_mut().enumerate().skip(1) {
        let cols: Vec<&[u64]> = set_of(mask as u32)
            .iter()
            .map(|&i| flat[i].as_slice())
            .collect();
        let (a, ka) = joint_codes(&cols, len);
        *slot = specific_information(&s, ks, &a, ka);
    }
    let (masks, covers) = lattice(n);
    // min over the sets of a node of their specific information, for each stimulus state
    let min_si = |node: &[u32]| -> Vec<f64> {
        (0..ks)
            .map(|x| {
                node.iter()
                    .map(|&m| si[m as usize][x])
                    .fold(f64::INFINITY, f64::min)
            })
            .collect()
    };
    let mins: Vec<Vec<f64>> = masks.iter().map(|m| min_si(m)).collect();
    let expect = |v: &[f64]| -> f64 { v.iter().zip(&ps).map(|(a, p)| a * p).sum() };
    let mut nodes: Vec<PidNode> = masks
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let imin = expect(&mins[i]);
            let lower: Vec<f64> = (0..ks)
                .map(|x| {
                    covers[i]
                        .iter()
                        .map(|&b| mins[b][x])
                        .fold(f64::NEG_INFINITY, f64::max)
                })
                .map(|u| if u.is_finite() { u } else { 0.0 })
                .collect();
            PidNode {
                sources: m.iter().map(|&k| set_of(k)).collect(),
                imin: clean(imin),
                pi: clean(imin - expect(&lower)),
                below: covers[i].clone(),
                above: Vec::new(),
            }
        })
        .collect();
    for i in 0..nodes.len() {
        for b in nodes[i].below.clone() {
            nodes[b].above.push(i);
        }
    }
    Ok(PidLattice { nodes })
}
