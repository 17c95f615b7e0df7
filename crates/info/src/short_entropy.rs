//! Plug-in entropies of many short histograms with the lookup tables of
//! [`plugin_entropy_short`] fetched once (the per-run measures of an evaluation).

use crate::entropy::{XLOGX_TABLE, log2_table, non_negative, plugin_entropy_short, xlogx_table};

/// [`plugin_entropy_short`] for many short histograms, its lookup tables fetched once: the
/// same value bit for bit (the same terms added in the same order; the `0.0` of an empty bin
/// adds nothing to a sum `≥ +0.0`, so empty bins are skipped without a branch on them).
#[derive(Debug, Clone, Copy)]
pub struct ShortEntropy {
    xlogx: &'static [f64; XLOGX_TABLE],
    log2: &'static [f64; XLOGX_TABLE],
}

impl Default for ShortEntropy {
    fn default() -> Self {
        ShortEntropy::new()
    }
}

impl ShortEntropy {
    /// The tables (computed on first use in the process).
    pub fn new() -> ShortEntropy {
        ShortEntropy {
            xlogx: xlogx_table().try_into().expect("table size"),
            log2: log2_table().try_into().expect("table size"),
        }
    }

    /// The totals below which [`ShortEntropy::small`] and [`ShortEntropy::small_log2`]
    /// take every value from the tables.
    pub const SMALL: u64 = XLOGX_TABLE as u64;

    /// `log2 n` as [`plugin_entropy_short`] takes it for a histogram of `n` counts.
    #[inline(always)]
    pub fn log2(&self, n: u64) -> f64 {
        if n < Self::SMALL {
            self.small_log2(n)
        } else {
            (n as f64).log2()
        }
    }

    /// [`ShortEntropy::log2`] of `n` below [`ShortEntropy::SMALL`] (`n` is taken modulo it).
    #[inline(always)]
    pub fn small_log2(&self, n: u64) -> f64 {
        self.log2[n as usize & (XLOGX_TABLE - 1)]
    }

    /// [`plugin_entropy_short`]`(counts)` for counts summing to `total`, given
    /// `log2_total = self.log2(total)` (histograms of one total share it).
    #[inline(always)]
    pub fn of(&self, counts: &[u64], total: u64, log2_total: f64) -> f64 {
        if total < Self::SMALL {
            self.small(counts, total, log2_total)
        } else {
            plugin_entropy_short_cold(counts)
        }
    }

    /// [`ShortEntropy::of`] for a `total` below [`ShortEntropy::SMALL`]: every count is at
    /// most the total, so each `c log2 c` is looked up without a branch (the counts are
    /// taken modulo [`ShortEntropy::SMALL`], so counts that do not sum to `total` give a
    /// wrong value, never a panic).
    #[inline(always)]
    pub fn small(&self, counts: &[u64], total: u64, log2_total: f64) -> f64 {
        debug_assert_eq!(counts.iter().sum::<u64>(), total);
        debug_assert!(total < Self::SMALL);
        let (mut s, mut bins) = (0.0, 0usize);
        for &c in counts {
            bins += (c > 0) as usize;
            s += self.small_term(c);
        }
        self.from_sum(s, bins, total, log2_total)
    }

    /// The term `c log2 c` of a count below [`ShortEntropy::SMALL`] (taken modulo it), for
    /// a caller that adds the terms itself: [`ShortEntropy::small`] is
    /// [`ShortEntropy::from_sum`] of their sum from `0.0` in count order and of the number
    /// of non-zero counts.
    #[inline(always)]
    pub fn small_term(&self, c: u64) -> f64 {
        self.xlogx[c as usize & (XLOGX_TABLE - 1)]
    }

    /// The entropy of counts summing to `total` whose terms ([`ShortEntropy::small_term`])
    /// add up to `s` (from `0.0`, in count order), `bins` of them non-zero.
    #[inline(always)]
    pub fn from_sum(&self, s: f64, bins: usize, total: u64, log2_total: f64) -> f64 {
        if total == 0 || bins <= 1 {
            return 0.0;
        }
        non_negative(log2_total - s / total as f64)
    }
}

/// [`plugin_entropy_short`], kept out of the callers of [`ShortEntropy::of`] (large totals
/// are rare there).
#[cold]
#[inline(never)]
fn plugin_entropy_short_cold(counts: &[u64]) -> f64 {
    plugin_entropy_short(counts)
}
