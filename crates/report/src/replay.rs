//! `replay.html`: one self-contained page that animates a recorded trajectory (the learning
//! trial from `learning.csv`, or the first evaluation run of a policy from
//! `trajectories.csv`) on a canvas, to scale: the robot drawn from the simulator's
//! [`entrobot_sim::Body`], a map of the centre's visits so far and a trail of the last
//! [`TRAIL`] moves fading with age (readable at 100 000 moves), a legend, the result of the
//! last move, the policy table in its own scroll box that keeps the current policy in view,
//! play/pause (from the start again at the end), stepping, speed, a scrub bar and keyboard
//! shortcuts.
//!
//! The trajectory is embedded compactly: per move, the pose quantised (x, y to 0.01 cm,
//! heading to 0.001 rad), delta-encoded, the state, action and explore flag in one byte, the
//! cumulative reward quantised to 0.001 points and delta-encoded, and the policy number
//! delta-encoded — all as zigzag LEB128 varints, base64. A trajectory of 100 000 moves takes
//! about 1–2 MB.

use entrobot_sim::{Body, SensorState};
use serde_json::json;

use crate::data::{Move, Results};
use crate::error::ReportError;
use crate::html::esc;

/// Which recorded trajectory to replay.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReplaySource {
    /// The learning trial (`learning.csv`), with the policy in effect at each move.
    Learning,
    /// The first evaluation run of policy `K` (`trajectories.csv`).
    Policy(u32),
}

const TEMPLATE: &str = include_str!("replay_template.html");

/// Moves of the recent trail drawn strong over the map of visits.
pub const TRAIL: usize = 40;

/// Quantisation of the embedded data: units per cm, per radian, per point.
pub const XY_SCALE: f64 = 100.0;
/// Units per radian of the embedded heading.
pub const HEADING_SCALE: f64 = 1000.0;
/// Units per point of the embedded cumulative reward.
pub const REWARD_SCALE: f64 = 1000.0;

fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

fn varint(out: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        out.push((v as u8 & 0x7f) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

/// Standard base64 (RFC 4648, with padding).
pub fn base64(bytes: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let b = [c[0], *c.get(1).unwrap_or(&0), *c.get(2).unwrap_or(&0)];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        s.push(T[(n >> 18) as usize & 63] as char);
        s.push(T[(n >> 12) as usize & 63] as char);
        s.push(if c.len() > 1 {
            T[(n >> 6) as usize & 63] as char
        } else {
            '='
        });
        s.push(if c.len() > 2 {
            T[n as usize & 63] as char
        } else {
            '='
        });
    }
    s
}

/// Encodes moves as described in the module documentation.
pub fn encode_moves(moves: &[Move]) -> Vec<u8> {
    let mut e = Encoder::with_capacity(moves.len());
    moves.iter().for_each(|m| e.push(m));
    e.out
}

/// The encoder of [`encode_moves`], one move at a time (a learning trial of millions of moves
/// is encoded as it is streamed from `learning.csv`, never held as moves).
struct Encoder {
    out: Vec<u8>,
    prev: (i64, i64, i64, i64, i64),
    cum: f64,
    n: usize,
    first_t: Option<u64>,
}

impl Encoder {
    fn with_capacity(moves: usize) -> Encoder {
        Encoder {
            out: Vec::with_capacity(moves.saturating_mul(9)),
            prev: (0, 0, 0, 0, 0),
            cum: 0.0,
            n: 0,
            first_t: None,
        }
    }

    fn push(&mut self, m: &Move) {
        let (px, py, ph, pc, pp) = self.prev;
        self.cum += m.reward;
        let x = (m.x * XY_SCALE).round() as i64;
        let y = (m.y * XY_SCALE).round() as i64;
        let h = (m.heading * HEADING_SCALE).round() as i64;
        let c = (self.cum * REWARD_SCALE).round() as i64;
        let p = m.policy as i64;
        let out = &mut self.out;
        varint(out, zigzag(x - px));
        varint(out, zigzag(y - py));
        varint(out, zigzag(h - ph));
        varint(
            out,
            (m.state as u64) | (m.action as u64) << 4 | (m.explore as u64) << 7,
        );
        varint(out, zigzag(c - pc));
        varint(out, zigzag(p - pp));
        self.prev = (x, y, h, c, p);
        self.n += 1;
        self.first_t.get_or_insert(m.t);
    }
}

/// The replay page of `source`.
pub fn replay_html(r: &Results, source: ReplaySource) -> Result<String, ReportError> {
    let m = &r.manifest;
    let mut enc = Encoder::with_capacity(0);
    let (title, kind) = match source {
        ReplaySource::Learning => {
            enc = Encoder::with_capacity(r.learning.moves.min(1 << 24) as usize);
            r.learning_moves(|m| enc.push(m))?;
            (
                format!(
                    "Learning trial (seed {}, {} moves, {} policies)",
                    m.seed,
                    r.learning.moves,
                    r.policies.len()
                ),
                "learning",
            )
        }
        ReplaySource::Policy(k) => {
            let t = r.trajectory(k).ok_or_else(|| ReportError::NoSuchPolicy {
                policy: k,
                file: r.dir.join("trajectories.csv"),
                known: r.trajectories.iter().map(|(p, _)| *p).collect(),
            })?;
            t.iter().for_each(|m| enc.push(m));
            (
                format!(
                    "Policy {k}: first frozen evaluation run (seed {}, {} moves)",
                    m.seed,
                    t.len()
                ),
                "policy",
            )
        }
    };
    let counts = r.learning_state_counts();
    let mut seen: [bool; 16] = std::array::from_fn(|s| counts[s] > 0);
    if let ReplaySource::Policy(k) = source {
        for s in r.trajectory(k).unwrap_or_default() {
            seen[s.state as usize] = true;
        }
    }
    let table_states: Vec<usize> = (0..16).filter(|&s| seen[s]).collect();
    let body = Body::of(&m.config.world);
    let meta = json!({
        "title": title,
        "kind": kind,
        "n": enc.n,
        "first_t": enc.first_t.unwrap_or(0),
        "arena": [m.config.world.arena_width, m.config.world.arena_height],
        "body": {
            "side": body.side,
            "corners": body.corners(),
            "sensors": body.sensors(),
            "front": body.front(),
        },
        "trail": TRAIL,
        "states": SensorState::all().map(|s| s.name()).collect::<Vec<_>>(),
        "actions": entrobot_sim::Action::ALL.map(|a| a.letter()),
        "table_states": table_states,
        "policies": r.policies.iter().map(|p| json!({
            "number": p.number, "first_move": p.first_move, "T": p.moves, "actions": p.actions,
        })).collect::<Vec<_>>(),
        "scale": {"xy": XY_SCALE, "heading": HEADING_SCALE, "reward": REWARD_SCALE},
    });
    let meta = serde_json::to_string(&meta)
        .expect("meta serialises")
        .replace("</", "<\\/");
    let data = base64(&enc.out);
    drop(enc);
    Ok(TEMPLATE
        .replacen("{{TITLE}}", &esc(&title), 2)
        .replacen("{{TRAIL}}", &TRAIL.to_string(), 1)
        .replacen("{{META}}", &meta, 1)
        .replacen("{{DATA}}", &data, 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc4648_vectors() {
        for (i, o) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(i.as_bytes()), o);
        }
    }

    #[test]
    fn varints_and_zigzag() {
        let mut v = Vec::new();
        varint(&mut v, zigzag(-1));
        varint(&mut v, zigzag(300));
        assert_eq!(v, vec![1, 0xd8, 0x04]);
    }
}
