//! Shannon information measures on distributions ([`Dist`]), in any logarithm base — Inform's
//! `inform_shannon_*` functions (PyInform's `pyinform.shannon`).
//!
//! Every function takes the base `b` of the logarithm (`2.0` for bits, `std::f64::consts::E`
//! for nats) and returns `value / log2(b)`; the base is not checked (`b = 1` gives ±∞ or NaN).
//! As in Inform, a function of an **invalid** distribution (one with no observation) returns
//! **NaN**, and so do the divergences of distributions with different supports; a relative
//! entropy whose `q` misses an event `p` has is unbounded and reported as NaN too (Inform's
//! convention; mathematically `+∞`). Pointwise (`p…`) variants take the events of each
//! distribution and return the local value of that event.
//!
//! ```
//! use entrobot_info::{Dist, shannon};
//! let joint = Dist::from_counts(vec![10, 70, 15, 5])?; // (x, y) coded 2x + y
//! let x = Dist::from_counts(vec![80, 20])?;
//! let y = Dist::from_counts(vec![25, 75])?;
//! let mi = shannon::mutual_info(&joint, &x, &y, 2.0);
//! assert!((mi - 0.214171).abs() < 1e-6);
//! let h_nats = shannon::entropy(&x, std::f64::consts::E);
//! assert!((h_nats - 0.500402).abs() < 1e-6);
//! # Ok::<(), entrobot_info::InfoError>(())
//! ```

use crate::dist::Dist;

/// Self-information `−log_b p(event)` (`+∞` for an event never observed, including one outside
/// the support, as Inform).
pub fn self_information(dist: &Dist, event: usize, base: f64) -> f64 {
    if !dist.is_valid() {
        return f64::NAN;
    }
    let p = if event < dist.len() {
        dist.p(event)
    } else {
        0.0
    };
    -p.log2() / base.log2()
}

/// Entropy `H(p) = −Σ p log_b p`.
pub fn entropy(dist: &Dist, base: f64) -> f64 {
    if !dist.is_valid() {
        return f64::NAN;
    }
    let mut h = 0.0;
    for (i, &c) in dist.counts().iter().enumerate() {
        if c != 0 {
            let p = dist.p(i);
            h -= p * p.log2();
        }
    }
    h / base.log2()
}

/// Mutual information `I(X; Y) = H(X) + H(Y) − H(X, Y)` from the joint and marginal
/// distributions.
pub fn mutual_info(joint: &Dist, x: &Dist, y: &Dist, base: f64) -> f64 {
    multi_mutual_info(joint, &[x, y], base)
}

/// Pointwise mutual information `log_b p(x, y) / (p(x) p(y))` of the events `event_joint`,
/// `event_x`, `event_y`.
pub fn pointwise_mutual_info(
    joint: &Dist,
    x: &Dist,
    y: &Dist,
    event_joint: usize,
    event_x: usize,
    event_y: usize,
    base: f64,
) -> f64 {
    multi_pointwise_mutual_info(joint, &[x, y], event_joint, &[event_x, event_y], base)
}

/// Conditional entropy `H(X | Y) = H(X, Y) − H(Y)` from the joint distribution and the
/// marginal of the condition.
pub fn conditional_entropy(joint: &Dist, marginal: &Dist, base: f64) -> f64 {
    entropy(joint, base) - entropy(marginal, base)
}

/// Pointwise conditional entropy `−log_b p(x | y)` of the events `event_joint` and
/// `event_marginal`.
pub fn pointwise_conditional_entropy(
    joint: &Dist,
    marginal: &Dist,
    event_joint: usize,
    event_marginal: usize,
    base: f64,
) -> f64 {
    self_information(joint, event_joint, base) - self_information(marginal, event_marginal, base)
}

/// Conditional mutual information `I(X; Y | Z) = H(X,Z) + H(Y,Z) − H(X,Y,Z) − H(Z)`.
pub fn conditional_mutual_info(xyz: &Dist, xz: &Dist, yz: &Dist, z: &Dist, base: f64) -> f64 {
    entropy(xz, base) + entropy(yz, base) - entropy(xyz, base) - entropy(z, base)
}

/// Pointwise conditional mutual information `log_b p(x,y,z) p(z) / (p(x,z) p(y,z))` of the
/// given events.
#[allow(clippy::too_many_arguments)] // one distribution and one event per variable group
pub fn pointwise_conditional_mutual_info(
    xyz: &Dist,
    xz: &Dist,
    yz: &Dist,
    z: &Dist,
    event_xyz: usize,
    event_xz: usize,
    event_yz: usize,
    event_z: usize,
    base: f64,
) -> f64 {
    self_information(xz, event_xz, base) + self_information(yz, event_yz, base)
        - self_information(xyz, event_xyz, base)
        - self_information(z, event_z, base)
}

fn comparable(p: &Dist, q: &Dist) -> bool {
    p.is_valid() && q.is_valid() && p.len() == q.len()
}

/// Relative entropy (Kullback–Leibler divergence) `D(p ‖ q) = Σ p log_b (p / q)`; NaN when `q`
/// misses an event of `p` (unbounded), as in Inform.
pub fn relative_entropy(p: &Dist, q: &Dist, base: f64) -> f64 {
    if !comparable(p, q) {
        return f64::NAN;
    }
    let mut re = 0.0;
    for (i, (&cp, &cq)) in p.counts().iter().zip(q.counts()).enumerate() {
        if cp != 0 && cq != 0 {
            let (u, v) = (p.p(i), q.p(i));
            re += u * (u / v).log2();
        } else if cp != 0 {
            return f64::NAN;
        }
    }
    re / base.log2()
}

/// Pointwise relative entropy `log_b (p(event) / q(event))` (`−∞` for an event `p` never saw,
/// `+∞` for one `q` never saw, NaN for one neither saw).
pub fn pointwise_relative_entropy(p: &Dist, q: &Dist, event: usize, base: f64) -> f64 {
    if !comparable(p, q) || event >= p.len() {
        return f64::NAN;
    }
    (p.p(event) / q.p(event)).log2() / base.log2()
}

/// Cross entropy `H(p, q) = −Σ p log_b q` (`+∞` when `q` misses an event of `p`).
pub fn cross_entropy(p: &Dist, q: &Dist, base: f64) -> f64 {
    if !comparable(p, q) {
        return f64::NAN;
    }
    let mut ce = 0.0;
    for (i, (&cp, &cq)) in p.counts().iter().zip(q.counts()).enumerate() {
        if cp != 0 || cq != 0 {
            ce -= p.p(i) * q.p(i).log2();
        }
    }
    ce / base.log2()
}

/// Multivariate mutual information (total correlation) `Σ_i H(X_i) − H(X_1, …, X_n)`; `0` for
/// fewer than two marginals.
pub fn multi_mutual_info(joint: &Dist, marginals: &[&Dist], base: f64) -> f64 {
    if marginals.len() < 2 {
        return 0.0;
    }
    let mut mi = -entropy(joint, base);
    for m in marginals {
        mi += entropy(m, base);
    }
    mi
}

/// Pointwise multivariate mutual information `log_b p(x_1, …, x_n) / Π p(x_i)` of the joint
/// event and one event per marginal; `0` for fewer than two marginals.
///
/// A missing event (fewer `events` than `marginals`) gives NaN.
pub fn multi_pointwise_mutual_info(
    joint: &Dist,
    marginals: &[&Dist],
    event_joint: usize,
    events: &[usize],
    base: f64,
) -> f64 {
    if marginals.len() < 2 {
        return 0.0;
    }
    if events.len() < marginals.len() {
        return f64::NAN;
    }
    let mut pmi = -self_information(joint, event_joint, base);
    for (m, &e) in marginals.iter().zip(events) {
        pmi += self_information(m, e, base);
    }
    pmi
}
