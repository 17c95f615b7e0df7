//! Empirical distributions over the events `0..n` ([`Dist`], the histogram PyInform's `Dist`
//! and Inform's `inform_dist` model), the input of the [`crate::shannon`] functions.

use crate::error::{InfoError, Result, positive};
use crate::symbol::Symbol;

/// An empirical distribution: observation counts of the events `0..len()`.
///
/// A distribution is *valid* ([`Dist::is_valid`]) once it holds at least one observation; the
/// probability of event `e` is then `count(e) / total()`.
///
/// ```
/// use entrobot_info::Dist;
/// let mut d = Dist::new(3)?;
/// d.tick(0)?;
/// d.tick(2)?;
/// d.tick(2)?;
/// assert_eq!(d.counts(), &[1, 0, 2]);
/// assert_eq!(d.total(), 3);
/// assert_eq!(d.probability(2)?, 2.0 / 3.0);
/// assert_eq!(Dist::infer(&[0u8, 1, 1, 3])?.counts(), &[1, 2, 0, 1]);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Dist {
    histogram: Vec<u64>,
    total: u64,
}

impl Dist {
    /// A distribution over `0..n` with no observation.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if `n == 0`.
    pub fn new(n: usize) -> Result<Self> {
        positive("support size", n as u64)?;
        Ok(Dist {
            histogram: vec![0; n],
            total: 0,
        })
    }

    /// A distribution with the given counts (event `e` observed `counts[e]` times).
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if `counts` is empty.
    pub fn from_counts(counts: Vec<u64>) -> Result<Self> {
        positive("support size", counts.len() as u64)?;
        let total = counts.iter().sum();
        Ok(Dist {
            histogram: counts,
            total,
        })
    }

    /// The distribution of the observed `events`, over `0..=max(events)` (Inform's
    /// `inform_dist_infer`).
    ///
    /// # Errors
    /// [`InfoError::EmptySeries`] if `events` is empty.
    pub fn infer<S: Symbol>(events: &[S]) -> Result<Self> {
        let max = events
            .iter()
            .map(|e| e.to_u64())
            .max()
            .ok_or(InfoError::EmptySeries)?;
        let mut d = Dist::new(max as usize + 1)?;
        for e in events {
            d.histogram[e.to_u64() as usize] += 1;
        }
        d.total = events.len() as u64;
        Ok(d)
    }

    /// The uniform distribution over `0..n`: one observation of each event.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if `n == 0`.
    pub fn uniform(n: usize) -> Result<Self> {
        Dist::from_counts(vec![1; n])
    }

    /// Size of the support (number of events).
    #[allow(clippy::len_without_is_empty)] // a distribution's support is never empty
    pub fn len(&self) -> usize {
        self.histogram.len()
    }

    /// Total number of observations.
    pub fn total(&self) -> u64 {
        self.total
    }

    /// The observation counts, indexed by event.
    pub fn counts(&self) -> &[u64] {
        &self.histogram
    }

    /// Whether the distribution holds at least one observation (so that probabilities exist).
    pub fn is_valid(&self) -> bool {
        self.total > 0
    }

    /// Resizes the support to `0..n`: growing adds events with no observation, shrinking drops
    /// the last events and their observations.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if `n == 0`.
    pub fn resize(&mut self, n: usize) -> Result<()> {
        positive("support size", n as u64)?;
        self.histogram.resize(n, 0);
        self.total = self.histogram.iter().sum();
        Ok(())
    }

    fn check(&self, event: usize) -> Result<()> {
        if event >= self.histogram.len() {
            return Err(InfoError::SymbolOutOfRange {
                symbol: event as u64,
                alphabet: self.histogram.len() as u64,
            });
        }
        Ok(())
    }

    /// Number of observations of `event`.
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] if `event >= len()`.
    pub fn get(&self, event: usize) -> Result<u64> {
        self.check(event)?;
        Ok(self.histogram[event])
    }

    /// Sets the number of observations of `event` to `count`.
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] if `event >= len()`.
    pub fn set(&mut self, event: usize, count: u64) -> Result<()> {
        self.check(event)?;
        self.total = self.total - self.histogram[event] + count;
        self.histogram[event] = count;
        Ok(())
    }

    /// Adds one observation of `event` and returns its new count.
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] if `event >= len()`.
    pub fn tick(&mut self, event: usize) -> Result<u64> {
        self.check(event)?;
        self.histogram[event] += 1;
        self.total += 1;
        Ok(self.histogram[event])
    }

    /// Adds one observation of each of `events`.
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] at the first event outside the support (the events
    /// before it are kept).
    pub fn accumulate<S: Symbol>(&mut self, events: &[S]) -> Result<()> {
        for e in events {
            self.tick(e.to_u64() as usize)?;
        }
        Ok(())
    }

    /// Probability `count(event) / total()` of `event`.
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] if `event >= len()`; [`InfoError::EmptySeries`] if the
    /// distribution holds no observation.
    pub fn probability(&self, event: usize) -> Result<f64> {
        self.check(event)?;
        if !self.is_valid() {
            return Err(InfoError::EmptySeries);
        }
        Ok(self.histogram[event] as f64 / self.total as f64)
    }

    /// The probabilities of all events, in event order.
    ///
    /// # Errors
    /// [`InfoError::EmptySeries`] if the distribution holds no observation.
    pub fn probabilities(&self) -> Result<Vec<f64>> {
        if !self.is_valid() {
            return Err(InfoError::EmptySeries);
        }
        let n = self.total as f64;
        Ok(self.histogram.iter().map(|&c| c as f64 / n).collect())
    }

    /// `p(event)` without checks: NaN when the distribution is invalid (as Inform).
    pub(crate) fn p(&self, event: usize) -> f64 {
        self.histogram[event] as f64 / self.total as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_follow_every_edit() {
        let mut d = Dist::from_counts(vec![3, 2, 3]).unwrap();
        d.set(1, 5).unwrap();
        assert_eq!((d.total(), d.get(1).unwrap()), (11, 5));
        d.resize(2).unwrap();
        assert_eq!((d.counts(), d.total()), (&[3, 5][..], 8));
        d.resize(4).unwrap();
        assert_eq!(d.counts(), &[3, 5, 0, 0]);
        assert!(Dist::new(0).is_err() && d.get(4).is_err() && d.tick(9).is_err());
        assert!(!Dist::new(2).unwrap().is_valid());
        assert_eq!(
            Dist::new(2).unwrap().probability(0),
            Err(InfoError::EmptySeries)
        );
    }
}
