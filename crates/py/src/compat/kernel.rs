//! The counting kernels of the PyInform layer: PyInform's `int32` series narrowed or scanned
//! in one pass, and the joint states of windows counted and evaluated (Inform's local values).

use std::collections::HashMap;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// `s as u8` (truncating) and `(min, max)` of `s`, in one pass (chunk by chunk: the copy
/// fills memory that was never zeroed, the reductions read the chunk again from L1).
#[inline(always)]
fn narrow_body(s: &[i32]) -> (Vec<u8>, i32, i32) {
    let mut out: Vec<u8> = Vec::with_capacity(s.len());
    let (mut lo, mut hi) = ([i32::MAX; 8], [i32::MIN; 8]);
    for xs in s.chunks(4096) {
        out.extend(xs.iter().map(|&v| v as u8));
        let whole = xs.len() / 8 * 8;
        for x in xs[..whole].chunks_exact(8) {
            for j in 0..8 {
                lo[j] = lo[j].min(x[j]);
                hi[j] = hi[j].max(x[j]);
            }
        }
        for &x in &xs[whole..] {
            lo[0] = lo[0].min(x);
            hi[0] = hi[0].max(x);
        }
    }
    let lo = lo.iter().copied().fold(i32::MAX, i32::min);
    let hi = hi.iter().copied().fold(i32::MIN, i32::max);
    (out, lo, hi)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn narrow_avx2(s: &[i32]) -> (Vec<u8>, i32, i32) {
    narrow_body(s)
}

/// `s` as bytes (truncated) with its smallest and largest value.
pub(super) fn narrow(s: &[i32]) -> (Vec<u8>, i32, i32) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the running CPU supports AVX2, checked just above.
        return unsafe { narrow_avx2(s) };
    }
    narrow_body(s)
}

/// `(min, max)` of `s` (`(i32::MAX, i32::MIN)` when empty), reading it once without a copy
/// (the plain loop: the compiler's vector min/max reductions).
#[inline(always)]
fn range_body(s: &[i32]) -> (i32, i32) {
    let (mut lo, mut hi) = (i32::MAX, i32::MIN);
    for &x in s {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    (lo, hi)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn range_avx2(s: &[i32]) -> (i32, i32) {
    range_body(s)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn range_avx512(s: &[i32]) -> (i32, i32) {
    range_body(s)
}

/// The smallest and largest value of `s`, vectorised where the CPU allows.
pub(super) fn range(s: &[i32]) -> (i32, i32) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the running CPU supports AVX-512 F, checked just above.
            return unsafe { range_avx512(s) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the running CPU supports AVX2, checked just above.
            return unsafe { range_avx2(s) };
        }
    }
    range_body(s)
}

/// A symbol as a digit of a joint code.
pub(super) trait Sym: Copy {
    fn code(self) -> u32;
}

impl Sym for i32 {
    #[inline(always)]
    fn code(self) -> u32 {
        self as u32
    }
}

impl Sym for u32 {
    #[inline(always)]
    fn code(self) -> u32 {
        self
    }
}

impl Sym for u8 {
    #[inline(always)]
    fn code(self) -> u32 {
        u32::from(self)
    }
}

/// One digit of a window's joint state: the symbol at `t + offset` of variable `var`, for the
/// window starting at `t`; the first digit is the most significant.
#[derive(Clone, Copy)]
pub(super) struct Digit {
    pub(super) var: usize,
    pub(super) offset: usize,
}

/// The windows of length `span` of `n` runs of `m` symbols (of every variable), their joint
/// states made of `digits` in base `b`, and the marginal states (`groups` of digit indices)
/// whose counts the local value needs.
pub(super) struct Layout<'a> {
    pub(super) n: usize,
    pub(super) m: usize,
    pub(super) span: usize,
    pub(super) b: u64,
    pub(super) digits: &'a [Digit],
    pub(super) groups: &'a [&'a [usize]],
}

/// Dense tables up to this many joint states, or up to [`DENSE_MAX`] and four per window.
const DENSE: u64 = 1 << 20;
const DENSE_MAX: u64 = 1 << 22;
const _: () = assert!(DENSE_MAX <= 1 << 32); // dense codes are u32

/// The local value of every window: `f(counts, N)` of its joint state, where `counts[0]` is the
/// count of the joint state, `counts[1 + g]` that of its marginal state of group `g`, and `N`
/// the number of windows (all as Inform's `double`s).
///
/// They go into `sink`: [`Sink::Each`] takes them in window order; [`Sink::Mean`] instead the
/// one value `Σ count · f / N` over the joint states in the order of their codes (Inform's
/// global sums, in Inform's order when the table is dense). `false` when the guard fails.
///
/// With `guard`, `l.b` is a guess that the counting pass checks against every symbol of every
/// variable: `false` when a symbol is outside `0..l.b` (or the table would not be dense), and
/// the caller finds the range and calls again without `guard`. A guess that passes is the
/// base itself when it is at most one more than the largest symbol (at least 2), so the values
/// are those of the unguarded call, bit for bit.
pub(super) fn local_values<S: Sym>(
    vars: &[&[S]],
    l: &Layout<'_>,
    sink: Sink<'_>,
    guard: bool,
    f: impl Fn(&[f64], f64) -> f64,
) -> PyResult<bool> {
    let too_large = || PyValueError::new_err("the joint state space is too large");
    let nd = l.digits.len() as u32;
    let space = match l.b.checked_pow(nd) {
        Some(space) => space,
        None if guard => return Ok(false), // the caller's checks come first
        None => return Err(too_large()),
    };
    let per_run = (l.m + 1).saturating_sub(l.span);
    let total = l.n * per_run;
    if let Sink::Each(out) = &sink
        && out.len() != total
    {
        return Err(PyValueError::new_err(format!(
            "{} places for the local values of {total} windows",
            out.len()
        )));
    }
    let code = |r: usize, t: usize| -> u64 {
        let base = r * l.m + t;
        l.digits.iter().fold(0u64, |c, d| {
            c * l.b + vars[d.var][base + d.offset].code() as u64
        })
    };
    // The distinct joint states (dense: every state of the space), each window's index among
    // them, and their counts.
    let dense = is_dense(space, total);
    let mut counts: Vec<u32>;
    let mut ids: Vec<u32> = Vec::new();
    let mut states: Vec<u64> = Vec::new();
    if guard && !dense {
        return Ok(false);
    }
    if dense {
        if guard {
            match guarded_counts(vars, l) {
                Some(c) => counts = c,
                None => return Ok(false),
            }
        } else {
            counts = vec![0; space as usize];
            dense_pass(vars, l, per_run, Pass::Count(&mut counts));
        }
    } else {
        let mut index: HashMap<u64, u32> = HashMap::new();
        counts = Vec::new();
        ids.reserve(total);
        for r in 0..l.n {
            for t in 0..per_run {
                let c = code(r, t);
                let id = *index.entry(c).or_insert_with(|| {
                    states.push(c);
                    counts.push(0);
                    (states.len() - 1) as u32
                });
                counts[id as usize] += 1;
                ids.push(id);
            }
        }
    }
    let state_of = |i: usize| if dense { i as u64 } else { states[i] };
    // Digits of a joint state, most significant first, and the code of a group of them.
    let mut digits = vec![0u64; nd as usize];
    let decode = |mut c: u64, digits: &mut [u64]| {
        for d in digits.iter_mut().rev() {
            *d = c % l.b;
            c /= l.b;
        }
    };
    let group_code = |g: &[usize], digits: &[u64]| g.iter().fold(0u64, |c, &i| c * l.b + digits[i]);
    let mut marginals: Vec<HashMap<u64, u64>> = vec![HashMap::new(); l.groups.len()];
    for (i, &c) in counts.iter().enumerate() {
        if c == 0 {
            continue;
        }
        decode(state_of(i), &mut digits);
        for (g, table) in l.groups.iter().zip(&mut marginals) {
            *table.entry(group_code(g, &digits)).or_insert(0) += u64::from(c);
        }
    }
    let big_n = total as f64;
    let mut args = vec![0f64; 1 + l.groups.len()];
    let mut value = vec![0f64; counts.len()];
    for (i, &c) in counts.iter().enumerate() {
        if c == 0 {
            continue;
        }
        decode(state_of(i), &mut digits);
        args[0] = f64::from(c);
        for (j, (g, table)) in l.groups.iter().zip(&marginals).enumerate() {
            args[1 + j] = table[&group_code(g, &digits)] as f64;
        }
        value[i] = f(&args, big_n);
    }
    match sink {
        Sink::Mean(mean) => {
            let sum = counts
                .iter()
                .zip(&value)
                .filter(|(c, _)| **c != 0)
                .fold(0.0, |acc, (&c, &v)| acc + f64::from(c) * v);
            *mean = sum / big_n;
        }
        Sink::Each(out) if dense => dense_pass(vars, l, per_run, Pass::Gather(&value, out)),
        Sink::Each(out) => {
            for (o, &i) in out.iter_mut().zip(&ids) {
                *o = value[i as usize];
            }
        }
    }
    Ok(true)
}

/// Where [`local_values`] puts its values.
pub(super) enum Sink<'a> {
    /// Their mean weighted by the counts (Inform's global value).
    Mean(&'a mut f64),
    /// Every window's, in order (a slice of exactly the number of windows).
    Each(&'a mut [f64]),
}

/// Whether the joint states of `total` windows in a space of `space` are counted in a dense
/// table.
fn is_dense(space: u64, total: usize) -> bool {
    space <= DENSE || (space <= DENSE_MAX && space <= 4 * total as u64)
}

/// The counts of the windows' joint states (indexed by code) in one pass, with `l.b` a guess
/// checked against every symbol of every variable on the way (as [`local_values`]' `guard`):
/// `None` when a symbol is outside `0..l.b` or the table would not be dense.
pub(super) fn guarded_counts<S: Sym>(vars: &[&[S]], l: &Layout<'_>) -> Option<Vec<u32>> {
    let space = l.b.checked_pow(l.digits.len() as u32)?;
    let per_run = (l.m + 1).saturating_sub(l.span);
    if !is_dense(space, l.n * per_run) {
        return None;
    }
    let mut counts = vec![0; space as usize];
    let mut seen = 0;
    dense_pass(vars, l, per_run, Pass::Guarded(&mut counts, &mut seen));
    (u64::from(seen) < l.b).then_some(counts)
}

/// [`guarded_counts`] of the windows of `l` (one variable, digits its `span` consecutive
/// symbols) through the windows one symbol longer at every other position, each holding two
/// windows of `l` (its prefix and its suffix): half the increments. Each run's last window
/// when their number is odd is counted on its own. `None` as [`guarded_counts`], or when a
/// run holds fewer than two windows or the longer windows' table would not be dense.
pub(super) fn guarded_counts_by_pairs<S: Sym>(x: &[S], l: &Layout<'_>) -> Option<Vec<u32>> {
    let per_run = (l.m + 1).checked_sub(l.span)?;
    if per_run < 2 || l.n == 0 {
        return None;
    }
    let space = l.b.checked_pow(l.span as u32)?;
    let long_space = space.checked_mul(l.b)?;
    if !is_dense(long_space, l.n * (per_run - 1)) {
        return None;
    }
    let digits: Vec<Digit> = (0..=l.span).map(|o| Digit { var: 0, offset: o }).collect();
    let long = Layout {
        n: l.n,
        m: l.m,
        span: l.span + 1,
        b: l.b,
        digits: &digits,
        groups: &[],
    };
    let mut long_counts = vec![0u32; long_space as usize];
    let mut seen = 0;
    dense_pass(
        &[x],
        &long,
        per_run - 1,
        Pass::GuardedEven(&mut long_counts, &mut seen),
    );
    // Every symbol of every run is checked: the longer windows span each run.
    if u64::from(seen) >= l.b {
        return None;
    }
    let mut counts = vec![0u32; space as usize];
    for (c, &k) in long_counts.iter().enumerate().filter(|(_, k)| **k != 0) {
        counts[c / l.b as usize] += k;
        counts[c % space as usize] += k;
    }
    if per_run % 2 == 1 {
        for r in 0..l.n {
            let start = r * l.m + per_run - 1;
            let code = x[start..start + l.span]
                .iter()
                .fold(0u64, |c, &v| c * l.b + u64::from(v.code()));
            counts[code as usize] += 1;
        }
    }
    Some(counts)
}

/// What a dense pass over the windows does with their joint codes.
pub(super) enum Pass<'a> {
    /// Count them.
    Count(&'a mut [u32]),
    /// Count them, each digit clamped to `b − 1` (a code stays in the table whatever the
    /// symbols), and keep the largest symbol (as `u32`: a negative one is larger than any
    /// base) of every variable, all its symbols, windows or not.
    Guarded(&'a mut [u32], &'a mut u32),
    /// As `Guarded`, counting only the windows at even positions of each run.
    GuardedEven(&'a mut [u32], &'a mut u32),
    /// Write the value of each (indexed by code), in window order (a slice of exactly the
    /// number of windows).
    Gather(&'a [f64], &'a mut [f64]),
}

/// Windows per chunk: their codes stay in L1 while they are built and used (even: see
/// [`Pass::GuardedEven`]).
const CHUNK: usize = 2048;
const _: () = assert!(CHUNK.is_multiple_of(2));

/// The joint codes of the windows of run `r` starting at `t .. t + out.len()`, digit by digit
/// (vectorised multiply-adds).
#[inline(always)]
fn chunk_codes<S: Sym>(
    vars: &[&[S]],
    l: &Layout<'_>,
    r: usize,
    t: usize,
    out: &mut [u32],
    clamp: bool,
) {
    let b = l.b as u32;
    out.fill(0);
    for d in l.digits {
        let start = r * l.m + t + d.offset;
        let src = &vars[d.var][start..start + out.len()];
        if clamp {
            let top = b.saturating_sub(1);
            for (c, &x) in out.iter_mut().zip(src) {
                *c = c.wrapping_mul(b).wrapping_add(x.code().min(top));
            }
        } else {
            for (c, &x) in out.iter_mut().zip(src) {
                *c = c.wrapping_mul(b).wrapping_add(x.code());
            }
        }
    }
}

/// The largest symbol (as `u32`) of every variable in the symbols the windows of run `r`
/// starting at `t .. t + len` span (read again from L1, just after [`chunk_codes`]).
#[inline(always)]
fn chunk_top<S: Sym>(vars: &[&[S]], l: &Layout<'_>, r: usize, t: usize, len: usize) -> u32 {
    let start = r * l.m + t;
    let end = (start + len + l.span - 1).min((r + 1) * l.m);
    vars.iter()
        .map(|v| v[start..end].iter().fold(0u32, |m, &x| m.max(x.code())))
        .max()
        .unwrap_or(0)
}

/// Counts `codes` into `counts`, or with three `spare` tables, into four interleaved ones
/// (summed at the end of the pass).
#[inline(always)]
fn count_codes(codes: &[u32], counts: &mut [u32], spare: &mut [Vec<u32>]) {
    let [c0, c1, c2] = spare else {
        for &c in codes {
            counts[c as usize] += 1;
        }
        return;
    };
    let quads = codes.chunks_exact(4);
    let tail = quads.remainder();
    for q in quads {
        counts[q[0] as usize] += 1;
        c0[q[1] as usize] += 1;
        c1[q[2] as usize] += 1;
        c2[q[3] as usize] += 1;
    }
    for &c in tail {
        counts[c as usize] += 1;
    }
}

#[inline(always)]
fn dense_pass_body<S: Sym>(vars: &[&[S]], l: &Layout<'_>, per_run: usize, mut pass: Pass<'_>) {
    let mut buf = [0u32; CHUNK];
    // Small tables: four interleaved copies, so that runs of one state do not wait on the
    // previous increment.
    let copies = match &pass {
        Pass::Count(c) | Pass::Guarded(c, _) if c.len() <= 1 << 14 => 4,
        _ => 1,
    };
    let mut spare: Vec<Vec<u32>> = match &pass {
        Pass::Count(c) | Pass::Guarded(c, _) if copies > 1 => vec![vec![0; c.len()]; copies - 1],
        _ => Vec::new(),
    };
    let mut done = 0;
    for r in 0..l.n {
        let mut t = 0;
        while t < per_run {
            let len = CHUNK.min(per_run - t);
            let codes = &mut buf[..len];
            let clamp = matches!(pass, Pass::Guarded(..) | Pass::GuardedEven(..));
            chunk_codes(vars, l, r, t, codes, clamp);
            match &mut pass {
                Pass::Guarded(counts, seen) => {
                    **seen = (**seen).max(chunk_top(vars, l, r, t, len));
                    count_codes(codes, counts, &mut spare);
                }
                Pass::Count(counts) => count_codes(codes, counts, &mut spare),
                // The chunks start at multiples of CHUNK (even): their even offsets are the
                // run's even positions.
                Pass::GuardedEven(counts, seen) => {
                    **seen = (**seen).max(chunk_top(vars, l, r, t, len));
                    for &c in codes.iter().step_by(2) {
                        counts[c as usize] += 1;
                    }
                }
                Pass::Gather(value, out) => {
                    for (o, &c) in out[done..done + len].iter_mut().zip(codes.iter()) {
                        *o = value[c as usize];
                    }
                    done += len;
                }
            }
            t += len;
        }
    }
    if let Pass::Count(counts) | Pass::Guarded(counts, _) = pass {
        for s in &spare {
            for (c, &x) in counts.iter_mut().zip(s) {
                *c += x;
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn dense_pass_avx2<S: Sym>(vars: &[&[S]], l: &Layout<'_>, per_run: usize, pass: Pass<'_>) {
    dense_pass_body(vars, l, per_run, pass)
}

/// One pass over every window with dense (`u32`) joint codes.
pub(super) fn dense_pass<S: Sym>(vars: &[&[S]], l: &Layout<'_>, per_run: usize, pass: Pass<'_>) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the running CPU supports AVX2, checked just above.
        return unsafe { dense_pass_avx2(vars, l, per_run, pass) };
    }
    dense_pass_body(vars, l, per_run, pass)
}

/// Symbols per chunk of [`byte_counts`]: the chunk stays in L1 between its passes.
const COUNT_CHUNK: usize = 4096;

/// The counts of the states `0..G` of a chunk whose states are all below `G`, in one pass of
/// vector compares (`G` counters in registers, no table).
#[inline(always)]
fn small_counts<const G: usize>(chunk: &[i32], total: &mut [u64]) {
    let mut c = [0u32; G];
    for &v in chunk {
        for (s, c) in c.iter_mut().enumerate() {
            *c += u32::from(v as u32 == s as u32);
        }
    }
    for (t, &c) in total.iter_mut().zip(&c) {
        *t += u64::from(c);
    }
}

/// Counts of the states `0..=255` of `s` (indexed by state), or `None` if a state is outside
/// that range (negative or larger): one pass, no copy. Chunk by chunk: the largest state
/// (as `u32`: a negative one is larger than 255); below 8, the counts by vector compares,
/// else four interleaved tables.
#[inline(always)]
fn byte_counts_body(s: &[i32]) -> Option<Vec<u64>> {
    let mut total = vec![0u64; 256];
    let mut t = [[0u32; 256]; 4];
    let mut in_tables = 0usize;
    for chunk in s.chunks(COUNT_CHUNK) {
        let hi = chunk.iter().fold(0u32, |m, &v| m.max(v as u32));
        match hi {
            0 => total[0] += chunk.len() as u64,
            1 => small_counts::<2>(chunk, &mut total),
            2 => small_counts::<3>(chunk, &mut total),
            3 => small_counts::<4>(chunk, &mut total),
            4 => small_counts::<5>(chunk, &mut total),
            5 => small_counts::<6>(chunk, &mut total),
            6 => small_counts::<7>(chunk, &mut total),
            7 => small_counts::<8>(chunk, &mut total),
            256.. => return None,
            _ => {
                let quads = chunk.chunks_exact(4);
                let tail = quads.remainder();
                for q in quads {
                    for j in 0..4 {
                        t[j][q[j] as usize] += 1;
                    }
                }
                for &v in tail {
                    t[0][v as usize] += 1;
                }
                in_tables += chunk.len();
                // The u32 tables never hold more than 2^30 + one chunk.
                if in_tables > 1 << 30 {
                    for row in &mut t {
                        for (o, c) in total.iter_mut().zip(row.iter_mut()) {
                            *o += u64::from(*c);
                            *c = 0;
                        }
                    }
                    in_tables = 0;
                }
            }
        }
    }
    for row in &t {
        for (o, &c) in total.iter_mut().zip(row.iter()) {
            *o += u64::from(c);
        }
    }
    Some(total)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn byte_counts_avx2(s: &[i32]) -> Option<Vec<u64>> {
    byte_counts_body(s)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw")]
fn byte_counts_avx512(s: &[i32]) -> Option<Vec<u64>> {
    byte_counts_body(s)
}

/// [`byte_counts_body`], vectorised where the CPU allows.
pub(super) fn byte_counts(s: &[i32]) -> Option<Vec<u64>> {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512bw")
        {
            // SAFETY: the running CPU supports AVX-512 F and BW, checked just above.
            return unsafe { byte_counts_avx512(s) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the running CPU supports AVX2, checked just above.
            return unsafe { byte_counts_avx2(s) };
        }
    }
    byte_counts_body(s)
}

/// Counts of the pairs `(x_t, y_t)` of states `0..=255`, indexed `x · 256 + y`, or `None` if a
/// state is outside that range: one pass over both, no copy.
pub(super) fn byte_pair_counts(x: &[i32], y: &[i32]) -> Option<Vec<u64>> {
    const OUT: usize = 1 << 16;
    let mut total = vec![0u64; OUT + 1];
    for (bx, by) in x.chunks(1 << 30).zip(y.chunks(1 << 30)) {
        let mut t = vec![0u32; OUT + 1];
        for (&u, &v) in bx.iter().zip(by) {
            let (u, v) = (u as u32, v as u32);
            let i = if u < 256 && v < 256 {
                (u << 8 | v) as usize
            } else {
                OUT
            };
            t[i] += 1;
        }
        for (o, &c) in total.iter_mut().zip(&t) {
            *o += u64::from(c);
        }
    }
    if total[OUT] != 0 {
        return None;
    }
    total.truncate(OUT);
    Some(total)
}
