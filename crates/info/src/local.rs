//! Local (pointwise) values and permutation-surrogate significance tests.
//!
//! Local values are returned per window, runs one after another (run `r` contributes
//! `n_r − span + 1` values, where `span` is the window length of the measure); their mean is the
//! average measure. Significance tests shuffle one variable across all windows (pooled over runs)
//! with `Xoshiro256PlusPlus::seed_from_u64(seed)`, recompute the measure on each surrogate and
//! report `p = (1 + #{surrogate ≥ observed}) / (1 + permutations)`.

use std::collections::HashMap;

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::counts::DENSE_LIMIT;
use crate::entropy::clean;
use crate::error::{InfoError, Result, positive};
use crate::kernel::{
    Comp, Var, check_aligned, check_window, comp_radices, n_windows, window_codes,
};
use crate::measures::{past_future, te_layout};
use crate::symbol::Runs;

/// Per-window codes of three variables `a`, `b`, `c` (c may be trivial, radix 1).
struct Triple {
    a: Vec<u64>,
    b: Vec<u64>,
    c: Vec<u64>,
    ra: u64,
    rb: u64,
    rc: u64,
}

fn triple(vars: &[Var<'_>], a: &[Comp], b: &[Comp], c: &[Comp], span: usize) -> Result<Triple> {
    check_aligned(vars)?;
    check_window(&vars[0], span)?;
    let group = |cs: &[Comp]| -> Result<(Vec<u64>, u64)> {
        if cs.is_empty() {
            let n = n_windows(&vars[0], span) as usize;
            return Ok((vec![0; n], 1));
        }
        let radices = comp_radices(vars, cs)?;
        let codes = window_codes(vars, cs, span)?;
        let mut out = codes[0].clone();
        let mut r = radices[0];
        for (cc, &rr) in codes.iter().zip(&radices).skip(1) {
            r = r.checked_mul(rr).ok_or(InfoError::StateSpaceTooLarge)?;
            for (o, &x) in out.iter_mut().zip(cc) {
                *o = *o * rr + x;
            }
        }
        Ok((out, r))
    };
    let (a, ra) = group(a)?;
    let (b, rb) = group(b)?;
    let (c, rc) = group(c)?;
    ra.checked_mul(rb)
        .and_then(|x| x.checked_mul(rc))
        .ok_or(InfoError::StateSpaceTooLarge)?;
    Ok(Triple {
        a,
        b,
        c,
        ra,
        rb,
        rc,
    })
}

/// A counter over codes: dense below [`DENSE_LIMIT`], hashed above.
enum Counter {
    Dense(Vec<u64>),
    Sparse(HashMap<u64, u64>),
}

impl Counter {
    fn new(space: u64) -> Self {
        if space <= DENSE_LIMIT {
            Counter::Dense(vec![0; space as usize])
        } else {
            Counter::Sparse(HashMap::new())
        }
    }
    fn add(&mut self, c: u64) {
        match self {
            Counter::Dense(v) => v[c as usize] += 1,
            Counter::Sparse(m) => *m.entry(c).or_insert(0) += 1,
        }
    }
    fn get(&self, c: u64) -> u64 {
        match self {
            Counter::Dense(v) => v[c as usize],
            Counter::Sparse(m) => m.get(&c).copied().unwrap_or(0),
        }
    }
    fn sum_xlogx(&self) -> f64 {
        let f = |c: u64| {
            if c < 2 {
                0.0
            } else {
                c as f64 * (c as f64).log2()
            }
        };
        match self {
            Counter::Dense(v) => v.iter().map(|&c| f(c)).sum(),
            Counter::Sparse(m) => {
                // In code order (as the dense table), not in hash order: reproducible sums.
                let mut v: Vec<(u64, u64)> = m.iter().map(|(&k, &c)| (k, c)).collect();
                v.sort_unstable();
                v.iter().map(|&(_, c)| f(c)).sum()
            }
        }
    }
}

struct Tables {
    ac: Counter,
    bc: Counter,
    abc: Counter,
    c: Counter,
    n: f64,
}

impl Triple {
    fn tables(&self, a: &[u64]) -> Tables {
        let mut t = Tables {
            ac: Counter::new(self.ra * self.rc),
            bc: Counter::new(self.rb * self.rc),
            abc: Counter::new(self.ra * self.rb * self.rc),
            c: Counter::new(self.rc),
            n: a.len() as f64,
        };
        for ((&x, &y), &z) in a.iter().zip(&self.b).zip(&self.c) {
            t.ac.add(x * self.rc + z);
            t.bc.add(y * self.rc + z);
            t.abc.add((x * self.rb + y) * self.rc + z);
            t.c.add(z);
        }
        t
    }

    /// Plug-in `I(a; b | c)` in bits with `a` replaced by `a_perm`.
    fn cmi(&self, a: &[u64]) -> f64 {
        let t = self.tables(a);
        // H = log2 n − S/n for each table: the log2 n terms cancel (2 − 1 − 1).
        clean((t.abc.sum_xlogx() + t.c.sum_xlogx() - t.ac.sum_xlogx() - t.bc.sum_xlogx()) / t.n)
    }

    fn local(&self) -> Vec<f64> {
        let t = self.tables(&self.a);
        self.a
            .iter()
            .zip(&self.b)
            .zip(&self.c)
            .map(|((&x, &y), &z)| {
                let abc = t.abc.get((x * self.rb + y) * self.rc + z) as f64;
                let c = t.c.get(z) as f64;
                let ac = t.ac.get(x * self.rc + z) as f64;
                let bc = t.bc.get(y * self.rc + z) as f64;
                // `+ 0.0`: a ratio of exactly 1 gives +0.0, never −0.0.
                ((abc * c) / (ac * bc)).log2() + 0.0
            })
            .collect()
    }

    fn significance(&self, permutations: usize, seed: u64) -> Result<Significance> {
        if permutations == 0 {
            return Err(InfoError::InvalidParameter {
                name: "permutations",
                value: 0,
                reason: "need at least one surrogate",
            });
        }
        let value = self.cmi(&self.a);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut perm = self.a.clone();
        let mut at_least = 0usize;
        let (mut s, mut s2) = (0.0, 0.0);
        for _ in 0..permutations {
            for i in (1..perm.len()).rev() {
                let j = rng.random_range(0..=i);
                perm.swap(i, j);
            }
            let v = self.cmi(&perm);
            if v >= value - 1e-12 {
                at_least += 1;
            }
            s += v;
            s2 += v * v;
        }
        let m = s / permutations as f64;
        let var = if permutations > 1 {
            ((s2 - permutations as f64 * m * m) / (permutations as f64 - 1.0)).max(0.0)
        } else {
            0.0
        };
        Ok(Significance {
            value,
            p_value: (1 + at_least) as f64 / (1 + permutations) as f64,
            surrogate_mean: m,
            surrogate_std: var.sqrt(),
            permutations,
        })
    }
}

/// Result of a permutation-surrogate test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Significance {
    /// The measure on the data, in bits.
    pub value: f64,
    /// `(1 + #{surrogates ≥ value}) / (1 + permutations)`.
    pub p_value: f64,
    /// Mean of the surrogate values, in bits.
    pub surrogate_mean: f64,
    /// Standard deviation of the surrogate values, in bits.
    pub surrogate_std: f64,
    /// Number of surrogates.
    pub permutations: usize,
}

fn mi_triple<R1: Runs + ?Sized, R2: Runs + ?Sized>(x: &R1, y: &R2) -> Result<Triple> {
    let v = vec![Var::new(x)?, Var::new(y)?];
    triple(
        &v,
        &[Comp {
            var: 0,
            offset: 0,
            len: 1,
        }],
        &[Comp {
            var: 1,
            offset: 0,
            len: 1,
        }],
        &[],
        1,
    )
}

fn ais_triple<R: Runs + ?Sized>(x: &R, k: usize) -> Result<Triple> {
    positive("k", k as u64)?;
    let v = vec![Var::new(x)?];
    triple(
        &v,
        &[Comp {
            var: 0,
            offset: 0,
            len: k,
        }],
        &[Comp {
            var: 0,
            offset: k,
            len: 1,
        }],
        &[],
        k + 1,
    )
}

fn te_triple<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    source: &R1,
    target: &R2,
    k: usize,
) -> Result<Triple> {
    te_given_triple::<R1, R2, R1>(source, target, &[], k)
}

/// Source, target next and (target history, conditions…) of the transfer-entropy windows.
fn te_given_triple<R1, R2, R3>(
    source: &R1,
    target: &R2,
    conditions: &[&R3],
    k: usize,
) -> Result<Triple>
where
    R1: Runs + ?Sized,
    R2: Runs + ?Sized,
    R3: Runs + ?Sized,
{
    positive("k", k as u64)?;
    let mut v = vec![Var::new(source)?, Var::new(target)?];
    for c in conditions {
        v.push(Var::new(*c)?);
    }
    let (comps, span) = te_layout(k, 1, conditions.len());
    triple(&v, &comps[0..1], &comps[1..2], &comps[2..], span)
}

/// Local mutual information `i(x_t; y_t) = log2 p(x_t, y_t) / (p(x_t) p(y_t))`, in bits, one value
/// per time step (runs concatenated); the mean is [`crate::mutual_information`].
///
/// # Errors
/// [`InfoError::EmptySeries`]; [`InfoError::MismatchedLengths`].
///
/// ```
/// let x = [0u8, 1, 0, 1];
/// // Each step of a copy carries log2 2 = 1 bit.
/// assert_eq!(entrobot_info::local_mutual_information(&x, &x)?, vec![1.0; 4]);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn local_mutual_information<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    x: &R1,
    y: &R2,
) -> Result<Vec<f64>> {
    Ok(mi_triple(x, y)?.local())
}

/// Local active information `a_t = log2 p(past, next) / (p(past) p(next))` with history `k`, in
/// bits, one value per window of length `k + 1` (`n − k` per run, PyInform `active_info(…,
/// local=True)`).
///
/// # Errors
/// As [`crate::active_information`].
///
/// ```
/// let a = entrobot_info::local_active_information(&[0u8, 1, 0, 1, 0], 1)?;
/// assert_eq!(a, vec![1.0; 4]);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn local_active_information<R: Runs + ?Sized>(x: &R, k: usize) -> Result<Vec<f64>> {
    Ok(ais_triple(x, k)?.local())
}

/// Local predictive information `log2 p(past, future) / (p(past) p(future))` with `past` and
/// `future` lengths, in bits, one value per window of length `past + future`
/// (`n − past − future + 1` per run, Inform's `inform_local_predictive_info`); the mean is
/// [`crate::predictive_information_past_future`].
///
/// ```
/// use entrobot_info as info;
/// let x = [0u8, 0, 1, 1, 1, 1, 0, 0, 0];
/// let local = info::local_predictive_information(&x, 2, 1)?;
/// assert_eq!(local.len(), 7);
/// let mean = local.iter().sum::<f64>() / 7.0;
/// assert!((mean - info::predictive_information_past_future(&x, 2, 1)?).abs() < 1e-12);
/// # Ok::<(), info::InfoError>(())
/// ```
///
/// # Errors
/// As [`crate::predictive_information_past_future`].
pub fn local_predictive_information<R: Runs + ?Sized>(
    x: &R,
    past: usize,
    future: usize,
) -> Result<Vec<f64>> {
    let comps = past_future(past, future)?;
    let v = vec![Var::new(x)?];
    Ok(triple(&v, &comps[0..1], &comps[1..2], &[], past + future)?.local())
}

/// Local excess entropy with history `k`: [`local_predictive_information`] with `past =
/// future = k`, one value per window of length `2k`; the mean is [`crate::excess_entropy`].
///
/// # Errors
/// As [`crate::excess_entropy`].
pub fn local_excess_entropy<R: Runs + ?Sized>(x: &R, k: usize) -> Result<Vec<f64>> {
    local_predictive_information(x, k, k)
}

/// Local transfer entropy `source → target` with target history `k` (source history 1), in
/// bits, one value per window (`n − k` per run, PyInform `transfer_entropy(…, local=True)`).
///
/// # Errors
/// As [`crate::transfer_entropy`].
///
/// ```
/// use entrobot_info as info;
/// let source = [0u8, 1, 1, 0, 1, 0, 0, 1];
/// let target = [0u8, 0, 1, 1, 0, 1, 0, 0];
/// let local = info::local_transfer_entropy(&source, &target, 1)?;
/// let mean = local.iter().sum::<f64>() / local.len() as f64;
/// assert!((mean - info::transfer_entropy(&source, &target, 1)?).abs() < 1e-12);
/// # Ok::<(), info::InfoError>(())
/// ```
pub fn local_transfer_entropy<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    source: &R1,
    target: &R2,
    k: usize,
) -> Result<Vec<f64>> {
    Ok(te_triple(source, target, k)?.local())
}

/// Local transfer entropy `source → target` with target history `k` given condition series
/// (PyInform `transfer_entropy(…, condition=…, local=True)`), in bits, one value per window
/// (`n − k` per run); the mean is [`crate::transfer_entropy_given`].
///
/// ```
/// use entrobot_info as info;
/// let (s, t, c) = ([0u8, 1, 1, 0, 1, 0, 0, 1], [0u8, 0, 1, 1, 0, 1, 0, 0], [1u8, 0, 0, 1, 1, 0, 1, 0]);
/// let local = info::local_transfer_entropy_given(&s, &t, &[&c[..]], 1)?;
/// let mean = local.iter().sum::<f64>() / local.len() as f64;
/// assert!((mean - info::transfer_entropy_given(&s, &t, &[&c[..]], 1)?).abs() < 1e-12);
/// # Ok::<(), info::InfoError>(())
/// ```
///
/// # Errors
/// As [`crate::transfer_entropy_given`].
pub fn local_transfer_entropy_given<R1, R2, R3>(
    source: &R1,
    target: &R2,
    conditions: &[&R3],
    k: usize,
) -> Result<Vec<f64>>
where
    R1: Runs + ?Sized,
    R2: Runs + ?Sized,
    R3: Runs + ?Sized,
{
    Ok(te_given_triple(source, target, conditions, k)?.local())
}

/// Permutation test of `I(X; Y)`: `y` is kept, the `x` values are shuffled across all time steps.
///
/// # Errors
/// As [`crate::mutual_information`]; [`InfoError::InvalidParameter`] if `permutations == 0`.
pub fn mutual_information_significance<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    x: &R1,
    y: &R2,
    permutations: usize,
    seed: u64,
) -> Result<Significance> {
    mi_triple(x, y)?.significance(permutations, seed)
}

/// Permutation test of the active information with history `k`: the pasts are shuffled across
/// windows relative to the next symbols (JIDT's surrogate).
///
/// # Errors
/// As [`crate::active_information`]; [`InfoError::InvalidParameter`] if `permutations == 0`.
pub fn active_information_significance<R: Runs + ?Sized>(
    x: &R,
    k: usize,
    permutations: usize,
    seed: u64,
) -> Result<Significance> {
    ais_triple(x, k)?.significance(permutations, seed)
}

/// Permutation test of the transfer entropy `source → target` with target history `k`: the
/// source values are shuffled across windows, keeping each (target next, target history) pair
/// (JIDT's surrogate).
///
/// # Errors
/// As [`crate::transfer_entropy`]; [`InfoError::InvalidParameter`] if `permutations == 0`.
///
/// ```
/// let source: Vec<u8> = (0..400u32).map(|t| ((t * 7919) % 13 % 2) as u8).collect();
/// let mut target = vec![0u8];
/// target.extend_from_slice(&source[..399]);
/// let s = entrobot_info::transfer_entropy_significance(&source, &target, 1, 99, 7)?;
/// assert_eq!(s.p_value, 0.01); // no surrogate reaches the observed value
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn transfer_entropy_significance<R1: Runs + ?Sized, R2: Runs + ?Sized>(
    source: &R1,
    target: &R2,
    k: usize,
    permutations: usize,
    seed: u64,
) -> Result<Significance> {
    te_triple(source, target, k)?.significance(permutations, seed)
}
