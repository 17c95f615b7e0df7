//! Dense window-counting kernel: per chunk of windows, build the joint codes column by column
//! (vectorisable multiply-adds, in `u16` lanes when the joint space fits, else `u32`), then
//! count them in interleaved tables (several copies break store-to-load dependencies when
//! consecutive windows hit the same bin). Compiled twice — baseline and AVX2 — and chosen at run
//! time.

use crate::kernel::window::{CHUNK, Comp, Var, chunks, n_windows, with_run};
use crate::symbol::VarRuns;

/// An unsigned code type for the dense kernel.
trait Code: Copy + Default {
    fn from_u64(v: u64) -> Self;
    fn mul_add(self, b: Self, x: Self) -> Self;
    fn idx(self) -> usize;
}

impl Code for u16 {
    #[inline(always)]
    fn from_u64(v: u64) -> Self {
        v as u16
    }
    #[inline(always)]
    fn mul_add(self, b: Self, x: Self) -> Self {
        self.wrapping_mul(b).wrapping_add(x)
    }
    #[inline(always)]
    fn idx(self) -> usize {
        self as usize
    }
}

impl Code for u32 {
    #[inline(always)]
    fn from_u64(v: u64) -> Self {
        v as u32
    }
    #[inline(always)]
    fn mul_add(self, b: Self, x: Self) -> Self {
        self.wrapping_mul(b).wrapping_add(x)
    }
    #[inline(always)]
    fn idx(self) -> usize {
        self as usize
    }
}

/// `codes[j] = codes[j] * b + s[a + j]`.
#[inline(always)]
#[allow(clippy::unnecessary_cast)]
fn fill<C: Code>(codes: &mut [C], vr: &VarRuns<'_>, run: usize, a: usize, b: C) {
    let m = codes.len();
    with_run!(vr, run, |s| {
        for (c, &x) in codes.iter_mut().zip(&s[a..a + m]) {
            *c = c.mul_add(b, C::from_u64(x as u64));
        }
    })
}

/// `out[j] = p[j] * mult + p[j + shift]` (block doubling).
#[inline(always)]
fn combine<C: Code>(out: &mut [C], p: &[C], shift: usize, mult: C) {
    let m = out.len();
    for ((o, &hi), &lo) in out.iter_mut().zip(&p[..m]).zip(&p[shift..shift + m]) {
        *o = hi.mul_add(mult, lo);
    }
}

/// Interleaved u32 count tables, flushed to u64 before they can overflow.
struct Hist {
    mask: usize,
    copies: usize,
    t: Vec<u32>,
    since_flush: u64,
    out: Vec<u64>,
    /// Tuple packing: `tuple` consecutive codes counted as one index of a `space^tuple` table
    /// (fewer increments); each tuple adds one count to each of its codes at flush time.
    tuple: usize,
    tt: Vec<u16>,
    /// Wide shadow of `tt`: the `u16` counters (L1-resident) spill here before they can wrap.
    tt_wide: Vec<u64>,
    tt_since: usize,
}

/// Largest table (entries) used for tuple packing and strided blocks: 64 KiB of u32 counters.
const PACK_LIMIT: usize = 1 << 14;
/// Largest table (entries) for strided blocks.
const STRIDE_LIMIT: usize = 1 << 14;

/// Series with fewer windows than this are counted in one plain table: interleaved copies
/// and tuple tables pay off only over many windows (a 200-move run would spend more time
/// clearing and flushing them than counting).
const SHORT_SERIES: usize = 1 << 12;

impl Hist {
    /// Tables for `space` codes; `short` for a few windows ([`SHORT_SERIES`]).
    fn new(space: usize, short: bool) -> Self {
        let size = space.next_power_of_two().max(1);
        let copies = if short {
            1
        } else if size <= 1 << 10 {
            8
        } else if size <= 1 << 14 {
            4
        } else {
            1
        };
        let tuple = if short {
            1
        } else if space.checked_pow(3).is_some_and(|v| v <= PACK_LIMIT) {
            3
        } else if space.checked_mul(space).is_some_and(|v| v <= PACK_LIMIT) {
            2
        } else {
            1
        };
        let tt = if tuple > 1 {
            vec![0; space.pow(tuple as u32)]
        } else {
            Vec::new()
        };
        Hist {
            mask: size - 1,
            copies,
            t: vec![0; size * copies],
            since_flush: 0,
            out: vec![0; space],
            tuple,
            tt_wide: vec![0; tt.len()],
            tt,
            tt_since: 0,
        }
    }

    #[inline(always)]
    fn add<C: Code>(&mut self, codes: &[C]) {
        if self.since_flush + codes.len() as u64 >= (u32::MAX / 2) as u64 {
            self.flush();
        }
        self.since_flush += codes.len() as u64;
        if self.tuple > 1 {
            if self.tt_since + codes.len() >= u16::MAX as usize {
                spill(&mut self.tt, &mut self.tt_wide);
                self.tt_since = 0;
            }
            self.tt_since += codes.len();
        }
        let mask = self.mask;
        let size = mask + 1;
        let sp = self.out.len();
        if self.tuple == 2 {
            let mut it = codes.chunks_exact(2);
            for c in &mut it {
                self.tt[c[0].idx() * sp + c[1].idx()] += 1;
            }
            for &c in it.remainder() {
                self.t[c.idx() & mask] += 1;
            }
            return;
        }
        if self.tuple == 3 {
            let mut it = codes.chunks_exact(3);
            for c in &mut it {
                self.tt[(c[0].idx() * sp + c[1].idx()) * sp + c[2].idx()] += 1;
            }
            for &c in it.remainder() {
                self.t[c.idx() & mask] += 1;
            }
            return;
        }
        match self.copies {
            8 => {
                let t = &mut self.t[..8 * size];
                let mut it = codes.chunks_exact(8);
                for c in &mut it {
                    for (k, &ck) in c.iter().enumerate() {
                        t[k * size + (ck.idx() & mask)] += 1;
                    }
                }
                for &c in it.remainder() {
                    t[c.idx() & mask] += 1;
                }
            }
            4 => {
                let (t0, rest) = self.t.split_at_mut(size);
                let (t1, rest) = rest.split_at_mut(size);
                let (t2, t3) = rest.split_at_mut(size);
                let mut it = codes.chunks_exact(4);
                for c in &mut it {
                    t0[c[0].idx() & mask] += 1;
                    t1[c[1].idx() & mask] += 1;
                    t2[c[2].idx() & mask] += 1;
                    t3[c[3].idx() & mask] += 1;
                }
                for &c in it.remainder() {
                    t0[c.idx() & mask] += 1;
                }
            }
            _ => {
                let t = &mut self.t[..size];
                for &c in codes {
                    t[c.idx() & mask] += 1;
                }
            }
        }
    }

    fn flush(&mut self) {
        let sp = self.out.len();
        if self.tuple > 1 {
            spill(&mut self.tt, &mut self.tt_wide);
            self.tt_since = 0;
            for (idx, n) in self.tt_wide.iter_mut().enumerate() {
                if *n > 0 {
                    let mut rest = idx;
                    for _ in 0..self.tuple {
                        self.out[rest % sp] += *n;
                        rest /= sp;
                    }
                    *n = 0;
                }
            }
        }
        let size = self.mask + 1;
        for k in 0..self.copies {
            let t = &mut self.t[k * size..(k + 1) * size];
            for (o, c) in self.out.iter_mut().zip(t.iter_mut()) {
                *o += *c as u64;
                *c = 0;
            }
        }
        self.since_flush = 0;
    }

    fn finish(mut self) -> Vec<u64> {
        self.flush();
        self.out
    }
}

/// Adds the `u16` counters into their wide shadow and clears them (vectorisable).
#[inline(always)]
fn spill(narrow: &mut [u16], wide: &mut [u64]) {
    for (w, n) in wide.iter_mut().zip(narrow.iter_mut()) {
        *w += *n as u64;
        *n = 0;
    }
}

#[inline(always)]
fn body<C: Code>(vars: &[Var<'_>], comps: &[Comp], span: usize, space: usize) -> Vec<u64> {
    let short = (n_windows(&vars[0], span) as usize) < SHORT_SERIES;
    let mut hist = Hist::new(space, short);
    // One long block of one variable: build codes by doubling (log2 L passes instead of L).
    let doubling = match comps {
        [c] if c.len >= 4 && c.offset == 0 && span == c.len => Some(*c),
        _ => None,
    };
    // A short contiguous block of one variable (e.g. AIS past+next) whose longer blocks still fit
    // a small table: count blocks of length L + j − 1 at every j-th position instead — each
    // covers j consecutive L-windows, so j times fewer increments.
    let block_len = {
        let contiguous = comps.iter().all(|c| c.var == comps[0].var)
            && comps
                .iter()
                .scan(0usize, |off, c| {
                    let ok = c.offset == *off;
                    *off += c.len;
                    Some(ok)
                })
                .all(|ok| ok);
        let total: usize = comps.iter().map(|c| c.len).sum();
        (contiguous && total == span && doubling.is_none() && !short).then_some(total)
    };
    if let Some(l) = block_len {
        let b = vars[comps[0].var].base as usize;
        let mut j = 1;
        while j < 4
            && b.checked_pow((l + j) as u32)
                .is_some_and(|v| v <= STRIDE_LIMIT)
        {
            j += 1;
        }
        if j >= 2 {
            return strided_blocks::<C>(&vars[comps[0].var], l, j, space, hist);
        }
    }
    let mut codes = [C::default(); CHUNK];
    let mut bufs: Vec<Vec<C>> = Vec::new();
    for ch in chunks(&vars[0], span, CHUNK) {
        let (run, start, m) = (ch.run, ch.start, ch.len);
        if let Some(c) = doubling {
            let v = &vars[c.var];
            let b = v.base;
            let l = c.len;
            // Pieces of length 1, 2, 4, … up to the largest power of two ≤ l.
            let mut p = 1usize;
            if bufs.is_empty() {
                bufs.push(vec![C::default(); CHUNK + l]);
            }
            let first = &mut bufs[0][..m + l - 1];
            first.fill(C::default());
            fill(first, &v.runs, run, start, C::from_u64(b));
            let mut level = 0;
            while 2 * p <= l {
                if bufs.len() <= level + 1 {
                    bufs.push(vec![C::default(); CHUNK + l]);
                }
                let (lo, hi) = bufs.split_at_mut(level + 1);
                let len = m + l - 2 * p;
                combine(
                    &mut hi[0][..len],
                    &lo[level][..len + p],
                    p,
                    C::from_u64(b.pow(p as u32)),
                );
                p *= 2;
                level += 1;
            }
            // Assemble l from the binary pieces, largest first.
            let cs = &mut codes[..m];
            cs.copy_from_slice(&bufs[level][..m]);
            let mut done = p;
            let mut piece = p / 2;
            let mut lv = level;
            while done < l {
                lv -= 1;
                if done + piece <= l {
                    let src = &bufs[lv][done..done + m];
                    let mult = C::from_u64(b.pow(piece as u32));
                    for (o, &s) in cs.iter_mut().zip(src) {
                        *o = o.mul_add(mult, s);
                    }
                    done += piece;
                }
                piece /= 2;
            }
        } else {
            let cs = &mut codes[..m];
            cs.fill(C::default());
            for c in comps {
                let v = &vars[c.var];
                for d in 0..c.len {
                    fill(cs, &v.runs, run, start + c.offset + d, C::from_u64(v.base));
                }
            }
        }
        hist.add(&codes[..m]);
    }
    hist.finish()
}

/// Counts of the `l`-blocks of `v` via blocks of length `l + j − 1` at every `j`-th position
/// (see `body`); the at most `j − 1` windows left at the end of each run are counted singly.
#[inline(always)]
fn strided_blocks<C: Code>(
    v: &Var<'_>,
    l: usize,
    j: usize,
    space: usize,
    mut hist: Hist,
) -> Vec<u64> {
    let b = v.base as usize;
    let long = l + j - 1;
    // u16 counters (L1-resident), spilled into a wide shadow before they can wrap.
    let mut lt = vec![0u16; b.pow(long as u32)];
    let mut wide = vec![0u64; lt.len()];
    let mut since = 0usize;
    let flush = |wide: &mut Vec<u64>, out: &mut Vec<u64>| {
        for (q, n) in wide.iter_mut().enumerate() {
            if *n > 0 {
                for i in 0..j {
                    // L-window at offset i inside the long block.
                    let code = (q / b.pow((j - 1 - i) as u32)) % space;
                    out[code] += *n;
                }
                *n = 0;
            }
        }
    };
    let mut codes = [C::default(); CHUNK];
    let per_chunk = CHUNK / j * j;
    let mut single: Vec<C> = Vec::new();
    for run in 0..v.runs.n_runs() {
        let n = v.runs.run_len(run);
        if n < l {
            continue;
        }
        let nw = n - l + 1;
        let groups = nw / j;
        let positions = groups * j; // long windows needed at 0, j, 2j, …, (groups − 1) j
        let mut start = 0;
        while start < positions {
            let m = per_chunk.min(positions - start);
            // Long-window codes at every position of the chunk with a full long window.
            let full = m - (j - 1);
            if since + full.div_ceil(j) >= u16::MAX as usize {
                spill(&mut lt, &mut wide);
                since = 0;
            }
            let cs = &mut codes[..full];
            cs.fill(C::default());
            for d in 0..long {
                fill(cs, &v.runs, run, start + d, C::from_u64(b as u64));
            }
            for &c in cs.iter().step_by(j) {
                lt[c.idx()] += 1;
            }
            since += full.div_ceil(j);
            start += m;
        }
        // Remaining l-windows at positions groups·j .. nw.
        let rest = nw - positions;
        if rest > 0 {
            single.clear();
            single.resize(rest, C::default());
            for d in 0..l {
                fill(
                    &mut single,
                    &v.runs,
                    run,
                    positions + d,
                    C::from_u64(b as u64),
                );
            }
            hist.add(&single);
        }
    }
    spill(&mut lt, &mut wide);
    flush(&mut wide, &mut hist.out);
    hist.finish()
}

#[inline(always)]
fn dispatch(vars: &[Var<'_>], comps: &[Comp], span: usize, space: usize) -> Vec<u64> {
    if space <= 1 << 16 {
        body::<u16>(vars, comps, span, space)
    } else {
        body::<u32>(vars, comps, span, space)
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn dispatch_avx2(vars: &[Var<'_>], comps: &[Comp], span: usize, space: usize) -> Vec<u64> {
    dispatch(vars, comps, span, space)
}

/// Dense counts (length `space`) of the windows described by `comps`; the joint space must be
/// at most `2^32` (callers keep it under [`crate::DENSE_LIMIT`]).
pub(crate) fn count_dense(vars: &[Var<'_>], comps: &[Comp], span: usize, space: usize) -> Vec<u64> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the running CPU supports AVX2, checked just above.
        return unsafe { dispatch_avx2(vars, comps, span, space) };
    }
    dispatch(vars, comps, span, space)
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

/// Adds the histogram of the byte runs `runs` (alphabet `b`) to `out`: vector compares for
/// small alphabets, interleaved tables otherwise.
pub(crate) fn count_bytes(runs: &[&[u8]], b: usize, out: &mut [u64; 256]) {
    for r in runs {
        if b <= SMALL_ALPHABET {
            count_small_bytes(r, b, out);
        } else {
            byte_hist(r, out);
        }
    }
}

/// Largest alphabet counted by [`count_small_bytes`].
const SMALL_ALPHABET: usize = 16;

/// Histogram of a byte series whose symbols are all `< b ≤ 16`, by vector compares: for each
/// symbol, 64 byte-lanes count its matches (at most 255 per lane before they are summed).
#[inline(always)]
fn small_bytes_body(s: &[u8], b: usize, out: &mut [u64; 256]) {
    const LANES: usize = 64;
    for chunk in s.chunks(255 * LANES) {
        let mut acc = [[0u8; LANES]; SMALL_ALPHABET];
        let mut it = chunk.chunks_exact(LANES);
        for block in &mut it {
            for (v, a) in acc.iter_mut().enumerate().take(b) {
                for (x, &c) in a.iter_mut().zip(block) {
                    *x += (c == v as u8) as u8;
                }
            }
        }
        for &c in it.remainder() {
            out[c as usize] += 1;
        }
        for (v, a) in acc.iter().enumerate().take(b) {
            out[v] += a.iter().map(|&x| x as u64).sum::<u64>();
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn small_bytes_avx2(s: &[u8], b: usize, out: &mut [u64; 256]) {
    small_bytes_body(s, b, out)
}

/// Adds the histogram of `s` (every symbol `< b`, `b ≤ 16`) to `out`.
fn count_small_bytes(s: &[u8], b: usize, out: &mut [u64; 256]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the running CPU supports AVX2, checked just above.
        return unsafe { small_bytes_avx2(s, b, out) };
    }
    small_bytes_body(s, b, out)
}
