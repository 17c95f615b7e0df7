//! Exploration schedules: the paper's (explore every `episode_length`-th move) and ε-greedy.

use rand::RngExt;

use crate::seeding::Stream;

/// An exploration schedule: how a learner picks its action from its greedy policy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Explorer {
    /// Explore (uniform over all actions) when `t mod episode_length == 0`, else exploit.
    /// Build it with [`Explorer::paper`].
    Paper {
        /// Moves per episode.
        episode_length: u64,
        /// The next explore move after the last `t` asked about, so that moves asked about in
        /// order need no division.
        next_explore: u64,
    },
    /// With probability `ε_t = epsilon · decay^t` explore, else exploit.
    EpsilonGreedy {
        /// The current ε.
        epsilon: f64,
        /// Its factor per move.
        decay: f64,
    },
}

impl Explorer {
    /// The paper's schedule with episodes of `episode_length` moves (at least 1).
    pub fn paper(episode_length: u64) -> Explorer {
        Explorer::Paper {
            episode_length,
            next_explore: 0,
        }
    }

    /// The probability that move `t` is an explore move (a uniform draw over all actions),
    /// as [`Explorer::choose`] would decide it if asked next: 0 or 1 on the paper's schedule,
    /// the current ε for ε-greedy. Changes nothing.
    #[inline]
    pub fn explore_probability(&self, t: u64) -> f64 {
        match *self {
            Explorer::Paper {
                episode_length,
                next_explore,
            } => paper_schedule(t, episode_length, next_explore).0 as u8 as f64,
            Explorer::EpsilonGreedy { epsilon, .. } => epsilon,
        }
    }

    /// The action for move `t` given the greedy action (`None` = RAND) and whether it was an
    /// explore move. Exploiting a RAND state draws uniformly too (not counted as exploring).
    /// Draws from `agent` only: the paper's schedule one draw per explore or RAND move;
    /// ε-greedy one draw for the coin and one for a uniform action when needed.
    #[inline]
    pub fn choose(
        &mut self,
        t: u64,
        greedy: Option<usize>,
        n_actions: usize,
        agent: &mut Stream,
    ) -> (usize, bool) {
        let explore = match self {
            Explorer::Paper {
                episode_length,
                next_explore,
            } => {
                let explores;
                (explores, *next_explore) = paper_schedule(t, *episode_length, *next_explore);
                explores
            }
            Explorer::EpsilonGreedy { epsilon, decay } => {
                let e = *epsilon;
                *epsilon *= *decay;
                e > 0.0 && agent.random::<f64>() < e
            }
        };
        match (explore, greedy) {
            (false, Some(a)) => (a, false),
            _ => (agent.random_range(0..n_actions), explore),
        }
    }
}

/// Move `t` on the paper's schedule (`t mod episode_length == 0` explores), given
/// `next_explore`, the schedule's next explore move after the last move it was asked about:
/// whether `t` explores, and the next explore move after `t`. Moves asked about in order need
/// no division; one asked out of order is decided, and the schedule resynchronised, the slow
/// way.
#[inline(always)]
fn paper_schedule(t: u64, episode_length: u64, next_explore: u64) -> (bool, u64) {
    if t == next_explore {
        (true, t + episode_length)
    } else if t < next_explore && next_explore - t < episode_length {
        (false, next_explore)
    } else {
        (
            t.is_multiple_of(episode_length),
            t - t % episode_length + episode_length,
        )
    }
}
