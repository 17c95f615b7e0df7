//! How one trial compares with the paper's (model §9): whether it is paper-like, where its
//! changes in the states `none`, `FL`, `FR`, `FL+FR` depart from the paper's Table 1, and the
//! first paper-like trial of a seed, so that a first `reproduce` says that one trial is one
//! sample and where a trial like the paper's is.

use entrobot_sim::{Action, PolicyRecord, SensorState};
use serde::{Deserialize, Serialize};

use crate::config::ExperimentConfig;
use crate::experiment::learning_trial;
use crate::study::{Change, STORY, paper_like, story_changes};

/// How far [`first_paper_like_trial`] looks: trials `0 … SEARCH − 1`.
pub const SEARCH: u64 = 1000;

fn action(a: Option<usize>) -> &'static str {
    a.and_then(Action::from_index)
        .map_or("RAND", Action::letter)
}

/// A change as `FR A→L`.
pub fn show_change(&(s, from, to): &Change) -> String {
    format!(
        "{} {}→{}",
        SensorState::from_bits(s as u8).name(),
        action(from),
        action(to)
    )
}

fn list(changes: &[Change]) -> String {
    if changes.is_empty() {
        return "none".into();
    }
    changes
        .iter()
        .map(show_change)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The closing lines are wrapped to this many characters (the terminal tables' width).
pub const WIDTH: usize = 100;

/// `text` split at spaces into lines of at most `width` characters (a longer word stays
/// whole), continuation lines indented by two spaces.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let len = line.chars().count();
        if len > 0 && len + 1 + word.chars().count() > width {
            lines.push(std::mem::replace(&mut line, "  ".to_string()));
        } else if len > 0 && !line.trim().is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    lines.push(line);
    lines
}

/// The comparison of one trial with the paper's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// Whether the trial is paper-like ([`paper_like`]).
    pub paper_like: bool,
    /// Its changes in the states `none`, `FL`, `FR`, `FL+FR`, as `FR A→L`.
    pub changes: Vec<String>,
    /// One sentence: paper-like, or where it departs from the paper's changes.
    pub verdict: String,
    /// The first paper-like trial of the seed among trials `0 … SEARCH − 1`.
    pub first_paper_like_trial: Option<u64>,
    /// The closing lines `reproduce` prints (and the report shows).
    pub lines: Vec<String>,
}

/// Where `ours` departs from the paper's story, in words.
fn departure(ours: &[Change]) -> String {
    let i = ours
        .iter()
        .zip(STORY.iter())
        .take_while(|(a, b)| a == b)
        .count();
    if i < ours.len() && i < STORY.len() {
        format!(
            "its change {} is {} where the paper's is {}",
            i + 1,
            show_change(&ours[i]),
            show_change(&STORY[i])
        )
    } else if i < STORY.len() {
        format!("it never makes the paper's {}", list(&STORY[i..]))
    } else {
        format!(
            "after the paper's changes it also makes {}",
            list(&ours[i..])
        )
    }
}

/// The first trial among `0 … SEARCH − 1` of `config` whose learning history is paper-like
/// (learning only: a few hundred microseconds a trial).
pub fn first_paper_like_trial(config: &ExperimentConfig) -> Option<u64> {
    (0..SEARCH).find(|&t| paper_like(&learning_trial(config, t).history.records))
}

/// Compares trial `trial` of `config`, whose learning history is `history`, with the paper's.
pub fn compare(config: &ExperimentConfig, trial: u64, history: &[PolicyRecord]) -> Comparison {
    let ours = story_changes(history);
    let like = paper_like(history);
    let verdict = if like {
        format!(
            "This trial is like the paper's: in the states none, FL, FR and FL+FR its policies change exactly as the paper's Table 1 ({}).",
            list(&STORY)
        )
    } else {
        format!(
            "This trial is not like the paper's: in the states none, FL, FR and FL+FR it changes {}; {} (the paper's: {}).",
            list(&ours),
            departure(&ours),
            list(&STORY)
        )
    };
    let first = if like {
        Some(
            (0..trial)
                .find(|&t| paper_like(&learning_trial(config, t).history.records))
                .unwrap_or(trial),
        )
    } else {
        first_paper_like_trial(config)
    };
    let seed = config.seed;
    let mut lines = wrap(&verdict, WIDTH);
    lines.extend(wrap(
        "One trial is one sample: `entrobot study` runs 1000 trials and says how often each finding holds and how large each effect is.",
        WIDTH,
    ));
    lines.push(match first {
        Some(t) => format!(
            "first paper-like trial of seed {seed}: entrobot reproduce --seed {seed} --trial {t}"
        ),
        None => format!(
            "no paper-like trial among trials 0–{} of seed {seed}",
            SEARCH - 1
        ),
    });
    Comparison {
        paper_like: like,
        changes: ours.iter().map(show_change).collect(),
        verdict,
        first_paper_like_trial: first,
        lines,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_are_wrapped() {
        let text = "a ".repeat(120);
        let lines = wrap(text.trim_end(), 100);
        assert!(lines.iter().all(|l| l.chars().count() <= 100), "{lines:?}");
        assert!(lines[1].starts_with("  a"));
        assert_eq!(lines.join(" ").split_whitespace().count(), 120);
        assert_eq!(wrap("short", 100), ["short"]);
    }

    #[test]
    fn departures_in_words() {
        assert_eq!(show_change(&STORY[4]), "FR A→L");
        assert_eq!(show_change(&STORY[0]), "none RAND→F");
        assert_eq!(departure(&STORY[..4]), "it never makes the paper's FR A→L");
        let mut v = STORY.to_vec();
        v.swap(2, 3);
        assert_eq!(
            departure(&v),
            "its change 3 is FL RAND→R where the paper's is FR RAND→A"
        );
        let mut v = STORY.to_vec();
        v.push((1, Some(2), Some(1)));
        assert_eq!(
            departure(&v),
            "after the paper's changes it also makes FL R→L"
        );
    }

    #[test]
    fn the_first_paper_like_trial_is_paper_like_and_first() {
        let config = ExperimentConfig::default();
        let t = first_paper_like_trial(&config).expect("one in 1000");
        assert!(paper_like(&learning_trial(&config, t).history.records));
        for u in 0..t {
            assert!(!paper_like(&learning_trial(&config, u).history.records));
        }
        let c = compare(&config, t, &learning_trial(&config, t).history.records);
        assert!(c.paper_like && c.first_paper_like_trial == Some(t));
        assert_eq!(
            c.lines.last().unwrap(),
            &format!("first paper-like trial of seed 1: entrobot reproduce --seed 1 --trial {t}")
        );
    }
}
