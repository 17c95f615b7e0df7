//! The counting kernel, below every measure: the window walk over runs ([`window`]) and the
//! dense, vectorised histogram of window codes ([`dense`]).

pub(crate) mod dense;
pub(crate) mod window;

pub(crate) use dense::{count_bytes, count_dense};
pub(crate) use window::{
    CHUNK, Comp, Var, check_aligned, check_window, chunk_codes, chunks, comp_radices, n_windows,
    window_codes,
};
