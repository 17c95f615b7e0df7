//! Policies: for each state, one action or RAND (a uniform draw over all actions).

use std::fmt::{self, Write};

use crate::robot::{Action, SensorState};

/// A deterministic-or-random policy over `n_states` states: `Some(action index)` or `None`
/// for RAND.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Policy {
    actions: Vec<Option<u8>>,
}

/// A policy specification that could not be read; the message says which part and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ParsePolicyError(String);

impl Policy {
    /// The all-RAND policy over `n_states` states (the paper's initial policy).
    pub fn random(n_states: usize) -> Policy {
        Policy {
            actions: vec![None; n_states],
        }
    }

    /// The number of states.
    pub fn n_states(&self) -> usize {
        self.actions.len()
    }

    /// The action index for `state`, or `None` for RAND.
    #[inline(always)]
    pub fn get(&self, state: usize) -> Option<usize> {
        self.actions[state].map(usize::from)
    }

    /// Sets the action for `state` (`None` for RAND).
    pub fn set(&mut self, state: usize, action: Option<usize>) {
        self.actions[state] = action.map(|a| u8::try_from(a).expect("action index fits u8"));
    }

    /// Whether every state is RAND.
    pub fn is_random(&self) -> bool {
        self.actions.iter().all(Option::is_none)
    }

    /// The robot action for `state`, or `None` for RAND.
    pub fn robot_action(&self, state: SensorState) -> Option<Action> {
        self.get(state.index()).and_then(Action::from_index)
    }

    /// The action's letter (`F`, `L`, `R`, `A`, `N`) or `RAND`, for a robot policy.
    pub fn robot_label(&self, state: SensorState) -> &'static str {
        self.robot_action(state).map_or("RAND", Action::letter)
    }

    /// Reads a robot policy from `STATE=ACTION` pairs separated by commas (STATE a bitmask
    /// number `0`–`15` or a state name such as `FR+RR`, ACTION one of `F L R A N`, or `RAND`);
    /// unlisted states are RAND, and `rand` alone is the all-RAND policy.
    ///
    /// Example: `0=F,1=R,2=L,3=A,FR+RR=L`.
    pub fn parse_robot(spec: &str) -> Result<Policy, ParsePolicyError> {
        let mut policy = Policy::random(SensorState::COUNT);
        let spec = spec.trim();
        if spec.eq_ignore_ascii_case("rand") {
            return Ok(policy);
        }
        if spec.is_empty() {
            return Err(ParsePolicyError(
                "empty policy: give STATE=ACTION pairs such as 0=F,1=R or `rand`".into(),
            ));
        }
        let mut seen = [false; SensorState::COUNT];
        for part in spec.split(',') {
            let Some((s, a)) = part.split_once('=') else {
                return Err(ParsePolicyError(format!(
                    "`{}` is not STATE=ACTION (for example 0=F or FR+RR=L)",
                    part.trim()
                )));
            };
            let state = SensorState::parse(s).ok_or_else(|| {
                ParsePolicyError(format!(
                    "unknown state `{}`: use 0-15 or a name such as none, FL, FR+RR",
                    s.trim()
                ))
            })?;
            if std::mem::replace(&mut seen[state.index()], true) {
                return Err(ParsePolicyError(format!(
                    "state {} is given twice",
                    state.name()
                )));
            }
            let action = if a.trim().eq_ignore_ascii_case("rand") {
                None
            } else {
                Some(Action::from_letter(a).ok_or_else(|| {
                    ParsePolicyError(format!(
                        "unknown action `{}` for state {}: use F, L, R, A, N or RAND",
                        a.trim(),
                        state.name()
                    ))
                })?)
            };
            policy.set(state.index(), action.map(Action::index));
        }
        Ok(policy)
    }

    /// The robot policy as a specification [`Policy::parse_robot`] reads back: the
    /// non-RAND states in bitmask order (`rand` for the all-RAND policy).
    pub fn robot_spec(&self) -> String {
        if self.is_random() {
            return "rand".into();
        }
        // One string written in place (a study writes every trial's final policy).
        let mut out = String::with_capacity(4 * SensorState::COUNT);
        for (s, a) in SensorState::all().filter_map(|s| self.robot_action(s).map(|a| (s, a))) {
            if !out.is_empty() {
                out.push(',');
            }
            write!(out, "{}={}", s.bits(), a).expect("writing to a String");
        }
        out
    }
}

impl fmt::Display for Policy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.robot_spec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_print() {
        let p = Policy::parse_robot("0=F,1=R,2=L,3=A,FR+RR=L").unwrap();
        assert_eq!(p.robot_spec(), "0=F,1=R,2=L,3=A,10=L");
        assert_eq!(Policy::parse_robot(&p.robot_spec()).unwrap(), p);
        assert_eq!(p.robot_label(SensorState::from_bits(4)), "RAND");
        assert!(Policy::parse_robot("rand").unwrap().is_random());
        assert!(Policy::parse_robot("0=Q").is_err());
        assert!(Policy::parse_robot("0F").is_err());
        assert!(Policy::parse_robot("16=F").is_err());
        assert!(Policy::parse_robot("0=F,none=L").is_err());
        assert!(Policy::parse_robot("").is_err());
    }
}
