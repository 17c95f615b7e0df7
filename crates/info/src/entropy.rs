//! Entropy estimators over a histogram of counts.

/// Plug-in (maximum-likelihood) Shannon entropy, in bits, of the empirical distribution given by
/// `counts` (zero counts are ignored): `H = −Σ p log2 p` with `p = c / n`.
///
/// Returns exactly `0.0` for an empty histogram or a single occupied bin.
pub fn plugin_entropy(counts: &[u64]) -> f64 {
    let n: u64 = counts.iter().sum();
    if n == 0 {
        return 0.0;
    }
    let nf = n as f64;
    // H = log2 n − (1/n) Σ c log2 c: one log per occupied bin.
    let s: f64 = counts
        .iter()
        .filter(|&&c| c > 1)
        .map(|&c| {
            let c = c as f64;
            c * c.log2()
        })
        .sum();
    let h = nf.log2() - s / nf;
    // Rounding can leave −0.0 or a few ulps below zero for a single occupied bin.
    if h <= 0.0 { 0.0 } else { h }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_and_degenerate() {
        assert_eq!(plugin_entropy(&[]), 0.0);
        assert_eq!(plugin_entropy(&[0, 7, 0]), 0.0);
        assert!((plugin_entropy(&[1, 1, 1, 1]) - 2.0).abs() < 1e-15);
        assert!((plugin_entropy(&[1, 1]) - 1.0).abs() < 1e-15);
    }
}
