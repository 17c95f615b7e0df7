//! Symbols, series, ensembles and label maps.
//!
//! A *symbol* is a small non-negative integer (`u8`, `u16`, `u32`, `u64` or `usize`); an
//! *alphabet* of size `b` holds the symbols `0..b`. A *series* is a slice of symbols; an
//! *ensemble* is several independent runs of one process (see [`Ensemble`]).

use std::collections::HashMap;
use std::hash::Hash;

use crate::error::{InfoError, Result, positive};

mod sealed {
    pub trait Sealed {}
}

/// An integer type usable as a symbol. Implemented for `u8` (fastest), `u16`, `u32`, `u64` and
/// `usize`; sealed.
pub trait Symbol: Copy + Send + Sync + 'static + sealed::Sealed {
    /// The symbol as a `u64`.
    fn to_u64(self) -> u64;
    #[doc(hidden)]
    fn var_runs(runs: Vec<&[Self]>) -> VarRuns<'_>;
}

/// Runs of one variable, whatever its integer type (internal plumbing, public only because
/// [`Symbol`] mentions it).
#[doc(hidden)]
#[derive(Debug, Clone)]
pub enum VarRuns<'a> {
    /// `u8` symbols.
    U8(Vec<&'a [u8]>),
    /// `u16` symbols.
    U16(Vec<&'a [u16]>),
    /// `u32` symbols.
    U32(Vec<&'a [u32]>),
    /// `u64` symbols.
    U64(Vec<&'a [u64]>),
    /// `usize` symbols.
    Usize(Vec<&'a [usize]>),
}

macro_rules! impl_symbol {
    ($t:ty, $v:ident) => {
        impl sealed::Sealed for $t {}
        impl Symbol for $t {
            #[inline]
            fn to_u64(self) -> u64 {
                self as u64
            }
            fn var_runs(runs: Vec<&[Self]>) -> VarRuns<'_> {
                VarRuns::$v(runs)
            }
        }
    };
}
impl_symbol!(u8, U8);
impl_symbol!(u16, U16);
impl_symbol!(u32, U32);
impl_symbol!(u64, U64);
impl_symbol!(usize, Usize);

impl VarRuns<'_> {
    /// Number of runs.
    pub(crate) fn n_runs(&self) -> usize {
        match self {
            VarRuns::U8(r) => r.len(),
            VarRuns::U16(r) => r.len(),
            VarRuns::U32(r) => r.len(),
            VarRuns::U64(r) => r.len(),
            VarRuns::Usize(r) => r.len(),
        }
    }

    /// Length of run `i`.
    pub(crate) fn run_len(&self, i: usize) -> usize {
        match self {
            VarRuns::U8(r) => r[i].len(),
            VarRuns::U16(r) => r[i].len(),
            VarRuns::U32(r) => r[i].len(),
            VarRuns::U64(r) => r[i].len(),
            VarRuns::Usize(r) => r[i].len(),
        }
    }

    /// Largest symbol over all runs (`None` if all runs are empty).
    pub(crate) fn max_symbol(&self) -> Option<u64> {
        fn mx<T: Copy + Ord + Into<u64>>(r: &[&[T]]) -> Option<u64> {
            r.iter()
                .filter_map(|s| s.iter().copied().max())
                .max()
                .map(Into::into)
        }
        match self {
            VarRuns::U8(r) => {
                // A branch-free maximum that vectorises well on long byte series.
                let mut best: Option<u8> = None;
                for s in r {
                    if s.is_empty() {
                        continue;
                    }
                    let m = s
                        .chunks(4096)
                        .fold(0u8, |m, c| m.max(c.iter().fold(0u8, |a, &b| a.max(b))));
                    best = Some(best.map_or(m, |b| b.max(m)));
                }
                best.map(u64::from)
            }
            VarRuns::U16(r) => mx(r),
            VarRuns::U32(r) => mx(r),
            VarRuns::U64(r) => mx(r),
            VarRuns::Usize(r) => r
                .iter()
                .filter_map(|s| s.iter().copied().max())
                .max()
                .map(|m| m as u64),
        }
    }

    /// Symbol `t` of run `i`, as `u64`.
    #[inline]
    pub(crate) fn get(&self, i: usize, t: usize) -> u64 {
        match self {
            VarRuns::U8(r) => r[i][t] as u64,
            VarRuns::U16(r) => r[i][t] as u64,
            VarRuns::U32(r) => r[i][t] as u64,
            VarRuns::U64(r) => r[i][t],
            VarRuns::Usize(r) => r[i][t] as u64,
        }
    }
}

/// Input accepted by the series measures: a single series (`[S]`, `Vec<S>`, `[S; N]`) or an
/// ensemble of runs (`[&[S]]`, `[Vec<S>]`, `Vec<&[S]>`, `Vec<Vec<S>>`, [`Ensemble`]).
///
/// A single series is an ensemble of one run.
pub trait Runs {
    /// The symbol type.
    type Sym: Symbol;
    /// The runs, in order.
    fn run_slices(&self) -> Vec<&[Self::Sym]>;
    /// The alphabet size, if the input declares one (only [`Ensemble::with_alphabet`] does);
    /// otherwise the PyInform convention `b = max(2, max symbol + 1)` is used.
    fn declared_alphabet(&self) -> Option<u64> {
        None
    }
}

impl<S: Symbol> Runs for [S] {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        vec![self]
    }
}
impl<S: Symbol> Runs for Vec<S> {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        vec![self.as_slice()]
    }
}
impl<S: Symbol, const N: usize> Runs for [S; N] {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        vec![self.as_slice()]
    }
}
impl<S: Symbol> Runs for [&[S]] {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        self.to_vec()
    }
}
impl<S: Symbol, const N: usize> Runs for [&[S]; N] {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        self.to_vec()
    }
}
impl<S: Symbol> Runs for Vec<&[S]> {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        self.clone()
    }
}
impl<S: Symbol> Runs for [Vec<S>] {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        self.iter().map(Vec::as_slice).collect()
    }
}
impl<S: Symbol> Runs for Vec<Vec<S>> {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        self.iter().map(Vec::as_slice).collect()
    }
}

/// Several independent runs of one process (PyInform's 2-D convention).
///
/// Counts **pool** over runs, and windows never cross from one run into the next: a window of
/// length `L` is taken at each of the `n_r − L + 1` positions of each run `r` long enough to hold
/// it. Runs may have different lengths (but two ensembles given to one joint measure must have
/// the same run lengths).
///
/// ```
/// use entrobot_info::{Ensemble, block_entropy};
/// let runs: Vec<&[u8]> = vec![&[0, 1], &[1, 0]];
/// // Windows 01 and 10, none across the runs; the declared alphabet does not change plug-in values.
/// let e = Ensemble::with_alphabet(runs.clone(), 4)?;
/// assert_eq!(block_entropy(&e, 2)?, 1.0);
/// assert_eq!(block_entropy(&runs, 2)?, 1.0);
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Ensemble<'a, S: Symbol> {
    runs: Vec<&'a [S]>,
    alphabet: Option<u64>,
}

impl<'a, S: Symbol> Ensemble<'a, S> {
    /// An ensemble whose alphabet is inferred as `max(2, max symbol + 1)` (PyInform).
    pub fn new(runs: Vec<&'a [S]>) -> Self {
        Ensemble {
            runs,
            alphabet: None,
        }
    }

    /// An ensemble with a declared alphabet `0..alphabet`; every symbol is checked.
    ///
    /// # Errors
    /// [`InfoError::SymbolOutOfRange`] if a symbol is `>= alphabet`;
    /// [`InfoError::InvalidParameter`] if `alphabet == 0`.
    pub fn with_alphabet(runs: Vec<&'a [S]>, alphabet: u64) -> Result<Self> {
        positive("alphabet", alphabet)?;
        for r in &runs {
            if let Some(&s) = r.iter().find(|s| s.to_u64() >= alphabet) {
                return Err(InfoError::SymbolOutOfRange {
                    symbol: s.to_u64(),
                    alphabet,
                });
            }
        }
        Ok(Ensemble {
            runs,
            alphabet: Some(alphabet),
        })
    }

    /// The runs.
    pub fn runs(&self) -> &[&'a [S]] {
        &self.runs
    }

    /// Total number of symbols over all runs.
    pub fn total_len(&self) -> usize {
        self.runs.iter().map(|r| r.len()).sum()
    }
}

impl<S: Symbol> Runs for Ensemble<'_, S> {
    type Sym = S;
    fn run_slices(&self) -> Vec<&[S]> {
        self.runs.clone()
    }
    fn declared_alphabet(&self) -> Option<u64> {
        self.alphabet
    }
}

/// The PyInform alphabet size of a series: `max(2, max symbol + 1)`.
///
/// # Errors
/// [`InfoError::EmptySeries`] if there is no symbol.
pub fn infer_alphabet<R: Runs + ?Sized>(data: &R) -> Result<u64> {
    alphabet_of(&var_runs_of(data), data.declared_alphabet())
}

pub(crate) fn var_runs_of<R: Runs + ?Sized>(data: &R) -> VarRuns<'_> {
    R::Sym::var_runs(data.run_slices())
}

pub(crate) fn alphabet_of(v: &VarRuns<'_>, declared: Option<u64>) -> Result<u64> {
    let m = v.max_symbol().ok_or(InfoError::EmptySeries)?;
    match declared {
        Some(b) => {
            if m >= b {
                Err(InfoError::SymbolOutOfRange {
                    symbol: m,
                    alphabet: b,
                })
            } else {
                Ok(b)
            }
        }
        None => Ok((m + 1).max(2)),
    }
}

/// A two-way map between arbitrary labels (strings, enums, …) and symbols `0..len`, assigning
/// symbols in first-seen order.
///
/// ```
/// use entrobot_info::SymbolMap;
/// let (map, symbols) = SymbolMap::from_labels(&["left", "right", "left"]);
/// assert_eq!(symbols, vec![0, 1, 0]);
/// assert_eq!(*map.label(1)?, "right");
/// # Ok::<(), entrobot_info::InfoError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct SymbolMap<L: Eq + Hash + Clone> {
    to_symbol: HashMap<L, u32>,
    labels: Vec<L>,
}

impl<L: Eq + Hash + Clone> SymbolMap<L> {
    /// An empty map.
    pub fn new() -> Self {
        SymbolMap {
            to_symbol: HashMap::new(),
            labels: Vec::new(),
        }
    }

    /// The symbol of `label`, assigning the next free symbol if it is new.
    pub fn intern(&mut self, label: &L) -> u32 {
        if let Some(&s) = self.to_symbol.get(label) {
            return s;
        }
        let s = self.labels.len() as u32;
        self.labels.push(label.clone());
        self.to_symbol.insert(label.clone(), s);
        s
    }

    /// Interns every label of `labels`, returning the symbol series.
    pub fn encode_all<'a, I>(&mut self, labels: I) -> Vec<u32>
    where
        I: IntoIterator<Item = &'a L>,
        L: 'a,
    {
        labels.into_iter().map(|l| self.intern(l)).collect()
    }

    /// Builds a map from a series of labels and returns it with the symbol series.
    pub fn from_labels<'a, I>(labels: I) -> (Self, Vec<u32>)
    where
        I: IntoIterator<Item = &'a L>,
        L: 'a,
    {
        let mut m = Self::new();
        let s = m.encode_all(labels);
        (m, s)
    }

    /// The symbol of a known label, without interning.
    pub fn symbol(&self, label: &L) -> Option<u32> {
        self.to_symbol.get(label).copied()
    }

    /// The label of a symbol.
    ///
    /// # Errors
    /// [`InfoError::UnknownSymbol`] if no label has that symbol.
    pub fn label(&self, symbol: u32) -> Result<&L> {
        self.labels
            .get(symbol as usize)
            .ok_or(InfoError::UnknownSymbol {
                symbol: symbol.into(),
                labels: self.labels.len(),
            })
    }

    /// Decodes a series of symbols back into labels.
    ///
    /// # Errors
    /// [`InfoError::UnknownSymbol`] if a symbol has no label.
    pub fn decode_all(&self, symbols: &[u32]) -> Result<Vec<L>> {
        symbols.iter().map(|&s| self.label(s).cloned()).collect()
    }

    /// Number of labels, i.e. the alphabet size.
    pub fn len(&self) -> usize {
        self.labels.len()
    }

    /// Whether no label has been seen.
    pub fn is_empty(&self) -> bool {
        self.labels.is_empty()
    }

    /// The labels in symbol order.
    pub fn labels(&self) -> &[L] {
        &self.labels
    }
}
