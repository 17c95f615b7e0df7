//! Typed errors of the crate. Public functions return [`Result`] instead of panicking on bad
//! input.

use thiserror::Error;

/// Everything that can go wrong when computing an information measure.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum InfoError {
    /// The series (or every run of the ensemble) is empty, or the ensemble has no run.
    #[error("empty series: no symbol to count")]
    EmptySeries,
    /// No window of the requested length fits in any run (e.g. history longer than the series).
    #[error(
        "window of length {window} does not fit in any run (longest run has {longest} symbols)"
    )]
    WindowTooLong {
        /// Length of the window the measure needs (for example `k + 1` for an entropy rate).
        window: usize,
        /// Length of the longest run.
        longest: usize,
    },
    /// A history length, block length or other size parameter is invalid (e.g. zero).
    #[error("invalid parameter {name} = {value}: {reason}")]
    InvalidParameter {
        /// Name of the parameter.
        name: &'static str,
        /// Value given.
        value: u64,
        /// Why it is invalid.
        reason: &'static str,
    },
    /// A real-valued parameter (log base, confidence level, probability) is out of its range.
    #[error("invalid parameter {name} = {value}: {reason}")]
    InvalidNumber {
        /// Name of the parameter.
        name: &'static str,
        /// Value given.
        value: f64,
        /// Why it is invalid.
        reason: &'static str,
    },
    /// A symbol is not smaller than the alphabet size.
    #[error("symbol {symbol} outside alphabet of size {alphabet}")]
    SymbolOutOfRange {
        /// The offending symbol.
        symbol: u64,
        /// The alphabet size.
        alphabet: u64,
    },
    /// Two series (or ensembles) that must be aligned differ in length or number of runs.
    #[error("mismatched lengths: {left} vs {right}")]
    MismatchedLengths {
        /// Length (or number of runs) of the first input.
        left: usize,
        /// Length (or number of runs) of the second input.
        right: usize,
    },
    /// The joint state space (alphabet to the power of the window length, times the other
    /// variables' spaces) does not fit in 64-bit codes.
    #[error("state space too large: more than 2^64 joint states")]
    StateSpaceTooLarge,
    /// A symbol has no label in a [`crate::SymbolMap`].
    #[error("symbol {symbol} has no label (the map has {labels} labels)")]
    UnknownSymbol {
        /// The symbol asked for.
        symbol: u64,
        /// Number of labels in the map (the symbols with a label are `0..labels`).
        labels: usize,
    },
    /// Two histograms with different radices, or two accumulators with different
    /// `[alphabet, block length]`, cannot be combined.
    #[error("incompatible shapes: {left:?} vs {right:?}")]
    IncompatibleShapes {
        /// Shape of the receiving histogram (its radices) or accumulator.
        left: Vec<u64>,
        /// Shape of the other one.
        right: Vec<u64>,
    },
    /// A measure over several variables got fewer than it needs (no source for a separable
    /// information, one series for an integration measure, …).
    #[error("too few {what}: need at least {need}, got {got}")]
    TooFewVariables {
        /// What is counted (for example `"sources"`).
        what: &'static str,
        /// The least number the measure accepts.
        need: usize,
        /// The number given.
        got: usize,
    },
    /// A probability vector is not a distribution: a row of a transition probability matrix or
    /// an intervention distribution with a negative or non-finite entry, or whose entries do
    /// not sum to 1 (within `1e-6`).
    #[error("invalid {what} {index}: {reason}")]
    InvalidDistribution {
        /// Which vector (`"TPM row"`, `"intervention"`).
        what: &'static str,
        /// Its index (the row of a matrix; 0 for a single vector).
        index: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// A partitioning (one part label per variable) is not valid: its labels must be
    /// `0..parts`, each used at least once.
    #[error("invalid partitioning {parts:?}: {reason}")]
    InvalidPartition {
        /// The labels given.
        parts: Vec<usize>,
        /// Why they are not a partitioning.
        reason: &'static str,
    },
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, InfoError>;

/// `Ok` if the size parameter `name` is at least 1, else [`InfoError::InvalidParameter`].
pub(crate) fn positive(name: &'static str, value: u64) -> Result<()> {
    if value == 0 {
        Err(InfoError::InvalidParameter {
            name,
            value: 0,
            reason: "must be at least 1",
        })
    } else {
        Ok(())
    }
}
