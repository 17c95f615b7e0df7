//! What entrobot's fuzz targets share (a dev-dependency of `entrobot-sim`, `entrobot-lab`
//! and `entrobot-report`, never of their libraries): how many cases a target runs and from
//! which seed ([`cases`]), and random edits of a valid input ([`edits`], [`mutate`]) that
//! insert a target's own fragments.
//!
//! The case-count contract: `cargo test` runs each target's bounded default from one fixed
//! seed, the same inputs every time; `ENTROBOT_FUZZ_CASES=N` runs `N` cases from a fresh
//! seed each run; `ENTROBOT_FUZZ_SEED=S` fixes the seed (to repeat a longer run).
//!
//! ```
//! use entrobot_fuzz_support::{Edit, mutate};
//!
//! let fragments = ["NaN"];
//! let edits = [Edit::Insert(2, 0), Edit::Truncate(4)];
//! assert_eq!(mutate(b"1,2,3", &edits, &fragments), b"1,Na");
//! ```
//! This crate is not the targets themselves: each target's inputs, fragments and checks
//! stay in its own crate's `tests/`.

use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};

/// The seed of the bounded run of `cargo test` ("entrobot").
const BOUNDED_SEED: u64 = 0x656e_7472_6f62_6f74;

/// Cases per target: `ENTROBOT_FUZZ_CASES`, else `default` (the bounded run of `cargo
/// test`), with the seed of the contract above and no failure files (crashes are kept as
/// named regression tests beside the targets).
pub fn cases(default: u32) -> ProptestConfig {
    cases_from(|k| std::env::var(k).ok(), default)
}

/// [`cases`] with the environment read through `var`.
fn cases_from(var: impl Fn(&str) -> Option<String>, default: u32) -> ProptestConfig {
    let number = |k: &str| var(k).and_then(|v| v.trim().parse::<u64>().ok());
    let long = number("ENTROBOT_FUZZ_CASES");
    ProptestConfig {
        cases: long.map_or(default, |n| n.min(u32::MAX as u64) as u32),
        rng_seed: match (number("ENTROBOT_FUZZ_SEED"), long) {
            (Some(seed), _) => RngSeed::Fixed(seed),
            (None, Some(_)) => RngSeed::Random,
            (None, None) => RngSeed::Fixed(BOUNDED_SEED),
        },
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// One edit of a byte string. Positions are taken modulo the length at the time of the
/// edit, so any position is valid.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Edit {
    /// XOR the byte at (position mod len) with a non-zero mask.
    Flip(usize, u8),
    /// Cut the text at (position mod len).
    Truncate(usize),
    /// Insert fragment `f` (an index into the target's fragments) at (position mod (len + 1)).
    Insert(usize, usize),
    /// Delete up to `n` bytes from (position mod len).
    Delete(usize, usize),
    /// Repeat the line at (position mod lines).
    DuplicateLine(usize),
}

/// Between 1 and `most` edits, inserting fragments `0..fragments`.
pub fn edits(fragments: usize, most: usize) -> impl Strategy<Value = Vec<Edit>> {
    let edit = prop_oneof![
        3 => (any::<usize>(), 1..=255u8).prop_map(|(p, m)| Edit::Flip(p, m)),
        1 => any::<usize>().prop_map(Edit::Truncate),
        3 => (any::<usize>(), 0..fragments.max(1)).prop_map(|(p, f)| Edit::Insert(p, f)),
        2 => (any::<usize>(), 1..40usize).prop_map(|(p, n)| Edit::Delete(p, n)),
        1 => any::<usize>().prop_map(Edit::DuplicateLine),
    ];
    prop::collection::vec(edit, 1..most.max(1) + 1)
}

/// `bytes` with `edits` applied in turn, [`Edit::Insert`] taking its text from `fragments`
/// (an index past the end inserts nothing).
pub fn mutate(bytes: &[u8], edits: &[Edit], fragments: &[&str]) -> Vec<u8> {
    let mut b = bytes.to_vec();
    for e in edits {
        match *e {
            Edit::Flip(p, m) if !b.is_empty() => {
                let i = p % b.len();
                b[i] ^= m;
            }
            Edit::Truncate(p) if !b.is_empty() => b.truncate(p % b.len()),
            Edit::Insert(p, f) => {
                let i = p % (b.len() + 1);
                let text = fragments.get(f).copied().unwrap_or("");
                b.splice(i..i, text.bytes());
            }
            Edit::Delete(p, n) if !b.is_empty() => {
                let i = p % b.len();
                b.drain(i..(i + n).min(b.len()));
            }
            Edit::DuplicateLine(p) => {
                let lines: Vec<&[u8]> = b.split_inclusive(|&c| c == b'\n').collect();
                if !lines.is_empty() {
                    let i = p % lines.len();
                    let mut out = Vec::with_capacity(b.len() * 2);
                    for (j, l) in lines.iter().enumerate() {
                        out.extend_from_slice(l);
                        if j == i {
                            out.extend_from_slice(l);
                        }
                    }
                    b = out;
                }
            }
            _ => {}
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_case_count_contract() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| {
                pairs
                    .iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        };
        let bounded = cases_from(env(&[]), 64);
        assert_eq!(bounded.cases, 64);
        assert_eq!(bounded.rng_seed, RngSeed::Fixed(BOUNDED_SEED));
        assert!(bounded.failure_persistence.is_none());
        let long = cases_from(env(&[("ENTROBOT_FUZZ_CASES", " 5000 ")]), 64);
        assert_eq!((long.cases, long.rng_seed), (5000, RngSeed::Random));
        let repeat = cases_from(
            env(&[("ENTROBOT_FUZZ_CASES", "10"), ("ENTROBOT_FUZZ_SEED", "7")]),
            64,
        );
        assert_eq!((repeat.cases, repeat.rng_seed), (10, RngSeed::Fixed(7)));
        let huge = cases_from(env(&[("ENTROBOT_FUZZ_CASES", "99999999999")]), 64);
        assert_eq!(huge.cases, u32::MAX);
        // Unreadable values are as if unset.
        let junk = cases_from(env(&[("ENTROBOT_FUZZ_CASES", "many")]), 64);
        assert_eq!(
            (junk.cases, junk.rng_seed),
            (64, RngSeed::Fixed(BOUNDED_SEED))
        );
    }

    #[test]
    fn each_edit_by_hand() {
        let f = ["<>"];
        assert_eq!(mutate(b"abc", &[Edit::Flip(4, 1)], &f), b"acc");
        assert_eq!(mutate(b"abc", &[Edit::Truncate(5)], &f), b"ab");
        assert_eq!(mutate(b"abc", &[Edit::Insert(3, 0)], &f), b"abc<>");
        assert_eq!(mutate(b"abc", &[Edit::Insert(1, 9)], &f), b"abc");
        assert_eq!(mutate(b"abcdef", &[Edit::Delete(2, 3)], &f), b"abf");
        assert_eq!(mutate(b"abc", &[Edit::Delete(2, 30)], &f), b"ab");
        assert_eq!(
            mutate(b"a\nb\n", &[Edit::DuplicateLine(3)], &f),
            b"a\nb\nb\n"
        );
        assert_eq!(mutate(b"", &[Edit::Flip(0, 1), Edit::Truncate(0)], &f), b"");
    }
}
