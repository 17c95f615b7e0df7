//! Streaming block counts: push symbols one at a time, read block measures at any moment.
//!
//! A [`BlockAccumulator`] with alphabet `b` and maximal block length `k` keeps, for every
//! `L = 1..=k`, the dense counts of the windows of length `L` seen so far (`Σ_L b^L` counters),
//! plus at most `k − 1` leading and `k − 1` trailing symbols. Its memory is therefore fixed at
//! construction — independent of how many symbols are pushed ([`BlockAccumulator::memory_bytes`]).
//!
//! Two accumulators combine exactly:
//! - [`BlockAccumulator::append`]: the other accumulator's symbols *continue* this one's current
//!   run (chunks of one long series). The windows that straddle the boundary are counted from
//!   this one's last `k − 1` symbols and the other's first `k − 1`, so splitting a series into
//!   chunks, accumulating each and appending them gives exactly the counts of the whole series.
//! - [`BlockAccumulator::merge_runs`]: the other accumulator's runs are *separate* runs of the
//!   ensemble (no window crosses between them), PyInform's 2-D pooling.
//!
//! [`BlockAccumulator::end_run`] closes the current run: the next pushed symbol starts a new run.

use crate::counts::{DENSE_LIMIT, JointCounts};
use crate::entropy::clean;
use crate::error::{InfoError, Result, positive};
use crate::measures::mi2;
use crate::symbol::Symbol;

/// Streaming counts of the blocks of length `1..=k` over an alphabet of size `b`.
///
/// ```
/// use entrobot_info::BlockAccumulator;
/// let series = [0u8, 1, 1, 0, 1, 0, 0, 1, 1];
/// let mut acc = BlockAccumulator::new(2, 3)?;
/// for chunk in series.chunks(4) {
///     acc.extend(chunk)?; // chunks of one run
/// }
/// assert_eq!(acc.block_entropies()?, entrobot_info::block_entropies(&series, 3)?);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BlockAccumulator {
    alphabet: u64,
    k: usize,
    /// `counts[l − 1]` holds the counts of the windows of length `l`, indexed by block code.
    counts: Vec<Vec<u64>>,
    /// First `min(k − 1, first run length)` symbols of the first run.
    head: Vec<u64>,
    /// Last `min(k − 1, current run length)` symbols of the current (last) run.
    tail: Vec<u64>,
    runs: u64,
    open: bool,
    n: u64,
    first_len: u64,
    cur_len: u64,
    longest: u64,
}

impl BlockAccumulator {
    /// An empty accumulator for symbols `0..alphabet` and blocks up to length `k`.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if `alphabet == 0` or `k == 0`;
    /// [`InfoError::StateSpaceTooLarge`] if `alphabet^k` exceeds [`DENSE_LIMIT`].
    pub fn new(alphabet: u64, k: usize) -> Result<Self> {
        positive("alphabet", alphabet)?;
        positive("k", k as u64)?;
        let top = alphabet
            .checked_pow(k as u32)
            .ok_or(InfoError::StateSpaceTooLarge)?;
        if top > DENSE_LIMIT {
            return Err(InfoError::StateSpaceTooLarge);
        }
        let counts = (1..=k)
            .map(|l| vec![0u64; alphabet.pow(l as u32) as usize])
            .collect();
        Ok(BlockAccumulator {
            alphabet,
            k,
            counts,
            head: Vec::with_capacity(k - 1),
            tail: Vec::with_capacity(k),
            runs: 0,
            open: false,
            n: 0,
            first_len: 0,
            cur_len: 0,
            longest: 0,
        })
    }

    /// Alphabet size.
    pub fn alphabet(&self) -> u64 {
        self.alphabet
    }

    /// Maximal block length.
    pub fn max_len(&self) -> usize {
        self.k
    }

    /// Number of symbols pushed (over all runs).
    pub fn len(&self) -> u64 {
        self.n
    }

    /// Whether no symbol was pushed.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Number of runs started.
    pub fn runs(&self) -> u64 {
        self.runs
    }

    /// Bytes of heap and inline memory held: fixed at construction (`8 · Σ_{L=1..k} b^L` for the
    /// counts plus `O(k)`), whatever the number of symbols pushed.
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.counts.capacity() * std::mem::size_of::<Vec<u64>>()
            + self.counts.iter().map(|c| c.capacity() * 8).sum::<usize>()
            + (self.head.capacity() + self.tail.capacity()) * 8
    }

    /// Appends one symbol to the current run (starting a run if none is open).
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] if `symbol >= alphabet` (nothing is recorded).
    pub fn push<S: Symbol>(&mut self, symbol: S) -> Result<()> {
        let s = symbol.to_u64();
        if s >= self.alphabet {
            return Err(InfoError::SymbolOutOfRange {
                symbol: s,
                alphabet: self.alphabet,
            });
        }
        if !self.open {
            self.open = true;
            self.runs += 1;
            self.tail.clear();
            self.cur_len = 0;
        }
        if self.runs == 1 && self.head.len() < self.k - 1 {
            self.head.push(s);
        }
        // Windows ending at s: s alone, then extended backwards over the tail.
        let mut code = s;
        let mut place = 1u64;
        self.counts[0][code as usize] += 1;
        for (l, &prev) in (2..=self.k).zip(self.tail.iter().rev()) {
            place *= self.alphabet;
            code += prev * place;
            self.counts[l - 1][code as usize] += 1;
        }
        if self.k > 1 {
            if self.tail.len() == self.k - 1 {
                self.tail.remove(0);
            }
            self.tail.push(s);
        }
        self.n += 1;
        self.cur_len += 1;
        if self.runs == 1 {
            self.first_len = self.cur_len;
        }
        self.longest = self.longest.max(self.cur_len);
        Ok(())
    }

    /// Pushes every symbol of `symbols` (see [`Self::push`]).
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] at the first bad symbol (the symbols before it are kept).
    pub fn extend<S: Symbol>(&mut self, symbols: &[S]) -> Result<()> {
        for &s in symbols {
            self.push(s)?;
        }
        Ok(())
    }

    /// Closes the current run: the next symbol starts a new, independent run (no window crosses).
    pub fn end_run(&mut self) {
        self.open = false;
    }

    fn check_shape(&self, other: &Self) -> Result<()> {
        if self.alphabet != other.alphabet || self.k != other.k {
            return Err(InfoError::IncompatibleShapes {
                left: vec![self.alphabet, self.k as u64],
                right: vec![other.alphabet, other.k as u64],
            });
        }
        Ok(())
    }

    fn add_counts(&mut self, other: &Self) {
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
    }

    /// Adds `other`'s runs as separate runs of the ensemble (ensemble semantics: no window
    /// crosses between this accumulator's last run and `other`'s first).
    ///
    /// # Errors
    /// [`InfoError::IncompatibleShapes`] if the alphabets or block lengths differ.
    pub fn merge_runs(&mut self, other: &Self) -> Result<()> {
        self.check_shape(other)?;
        if other.runs == 0 {
            return Ok(());
        }
        if self.runs == 0 {
            *self = other.clone();
            return Ok(());
        }
        self.add_counts(other);
        self.runs += other.runs;
        self.n += other.n;
        self.tail = other.tail.clone();
        self.open = other.open;
        self.cur_len = other.cur_len;
        self.longest = self.longest.max(other.longest);
        Ok(())
    }

    /// Appends `other` as the continuation of this accumulator's current run (chunked series):
    /// afterwards the counts are exactly those of the concatenated symbols. If this accumulator's
    /// run was closed with [`Self::end_run`] (or it is empty), this is [`Self::merge_runs`].
    ///
    /// # Errors
    /// [`InfoError::IncompatibleShapes`] if the alphabets or block lengths differ.
    pub fn append(&mut self, other: &Self) -> Result<()> {
        self.check_shape(other)?;
        if other.runs == 0 {
            return Ok(());
        }
        if self.runs == 0 || !self.open {
            return self.merge_runs(other);
        }
        self.add_counts(other);
        // Windows straddling the boundary: start in self.tail, end in other.head.
        let mut w = self.tail.clone();
        let cut = w.len();
        w.extend_from_slice(&other.head);
        for i in 0..cut {
            let mut code = 0u64;
            for (l, &s) in (1..=self.k).zip(&w[i..]) {
                code = code * self.alphabet + s;
                if i + l > cut {
                    self.counts[l - 1][code as usize] += 1;
                }
            }
        }
        let merged_len = self.cur_len + other.first_len;
        if self.runs == 1 {
            let room = (self.k - 1).saturating_sub(self.head.len());
            self.head.extend(other.head.iter().take(room));
            self.first_len = merged_len;
        }
        if other.runs == 1 {
            let mut t = self.tail.clone();
            t.extend_from_slice(&other.tail);
            let drop = t.len().saturating_sub(self.k - 1);
            self.tail = t[drop..].to_vec();
            self.cur_len = merged_len;
        } else {
            self.tail = other.tail.clone();
            self.cur_len = other.cur_len;
        }
        self.longest = self.longest.max(other.longest).max(merged_len);
        self.runs += other.runs - 1;
        self.n += other.n;
        self.open = other.open;
        Ok(())
    }

    fn table(&self, l: usize) -> Result<&Vec<u64>> {
        if l == 0 || l > self.k {
            return Err(InfoError::InvalidParameter {
                name: "block length",
                value: l as u64,
                reason: "must be in 1..=k of the accumulator",
            });
        }
        let t = &self.counts[l - 1];
        if self.n == 0 {
            return Err(InfoError::EmptySeries);
        }
        if (self.longest as usize) < l {
            return Err(InfoError::WindowTooLong {
                window: l,
                longest: self.longest as usize,
            });
        }
        Ok(t)
    }

    /// Counts of the windows of length `l` (`1 ≤ l ≤ k`), one variable of radix `b^l`.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if `l` is not in `1..=k`; [`InfoError::EmptySeries`];
    /// [`InfoError::WindowTooLong`] if no run holds `l` symbols.
    pub fn block_counts(&self, l: usize) -> Result<JointCounts> {
        let t = self.table(l)?;
        JointCounts::from_dense(vec![self.alphabet.pow(l as u32)], t.clone())
    }

    fn split_counts(&self, first: usize, second: usize) -> Result<JointCounts> {
        let t = self.table(first + second)?;
        JointCounts::from_dense(
            vec![
                self.alphabet.pow(first as u32),
                self.alphabet.pow(second as u32),
            ],
            t.clone(),
        )
    }

    /// Block entropy `H(l)` in bits, as [`crate::block_entropy`] on the pushed symbols.
    ///
    /// # Errors
    /// As [`Self::block_counts`].
    pub fn block_entropy(&self, l: usize) -> Result<f64> {
        let t = self.table(l)?;
        Ok(crate::entropy::plugin_entropy(t))
    }

    /// `[H(1), …, H(k)]` in bits.
    ///
    /// # Errors
    /// As [`Self::block_counts`] with `l = k`.
    pub fn block_entropies(&self) -> Result<Vec<f64>> {
        (1..=self.k).map(|l| self.block_entropy(l)).collect()
    }

    /// `H(l) − H(l − 1)` in bits, as [`crate::block_entropy_rate`].
    ///
    /// # Errors
    /// As [`Self::block_counts`].
    pub fn block_entropy_rate(&self, l: usize) -> Result<f64> {
        let h = self.block_entropy(l)?;
        Ok(if l == 1 {
            h
        } else {
            h - self.block_entropy(l - 1)?
        })
    }

    /// Entropy rate with history `h` (needs `h + 1 ≤ k`), as [`crate::entropy_rate`].
    ///
    /// # Errors
    /// As [`Self::block_counts`] with `l = h + 1`; `h == 0` is invalid.
    pub fn entropy_rate(&self, h: usize) -> Result<f64> {
        positive("history", h as u64)?;
        let j = self.split_counts(h, 1)?;
        Ok(clean(j.entropy() - j.marginal(&[0])?.entropy()))
    }

    /// Active information with history `h` (needs `h + 1 ≤ k`), as
    /// [`crate::active_information`].
    ///
    /// # Errors
    /// As [`Self::entropy_rate`].
    pub fn active_information(&self, h: usize) -> Result<f64> {
        positive("history", h as u64)?;
        mi2(&self.split_counts(h, 1)?)
    }

    /// Excess entropy with history `h` (needs `2h ≤ k`), as [`crate::excess_entropy`].
    ///
    /// # Errors
    /// As [`Self::block_counts`] with `l = 2h`; `h == 0` is invalid.
    pub fn excess_entropy(&self, h: usize) -> Result<f64> {
        positive("history", h as u64)?;
        mi2(&self.split_counts(h, h)?)
    }
}
