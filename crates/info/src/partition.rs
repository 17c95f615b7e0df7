//! Set partitions of `n` variables (Inform's `inform_first_partitioning` /
//! `inform_next_partitioning`), as *part labels*: `parts[i]` is the part of variable `i`.
//!
//! The labels are restricted growth strings (`parts[0] = 0`, each label at most one more than
//! every label before it), so each partitioning has exactly one labelling. They come in
//! lexicographic order, from the coarsest (`[0, 0, …, 0]`, one part) to the finest
//! (`[0, 1, …, n − 1]`); there are Bell(n) of them.

use crate::error::{InfoError, Result};

/// Iterator over the partitionings of `n` variables (see the [module](self) docs).
///
/// ```
/// use entrobot_info::partitions;
/// let all: Vec<Vec<usize>> = partitions(3).collect();
/// assert_eq!(all, [[0, 0, 0], [0, 0, 1], [0, 1, 0], [0, 1, 1], [0, 1, 2]]);
/// assert_eq!(partitions(5).count(), 52); // Bell(5)
/// ```
#[derive(Debug, Clone)]
pub struct Partitions {
    next: Option<Vec<usize>>,
}

/// All partitionings of `n` variables as part labels, coarsest first (none if `n == 0`).
pub fn partitions(n: usize) -> Partitions {
    Partitions {
        next: (n > 0).then(|| vec![0; n]),
    }
}

impl Iterator for Partitions {
    type Item = Vec<usize>;

    fn next(&mut self) -> Option<Vec<usize>> {
        let current = self.next.take()?;
        self.next = successor(&current);
        Some(current)
    }
}

/// The next restricted growth string: the rightmost label that may grow does, the labels after
/// it restart at 0.
fn successor(parts: &[usize]) -> Option<Vec<usize>> {
    let mut prefix_max = Vec::with_capacity(parts.len());
    let mut m = 0;
    for &p in parts {
        prefix_max.push(m);
        m = m.max(p);
    }
    let i = (1..parts.len())
        .rev()
        .find(|&i| parts[i] <= prefix_max[i])?;
    let mut next = parts.to_vec();
    next[i] += 1;
    next[i + 1..].fill(0);
    Some(next)
}

/// The number of parts of a valid labelling (its largest label plus one; 0 for no variable).
pub fn part_count(parts: &[usize]) -> usize {
    parts.iter().max().map_or(0, |m| m + 1)
}

/// The number of parts of `parts`, after checking it labels `n` variables with labels
/// `0..k`, each used.
///
/// # Errors
/// [`InfoError::MismatchedLengths`] if `parts.len() != n`; [`InfoError::InvalidPartition`] if
/// a label in `0..k` is unused.
pub(crate) fn check_parts(parts: &[usize], n: usize) -> Result<usize> {
    if parts.len() != n {
        return Err(InfoError::MismatchedLengths {
            left: n,
            right: parts.len(),
        });
    }
    let k = part_count(parts);
    let mut used = vec![false; k];
    for &p in parts {
        used[p] = true;
    }
    if used.iter().any(|u| !u) {
        return Err(InfoError::InvalidPartition {
            parts: parts.to_vec(),
            reason: "the labels must be 0..parts, each used at least once",
        });
    }
    Ok(k)
}

/// The variables of each part, in increasing order.
pub(crate) fn members(parts: &[usize], k: usize) -> Vec<Vec<usize>> {
    let mut m = vec![Vec::new(); k];
    for (i, &p) in parts.iter().enumerate() {
        m[p].push(i);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_labelling_is_valid_and_distinct() {
        for n in 1..=6 {
            let all: Vec<Vec<usize>> = partitions(n).collect();
            for p in &all {
                assert!(check_parts(p, n).is_ok(), "{p:?}");
            }
            let mut sorted = all.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted, all, "lexicographic and distinct");
            assert_eq!(all.last().unwrap(), &(0..n).collect::<Vec<_>>());
        }
        assert_eq!(partitions(0).count(), 0);
    }

    #[test]
    fn invalid_labellings_are_refused() {
        assert!(check_parts(&[1, 1], 2).is_err());
        assert!(check_parts(&[0, 2], 2).is_err());
        assert!(check_parts(&[0], 2).is_err());
        assert_eq!(check_parts(&[0, 1, 0], 3), Ok(2));
    }
}
