//! Random streams: one generator per purpose, seeded from `(master seed, purpose, indices)`.
//!
//! The mixing function is SplitMix64's finaliser applied to the running hash of the master
//! seed, a purpose tag and each index in turn. It is fixed: changing it changes every result
//! and breaks the `value_stability` tests.

use rand_xoshiro::Xoshiro256PlusPlus;
use rand_xoshiro::rand_core::SeedableRng;

/// The generator of every random stream: Xoshiro256++ (portable, stable across versions).
pub type Stream = Xoshiro256PlusPlus;

/// What a stream is for. A learning trial and an evaluation run each have a `World` stream
/// (motion noise) and an `Agent` stream (explore and RAND draws).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StreamKind {
    /// Motion noise of the world.
    World,
    /// The agent's own draws: exploration and RAND actions.
    Agent,
}

/// Which run a stream belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StreamPath {
    /// The learning trial with this index (`reproduce` and `learn` use trial 0).
    Learning {
        /// Trial index.
        trial: u64,
    },
    /// Evaluation run `run` of policy `policy` (its number in the history, from 1; 0 for a
    /// policy given by the user) of trial `trial`.
    Evaluation {
        /// Trial index.
        trial: u64,
        /// Policy number.
        policy: u64,
        /// Run index, from 0.
        run: u64,
    },
    /// Evaluation run `run` of the policy in effect at checkpoint `checkpoint` (its index,
    /// from 1; the final policy is the last) of trial `trial`, when evaluation happens at
    /// learning-time checkpoints rather than at every policy change.
    Checkpoint {
        /// Trial index.
        trial: u64,
        /// Checkpoint index.
        checkpoint: u64,
        /// Run index, from 0.
        run: u64,
    },
}

/// SplitMix64's increment: its state advances by this between outputs.
pub(crate) const SPLITMIX_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output for the state before `z` (the state advanced, then mixed).
#[inline]
pub(crate) const fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(SPLITMIX_GAMMA);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The 64-bit seed of the stream `kind` of `path` under `master` seed.
///
/// ```
/// use entrobot_sim::{StreamKind, StreamPath, stream_seed};
///
/// let path = StreamPath::Learning { trial: 0 };
/// let world = stream_seed(7, StreamKind::World, path);
/// assert_eq!(world, stream_seed(7, StreamKind::World, path)); // a pure function
/// assert_ne!(world, stream_seed(7, StreamKind::Agent, path)); // one stream per purpose
/// ```
pub fn stream_seed(master: u64, kind: StreamKind, path: StreamPath) -> u64 {
    let (h, last) = seed_prefix(master, kind, path);
    splitmix64(h ^ last)
}

/// The running hash of [`stream_seed`] before its last index, and that index.
#[inline]
fn seed_prefix(master: u64, kind: StreamKind, path: StreamPath) -> (u64, u64) {
    let kind_tag = match kind {
        StreamKind::World => 0x0057_4F52_4C44, // "WORLD"
        StreamKind::Agent => 0x0041_4745_4E54, // "AGENT"
    };
    let (path_tag, indices): (u64, [u64; 3]) = match path {
        StreamPath::Learning { trial } => (1, [trial, 0, 0]),
        StreamPath::Evaluation { trial, policy, run } => (2, [trial, policy, run]),
        StreamPath::Checkpoint {
            trial,
            checkpoint,
            run,
        } => (3, [trial, checkpoint, run]),
    };
    let mut h = splitmix64(master);
    for x in [kind_tag, path_tag, indices[0], indices[1]] {
        h = splitmix64(h ^ x);
    }
    (h, indices[2])
}

/// The seeds of both streams of every run of one evaluated policy: [`stream_seed`] of the
/// path with each run index, the hash of everything before the run index computed once (an
/// evaluation seeds two streams for each of its many runs).
///
/// ```
/// use entrobot_sim::seeding::RunSeeds;
/// use entrobot_sim::{StreamKind, StreamPath, stream_seed};
///
/// let path = |run| StreamPath::Evaluation { trial: 3, policy: 2, run };
/// let seeds = RunSeeds::new(7, path(0));
/// assert_eq!(seeds.world(5), stream_seed(7, StreamKind::World, path(5)));
/// assert_eq!(seeds.agent(5), stream_seed(7, StreamKind::Agent, path(5)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunSeeds {
    world: u64,
    agent: u64,
}

impl RunSeeds {
    /// The seeds of the runs of `path` (an evaluation or checkpoint path; its run index is
    /// ignored) under `master` seed.
    pub fn new(master: u64, path: StreamPath) -> RunSeeds {
        RunSeeds {
            world: seed_prefix(master, StreamKind::World, path).0,
            agent: seed_prefix(master, StreamKind::Agent, path).0,
        }
    }

    /// The world stream's seed of run `run`.
    #[inline]
    pub fn world(&self, run: u64) -> u64 {
        splitmix64(self.world ^ run)
    }

    /// The agent stream's seed of run `run`.
    #[inline]
    pub fn agent(&self, run: u64) -> u64 {
        splitmix64(self.agent ^ run)
    }
}

/// A fresh generator for the stream `kind` of `path` under `master` seed.
pub fn stream(master: u64, kind: StreamKind, path: StreamPath) -> Stream {
    Stream::seed_from_u64(stream_seed(master, kind, path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_seeds_are_the_stream_seeds_of_each_run() {
        for master in [0, 1, u64::MAX] {
            for trial in [0, 5, 1 << 40] {
                for number in [0, 1, 12] {
                    let paths = [
                        |trial, policy, run| StreamPath::Evaluation { trial, policy, run },
                        |trial, checkpoint, run| StreamPath::Checkpoint {
                            trial,
                            checkpoint,
                            run,
                        },
                    ];
                    for path in paths {
                        let seeds = RunSeeds::new(master, path(trial, number, 99));
                        for run in [0, 1, 2, 19, 1000, u64::MAX] {
                            let p = path(trial, number, run);
                            assert_eq!(seeds.world(run), stream_seed(master, StreamKind::World, p));
                            assert_eq!(seeds.agent(run), stream_seed(master, StreamKind::Agent, p));
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn streams_are_distinct() {
        let mut seen = std::collections::HashSet::new();
        for master in 0..3 {
            for kind in [StreamKind::World, StreamKind::Agent] {
                for trial in 0..5 {
                    assert!(seen.insert(stream_seed(master, kind, StreamPath::Learning { trial })));
                    for policy in 0..4 {
                        for run in 0..4 {
                            let p = StreamPath::Evaluation { trial, policy, run };
                            assert!(seen.insert(stream_seed(master, kind, p)));
                            let c = StreamPath::Checkpoint {
                                trial,
                                checkpoint: policy,
                                run,
                            };
                            assert!(seen.insert(stream_seed(master, kind, c)));
                        }
                    }
                }
            }
        }
    }
}
