//! Summary statistics over runs: mean, standard error and the 95% half-width of model §6.

use serde::Serialize;

/// The `z` of a two-sided 95% normal interval.
pub const Z95: f64 = 1.96;

/// Mean and spread of one measure over `n` runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    /// Number of runs.
    pub n: u64,
    /// Sample mean.
    pub mean: f64,
    /// Sample standard deviation (divisor `n − 1`); `None` when `n = 1`.
    pub sd: Option<f64>,
}

impl Estimate {
    /// The estimate of `values` (at least one).
    ///
    /// ```
    /// use entrobot_lab::Estimate;
    ///
    /// let e = Estimate::of([1.0, 2.0, 3.0]);
    /// assert_eq!((e.n, e.mean, e.sd), (3, 2.0, Some(1.0)));
    /// assert_eq!(e.half_width(), Some(1.96 * (1.0 / 3f64.sqrt()))); // 1.96 · s / √n
    /// ```
    pub fn of(values: impl IntoIterator<Item = f64>) -> Estimate {
        let mut w = Welford::default();
        for x in values {
            w.push(x);
        }
        w.estimate()
    }

    /// Standard error `s / √n`, 0 when `n = 1` (model §9).
    pub fn se(&self) -> f64 {
        self.sd.map_or(0.0, |s| s / (self.n as f64).sqrt())
    }

    /// The 95% half-width `1.96 · s / √n`, `None` when `n = 1`.
    pub fn half_width(&self) -> Option<f64> {
        self.sd.map(|_| Z95 * self.se())
    }
}

/// The running mean and spread of values given one at a time: [`Estimate::of`] without
/// holding the values. Two passes over a small buffer would allocate; Welford's update is
/// exact enough and order-fixed, so values pushed in the same order give the same estimate
/// bit for bit, whatever the threads.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Welford {
    n: u64,
    mean: f64,
    m2: f64,
}

impl Welford {
    /// Adds the next value.
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        welford_step(&mut self.mean, &mut self.m2, self.n as f64, x);
    }

    /// The estimate of the values pushed so far.
    pub fn estimate(&self) -> Estimate {
        welford_estimate(self.n, self.mean, self.m2)
    }
}

/// Welford's update of a running mean and sum of squared deviations by the `n`-th value `x`
/// (the one place its operations are written: [`Welford`] and the lab's side-by-side folds
/// take it, so their estimates agree bit for bit).
#[inline(always)]
pub(crate) fn welford_step(mean: &mut f64, m2: &mut f64, n: f64, x: f64) {
    let d = x - *mean;
    *mean += d / n;
    *m2 += d * (x - *mean);
}

/// The estimate of `n` values of running mean `mean` and sum of squared deviations `m2`
/// ([`welford_step`]'s state).
pub(crate) fn welford_estimate(n: u64, mean: f64, m2: f64) -> Estimate {
    Estimate {
        n,
        mean,
        sd: (n > 1).then(|| (m2 / (n - 1) as f64).max(0.0).sqrt()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        let e = Estimate::of([1.0, 2.0, 3.0, 4.0]);
        assert_eq!(e.mean, 2.5);
        let sd = (5.0f64 / 3.0).sqrt();
        assert!((e.sd.unwrap() - sd).abs() < 1e-15);
        assert!((e.se() - sd / 2.0).abs() < 1e-15);
        assert!((e.half_width().unwrap() - 1.96 * sd / 2.0).abs() < 1e-15);
        let one = Estimate::of([7.0]);
        assert_eq!(
            (one.mean, one.sd, one.se(), one.half_width()),
            (7.0, None, 0.0, None)
        );
    }
}
