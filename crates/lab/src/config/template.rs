//! The configuration as commented TOML (`entrobot config`): every key with its value and a
//! note, read back to the same value by [`super::Sources`].

use std::fmt::Write as _;

use entrobot_sim::DEFAULT_EPSILON;
use entrobot_sim::{Explorer, LearnerKind, LearnerParams};
use serde::Serialize;

use super::ExperimentConfig;

impl ExperimentConfig {
    /// The configuration as commented TOML that a [`super::Sources`] layer reads
    /// back to the same value.
    pub fn to_commented_toml(&self) -> String {
        let w = &self.world;
        let opt = |key: &str, v: Option<f64>, centre: f64| match v {
            Some(v) => format!("{key} = {}\n", fmt_f64(v)),
            None => format!(
                "# {key} = {}    # unset: centre of the arena; 0 to the arena side\n",
                fmt_f64(centre)
            ),
        };
        let stop = kebab(&w.forward_stop);
        let mut s = String::new();
        let _ = write!(
            s,
            "\
# entrobot configuration. Every value shown is the default, which reproduces the paper.
# Lengths in cm, angles in radians, rewards in points. Each note ends with the key's range
# (values outside it are refused): within them every reward, measure and output is finite.

# Master seed: decides every random stream (docs/model.md §8). Range: 0 to 2^63 − 1.
seed = {seed}

[world]
arena_width = {aw}         # white area along x; (0, 1e6]
arena_height = {ah}        # white area along y; (0, 1e6]
robot_width = {rw}          # side of the square robot; (0, smaller arena side)
max_forward = {mf}         # longest forward move before noise; (0, 1e6]
edge_margin = {em}          # a forward move stops this far past the edge; [0, 1e6]
forward_noise_max = {fn_}    # overshoot drawn from U[0, forward_noise_max); [0, 1e6]
turn_noise_max = {tn}      # turn error drawn from U[-turn_noise_max, turn_noise_max); [0, π/2]
# Choices (SPEC): where the paper is ambiguous, the default is its reading.
sensor_inset = {si}          # sensors this far inside each corner (paper: at the corners); [0, robot_width/2)
forward_stop = \"{stop}\"      # \"first\": a move ends when the first front sensor is past the edge; \"both\"
{sx}{sy}start_heading = {sh}         # start heading, counter-clockwise from +x; any finite number

[learning]
moves = {lm}                # moves in the learning trial, counted from 0; [1, 2^53]
episode_length = {el}         # move t explores when t mod episode_length == 0; [1, 2^53]

{learner}
[evaluation]
runs = {er}                # frozen runs per policy (1 = the paper's protocol); [1, 2^53], runs × moves at most 2^53
moves = {ev}               # moves per run; [1, 2^53]
policies = \"{ep}\"       # evaluate every policy of the \"history\", or the one in effect at \"checkpoints\" (every 10 moves, and the final one)
",
            seed = self.seed,
            aw = fmt_f64(w.arena_width),
            ah = fmt_f64(w.arena_height),
            rw = fmt_f64(w.robot_width),
            mf = fmt_f64(w.max_forward),
            em = fmt_f64(w.edge_margin),
            fn_ = fmt_f64(w.forward_noise_max),
            tn = fmt_f64(w.turn_noise_max),
            si = fmt_f64(w.sensor_inset),
            sx = opt("start_x", w.start_x, w.start_pose().x),
            sy = opt("start_y", w.start_y, w.start_pose().y),
            sh = fmt_f64(w.start_heading),
            lm = self.learning.moves,
            el = self.learning.episode_length,
            learner = learner_section(&self.learner),
            er = self.evaluation.runs,
            ev = self.evaluation.moves,
            ep = kebab(&self.evaluation.policies),
        );
        s
    }
}

/// The `[learner]` section for `params`' kind as commented TOML: every key of that kind,
/// with its value (or, where unset, its default in a comment).
pub fn learner_section(params: &LearnerParams) -> String {
    let kind = params.kind;
    let what = match kind {
        LearnerKind::Paper => {
            "the paper's on-policy Monte Carlo control with one-step values (docs/model.md §5)"
        }
        LearnerKind::MonteCarlo => {
            "on-policy Monte Carlo control with returns to the episode's end"
        }
        LearnerKind::QLearning => "tabular Q-learning",
        LearnerKind::Sarsa => "tabular SARSA",
        LearnerKind::ExpectedSarsa => "tabular expected SARSA",
    };
    let mut s = format!("[learner]\nkind = \"{}\"          # {what}\n", kind.name());
    let e = params.explorer(1);
    for &key in LearnerParams::keys(kind) {
        let (value, note): (Option<String>, &str) = match key {
            "update" => (
                Some(format!("\"{}\"", kebab(&params.update_rule()))),
                "re-evaluate the policy after \"every-move\" or only \"on-reward\" (Choice)",
            ),
            "estimate" => (
                Some(format!(
                    "\"{}\"",
                    kebab(&params.estimate.unwrap_or_default())
                )),
                "value of a state-action pair: \"mean\" or \"max\" of its rewards",
            ),
            "returns" => (
                Some(format!(
                    "\"{}\"",
                    kebab(&params.returns.unwrap_or_default())
                )),
                "\"immediate\" reward or discounted sum to the \"episode\" end",
            ),
            "visits" => (
                Some(format!("\"{}\"", kebab(&params.visits.unwrap_or_default()))),
                "update \"every\" visit or only the \"first\" of a pair per episode",
            ),
            "alpha" => (
                params.alpha_or_default().map(fmt_f64),
                if kind == LearnerKind::MonteCarlo {
                    "step size in (0, 1]; unset: sample means"
                } else {
                    "step size in (0, 1]"
                },
            ),
            "gamma" => (
                Some(fmt_f64(params.gamma_or_default())),
                "discount in [0, 1]",
            ),
            "exploration" => (
                Some(format!(
                    "\"{}\"",
                    kebab(&params.exploration.unwrap_or_default())
                )),
                "\"paper\": explore when t mod episode_length == 0; or \"epsilon-greedy\"",
            ),
            "epsilon" => (
                Some(fmt_f64(match e {
                    Explorer::EpsilonGreedy { epsilon, .. } => epsilon,
                    Explorer::Paper { .. } => params.epsilon.unwrap_or(DEFAULT_EPSILON),
                })),
                "ε of epsilon-greedy, in [0, 1] (greedy taken with probability 1 − ε + ε/5)",
            ),
            "epsilon_decay" => (
                Some(fmt_f64(params.epsilon_decay.unwrap_or(1.0))),
                "ε is multiplied by this after every move, in (0, 1]",
            ),
            "initial_value" => (
                Some(fmt_f64(params.initial_value.unwrap_or(0.0))),
                "value of an untried action (larger is optimistic), in [-1e12, 1e12]",
            ),
            _ => (None, ""),
        };
        match value {
            Some(v) => s.push_str(&format!("{key} = {v}    # {note}\n")),
            None => s.push_str(&format!("# {key} = 0.1    # {note}\n")),
        }
    }
    s
}

/// The name a unit-variant enum takes in the configuration (its serde name, e.g.
/// `"every-move"`).
fn kebab<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// A float as TOML: always with a decimal point, shortest round-trip digits.
fn fmt_f64(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'i', 'n']) {
        s
    } else {
        format!("{s}.0")
    }
}
