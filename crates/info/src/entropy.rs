//! Entropy estimators over a histogram of counts, and bootstrap confidence intervals.
//!
//! Every estimator takes the counts `c_i` of a histogram (zero counts allowed and ignored unless
//! said otherwise), with `n = Σ c_i` observations, and returns bits. Notation: `K_obs` is the
//! number of non-zero bins; `K` is the number of possible values (the length of the slice).
//! All of them return exactly `0.0` (never `−0.0`) for an empty histogram; all but NSB return
//! exactly `0.0` when a single bin is occupied.

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use std::sync::OnceLock;

use crate::error::{InfoError, Result};
use crate::special::{digamma, ln_gamma_diff, nsb_prior};

const LN2: f64 = std::f64::consts::LN_2;

/// An entropy estimator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Estimator {
    /// [`plugin_entropy`].
    PlugIn,
    /// [`miller_madow_entropy`] (`K_obs`).
    MillerMadow,
    /// [`jackknife_entropy`].
    Jackknife,
    /// [`chao_shen_entropy`].
    ChaoShen,
    /// [`grassberger_entropy`] (Grassberger 2003).
    Grassberger,
    /// [`grassberger1988_entropy`].
    Grassberger1988,
    /// [`zhang_entropy`].
    Zhang,
    /// [`shrinkage_entropy`] with `K` = the number of possible values.
    Shrinkage,
    /// [`nsb_entropy`] with `K` = the number of possible values (slice length, or the joint
    /// space of a [`crate::JointCounts`]).
    Nsb,
}

impl Estimator {
    /// Every estimator, for iteration.
    pub const ALL: [Estimator; 9] = [
        Estimator::PlugIn,
        Estimator::MillerMadow,
        Estimator::Jackknife,
        Estimator::ChaoShen,
        Estimator::Grassberger,
        Estimator::Grassberger1988,
        Estimator::Zhang,
        Estimator::Shrinkage,
        Estimator::Nsb,
    ];

    /// Estimates the entropy (bits) of `counts` with this estimator.
    ///
    /// ```
    /// use entrobot_info::Estimator;
    /// let counts = [6, 3, 1];
    /// let plugin = Estimator::PlugIn.estimate(&counts);
    /// // Miller–Madow adds (K_obs − 1) / (2 n ln 2) bits.
    /// let mm = Estimator::MillerMadow.estimate(&counts);
    /// assert!((mm - plugin - 2.0 / (20.0 * std::f64::consts::LN_2)).abs() < 1e-15);
    /// ```
    pub fn estimate(self, counts: &[u64]) -> f64 {
        let nz: Vec<u64> = counts.iter().copied().filter(|&c| c > 0).collect();
        estimate_nonzero(self, &nz, counts.len() as u64)
    }
}

/// `estimator` on the non-zero counts `nz` of a space of `space` possible values.
pub(crate) fn estimate_nonzero(estimator: Estimator, nz: &[u64], space: u64) -> f64 {
    match estimator {
        Estimator::PlugIn => plugin_entropy(nz),
        Estimator::MillerMadow => miller_madow_entropy(nz),
        Estimator::Jackknife => jackknife_entropy(nz),
        Estimator::ChaoShen => chao_shen_entropy(nz),
        Estimator::Grassberger => grassberger_entropy(nz),
        Estimator::Grassberger1988 => grassberger1988_entropy(nz),
        Estimator::Zhang => zhang_entropy(nz),
        Estimator::Shrinkage => shrinkage_core(nz, space.max(nz.len() as u64) as f64),
        Estimator::Nsb => nsb_core(nz, space.max(nz.len() as u64) as f64),
    }
}

fn n_and_kobs(counts: &[u64]) -> (u64, usize) {
    (
        counts.iter().sum(),
        counts.iter().filter(|&&c| c > 0).count(),
    )
}

/// `h`, or exactly `0.0` if it is not positive (clamps the small negative values some
/// estimators give on nearly constant samples, and `−0.0`).
#[inline]
pub(crate) fn non_negative(h: f64) -> f64 {
    if h <= 0.0 { 0.0 } else { h }
}

/// Removes rounding noise around zero: values within 1e-13 bits of 0 become exactly 0 (for
/// differences of entropies, which cancel only to rounding).
pub(crate) fn clean(h: f64) -> f64 {
    if h.abs() < 1e-13 { 0.0 } else { h }
}

/// The skeleton every estimator but NSB and shrinkage shares: exactly `0.0` for an empty
/// histogram or a single occupied bin, otherwise `estimate(n, K_obs)` clamped at `0`.
fn occupied(counts: &[u64], estimate: impl FnOnce(u64, usize) -> f64) -> f64 {
    let (n, k) = n_and_kobs(counts);
    if n == 0 || k <= 1 {
        return 0.0;
    }
    non_negative(estimate(n, k))
}

/// The digamma-corrected estimators' form `[lead(n) − (1/n) Σ_{c>0} c · g(c, (−1)^c)] / ln 2`
/// (Grassberger 1988 and 2003), through [`occupied`].
fn digamma_form(counts: &[u64], lead: impl FnOnce(f64) -> f64, g: impl Fn(f64, f64) -> f64) -> f64 {
    occupied(counts, |n, _| {
        let nf = n as f64;
        let s: f64 = counts
            .iter()
            .filter(|&&c| c > 0)
            .map(|&c| {
                let cf = c as f64;
                let sign = if c % 2 == 0 { 1.0 } else { -1.0 };
                cf * g(cf, sign)
            })
            .sum();
        (lead(nf) - s / nf) / LN2
    })
}

pub(crate) const XLOGX_TABLE: usize = 4096;

pub(crate) fn xlogx_table() -> &'static [f64] {
    static T: OnceLock<Vec<f64>> = OnceLock::new();
    T.get_or_init(|| {
        (0..XLOGX_TABLE)
            .map(|c| {
                if c < 2 {
                    0.0
                } else {
                    let c = c as f64;
                    c * c.log2()
                }
            })
            .collect()
    })
}

/// `log2 n` for `n < XLOGX_TABLE` (`f64::log2` of each, looked up: entropies of short series
/// take the log of the same few totals again and again).
pub(crate) fn log2_table() -> &'static [f64] {
    static T: OnceLock<Vec<f64>> = OnceLock::new();
    T.get_or_init(|| (0..XLOGX_TABLE).map(|n| (n as f64).log2()).collect())
}

/// `log2 n`, from a table for small `n` (the same value as `(n as f64).log2()`).
#[inline]
fn log2_count(n: u64) -> f64 {
    let table = log2_table();
    if (n as usize) < table.len() {
        table[n as usize]
    } else {
        (n as f64).log2()
    }
}

/// `c · log2 c` (0 for c ≤ 1), from a table for small counts.
#[inline]
fn xlog2x(c: u64, table: &[f64]) -> f64 {
    if (c as usize) < table.len() {
        table[c as usize]
    } else {
        let c = c as f64;
        c * c.log2()
    }
}

/// Plug-in entropy in bits of counts summing to `total`: `log2 n − (1/n) Σ c log2 c`.
/// Exactly `0.0` when at most one count is non-zero.
pub(crate) fn plugin_from_iter<I: Iterator<Item = u64>>(counts: I, total: u64) -> f64 {
    plugin_sum::<true>(counts, total)
}

/// [`plugin_from_iter`], skipping empty bins by a branch if `SKIP` (else adding their `0.0`).
fn plugin_sum<const SKIP: bool>(counts: impl Iterator<Item = u64>, total: u64) -> f64 {
    if total == 0 {
        return 0.0;
    }
    let t = xlogx_table();
    let (mut s, mut bins) = (0.0, 0usize);
    for c in counts {
        if !SKIP || c > 0 {
            bins += (c > 0) as usize;
            s += xlog2x(c, t);
        }
    }
    if bins <= 1 {
        return 0.0;
    }
    let nf = total as f64;
    non_negative(log2_count(total) - s / nf)
}

/// Plug-in (maximum-likelihood) Shannon entropy, in bits, of the empirical distribution given by
/// `counts` (zero counts are ignored): `H = −Σ p log2 p` with `p = c / n`.
///
/// Returns exactly `0.0` for an empty histogram or a single occupied bin.
///
/// ```
/// assert_eq!(entrobot_info::plugin_entropy(&[5, 5, 0]), 1.0);
/// assert_eq!(entrobot_info::plugin_entropy(&[0, 7]), 0.0);
/// ```
pub fn plugin_entropy(counts: &[u64]) -> f64 {
    let n: u64 = counts.iter().sum();
    plugin_from_iter(counts.iter().copied(), n)
}

/// [`plugin_entropy`] bit for bit, with no branch on empty bins (each adds `0.0` to a sum
/// `≥ +0.0`): for short histograms with unpredictable empty bins, not long sparse tables.
#[inline]
pub fn plugin_entropy_short(counts: &[u64]) -> f64 {
    plugin_sum::<false>(counts.iter().copied(), counts.iter().sum())
}

/// Plug-in entropy in an arbitrary logarithm base `base` (e.g. `std::f64::consts::E` for nats):
/// [`plugin_entropy`]` / log2(base)`.
///
/// # Errors
/// [`InfoError::InvalidNumber`] unless `base > 1` and finite.
pub fn plugin_entropy_base(counts: &[u64], base: f64) -> Result<f64> {
    if !(base > 1.0 && base.is_finite()) {
        return Err(InfoError::InvalidNumber {
            name: "base",
            value: base,
            reason: "log base must be finite and > 1",
        });
    }
    Ok(plugin_entropy(counts) / base.log2())
}

/// Miller–Madow entropy, in bits: `H_plugin + (K_obs − 1) / (2 n ln 2)` with `K_obs` the number
/// of **observed** (non-zero) bins — the convention of the vectors README and of infomeasure
/// (`formula_miller_madow_K_observed`), not the alphabet size.
pub fn miller_madow_entropy(counts: &[u64]) -> f64 {
    occupied(counts, |n, k| {
        plugin_entropy(counts) + (k as f64 - 1.0) / (2.0 * n as f64 * LN2)
    })
}

/// Jackknife (leave-one-out) entropy, in bits (Zahl 1977): `n·H − (n − 1)/n · Σ_j H_(−j)` where
/// `H_(−j)` is the plug-in entropy with observation `j` removed (computed per bin: removing any
/// observation of bin `i` gives the same histogram, weighted by `c_i`). Returns the plug-in value
/// for `n ≤ 1`.
pub fn jackknife_entropy(counts: &[u64]) -> f64 {
    // n ≤ 1 implies a single occupied bin, which `occupied` answers with 0.
    occupied(counts, |n, _| {
        let nf = n as f64;
        // Σ c log2 c of the full histogram, then adjust one bin at a time.
        let xl = |c: u64| {
            if c < 2 {
                0.0
            } else {
                c as f64 * (c as f64).log2()
            }
        };
        let s: f64 = counts.iter().map(|&c| xl(c)).sum();
        let m = nf - 1.0;
        let mut loo = 0.0;
        for &c in counts.iter().filter(|&&c| c > 0) {
            let s_minus = s - xl(c) + xl(c - 1);
            let h = m.log2() - s_minus / m;
            loo += c as f64 * h;
        }
        nf * plugin_entropy(counts) - (nf - 1.0) / nf * loo
    })
}

/// Chao–Shen coverage-adjusted entropy, in bits (Chao & Shen 2003), as infomeasure computes it:
/// coverage `C = 1 − f1/n` (`f1` = number of singletons; if every observation is a singleton,
/// `f1 = n − 1`), `p̃ = C c / n`, and `H = −Σ p̃ log2 p̃ / (1 − (1 − p̃)^n)` (Horvitz–Thompson).
pub fn chao_shen_entropy(counts: &[u64]) -> f64 {
    occupied(counts, |n, _| {
        let nf = n as f64;
        let mut f1 = counts.iter().filter(|&&c| c == 1).count() as f64;
        if f1 == nf {
            f1 = nf - 1.0;
        }
        let cov = 1.0 - f1 / nf;
        counts
            .iter()
            .filter(|&&c| c > 0)
            .map(|&c| {
                let pa = cov * c as f64 / nf;
                -pa * pa.log2() / (1.0 - (1.0 - pa).powf(nf))
            })
            .sum()
    })
}

/// Grassberger (2003) entropy, in bits: `H = [ψ(n) − (1/n) Σ c_i G(c_i)] / ln 2` with
/// `G(c) = ψ(c) + ½ (−1)^c [ψ((c+1)/2) − ψ(c/2)]` (dit's `entropy_2` variant). The estimate can
/// fall below zero for nearly deterministic samples; it is clamped at `0`, and a single occupied
/// bin gives exactly `0` (dit reports −0.13 bits for six equal symbols).
pub fn grassberger_entropy(counts: &[u64]) -> f64 {
    digamma_form(counts, digamma, |c, sign| {
        digamma(c) + 0.5 * sign * (digamma((c + 1.0) / 2.0) - digamma(c / 2.0))
    })
}

/// Grassberger (1988) entropy, in bits, as infomeasure's `grassberger` computes it:
/// `H = [ln n − (1/n) Σ c_i (ψ(c_i) + (−1)^{c_i} / (c_i + 1))] / ln 2`. Clamped at `0`; a single
/// occupied bin gives exactly `0` (infomeasure reports −0.083 bits for six equal symbols).
pub fn grassberger1988_entropy(counts: &[u64]) -> f64 {
    digamma_form(counts, f64::ln, |c, sign| digamma(c) + sign / (c + 1.0))
}

/// Zhang (2012) entropy, in bits: `H = Σ_{v=1}^{n−1} (1/v) Σ_i p_i Π_{j=1}^{v} (1 − (c_i − 1)/(n − j))`
/// (infomeasure's `zhang`, dit's `entropy_1`). The inner sum of a bin of count `c` telescopes
/// to `Σ_{j=c}^{n−1} 1/j` (`= ψ(n) − ψ(c)`), so the bins are taken in decreasing count with
/// one running tail sum: cost `O(K_obs log K_obs + n)`, not `O(n · K_obs)`.
pub fn zhang_entropy(counts: &[u64]) -> f64 {
    occupied(counts, |n, _| {
        let nf = n as f64;
        let mut by_count: Vec<u64> = counts.iter().copied().filter(|&c| c > 0).collect();
        by_count.sort_unstable_by(|a, b| b.cmp(a));
        // `tail` = Σ_{j=next}^{n−1} 1/j, summed from the smallest terms up.
        let (mut next, mut tail, mut h) = (n, 0.0, 0.0);
        for c in by_count {
            while next > c {
                next -= 1;
                tail += 1.0 / next as f64;
            }
            h += c as f64 / nf * tail;
        }
        h / LN2
    })
}

/// James–Stein shrinkage entropy (Hausser & Strimmer 2009), in bits, with `K = counts.len()`
/// possible values: `p̂ = λ/K + (1 − λ) c/n` with
/// `λ = clamp((1 − Σ p²) / ((n − 1) Σ (1/K − p)²), 0, 1)` (`λ = 1` when the data are exactly
/// uniform), then the plug-in entropy of `p̂`.
pub fn shrinkage_entropy(counts: &[u64]) -> f64 {
    let nz: Vec<u64> = counts.iter().copied().filter(|&c| c > 0).collect();
    shrinkage_core(&nz, counts.len().max(nz.len()) as f64)
}

fn shrinkage_core(nz: &[u64], k: f64) -> f64 {
    let n: u64 = nz.iter().sum();
    if n <= 1 || k <= 1.0 {
        return 0.0;
    }
    let nf = n as f64;
    let unseen = k - nz.len() as f64;
    let target = 1.0 / k;
    let sum_p2: f64 = nz.iter().map(|&c| (c as f64 / nf).powi(2)).sum();
    let dev: f64 = nz
        .iter()
        .map(|&c| (target - c as f64 / nf).powi(2))
        .sum::<f64>()
        + unseen * target * target;
    let lambda = if dev == 0.0 {
        1.0
    } else {
        ((1.0 - sum_p2) / ((nf - 1.0) * dev)).clamp(0.0, 1.0)
    };
    let term = |p: f64| if p > 0.0 { -p * p.log2() } else { 0.0 };
    let mut h: f64 = nz
        .iter()
        .map(|&c| term(lambda * target + (1.0 - lambda) * c as f64 / nf))
        .sum();
    h += unseen * term(lambda * target);
    non_negative(h)
}

/// NSB entropy (Nemenman, Shafee & Bialek 2002), in bits: the posterior mean of the entropy
/// under the NSB mixture-of-Dirichlet prior over `K = counts.len()` possible values (zero
/// counts included), i.e. `∫ dξ(β) ρ(c|β) E[H|c,β] / ∫ dξ(β) ρ(c|β)` with
/// `dξ/dβ = K ψ₁(Kβ + 1) − ψ₁(β + 1)`, `ρ(c|β) ∝ Γ(Kβ)/Γ(n + Kβ) Π Γ(c_i + β)/Γ(β)` and
/// `E[H|c,β] = ψ(n + Kβ + 1) − Σ_i (c_i + β)/(n + Kβ) ψ(c_i + β + 1)`, integrated over `ln β`
/// by adaptive Gauss–Legendre quadrature.
///
/// Unlike the other estimators, NSB is **not** zero on a constant sample when `K > 1`: the
/// prior keeps mass on unseen values (six equal symbols with `K = 4` give ≈ 0.2499 bits, as ndd
/// reports). Use [`nsb_entropy_with_alphabet`] to give `K` explicitly.
pub fn nsb_entropy(counts: &[u64]) -> f64 {
    let nz: Vec<u64> = counts.iter().copied().filter(|&c| c > 0).collect();
    nsb_core(&nz, counts.len().max(nz.len()) as f64)
}

/// [`nsb_entropy`] with an explicit number of possible values `alphabet` (`K`).
///
/// # Errors
/// [`InfoError::InvalidParameter`] if `alphabet` is smaller than the number of non-zero bins.
pub fn nsb_entropy_with_alphabet(counts: &[u64], alphabet: u64) -> Result<f64> {
    let nz: Vec<u64> = counts.iter().copied().filter(|&c| c > 0).collect();
    if (alphabet as usize) < nz.len() {
        return Err(InfoError::InvalidParameter {
            name: "alphabet",
            value: alphabet,
            reason: "smaller than the number of observed values",
        });
    }
    Ok(nsb_core(&nz, alphabet as f64))
}

fn nsb_core(nz: &[u64], k: f64) -> f64 {
    let n: u64 = nz.iter().sum();
    if n == 0 || k <= 1.0 {
        return 0.0;
    }
    // Group bins by count: (count, multiplicity).
    let mut sorted = nz.to_vec();
    sorted.sort_unstable();
    let mut groups: Vec<(f64, f64)> = Vec::new();
    for c in sorted {
        match groups.last_mut() {
            Some((v, m)) if *v == c as f64 => *m += 1.0,
            _ => groups.push((c as f64, 1.0)),
        }
    }
    let nf = n as f64;
    let k0 = k - nz.len() as f64;
    let log_f = |u: f64| -> f64 {
        let b = u.exp();
        let a = k * b;
        let mut lr = -ln_gamma_diff(a, nf);
        for &(c, m) in &groups {
            lr += m * ln_gamma_diff(b, c);
        }
        let prior = nsb_prior(k, b);
        lr + prior.max(f64::MIN_POSITIVE).ln() + u
    };
    let mean_h = |u: f64| -> f64 {
        let b = u.exp();
        let a = k * b;
        let mut s = k0 * b * digamma(b + 1.0);
        for &(c, m) in &groups {
            s += m * (c + b) * digamma(c + b + 1.0);
        }
        digamma(nf + a + 1.0) - s / (nf + a)
    };
    // Locate the mode of the integrand on a coarse grid, then bound the region that matters.
    let (lo, hi, step) = (-45.0f64, 25.0f64, 0.05f64);
    let steps = ((hi - lo) / step) as usize;
    let mut best = (f64::NEG_INFINITY, lo);
    let grid: Vec<f64> = (0..=steps).map(|i| lo + i as f64 * step).collect();
    let vals: Vec<f64> = grid.iter().map(|&u| log_f(u)).collect();
    for (&u, &v) in grid.iter().zip(&vals) {
        if v > best.0 {
            best = (v, u);
        }
    }
    let cut = best.0 - 60.0;
    let first = vals.iter().position(|&v| v > cut).unwrap_or(0);
    let last = vals.iter().rposition(|&v| v > cut).unwrap_or(steps);
    let a = grid[first.saturating_sub(1)];
    let b = grid[(last + 1).min(steps)];
    let shift = best.0;
    let f = |u: f64| -> (f64, f64) {
        let w = (log_f(u) - shift).exp();
        (w, w * mean_h(u))
    };
    // Scale of the integrals (trapezoid on the grid) for an absolute tolerance.
    let z_coarse: f64 = vals.iter().map(|&v| (v - shift).exp()).sum::<f64>() * step;
    // Rounding in the log-weight grows with its terms' magnitude: refine down to that floor.
    let magnitude = {
        let bm = best.1.exp();
        ln_gamma_diff(k * bm, nf).abs()
            + groups
                .iter()
                .map(|&(c, m)| m * ln_gamma_diff(bm, c).abs())
                .sum::<f64>()
    };
    let tol0 = (16.0 * f64::EPSILON * magnitude).max(1e-13) * z_coarse;
    let tol1 = tol0 * k.ln().max(1.0);
    // 64 panels on each side of the mode, each refined adaptively; the budget only guards
    // against rounding noise ever stalling the refinement.
    let m = best.1.clamp(a, b);
    let mut budget = 20_000usize;
    let (mut z, mut w) = (0.0, 0.0);
    for (lo, hi) in [(a, m), (m, b)] {
        let panels = 64;
        let width = (hi - lo) / panels as f64;
        for i in 0..panels {
            let p0 = lo + i as f64 * width;
            let (zi, wi) = adaptive_gl(&f, p0, p0 + width, tol0 / 128.0, tol1 / 128.0, &mut budget);
            z += zi;
            w += wi;
        }
    }
    non_negative(w / z / LN2)
}

/// 10-point Gauss–Legendre nodes and weights on [−1, 1].
const GL_X: [f64; 5] = [
    0.148_874_338_981_631_2,
    0.433_395_394_129_247_2,
    0.679_409_568_299_024_4,
    0.865_063_366_688_984_5,
    0.973_906_528_517_171_7,
];
const GL_W: [f64; 5] = [
    0.295_524_224_714_752_9,
    0.269_266_719_309_996_4,
    0.219_086_362_515_982,
    0.149_451_349_150_580_6,
    0.066_671_344_308_688_1,
];

fn gl10<F: Fn(f64) -> (f64, f64)>(f: &F, a: f64, b: f64) -> (f64, f64) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let (mut s0, mut s1) = (0.0, 0.0);
    for (&x, &w) in GL_X.iter().zip(&GL_W) {
        let (p0, p1) = f(c - h * x);
        let (q0, q1) = f(c + h * x);
        s0 += w * (p0 + q0);
        s1 += w * (p1 + q1);
    }
    (s0 * h, s1 * h)
}

fn adaptive_gl<F: Fn(f64) -> (f64, f64)>(
    f: &F,
    a: f64,
    b: f64,
    tol0: f64,
    tol1: f64,
    budget: &mut usize,
) -> (f64, f64) {
    let whole = gl10(f, a, b);
    let m = 0.5 * (a + b);
    let l = gl10(f, a, m);
    let r = gl10(f, m, b);
    let halves = (l.0 + r.0, l.1 + r.1);
    if *budget == 0 || ((halves.0 - whole.0).abs() <= tol0 && (halves.1 - whole.1).abs() <= tol1) {
        return halves;
    }
    *budget -= 1;
    let l = adaptive_gl(f, a, m, tol0 / 2.0, tol1 / 2.0, budget);
    let r = adaptive_gl(f, m, b, tol0 / 2.0, tol1 / 2.0, budget);
    (l.0 + r.0, l.1 + r.1)
}

/// A bootstrap confidence interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConfidenceInterval {
    /// The estimate on the original counts, in bits.
    pub estimate: f64,
    /// Lower percentile bound, in bits.
    pub lower: f64,
    /// Upper percentile bound, in bits.
    pub upper: f64,
    /// Standard deviation of the bootstrap replicates, in bits.
    pub std_error: f64,
    /// Confidence level (e.g. 0.95).
    pub level: f64,
    /// Number of bootstrap replicates.
    pub replicates: usize,
}

/// Percentile bootstrap confidence interval of `estimator` on `counts`: `replicates` times, draw
/// `n` observations with replacement from the empirical distribution (a multinomial resample of
/// the histogram, i.i.d. assumption), apply the estimator; the bounds are the `(1 − level)/2` and
/// `(1 + level)/2` quantiles of the replicates (linear interpolation). Reproducible: the
/// generator is `Xoshiro256PlusPlus::seed_from_u64(seed)`.
///
/// # Errors
/// [`InfoError::EmptySeries`] if `counts` sums to zero; [`InfoError::InvalidParameter`] if
/// `replicates < 2`; [`InfoError::InvalidNumber`] if `level` is not in `(0, 1)`.
///
/// ```
/// use entrobot_info::{Estimator, bootstrap_ci};
/// let ci = bootstrap_ci(&[30, 20, 10, 5], Estimator::PlugIn, 200, 0.9, 7)?;
/// assert!(ci.lower <= ci.estimate && ci.estimate <= ci.upper);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
pub fn bootstrap_ci(
    counts: &[u64],
    estimator: Estimator,
    replicates: usize,
    level: f64,
    seed: u64,
) -> Result<ConfidenceInterval> {
    let n: u64 = counts.iter().sum();
    if n == 0 {
        return Err(InfoError::EmptySeries);
    }
    if replicates < 2 {
        return Err(InfoError::InvalidParameter {
            name: "replicates",
            value: replicates as u64,
            reason: "need at least 2 bootstrap replicates",
        });
    }
    if !(level > 0.0 && level < 1.0) {
        return Err(InfoError::InvalidNumber {
            name: "level",
            value: level,
            reason: "confidence level must be in (0, 1)",
        });
    }
    let mut cum = Vec::with_capacity(counts.len());
    let mut acc = 0u64;
    for &c in counts {
        acc += c;
        cum.push(acc);
    }
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut res = vec![0u64; counts.len()];
    let mut reps = Vec::with_capacity(replicates);
    for _ in 0..replicates {
        res.fill(0);
        for _ in 0..n {
            let u = rng.random_range(0..n);
            let bin = cum.partition_point(|&c| c <= u);
            res[bin] += 1;
        }
        reps.push(estimator.estimate(&res));
    }
    let mean = reps.iter().sum::<f64>() / replicates as f64;
    let var = reps.iter().map(|r| (r - mean) * (r - mean)).sum::<f64>() / (replicates as f64 - 1.0);
    reps.sort_by(f64::total_cmp);
    let q = |p: f64| -> f64 {
        let pos = p * (replicates as f64 - 1.0);
        let i = pos.floor() as usize;
        let f = pos - i as f64;
        if i + 1 < reps.len() {
            reps[i] * (1.0 - f) + reps[i + 1] * f
        } else {
            reps[i]
        }
    };
    Ok(ConfidenceInterval {
        estimate: estimator.estimate(counts),
        lower: q((1.0 - level) / 2.0),
        upper: q((1.0 + level) / 2.0),
        std_error: var.sqrt(),
        level,
        replicates,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_short_plugin_entropy_is_the_plugin_entropy_bit_for_bit() {
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = |n: u64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % n
        };
        for case in 0..20_000 {
            let len = next(20) as usize;
            // Small counts, counts beyond the table, and many empty bins.
            let scale = [3, 50, 5000, 1 << 40][case % 4];
            let counts: Vec<u64> = (0..len)
                .map(|_| if next(3) == 0 { 0 } else { next(scale) })
                .collect();
            assert_eq!(
                plugin_entropy_short(&counts).to_bits(),
                plugin_entropy(&counts).to_bits(),
                "{counts:?}"
            );
            let (short, total) = (
                crate::short_entropy::ShortEntropy::new(),
                counts.iter().sum(),
            );
            assert_eq!(
                short.of(&counts, total, short.log2(total)).to_bits(),
                plugin_entropy(&counts).to_bits(),
                "{counts:?}"
            );
        }
    }

    #[test]
    fn uniform_and_degenerate() {
        assert_eq!(plugin_entropy(&[]), 0.0);
        assert_eq!(plugin_entropy(&[0, 7, 0]), 0.0);
        assert!((plugin_entropy(&[1, 1, 1, 1]) - 2.0).abs() < 1e-15);
        assert!((plugin_entropy(&[1, 1]) - 1.0).abs() < 1e-15);
        for e in Estimator::ALL {
            if e != Estimator::Nsb {
                let h = e.estimate(&[0, 6, 0, 0]);
                assert!(h == 0.0 && h.is_sign_positive(), "{e:?}");
            }
            assert_eq!(e.estimate(&[]), 0.0);
        }
    }

    #[test]
    fn bootstrap_reproducible() {
        let c = [30, 20, 10, 5];
        let a = bootstrap_ci(&c, Estimator::MillerMadow, 200, 0.9, 7).unwrap();
        let b = bootstrap_ci(&c, Estimator::MillerMadow, 200, 0.9, 7).unwrap();
        assert_eq!(a, b);
        assert!(a.lower <= a.estimate && a.estimate <= a.upper);
    }

    /// The Zhang estimator as the product formula computes it, `O(n · K_obs)`.
    fn zhang_by_products(counts: &[u64]) -> f64 {
        let n: u64 = counts.iter().sum();
        if counts.iter().filter(|&&c| c > 0).count() <= 1 {
            return 0.0;
        }
        let nf = n as f64;
        let mut h = 0.0;
        for &c in counts.iter().filter(|&&c| c > 0) {
            let (mut prod, mut inner) = (1.0, 0.0);
            for v in 1..=(n - c) {
                prod *= 1.0 - (c as f64 - 1.0) / (nf - v as f64);
                if prod == 0.0 {
                    break;
                }
                inner += prod / v as f64;
            }
            h += c as f64 / nf * inner;
        }
        h / LN2
    }

    #[test]
    fn zhang_equals_the_product_formula() {
        let mut state = 12345u64;
        let mut next = |m: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) % m
        };
        for _ in 0..300 {
            let k = 1 + next(12) as usize;
            let counts: Vec<u64> = (0..k).map(|_| next(40)).collect();
            let (a, b) = (zhang_entropy(&counts), zhang_by_products(&counts));
            assert!(
                (a - b).abs() <= 1e-12 * b.max(1.0),
                "{counts:?}: {a} vs {b}"
            );
        }
        assert_eq!(zhang_entropy(&[5, 0]), 0.0);
        assert_eq!(zhang_entropy(&[1, 1]), zhang_by_products(&[1, 1]));
    }

    #[test]
    fn zhang_is_linear_in_distinct_labels() {
        // 10^6 labels seen once each: the product formula takes ~10^12 steps; the tail sum
        // takes n. Every bin's inner sum is then the harmonic number H_{n−1}.
        let n = 1_000_000u64;
        let counts = vec![1u64; n as usize];
        let harmonic: f64 = (1..n).rev().map(|j| 1.0 / j as f64).sum();
        let h = zhang_entropy(&counts);
        assert!((h - harmonic / LN2).abs() < 1e-9, "{h}");
    }
}
