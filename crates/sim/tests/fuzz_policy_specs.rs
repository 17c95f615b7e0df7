//! Fuzzing of the policy specifications users give (`entrobot evaluate --policy SPEC`,
//! Python's `Policy.parse`): [`Policy::parse_robot`] and [`SensorState::parse`], on stable
//! Rust with proptest. Any text is refused with a message or accepted as a policy whose own
//! specification ([`Policy::robot_spec`]) reads back to the same policy; never a panic. (A
//! message quotes the input as given, newlines and control characters included; the command
//! line prints every error as one line with control characters escaped.)
//!
//! `cargo test` runs a bounded number of cases (well under a second); a longer run sets the
//! case count with `ENTROBOT_FUZZ_CASES` (new inputs each run; `ENTROBOT_FUZZ_SEED=N`
//! repeats one):
//!
//! ```text
//! ENTROBOT_FUZZ_CASES=200000 cargo test --release -p entrobot-sim --test fuzz_policy_specs
//! ```

use entrobot_fuzz_support::cases;
use entrobot_sim::{Policy, SensorState};
use proptest::prelude::*;

/// Pieces of specifications: states, actions, separators and odd text.
const PIECES: &[&str] = &[
    "0",
    "1",
    "15",
    "16",
    "255",
    "256",
    "-1",
    "+0",
    "none",
    "NONE",
    "FL",
    "FR",
    "RL",
    "RR",
    "FL+FR",
    "fr+rr",
    "FL+FL",
    "FL+",
    "+",
    "",
    "=",
    "==",
    ",",
    ",,",
    " ",
    "\t",
    "\n",
    "F",
    "L",
    "R",
    "A",
    "N",
    "RAND",
    "rand",
    "Q",
    "f",
    "é",
    "\u{0}",
    "\u{1b}",
    "FR+RR=L",
    "0=F",
    "18446744073709551616",
];

fn check(spec: &str) {
    match Policy::parse_robot(spec) {
        Ok(p) => {
            let again = Policy::parse_robot(&p.robot_spec())
                .unwrap_or_else(|e| panic!("{spec:?}: its own spec is refused: {e}"));
            assert_eq!(again.robot_spec(), p.robot_spec(), "{spec:?}");
        }
        Err(e) => {
            let m = e.to_string();
            assert!(!m.trim().is_empty(), "{spec:?}: an empty message");
        }
    }
}

proptest! {
    #![proptest_config(cases(512))]

    #[test]
    fn any_text_is_a_policy_or_a_refusal(spec in "\\PC{0,40}") {
        check(&spec);
    }

    #[test]
    fn specs_of_pieces_are_a_policy_or_a_refusal(
        pieces in prop::collection::vec(0..PIECES.len(), 0..12),
    ) {
        let spec: String = pieces.iter().map(|&i| PIECES[i]).collect();
        check(&spec);
        // A state alone: a state or nothing, and a state's name reads back.
        if let Some(s) = SensorState::parse(&spec) {
            assert_eq!(SensorState::parse(&s.name()), Some(s));
        }
    }
}
