//! The robot's actions and its 16 sensor states.

use std::fmt;

/// One of the robot's five actions, in the paper's order (which is also the tie order of the
/// learner and the action index of [`crate::Environment`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum Action {
    /// Forward: translate along the heading (blocked while a front sensor is dark).
    F = 0,
    /// Left: rotate by +π/2 (counter-clockwise) plus noise.
    L = 1,
    /// Right: rotate by −π/2 plus noise.
    R = 2,
    /// About face: rotate by π plus noise.
    A = 3,
    /// No move.
    N = 4,
}

impl Action {
    /// All actions in index order F, L, R, A, N.
    pub const ALL: [Action; 5] = [Action::F, Action::L, Action::R, Action::A, Action::N];
    /// The number of actions.
    pub const COUNT: usize = 5;

    /// The action with index `i` (`0..5`), or `None`.
    #[inline]
    pub fn from_index(i: usize) -> Option<Action> {
        Self::ALL.get(i).copied()
    }

    /// The action's index `0..5`.
    #[inline]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The action's one-letter name: `F`, `L`, `R`, `A` or `N`.
    pub fn letter(self) -> &'static str {
        ["F", "L", "R", "A", "N"][self.index()]
    }

    /// Parses a one-letter name (case-insensitive).
    pub fn from_letter(s: &str) -> Option<Action> {
        match s.trim().to_ascii_uppercase().as_str() {
            "F" => Some(Action::F),
            "L" => Some(Action::L),
            "R" => Some(Action::R),
            "A" => Some(Action::A),
            "N" => Some(Action::N),
            _ => None,
        }
    }
}

impl fmt::Display for Action {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.letter())
    }
}

/// The robot's sensor state: a 4-bit mask of the sensors that read dark,
/// FL = 1, FR = 2, RL = 4, RR = 8 (front-left, front-right, rear-left, rear-right).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct SensorState(u8);

const SENSOR_NAMES: [&str; 4] = ["FL", "FR", "RL", "RR"];

impl SensorState {
    /// The number of possible states.
    pub const COUNT: usize = 16;
    /// Front-left sensor bit.
    pub const FL: u8 = 1;
    /// Front-right sensor bit.
    pub const FR: u8 = 2;
    /// Rear-left sensor bit.
    pub const RL: u8 = 4;
    /// Rear-right sensor bit.
    pub const RR: u8 = 8;

    /// The state with bitmask `bits` (only the low four bits are kept).
    #[inline]
    pub const fn from_bits(bits: u8) -> SensorState {
        SensorState(bits & 15)
    }

    /// The bitmask `0..16`.
    #[inline]
    pub const fn bits(self) -> u8 {
        self.0
    }

    /// The state as an index `0..16`.
    #[inline]
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// Whether a front sensor (FL or FR) reads dark: the paper's "front active" states.
    #[inline]
    pub const fn front_active(self) -> bool {
        self.0 & 3 != 0
    }

    /// The state's name: `none`, or the dark sensors joined by `+` in the order FL, FR, RL, RR
    /// (for example `FR+RR`).
    pub fn name(self) -> String {
        if self.0 == 0 {
            return "none".to_string();
        }
        SENSOR_NAMES
            .iter()
            .enumerate()
            .filter(|(i, _)| self.0 & (1 << i) != 0)
            .map(|(_, n)| *n)
            .collect::<Vec<_>>()
            .join("+")
    }

    /// Parses a state given as a bitmask number (`0`–`15`) or a name (`none`, `FL+FR`, …;
    /// case-insensitive, sensors in any order).
    pub fn parse(s: &str) -> Option<SensorState> {
        let s = s.trim();
        if let Ok(n) = s.parse::<u8>() {
            return (n < 16).then_some(SensorState(n));
        }
        if s.eq_ignore_ascii_case("none") {
            return Some(SensorState(0));
        }
        let mut bits = 0u8;
        for part in s.split('+') {
            let i = SENSOR_NAMES
                .iter()
                .position(|n| n.eq_ignore_ascii_case(part.trim()))?;
            if bits & (1 << i) != 0 {
                return None;
            }
            bits |= 1 << i;
        }
        Some(SensorState(bits))
    }

    /// All 16 states in bitmask order.
    pub fn all() -> impl Iterator<Item = SensorState> {
        (0..16u8).map(SensorState)
    }
}

impl fmt::Display for SensorState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for s in SensorState::all() {
            assert_eq!(SensorState::parse(&s.name()), Some(s));
            assert_eq!(SensorState::parse(&s.bits().to_string()), Some(s));
        }
        assert_eq!(SensorState::from_bits(0).name(), "none");
        assert_eq!(SensorState::from_bits(3).name(), "FL+FR");
        assert_eq!(SensorState::from_bits(10).name(), "FR+RR");
        assert_eq!(SensorState::from_bits(15).name(), "FL+FR+RL+RR");
        assert_eq!(
            SensorState::parse("rr+fr"),
            Some(SensorState::from_bits(10))
        );
        assert_eq!(SensorState::parse("16"), None);
        assert_eq!(SensorState::parse("FL+FL"), None);
        assert_eq!(SensorState::parse("XY"), None);
    }

    #[test]
    fn front_active_is_fl_or_fr() {
        let active: Vec<u8> = SensorState::all()
            .filter(|s| s.front_active())
            .map(|s| s.bits())
            .collect();
        assert_eq!(active, vec![1, 2, 3, 5, 6, 7, 9, 10, 11, 13, 14, 15]);
    }
}
