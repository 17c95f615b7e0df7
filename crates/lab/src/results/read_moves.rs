//! Reading the moves of `learning.csv` (streamed, never held whole) and `trajectories.csv`,
//! each move checked against the rules that wrote it: its `state_name` names its `state`,
//! its `t` runs 0, 1, 2, …, its policy is the one `policies.csv` has in effect.

use std::path::Path;

use entrobot_sim::{Action, SensorState};

use super::moves::Move;
use super::reproduce::PolicyRow;
use super::table::{ReadError, ReadProblem, Table};

const ACTION_WORDS: &str = "F L R A or N";

/// The columns of a move of `learning.csv` (`explore` is `Some`) or `trajectories.csv`.
struct MoveColumns {
    t: usize,
    x: usize,
    y: usize,
    heading: usize,
    state: usize,
    state_name: usize,
    action: usize,
    reward: usize,
    policy: usize,
    explore: Option<usize>,
}

impl MoveColumns {
    fn of(t: &Table, learning: bool) -> Result<MoveColumns, ReadError> {
        let c = |n| t.col(n);
        Ok(MoveColumns {
            t: c("t")?,
            x: c("x")?,
            y: c("y")?,
            heading: c("heading")?,
            state: c("state")?,
            state_name: c("state_name")?,
            action: c("action")?,
            reward: c("reward")?,
            policy: c("policy")?,
            explore: if learning { Some(c("explore")?) } else { None },
        })
    }

    /// The move of one record, every cell checked (`state_name` must name `state`).
    fn parse(&self, t: &Table, line: u64, rec: &csv::StringRecord) -> Result<Move, ReadError> {
        let state: u8 = t.parse(line, rec, self.state, "state")?;
        if state >= 16 {
            return Err(t.err(
                line,
                ReadProblem::NotOneOf {
                    column: "state".into(),
                    value: state.to_string(),
                    expected: "a state (0-15)",
                },
            ));
        }
        let name = t.text(rec, self.state_name);
        let expected = SensorState::from_bits(state).name();
        if name != expected {
            return Err(t.err(
                line,
                ReadProblem::Inconsistent(format!(
                    "column `state_name`: `{name}` contradicts state {state} (`{expected}`)"
                )),
            ));
        }
        let a = t.text(rec, self.action);
        let action = Action::ALL
            .iter()
            .position(|x| x.letter() == a)
            .ok_or_else(|| {
                t.err(
                    line,
                    ReadProblem::NotOneOf {
                        column: "action".into(),
                        value: a.to_string(),
                        expected: ACTION_WORDS,
                    },
                )
            })?;
        let explore = match self.explore {
            None => false,
            Some(ce) => match t.text(rec, ce) {
                "0" => false,
                "1" => true,
                e => {
                    return Err(t.err(
                        line,
                        ReadProblem::NotOneOf {
                            column: "explore".into(),
                            value: e.to_string(),
                            expected: "0 or 1",
                        },
                    ));
                }
            },
        };
        Ok(Move {
            t: t.parse(line, rec, self.t, "t")?,
            x: t.f64(line, rec, self.x, "x")?,
            y: t.f64(line, rec, self.y, "y")?,
            heading: t.f64(line, rec, self.heading, "heading")?,
            state,
            action: action as u8,
            reward: t.f64(line, rec, self.reward, "reward")?,
            explore,
            policy: t.parse(line, rec, self.policy, "policy")?,
        })
    }
}

/// Streams `learning.csv` to `each`, record by record, checking each move as the writer
/// wrote it: `t` runs 0, 1, 2, …; the file ends where the last policy does (its length is
/// the sum of `T`); when `policies` are the learning history (`history`), each move's
/// policy is the one in effect at `t` (`first_move ≤ t < first_move + T`), else (the
/// checkpoints' policies) a policy number of `policies.csv`, never decreasing. Returns the
/// number of moves.
pub(super) fn stream_learning(
    path: &Path,
    policies: &[PolicyRow],
    history: bool,
    mut each: impl FnMut(&Move),
) -> Result<u64, ReadError> {
    let mut rows = Table::stream(path)?;
    let cols = MoveColumns::of(&rows.table, true)?;
    let total: u64 = policies.iter().fold(0u64, |a, p| a.saturating_add(p.moves));
    let mut n = 0u64;
    let mut current = 0usize;
    let mut previous = 0u32;
    let mut last_line = 1u64;
    while let Some((line, t, rec)) = rows.next()? {
        let m = cols.parse(t, line, rec)?;
        last_line = line;
        if m.t != n {
            return Err(t.err(
                line,
                ReadProblem::Inconsistent(format!(
                    "column `t`: {} where move {n} was expected (t runs 0, 1, 2, …)",
                    m.t
                )),
            ));
        }
        while current < policies.len()
            && n >= policies[current]
                .first_move
                .saturating_add(policies[current].moves)
        {
            current += 1;
        }
        let Some(p) = policies.get(current) else {
            return Err(t.err(
                line,
                ReadProblem::Inconsistent(format!(
                    "move {n} is past the learning trial's end: the T of policies.csv sum to {total} moves"
                )),
            ));
        };
        if !history {
            // The history's policies: numbered from 1, never decreasing.
            if m.policy == 0 || m.policy < previous {
                return Err(t.err(
                    line,
                    ReadProblem::Inconsistent(format!(
                        "column `policy`: {} after policy {previous} (the history's policies, from 1, never decrease)",
                        m.policy
                    )),
                ));
            }
            previous = m.policy;
        } else if m.policy != p.number {
            return Err(t.err(
                line,
                ReadProblem::Inconsistent(format!(
                    "column `policy`: {} where policies.csv has policy {} in effect at move {n}",
                    m.policy, p.number
                )),
            ));
        }
        each(&m);
        n += 1;
    }
    if n == 0 {
        return Err(ReadError::new(path, None, ReadProblem::NoRows("moves")));
    }
    if n != total {
        return Err(ReadError::new(
            path,
            Some(last_line + 1),
            ReadProblem::Inconsistent(format!(
                "ends after {n} moves where the T of policies.csv sum to {total}"
            )),
        ));
    }
    Ok(n)
}

/// The run of policy `p` ended (at `line`, or at the end of the file) after `n` moves where
/// every run has `moves`.
fn short_run(path: &Path, line: u64, p: u32, n: usize, moves: u64) -> ReadError {
    ReadError::new(
        path,
        Some(line),
        ReadProblem::Inconsistent(format!(
            "policy {p}'s run ends after {n} moves where the manifest's evaluation.moves is {moves}"
        )),
    )
}

/// `trajectories.csv`: the first evaluation run of each policy of `policies`, in policy
/// order, each once, its `t` running 0, 1, 2, … to `moves − 1` (`evaluation.moves`).
pub(super) fn read_trajectories(
    path: &Path,
    policies: &[PolicyRow],
    moves: u64,
) -> Result<Vec<(u32, Vec<Move>)>, ReadError> {
    let mut rows = Table::stream(path)?;
    let cols = MoveColumns::of(&rows.table, false)?;
    let mut out: Vec<(u32, Vec<Move>)> = Vec::new();
    let mut last_line = 1u64;
    while let Some((line, t, rec)) = rows.next()? {
        last_line = line;
        let m = cols.parse(t, line, rec)?;
        if !policies.iter().any(|p| p.number == m.policy) {
            return Err(t.err(line, ReadProblem::UnknownPolicy(m.policy)));
        }
        match out.last_mut() {
            Some((p, v)) if *p == m.policy => {
                if v.len() as u64 >= moves {
                    return Err(t.err(
                        line,
                        ReadProblem::Inconsistent(format!(
                            "policy {p}'s run has more than the manifest's evaluation.moves ({moves})"
                        )),
                    ));
                }
                if m.t != v.len() as u64 {
                    return Err(t.err(
                        line,
                        ReadProblem::Inconsistent(format!(
                            "column `t`: {} where move {} of policy {p}'s run was expected (t runs 0, 1, 2, …)",
                            m.t,
                            v.len()
                        )),
                    ));
                }
                v.push(m)
            }
            last => {
                if let Some((p, v)) = &last
                    && (v.len() as u64) < moves
                {
                    return Err(short_run(path, line, *p, v.len(), moves));
                }
                if let Some((p, _)) = last
                    && m.policy <= *p
                {
                    return Err(t.err(
                        line,
                        ReadProblem::Inconsistent(format!(
                            "column `policy`: {} after policy {p} (each policy's run once, in policy order)",
                            m.policy
                        )),
                    ));
                }
                if m.t != 0 {
                    return Err(t.err(
                        line,
                        ReadProblem::Inconsistent(format!(
                            "column `t`: {} where policy {}'s run starts at move 0",
                            m.t, m.policy
                        )),
                    ));
                }
                out.push((m.policy, vec![m]))
            }
        }
    }
    if let Some((p, v)) = out.last()
        && (v.len() as u64) < moves
    {
        return Err(short_run(path, last_line + 1, *p, v.len(), moves));
    }
    let found: Vec<u32> = out.iter().map(|(p, _)| *p).collect();
    let expected: Vec<u32> = policies.iter().map(|p| p.number).collect();
    if found != expected {
        return Err(ReadError::new(
            path,
            None,
            ReadProblem::PolicySets { found, expected },
        ));
    }
    Ok(out)
}
