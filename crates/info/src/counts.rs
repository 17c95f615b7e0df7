//! Histograms (counts) over one or several variables, and the window-counting engine.
//!
//! A [`JointCounts`] holds the counts of the joint states of several variables. Variable `i`
//! takes values `0..radices[i]`; a joint state is stored as the mixed-radix *code*
//! `((v0 · r1 + v1) · r2 + v2) …` (first variable most significant). Blocks of `L` consecutive
//! symbols of a series with alphabet `b` use the code `Σ x[t+j] · b^(L−1−j)` (earliest symbol
//! most significant), so a block's prefix is `code / b^m` and its suffix `code % b^m`.
//!
//! Tables with at most [`DENSE_LIMIT`] joint states are dense arrays; larger ones are hash maps
//! holding only the observed states.

use std::collections::HashMap;
use std::sync::OnceLock;

use crate::entropy::{Estimator, estimate_nonzero};
use crate::error::{InfoError, Result};
use crate::symbol::{Runs, VarRuns, alphabet_of, var_runs_of};

/// Largest number of joint states stored as a dense table (2^22); larger spaces are sparse.
pub const DENSE_LIMIT: u64 = 1 << 22;

#[derive(Debug, Clone, PartialEq)]
enum Table {
    Dense(Vec<u64>),
    Sparse(HashMap<u64, u64>),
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
            Table::Sparse(HashMap::new())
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
            Table::Sparse(m) => {
                let mut v: Vec<(u64, u64)> = m
                    .iter()
                    .filter(|(_, c)| **c > 0)
                    .map(|(&k, &c)| (k, c))
                    .collect();
                v.sort_unstable();
                v
            }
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
        let mut out = JointCounts::zeros(radices)?;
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
    /// [`InfoError::Incompatible`] if the radices differ.
    pub fn merge(&mut self, other: &JointCounts) -> Result<()> {
        if self.radices != other.radices {
            return Err(InfoError::Incompatible("histograms with different radices"));
        }
        for (code, n) in other.nonzero() {
            self.add_unchecked(code, n);
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Plug-in entropy kernel.

const XLOGX_TABLE: usize = 4096;

fn xlogx_table() -> &'static [f64] {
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

/// `c · log2 c` (0 for c ≤ 1), from a table for small counts.
#[inline]
pub(crate) fn xlog2x(c: u64, table: &[f64]) -> f64 {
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
    if total == 0 {
        return 0.0;
    }
    let t = xlogx_table();
    let mut s = 0.0;
    let mut occupied = 0usize;
    for c in counts {
        if c > 0 {
            occupied += 1;
            s += xlog2x(c, t);
        }
    }
    if occupied <= 1 {
        return 0.0;
    }
    let nf = total as f64;
    let h = nf.log2() - s / nf;
    if h <= 0.0 { 0.0 } else { h }
}

// ---------------------------------------------------------------------------------------------
// Window-counting engine.

/// A variable: its runs and alphabet.
#[derive(Debug, Clone)]
pub(crate) struct Var<'a> {
    pub runs: VarRuns<'a>,
    pub base: u64,
}

impl<'a> Var<'a> {
    pub(crate) fn new<R: Runs + ?Sized>(r: &'a R) -> Result<Self> {
        let runs = var_runs_of(r);
        if runs.n_runs() == 0 {
            return Err(InfoError::EmptySeries);
        }
        let base = alphabet_of(&runs, r.declared_alphabet())?;
        Ok(Var { runs, base })
    }

    pub(crate) fn longest(&self) -> usize {
        (0..self.runs.n_runs())
            .map(|i| self.runs.run_len(i))
            .max()
            .unwrap_or(0)
    }
}

/// Checks that all variables have the same number of runs and the same run lengths.
pub(crate) fn check_aligned(vars: &[Var<'_>]) -> Result<()> {
    let first = &vars[0].runs;
    for v in &vars[1..] {
        if v.runs.n_runs() != first.n_runs() {
            return Err(InfoError::MismatchedLengths {
                left: first.n_runs(),
                right: v.runs.n_runs(),
            });
        }
        for i in 0..first.n_runs() {
            if v.runs.run_len(i) != first.run_len(i) {
                return Err(InfoError::MismatchedLengths {
                    left: first.run_len(i),
                    right: v.runs.run_len(i),
                });
            }
        }
    }
    Ok(())
}

/// One component of a window: symbols `var[t + offset .. t + offset + len]` of the window
/// starting at `t`, coded base `alphabet(var)` into one digit group of radix `b^len`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Comp {
    pub var: usize,
    pub offset: usize,
    pub len: usize,
}

pub(crate) fn comp_radices(vars: &[Var<'_>], comps: &[Comp]) -> Result<Vec<u64>> {
    comps
        .iter()
        .map(|c| {
            vars[c.var]
                .base
                .checked_pow(c.len as u32)
                .ok_or(InfoError::StateSpaceTooLarge)
        })
        .collect()
}

/// Number of windows of length `span` over the runs: `Σ_r max(0, n_r − span + 1)`.
pub(crate) fn n_windows(v: &Var<'_>, span: usize) -> u64 {
    (0..v.runs.n_runs())
        .map(|i| {
            let n = v.runs.run_len(i);
            if n >= span { (n - span + 1) as u64 } else { 0 }
        })
        .sum()
}

/// Checks that at least one window of length `span` fits.
pub(crate) fn check_window(v: &Var<'_>, span: usize) -> Result<()> {
    if v.longest() == 0 {
        return Err(InfoError::EmptySeries);
    }
    if n_windows(v, span) == 0 {
        return Err(InfoError::WindowTooLong {
            window: span,
            longest: v.longest(),
        });
    }
    Ok(())
}

pub(crate) const CHUNK: usize = 2048;

#[macro_export]
#[doc(hidden)]
macro_rules! with_run {
    ($runs:expr, $i:expr, |$s:ident| $body:expr) => {
        match $runs {
            VarRuns::U8(r) => {
                let $s = r[$i];
                $body
            }
            VarRuns::U16(r) => {
                let $s = r[$i];
                $body
            }
            VarRuns::U32(r) => {
                let $s = r[$i];
                $body
            }
            VarRuns::U64(r) => {
                let $s = r[$i];
                $body
            }
            VarRuns::Usize(r) => {
                let $s = r[$i];
                $body
            }
        }
    };
}

#[inline]
#[allow(clippy::unnecessary_cast)]
fn fill_u64(codes: &mut [u64], vr: &VarRuns<'_>, run: usize, a: usize, b: u64) {
    let m = codes.len();
    with_run!(vr, run, |s| {
        for (c, &x) in codes.iter_mut().zip(&s[a..a + m]) {
            *c = c.wrapping_mul(b).wrapping_add(x as u64);
        }
    })
}

/// Byte histogram with four interleaved tables.
fn byte_hist(s: &[u8], out: &mut [u64; 256]) {
    for big in s.chunks(1 << 30) {
        let mut t = [[0u32; 256]; 4];
        let mut it = big.chunks_exact(4);
        for c in &mut it {
            t[0][c[0] as usize] += 1;
            t[1][c[1] as usize] += 1;
            t[2][c[2] as usize] += 1;
            t[3][c[3] as usize] += 1;
        }
        for &c in it.remainder() {
            t[0][c as usize] += 1;
        }
        for (i, o) in out.iter_mut().enumerate() {
            *o += (t[0][i] + t[1][i] + t[2][i] + t[3][i]) as u64;
        }
    }
}

/// Counts the windows described by `comps` (all windows of length `span` inside each run) into
/// a joint histogram with one variable per component.
pub(crate) fn tabulate(vars: &[Var<'_>], comps: &[Comp], span: usize) -> Result<JointCounts> {
    check_aligned(vars)?;
    let radices = comp_radices(vars, comps)?;
    let space = product(&radices)?;
    let n_runs = vars[0].runs.n_runs();
    let mut out = JointCounts::zeros(radices)?;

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
        let b = vars[*var].base as usize;
        for r in rs {
            if b <= crate::kernel::SMALL_ALPHABET {
                crate::kernel::count_small_bytes(r, b, &mut h);
            } else {
                byte_hist(r, &mut h);
            }
        }
        if let Table::Dense(d) = &mut out.table {
            for (o, &c) in d.iter_mut().zip(h.iter()) {
                *o = c;
            }
        }
        out.total = h.iter().sum();
        return Ok(out);
    }

    if space <= DENSE_LIMIT {
        let counts = crate::kernel::count_dense(vars, comps, span, space as usize);
        out.total = counts.iter().sum();
        out.table = Table::Dense(counts);
    } else {
        let mut codes = vec![0u64; CHUNK];
        for run in 0..n_runs {
            let n = vars[0].runs.run_len(run);
            if n < span {
                continue;
            }
            let nw = n - span + 1;
            let mut start = 0;
            while start < nw {
                let m = CHUNK.min(nw - start);
                let cs = &mut codes[..m];
                cs.fill(0);
                for c in comps {
                    let v = &vars[c.var];
                    for d in 0..c.len {
                        fill_u64(cs, &v.runs, run, start + c.offset + d, v.base);
                    }
                }
                for &c in cs.iter() {
                    out.add_unchecked(c, 1);
                }
                start += m;
            }
        }
    }
    Ok(out)
}

/// The per-window codes of each component (for local values and permutation tests), in window
/// order, runs one after another.
pub(crate) fn window_codes(vars: &[Var<'_>], comps: &[Comp], span: usize) -> Result<Vec<Vec<u64>>> {
    check_aligned(vars)?;
    comp_radices(vars, comps)?;
    let mut out = vec![Vec::new(); comps.len()];
    for run in 0..vars[0].runs.n_runs() {
        let n = vars[0].runs.run_len(run);
        if n < span {
            continue;
        }
        let nw = n - span + 1;
        for (ci, c) in comps.iter().enumerate() {
            let v = &vars[c.var];
            let mut codes = vec![0u64; nw];
            for d in 0..c.len {
                fill_u64(&mut codes, &v.runs, run, c.offset + d, v.base);
            }
            out[ci].extend_from_slice(&codes);
        }
    }
    Ok(out)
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
        let mut c = JointCounts::zeros(vec![radix])?;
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
