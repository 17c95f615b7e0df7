//! The window walk: variables, window components, and the one iterator over the chunks of
//! windows that every counting path (dense, sparse, per-window codes) follows.

use crate::error::{InfoError, Result};
use crate::symbol::{Runs, VarRuns, alphabet_of, var_runs_of};

/// Windows per chunk: codes of one chunk stay in L1 while they are built and counted.
pub(crate) const CHUNK: usize = 2048;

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

/// The radix `b^len` of each component.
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
        .map(|i| windows_in(v.runs.run_len(i), span) as u64)
        .sum()
}

/// Windows of length `span ≥ 1` in a run of `n` symbols.
#[inline]
fn windows_in(n: usize, span: usize) -> usize {
    (n + 1).saturating_sub(span)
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

/// A chunk of the window walk: the windows starting at `start .. start + len` of run `run`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Chunk {
    pub run: usize,
    pub start: usize,
    pub len: usize,
}

/// The windows of length `span` of every run, in order (runs one after another, windows never
/// crossing runs), in chunks of at most `size` windows.
pub(crate) fn chunks<'v>(
    v: &'v Var<'_>,
    span: usize,
    size: usize,
) -> impl Iterator<Item = Chunk> + 'v {
    (0..v.runs.n_runs()).flat_map(move |run| {
        let nw = windows_in(v.runs.run_len(run), span);
        (0..nw).step_by(size).map(move |start| Chunk {
            run,
            start,
            len: size.min(nw - start),
        })
    })
}

/// Runs `$body` with `$s` bound to run `$i` of `$runs` as a slice of its own symbol type.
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
pub(crate) use with_run;

/// `codes[j] = codes[j] · b + s[a + j]` over run `run` of `vr`, wrapping.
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

/// The joint codes of the windows of `chunk` made of `comps` (first component most
/// significant), into `codes[..chunk.len]`.
pub(crate) fn chunk_codes(vars: &[Var<'_>], comps: &[Comp], chunk: Chunk, codes: &mut [u64]) {
    let cs = &mut codes[..chunk.len];
    cs.fill(0);
    for c in comps {
        let v = &vars[c.var];
        for d in 0..c.len {
            fill_u64(cs, &v.runs, chunk.run, chunk.start + c.offset + d, v.base);
        }
    }
}

/// The per-window codes of each component (for local values and permutation tests), in window
/// order, runs one after another.
pub(crate) fn window_codes(vars: &[Var<'_>], comps: &[Comp], span: usize) -> Result<Vec<Vec<u64>>> {
    check_aligned(vars)?;
    comp_radices(vars, comps)?;
    let mut out = vec![Vec::new(); comps.len()];
    let mut codes = vec![0u64; CHUNK];
    for ch in chunks(&vars[0], span, CHUNK) {
        for (o, c) in out.iter_mut().zip(comps) {
            chunk_codes(vars, std::slice::from_ref(c), ch, &mut codes);
            o.extend_from_slice(&codes[..ch.len]);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_cover_every_window_once_in_order() {
        let a = [0u8; 5000];
        let b = [0u8; 3];
        let c = [0u8; 1];
        let runs: Vec<&[u8]> = vec![&a, &b, &c, &a];
        let v = Var::new(&runs).unwrap();
        let got: Vec<Chunk> = chunks(&v, 3, CHUNK).collect();
        let want = [
            (0, 0, 2048),
            (0, 2048, 2048),
            (0, 4096, 902),
            (1, 0, 1),
            (3, 0, 2048),
            (3, 2048, 2048),
            (3, 4096, 902),
        ]
        .map(|(run, start, len)| Chunk { run, start, len });
        assert_eq!(got, want);
        assert_eq!(n_windows(&v, 3), 2 * 4998 + 1);
    }
}
