//! Special functions needed by the estimators (digamma, trigamma, log-gamma), for `x > 0`.

const LN_SQRT_2PI: f64 = 0.918_938_533_204_672_8;

/// Digamma ψ(x) for `x > 0`: recurrence up to `x ≥ 16`, then the asymptotic series.
pub(crate) fn digamma(mut x: f64) -> f64 {
    let mut acc = 0.0;
    while x < 16.0 {
        acc -= 1.0 / x;
        x += 1.0;
    }
    let r = 1.0 / (x * x);
    let series = r
        * (1.0 / 12.0
            - r * (1.0 / 120.0
                - r * (1.0 / 252.0
                    - r * (1.0 / 240.0 - r * (1.0 / 132.0 - r * (691.0 / 32760.0))))));
    acc + x.ln() - 0.5 / x - series
}

/// Trigamma ψ₁(x) for `x > 0`.
pub(crate) fn trigamma(mut x: f64) -> f64 {
    let mut acc = 0.0;
    while x < 16.0 {
        acc += 1.0 / (x * x);
        x += 1.0;
    }
    let r = 1.0 / (x * x);
    // 1/x + 1/(2x²) + Σ B_{2n} / x^{2n+1}
    let series = (1.0 / x)
        * (1.0
            + 0.5 / x
            + r * (1.0 / 6.0
                - r * (1.0 / 30.0 - r * (1.0 / 42.0 - r * (1.0 / 30.0 - r * (5.0 / 66.0))))));
    acc + series
}

/// `ψ₁(x) − 1/x − 1/(2x²)` for `x ≥ 16` (asymptotic remainder of the trigamma function).
fn trigamma_remainder(x: f64) -> f64 {
    let r = 1.0 / (x * x);
    (r / x)
        * (1.0 / 6.0 - r * (1.0 / 30.0 - r * (1.0 / 42.0 - r * (1.0 / 30.0 - r * (5.0 / 66.0)))))
}

/// `K ψ₁(Kβ + 1) − ψ₁(β + 1)` (the NSB prior density over β) without cancellation for large β.
pub(crate) fn nsb_prior(k: f64, beta: f64) -> f64 {
    if beta < 16.0 {
        return k * trigamma(k * beta + 1.0) - trigamma(beta + 1.0);
    }
    // ψ₁(x + 1) = ψ₁(x) − 1/x²; the 1/x terms cancel exactly.
    (k - 1.0) / (2.0 * k * beta * beta) + k * trigamma_remainder(k * beta)
        - trigamma_remainder(beta)
}

/// `ln Γ(x + c) − ln Γ(x)` for `x > 0`, `c ≥ 0`, accurate when `x` is large (Stirling difference
/// with `ln_1p`).
pub(crate) fn ln_gamma_diff(x: f64, c: f64) -> f64 {
    if c == 0.0 {
        return 0.0;
    }
    if x < 16.0 {
        return ln_gamma(x + c) - ln_gamma(x);
    }
    let y = x + c;
    let series = |z: f64| {
        let r = 1.0 / (z * z);
        (1.0 / z)
            * (1.0 / 12.0
                - r * (1.0 / 360.0 - r * (1.0 / 1260.0 - r * (1.0 / 1680.0 - r * (1.0 / 1188.0)))))
    };
    (x - 0.5) * (c / x).ln_1p() + c * y.ln() - c + series(y) - series(x)
}

/// ln Γ(x) for `x > 0`.
pub(crate) fn ln_gamma(mut x: f64) -> f64 {
    let mut prod = 1.0f64;
    let mut shift = 0.0f64;
    while x < 16.0 {
        prod *= x;
        if prod > 1e280 {
            shift += prod.ln();
            prod = 1.0;
        }
        x += 1.0;
    }
    let r = 1.0 / (x * x);
    let series = (1.0 / x)
        * (1.0 / 12.0
            - r * (1.0 / 360.0 - r * (1.0 / 1260.0 - r * (1.0 / 1680.0 - r * (1.0 / 1188.0)))));
    (x - 0.5) * x.ln() - x + LN_SQRT_2PI + series - prod.ln() - shift
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        // ψ(1) = −γ, ψ(1/2) = −γ − 2 ln 2, ψ₁(1) = π²/6, ln Γ(1/2) = ln √π.
        let g = 0.577_215_664_901_532_9;
        assert!((digamma(1.0) + g).abs() < 1e-14);
        assert!((digamma(0.5) + g + 2.0 * 2f64.ln()).abs() < 1e-14);
        assert!((digamma(1e5) - 11.512_920_464_961_896).abs() < 1e-12);
        assert!((trigamma(1.0) - std::f64::consts::PI.powi(2) / 6.0).abs() < 1e-14);
        assert!((trigamma(0.5) - std::f64::consts::PI.powi(2) / 2.0).abs() < 1e-13);
        assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-14);
        assert!((ln_gamma(10.0) - 362_880f64.ln()).abs() < 1e-12);
        assert!((ln_gamma(1e-10) - 23.025_850_929_882_73).abs() < 1e-9);
        for (x, c) in [(20.0, 3.0), (1e6, 5e4), (17.5, 1e5), (3.0, 40.0)] {
            let d = ln_gamma_diff(x, c);
            let want = ln_gamma(x + c) - ln_gamma(x);
            assert!(
                (d - want).abs() < 1e-9 * want.abs().max(1.0),
                "{x} {c}: {d} {want}"
            );
        }
        for b in [0.5, 15.9, 16.0, 100.0, 1e4] {
            let want = 3.0 * trigamma(3.0 * b + 1.0) - trigamma(b + 1.0);
            assert!((nsb_prior(3.0, b) - want).abs() < 1e-9 * want, "{b}");
        }
    }
}
