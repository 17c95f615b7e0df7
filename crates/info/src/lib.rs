//! # entrobot-info
//!
//! Information theory for discrete time series: entropy estimators over counts, block
//! entropies, entropy rate, active information storage, excess entropy, mutual, conditional and
//! transfer information, their local values and permutation significance, bootstrap confidence
//! intervals, a streaming block-count accumulator, and the rest of Inform's measures: separable
//! information, information flow, integration, partial information decomposition,
//! black-boxing and partitions, transition matrices and effective information.
//!
//! **What it is for:** measuring series of small-integer *symbols* (states, actions, …) — one
//! series or an ensemble of independent runs of the same process. **What it is not for:** it
//! knows nothing of robots, simulations, files or plotting; it does no discretisation of
//! continuous data and no continuous-variable (kernel, KSG) estimators. Labels are mapped to
//! symbols with [`SymbolMap`].
//!
//! ## Modules
//!
//! | module | role |
//! |---|---|
//! | [`symbol`] | symbols, series, ensembles ([`Runs`], [`Ensemble`]) and label maps ([`SymbolMap`]) |
//! | [`measures`] | plug-in measures on series and ensembles: entropies, rates, AIS, excess entropy, MI, CMI, TE |
//! | [`local`] | local (pointwise) information values and permutation-surrogate significance tests |
//! | [`local_entropy`] | local (pointwise) block entropy, entropy rate and conditional entropy |
//! | [`counts`] | joint histograms ([`JointCounts`]) and counting windows into them |
//! | [`divergence`] | relative entropy and cross entropy between the symbol distributions of two series |
//! | [`dist`] | empirical distributions over events ([`Dist`], PyInform's `Dist`) |
//! | [`shannon`] | Shannon functions on distributions in any base (entropy, MI, CMI, KL, cross entropy, pointwise values) |
//! | [`entropy`](mod@entropy) | entropy estimators over counts and bootstrap confidence intervals |
//! | [`short_entropy`] | plug-in entropies of many short histograms, the lookup tables fetched once ([`ShortEntropy`](short_entropy::ShortEntropy)) |
//! | [`streaming`] | a fixed-memory streaming block-count accumulator ([`BlockAccumulator`]) |
//! | [`separable`] | separable information (average and local): active information plus each source's transfer entropy |
//! | [`flow`] | information flow between groups of variables given a background (Inform's `inform_information_flow`) |
//! | [`integration`](mod@integration) | integration (multi-information) and the local evidence of integration over partitionings |
//! | [`pid`](mod@pid) | partial information decomposition on the Williams–Beer redundancy lattice ([`PidLattice`]) |
//! | [`blackbox`] | black-boxing variables with histories and futures into one, and the parts of a partitioning ([`Boxed`]) |
//! | [`partition`] | the set partitions of `n` variables in Inform's order ([`partitions`]) |
//! | [`tpm`] | transition probability matrices of series |
//! | [`effective`] | effective information of a transition probability matrix under an intervention |
//! | [`error`] | the typed error ([`InfoError`]) every fallible function returns |
//! | `columns` (private) | aligned variables as `u64` columns, dense joint codes and their entropies |
//! | `kernel` (private) | the window walk over runs and the vectorised dense histogram kernel |
//! | `special` (private) | digamma, log-gamma differences and the NSB prior |
//!
//! ## Conventions (PyInform 0.2 / JIDT, see the repository's `tests/vectors/README.md`)
//!
//! - **Units:** every value is in **bits** (log base 2), except [`plugin_entropy_base`].
//! - **Windows overlap:** `H(L)` counts the `n − L + 1` windows of length `L`.
//! - **Entropy rate** with history `k` is `H(x_t | x^(k)_{t−1})` over the `n − k` windows of
//!   length `k + 1` ([`entropy_rate`]); `H(L) − H(L − 1)`, each over its own windows, is the
//!   different [`block_entropy_rate`].
//! - **Active information** with history `k`: `I(x^(k)_{t−1}; x_t)` over those `n − k` windows,
//!   marginals from the same windows ([`active_information`]).
//! - **Excess entropy** with history `k`: `I(past k; future k)` over the `n − 2k + 1` windows of
//!   length `2k` ([`excess_entropy`]; JIDT calls it predictive information and reports it in log
//!   base `b`).
//! - **Transfer entropy** `a → b` with target history `k`: `I(a_{t−1}; b_t | b^(k)_{t−1})` over
//!   the `n − k` windows ([`transfer_entropy`]); conditions are taken at `t − 1`.
//! - **Ensembles:** counts pool over runs; windows never cross from one run into the next
//!   (PyInform's 2-D convention, JIDT's pooled columns). Concatenating runs is *not* the same.
//! - **Alphabet:** inferred as `b = max(2, max + 1)` (PyInform) unless declared with
//!   [`Ensemble::with_alphabet`]. Plug-in values do not depend on `b`. Miller–Madow uses the
//!   number of observed values `K_obs`; NSB uses `K` = the alphabet.
//! - **Zero:** the entropy of a constant series is exactly `0.0`, never `−0.0`; information
//!   measures within `1e-13` bits of zero are reported as exactly `0.0`.
//!
//! ## Estimators
//!
//! Plug-in, Miller–Madow, jackknife, Chao–Shen, Grassberger (2003 and 1988 variants), Zhang,
//! James–Stein shrinkage and NSB, over counts ([`entropy`](mod@entropy) module, [`Estimator`]), with seeded percentile
//! bootstrap intervals ([`bootstrap_ci`]). The measures on series are plug-in; combine a
//! [`JointCounts`] with an [`Estimator`] for bias-corrected joint entropies.
//!
//! ## Reference values matched (tests under `tests/validation`)
//!
//! Every value of the repository's `tests/vectors` whose definition is implemented here is matched to 1e-9
//! relative / 1e-12 absolute: block entropies, AIS, entropy rates, excess entropies (also JIDT's
//! log-base-b values), MI, conditional entropy, TE, the pooled ensemble values, plug-in,
//! Miller–Madow, Chao–Shen, Zhang, shrinkage and Grassberger (1988 = infomeasure, 2003 = dit's
//! `entropy_2`). Not matched, on purpose: the negative Grassberger values on a constant series
//! (clamped to 0 here), infomeasure's NSB (NaN or another definition), and ndd's NSB beyond
//! ~5e-5 (same definition, coarser quadrature; ours agrees with a SciPy high-precision
//! integration to 1e-9). PyInform's *conditional* TE over several runs is not followed either:
//! libinform 1.0 mixes the runs of the condition (it gives different values for two identical
//! runs than for one); the pooled definition is used.
//!
//! Inform 1.0.1's own unit-test values (`tests/inform_values`, to 1e-6, its precision) are
//! matched for the Shannon functions, relative and cross entropy, conditional TE, predictive
//! information, separable information, information flow, integration evidence, the PID
//! lattices and decompositions, black-boxing, partitions, transition matrices and effective
//! information; and dit's values (`tests/vectors/multivariable_dit.json`, to 1e-9) for the
//! Williams–Beer PID, total correlation, group CMI, effective and separable information.
//! Differences from Inform, on purpose: black-box codes may use up to 64 bits (Inform: 30);
//! [`pid()`] takes at most [`PID_MAX_SOURCES`] sources and orders its lattice differently (any
//! topological order is valid; nodes are found by name with [`PidLattice::node`]);
//! [`transition_matrix`] reports a state never left as a zero row without an error (Inform
//! sets `INFORM_ETPMROW`), and [`effective_information`] refuses such a matrix.
//!
//! ## Performance
//!
//! Counting is the whole cost. Dense tables (up to [`DENSE_LIMIT`] states) are filled chunk by
//! chunk: codes are built column by column with vectorised multiply-adds (`u16` lanes when the
//! joint space fits, AVX2 selected at run time), long blocks by doubling, and counted with
//! interleaved tables, tuple packing (several consecutive codes as one index) or, for short
//! blocks, longer blocks at every j-th position, so fewer increments are needed; small byte
//! alphabets are histogrammed by vector compares. Shorter blocks are marginals of the longest.
//!
//! ## Example
//!
//! ```
//! use entrobot_info as info;
//! let states: Vec<u8> = (0..200).map(|t| (t * 7 % 16) as u8).collect();
//! let actions: Vec<u8> = states.iter().map(|s| s % 5).collect();
//! let h_a_given_s = info::conditional_entropy(&states.iter().map(|s| s % 5).collect::<Vec<u8>>(), &states)?;
//! assert_eq!(h_a_given_s, 0.0);
//! let i_sa = info::mutual_information(&states, &actions)?;
//! let blocks = info::block_entropies(&states, 4)?; // H(1..=4)
//! let h1 = info::entropy_rate(&states, 1)?;
//! let e1 = info::excess_entropy(&states, 1)?;
//! assert!(i_sa > 0.0 && blocks.len() == 4 && h1 >= 0.0 && e1 >= 0.0);
//! # Ok::<(), info::InfoError>(())
//! ```

pub mod blackbox;
mod columns;
pub mod counts;
pub mod dist;
pub mod divergence;
pub mod effective;
pub mod entropy;
pub mod error;
pub mod flow;
pub mod integration;
mod kernel;
pub mod local;
pub mod local_entropy;
pub mod measures;
pub mod partition;
pub mod pid;
pub mod separable;
pub mod shannon;
pub mod short_entropy;
mod special;
pub mod streaming;
pub mod symbol;
pub mod tpm;

pub use blackbox::{Boxed, black_box, black_box_parts};
pub use effective::effective_information;
pub use flow::information_flow;
pub use integration::{
    INTEGRATION_MAX_VARIABLES, IntegrationEvidence, integration, integration_evidence,
    integration_evidence_part,
};
pub use partition::{Partitions, part_count, partitions};
pub use pid::{PID_MAX_SOURCES, PidLattice, PidNode, pid};
pub use separable::{local_separable_information, separable_information};
pub use tpm::{TPM_MAX_STATES, transition_matrix};

pub use counts::{DENSE_LIMIT, JointCounts};
pub use dist::Dist;
pub use divergence::{cross_entropy, local_relative_entropy, relative_entropy};
pub use entropy::{
    ConfidenceInterval, Estimator, bootstrap_ci, chao_shen_entropy, grassberger_entropy,
    grassberger1988_entropy, jackknife_entropy, miller_madow_entropy, nsb_entropy,
    nsb_entropy_with_alphabet, plugin_entropy, plugin_entropy_base, shrinkage_entropy,
    zhang_entropy,
};
pub use error::{InfoError, Result};
pub use local::{
    Significance, active_information_significance, local_active_information, local_excess_entropy,
    local_mutual_information, local_predictive_information, local_transfer_entropy,
    local_transfer_entropy_given, mutual_information_significance, transfer_entropy_significance,
};
pub use local_entropy::{local_block_entropy, local_conditional_entropy, local_entropy_rate};
pub use measures::{
    active_information, block_counts, block_entropies, block_entropy, block_entropy_rate,
    conditional_entropy, conditional_mutual_information, conditional_transfer_entropy,
    entropy_rate, entropy_with, excess_entropy, histogram, joint_entropy, mutual_information,
    predictive_information, predictive_information_past_future, transfer_entropy,
    transfer_entropy_given, transfer_entropy_with_source_history,
};
pub use streaming::BlockAccumulator;
pub use symbol::{Ensemble, Runs, Symbol, SymbolMap, infer_alphabet};

/// Plug-in entropy `H(X)` of the symbols of a series or ensemble, in bits (see
/// [`measures::entropy`]).
///
/// # Errors
/// [`InfoError::EmptySeries`] if there is no symbol.
pub fn series_entropy<R: Runs + ?Sized>(x: &R) -> Result<f64> {
    measures::entropy(x)
}
