//! How often a finding held over trials: counts, fractions and 95% Wilson intervals, and
//! their cells in `findings.csv` order.

use serde::Serialize;

use crate::stats::Z95;

/// The 95% Wilson score interval of `k` successes in `n` trials (`None` when `n = 0`).
pub fn wilson(k: u64, n: u64) -> Option<(f64, f64)> {
    if n == 0 {
        return None;
    }
    let (k, n) = (k as f64, n as f64);
    let z2 = Z95 * Z95;
    let p = k / n;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z95 / denom * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    Some(((centre - half).max(0.0), (centre + half).min(1.0)))
}

/// How often one finding held.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct FindingCount {
    /// Trials where it holds.
    pub holds: u64,
    /// Trials where it applies.
    pub trials: u64,
}

impl FindingCount {
    /// `holds / trials`, `None` with no trial.
    pub fn fraction(&self) -> Option<f64> {
        (self.trials > 0).then(|| self.holds as f64 / self.trials as f64)
    }

    /// The Wilson interval.
    pub fn interval(&self) -> Option<(f64, f64)> {
        wilson(self.holds, self.trials)
    }

    pub(crate) fn push(&mut self, f: Option<bool>) {
        if let Some(h) = f {
            self.trials += 1;
            self.holds += h as u64;
        }
    }
}

/// A finding's cells in `findings.csv` order: `finding, holds, trials, fraction, ci_low,
/// ci_high`.
pub(crate) fn finding_cells(id: &str, c: &FindingCount) -> Vec<String> {
    let ci = c.interval();
    vec![
        id.to_string(),
        c.holds.to_string(),
        c.trials.to_string(),
        fmt_opt(c.fraction()),
        fmt_opt(ci.map(|x| x.0)),
        fmt_opt(ci.map(|x| x.1)),
    ]
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_known_values() {
        // Known values (z = 1.96): 0/10 -> [0, 0.2775], 10/10 -> [0.7225, 1],
        // 5/10 -> [0.2366, 0.7634], 81/263 -> [0.2553, 0.3662].
        let close = |a: (f64, f64), b: (f64, f64)| {
            assert!(
                (a.0 - b.0).abs() < 5e-5 && (a.1 - b.1).abs() < 5e-5,
                "{a:?} vs {b:?}"
            )
        };
        close(wilson(0, 10).unwrap(), (0.0, 0.2775));
        close(wilson(10, 10).unwrap(), (0.7225, 1.0));
        close(wilson(5, 10).unwrap(), (0.2366, 0.7634));
        close(wilson(81, 263).unwrap(), (0.2553, 0.3662));
        close(wilson(1, 1).unwrap(), (0.2065, 1.0));
        assert_eq!(wilson(0, 0), None);
    }
}
