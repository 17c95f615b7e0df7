//! Histograms (counts) over one or several variables, and the window-counting engine.
//!
//! A [`JointCounts`] holds the counts of the joint states of several variables. Variable `i`
//! takes values `0..radices[i]`; a joint state is stored as the mixed-radix *code*
//! `((v0 · r1 + v1) · r2 + v2) …` (first variable most significant). Blocks of `L` consecutive
//! symbols of a series with alphabet `b` use the code `Σ x[t+j] · b^(L−1−j)` (earliest symbol
//! most significant), so a block's prefix is `code / b^m` and its suffix `code % b^m`.
//!
//! Tables with at most [`DENSE_LIMIT`] joint states are dense arrays unless they would be mostly
//! empty (a short series counted in a large space: its sorted window codes are kept instead);
//! larger ones are ordered maps holding only the observed states. Either way entropies sum their terms in code order, so
//! a value does not depend on the representation or on the run (no hash order).

use std::collections::BTreeMap;

use crate::entropy::{Estimator, clean, estimate_nonzero, plugin_from_iter};
use crate::error::{InfoError, Result};
use crate::kernel::{
    CHUNK, Comp, Var, check_aligned, chunk_codes, chunks, comp_radices, count_bytes, count_dense,
    n_windows,
};
use crate::symbol::{Runs, VarRuns};

/// Largest number of joint states stored as a dense table (2^22); larger spaces are sparse.
pub const DENSE_LIMIT: u64 = 1 << 22;

#[derive(Debug, Clone, PartialEq)]
enum Table {
    Dense(Vec<u64>),
    /// Observed states only, in code order, so that sums over them run in the dense order.
    Sparse(BTreeMap<u64, u64>),
}

/// Counts of the joint states of one or several discrete variables.
#[derive(Debug, Clone, PartialEq)]
pub struct JointCounts {
    radices: Vec<u64>,
    space: u64,
    total: u64,
    table: Table,
}

fn product(radices: &[u64]) -> Result<u64> {
    radices
        .iter()
        .try_fold(1u64, |a, &r| a.checked_mul(r))
        .ok_or(InfoError::StateSpaceTooLarge)
}

impl JointCounts {
    /// A one-variable histogram: `counts[v]` is the number of observations of value `v`.
    pub fn from_counts(counts: Vec<u64>) -> Self {
        let space = counts.len() as u64;
        let total = counts.iter().sum();
        JointCounts {
            radices: vec![space],
            space,
            total,
            table: Table::Dense(counts),
        }
    }

    /// A dense joint histogram over variables with the given radices; `counts` is indexed by
    /// the mixed-radix code (first variable most significant).
    ///
    /// # Errors
    /// [`InfoError::MismatchedLengths`] if `counts.len()` is not the product of the radices;
    /// [`InfoError::StateSpaceTooLarge`] if that product overflows.
    pub fn from_dense(radices: Vec<u64>, counts: Vec<u64>) -> Result<Self> {
        let space = product(&radices)?;
        if space != counts.len() as u64 {
            return Err(InfoError::MismatchedLengths {
                left: counts.len(),
                right: space as usize,
            });
        }
        let total = counts.iter().sum();
        Ok(JointCounts {
            radices,
            space,
            total,
            table: Table::Dense(counts),
        })
    }

    /// An empty histogram over the given radices (dense if small enough).
    ///
    /// # Errors
    /// [`InfoError::StateSpaceTooLarge`] if the product of the radices overflows `u64`.
    pub fn zeros(radices: Vec<u64>) -> Result<Self> {
        let space = product(&radices)?;
        let table = if space <= DENSE_LIMIT {
            Table::Dense(vec![0; space as usize])
        } else {
            Table::Sparse(BTreeMap::new())
        };
        Ok(JointCounts {
            radices,
            space,
            total: 0,
            table,
        })
    }

    /// An empty histogram over the given radices that will hold about `entries` observations:
    /// dense unless [`sparse_is_cheaper`].
    pub(crate) fn with_room(radices: Vec<u64>, entries: u64) -> Result<Self> {
        let space = product(&radices)?;
        let table = if sparse_is_cheaper(space, entries) {
            Table::Sparse(BTreeMap::new())
        } else {
            Table::Dense(vec![0; space as usize])
        };
        Ok(JointCounts {
            radices,
            space,
            total: 0,
            table,
        })
    }

    /// Adds `n` observations of the joint state `code`.
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] if `code` is not below the size of the joint space.
    pub fn add(&mut self, code: u64, n: u64) -> Result<()> {
        if code >= self.space {
            return Err(InfoError::SymbolOutOfRange {
                symbol: code,
                alphabet: self.space,
            });
        }
        self.add_unchecked(code, n);
        Ok(())
    }

    #[inline]
    pub(crate) fn add_unchecked(&mut self, code: u64, n: u64) {
        self.total += n;
        match &mut self.table {
            Table::Dense(v) => v[code as usize] += n,
            Table::Sparse(m) => *m.entry(code).or_insert(0) += n,
        }
    }

    /// The joint histogram of several aligned series (or ensembles with equal run lengths): one
    /// observation per time step, variable `i` taken from `vars[i]`. The radices are the
    /// alphabets of the series (`max(2, max + 1)` unless declared).
    ///
    /// # Errors
    /// [`InfoError::EmptySeries`], [`InfoError::MismatchedLengths`],
    /// [`InfoError::StateSpaceTooLarge`].
    ///
    /// ```
    /// use entrobot_info::JointCounts;
    /// let x = [0u8, 1, 2, 3];
    /// let parity = [0u8, 1, 0, 1];
    /// let j = JointCounts::of_series(&[&x[..], &parity[..]])?;
    /// assert_eq!(j.radices(), &[4, 2]);
    /// assert_eq!(j.mutual_information(&[0], &[1])?, 1.0);
    /// assert_eq!(j.marginal(&[1])?.entropy(), 1.0);
    /// # Ok::<(), entrobot_info::InfoError>(())
    /// ```
    pub fn of_series<R: Runs + ?Sized>(vars: &[&R]) -> Result<Self> {
        let v: Vec<Var<'_>> = vars.iter().map(|r| Var::new(*r)).collect::<Result<_>>()?;
        let comps: Vec<Comp> = (0..v.len())
            .map(|i| Comp {
                var: i,
                offset: 0,
                len: 1,
            })
            .collect();
        tabulate(&v, &comps, 1)
    }

    /// Radix (number of values) of each variable.
    pub fn radices(&self) -> &[u64] {
        &self.radices
    }

    /// Number of joint states (product of the radices).
    pub fn space(&self) -> u64 {
        self.space
    }

    /// Total number of observations.
    pub fn total(&self) -> u64 {
        self.total
    }

    /// Count of the joint state `code`.
    pub fn count(&self, code: u64) -> u64 {
        match &self.table {
            Table::Dense(v) => v.get(code as usize).copied().unwrap_or(0),
            Table::Sparse(m) => m.get(&code).copied().unwrap_or(0),
        }
    }

    /// The mixed-radix code of a joint state given by its values.
    ///
    /// # Errors
    /// [`InfoError::MismatchedLengths`] if `values` has the wrong length;
    /// [`InfoError::SymbolOutOfRange`] if a value is not below its radix.
    pub fn code_of(&self, values: &[u64]) -> Result<u64> {
        if values.len() != self.radices.len() {
            return Err(InfoError::MismatchedLengths {
                left: values.len(),
                right: self.radices.len(),
            });
        }
        let mut c = 0u64;
        for (&v, &r) in values.iter().zip(&self.radices) {
            if v >= r {
                return Err(InfoError::SymbolOutOfRange {
                    symbol: v,
                    alphabet: r,
                });
            }
            c = c * r + v;
        }
        Ok(c)
    }

    /// The observed joint states and their counts, sorted by code.
    pub fn nonzero(&self) -> Vec<(u64, u64)> {
        match &self.table {
            Table::Dense(v) => v
                .iter()
                .enumerate()
                .filter(|(_, c)| **c > 0)
                .map(|(i, &c)| (i as u64, c))
                .collect(),
            Table::Sparse(m) => m
                .iter()
                .filter(|(_, c)| **c > 0)
                .map(|(&k, &c)| (k, c))
                .collect(),
        }
    }

    /// The dense table of counts indexed by code, if the table is dense.
    pub fn dense(&self) -> Option<&[u64]> {
        match &self.table {
            Table::Dense(v) => Some(v),
            Table::Sparse(_) => None,
        }
    }

    fn nonzero_counts(&self) -> Vec<u64> {
        match &self.table {
            Table::Dense(v) => v.iter().copied().filter(|&c| c > 0).collect(),
            Table::Sparse(m) => m.values().copied().filter(|&c| c > 0).collect(),
        }
    }

    /// Plug-in entropy of the joint distribution, in bits. Exactly `0.0` when at most one
    /// state is observed.
    pub fn entropy(&self) -> f64 {
        match &self.table {
            Table::Dense(v) => plugin_from_iter(v.iter().copied(), self.total),
            Table::Sparse(m) => plugin_from_iter(m.values().copied(), self.total),
        }
    }

    /// Entropy of the joint distribution with the given estimator, in bits. Estimators that
    /// need the number of possible states `K` (NSB) use [`Self::space`].
    pub fn entropy_with(&self, estimator: Estimator) -> f64 {
        if estimator == Estimator::PlugIn {
            return self.entropy();
        }
        estimate_nonzero(estimator, &self.nonzero_counts(), self.space)
    }

    /// The marginal histogram of the variables `keep` (indices into [`Self::radices`], in the
    /// order given).
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if an index is out of range.
    pub fn marginal(&self, keep: &[usize]) -> Result<JointCounts> {
        if let Some(&bad) = keep.iter().find(|&&i| i >= self.radices.len()) {
            return Err(InfoError::InvalidParameter {
                name: "keep",
                value: bad as u64,
                reason: "variable index out of range",
            });
        }
        let radices: Vec<u64> = keep.iter().map(|&i| self.radices[i]).collect();
        // Place value of each variable in the joint code.
        let nv = self.radices.len();
        let mut place = vec![1u64; nv];
        for i in (0..nv.saturating_sub(1)).rev() {
            place[i] = place[i + 1] * self.radices[i + 1];
        }
        // Fast path: keeping a leading run of variables is a division.
        let is_prefix = keep.iter().enumerate().all(|(j, &i)| i == j);
        let mut out = JointCounts::with_room(radices, self.total)?;
        if is_prefix {
            let div = if keep.is_empty() {
                self.space
            } else {
                place[keep.len() - 1]
            };
            if let (Table::Dense(src), Table::Dense(dst)) = (&self.table, &mut out.table) {
                let d = div as usize;
                for (o, chunk) in dst.iter_mut().zip(src.chunks(d.max(1))) {
                    *o = chunk.iter().sum();
                }
                out.total = self.total;
                return Ok(out);
            }
        }
        let map = |code: u64| -> u64 {
            let mut c = 0u64;
            for &i in keep {
                c = c * self.radices[i] + (code / place[i]) % self.radices[i];
            }
            c
        };
        match &self.table {
            Table::Dense(v) => {
                for (code, &n) in v.iter().enumerate() {
                    if n > 0 {
                        out.add_unchecked(map(code as u64), n);
                    }
                }
            }
            Table::Sparse(m) => {
                for (&code, &n) in m {
                    out.add_unchecked(map(code), n);
                }
            }
        }
        Ok(out)
    }

    /// Adds the counts of `other` (same radices) to `self`.
    ///
    /// # Errors
    /// [`InfoError::IncompatibleShapes`] if the radices differ.
    pub fn merge(&mut self, other: &JointCounts) -> Result<()> {
        if self.radices != other.radices {
            return Err(InfoError::IncompatibleShapes {
                left: self.radices.clone(),
                right: other.radices.clone(),
            });
        }
        for (code, n) in other.nonzero() {
            self.add_unchecked(code, n);
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Measures on a joint histogram.

impl JointCounts {
    /// `I(A; B)` between two groups of variables of this histogram (indices into
    /// [`Self::radices`]), plug-in, in bits.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if an index is out of range.
    pub fn mutual_information(&self, a: &[usize], b: &[usize]) -> Result<f64> {
        let ab: Vec<usize> = a.iter().chain(b).copied().collect();
        Ok(clean(
            self.marginal(a)?.entropy() + self.marginal(b)?.entropy()
                - self.marginal(&ab)?.entropy(),
        ))
    }

    /// `H(A | B)` between two groups of variables, plug-in, in bits.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if an index is out of range.
    pub fn conditional_entropy(&self, a: &[usize], given: &[usize]) -> Result<f64> {
        let ab: Vec<usize> = a.iter().chain(given).copied().collect();
        Ok(clean(
            self.marginal(&ab)?.entropy() - self.marginal(given)?.entropy(),
        ))
    }

    /// `I(A; B | C)` between groups of variables, plug-in, in bits.
    ///
    /// # Errors
    /// [`InfoError::InvalidParameter`] if an index is out of range.
    pub fn conditional_mutual_information(
        &self,
        a: &[usize],
        b: &[usize],
        c: &[usize],
    ) -> Result<f64> {
        let cat = |x: &[usize], y: &[usize]| -> Vec<usize> { x.iter().chain(y).copied().collect() };
        let ac = cat(a, c);
        let bc = cat(b, c);
        let abc = cat(&cat(a, b), c);
        Ok(clean(
            self.marginal(&ac)?.entropy() + self.marginal(&bc)?.entropy()
                - self.marginal(&abc)?.entropy()
                - self.marginal(c)?.entropy(),
        ))
    }
}

// ---------------------------------------------------------------------------------------------
// Counting windows into joint histograms.

/// Counts the windows described by `comps` (all windows of length `span` inside each run) into
/// a joint histogram with one variable per component.
pub(crate) fn tabulate(vars: &[Var<'_>], comps: &[Comp], span: usize) -> Result<JointCounts> {
    check_aligned(vars)?;
    let radices = comp_radices(vars, comps)?;
    let space = product(&radices)?;

    // Fast path: a plain histogram of one byte series.
    if let [
        Comp {
            var,
            offset: 0,
            len: 1,
        },
    ] = comps
        && span == 1
        && let VarRuns::U8(rs) = &vars[*var].runs
    {
        let mut h = [0u64; 256];
        count_bytes(rs, vars[*var].base as usize, &mut h);
        let counts = h[..space as usize].to_vec();
        return JointCounts::from_dense(radices, counts);
    }

    let windows = n_windows(&vars[0], span);
    if !sparse_is_cheaper(space, windows) {
        let counts = count_dense(vars, comps, span, space as usize);
        return JointCounts::from_dense(radices, counts);
    }
    // Few windows in a large space (a short series, long blocks): sort the window codes rather
    // than size a table by the space. The table is then in code order, as a dense one.
    let mut codes = Vec::with_capacity(windows as usize);
    let mut buf = vec![0u64; CHUNK];
    for ch in chunks(&vars[0], span, CHUNK) {
        chunk_codes(vars, comps, ch, &mut buf);
        codes.extend_from_slice(&buf[..ch.len]);
    }
    codes.sort_unstable();
    let mut runs: Vec<(u64, u64)> = Vec::new();
    for c in codes {
        match runs.last_mut() {
            Some((last, n)) if *last == c => *n += 1,
            _ => runs.push((c, 1)),
        }
    }
    Ok(JointCounts {
        radices,
        space,
        total: windows,
        table: Table::Sparse(runs.into_iter().collect()),
    })
}

/// Whether `entries` observations in a joint space of `space` states are better kept as an
/// ordered map than as a dense table, whose cost (time and memory) grows with the space: always
/// above [`DENSE_LIMIT`], and for spaces of more than 4096 states that exceed 16 entries per
/// observation.
pub(crate) fn sparse_is_cheaper(space: u64, entries: u64) -> bool {
    space > DENSE_LIMIT || (space > 1 << 12 && space / 16 > entries)
}

/// Counts of the blocks of every length `1..=max_len` in one pass: the blocks of length
/// `max_len` are counted, shorter ones are obtained by marginalising onto prefixes and adding
/// the short windows at the end of each run that are no prefix of a long one.
pub(crate) fn block_counts_upto(v: &Var<'_>, max_len: usize) -> Result<Vec<JointCounts>> {
    let b = v.base;
    let long = tabulate(
        std::slice::from_ref(v),
        &[Comp {
            var: 0,
            offset: 0,
            len: max_len,
        }],
        max_len,
    )?;
    let mut res = Vec::with_capacity(max_len);
    for l in 1..max_len {
        let radix = b
            .checked_pow(l as u32)
            .ok_or(InfoError::StateSpaceTooLarge)?;
        let div = b.pow((max_len - l) as u32);
        let mut c = JointCounts::with_room(vec![radix], long.total + max_len as u64)?;
        match (&long.table, &mut c.table) {
            (Table::Dense(src), Table::Dense(dst)) => {
                for (o, chunk) in dst.iter_mut().zip(src.chunks(div as usize)) {
                    *o = chunk.iter().sum();
                }
                c.total = long.total;
            }
            _ => {
                for (code, n) in long.nonzero() {
                    c.add_unchecked(code / div, n);
                }
            }
        }
        // Tail windows of each run: starts p with p + max_len > n and p + l <= n.
        for run in 0..v.runs.n_runs() {
            let n = v.runs.run_len(run);
            if n < l {
                continue;
            }
            let first = (n + 1).saturating_sub(max_len);
            for p in first..=(n - l) {
                let mut code = 0u64;
                for j in 0..l {
                    code = code * b + v.runs.get(run, p + j);
                }
                c.add_unchecked(code, 1);
            }
        }
        res.push(c);
    }
    res.push(long);
    Ok(res)
}
