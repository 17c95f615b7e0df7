//! The answer to the paper's question over a study's trials (model §10): the findings along
//! the power ladder, the effects over trials (all and paper-like), the per-trial
//! `effects.csv` rows, and the stated answer built from those numbers alone.

use std::fmt::Write as _;

use serde_json::{Value, json};

use super::finding_count::{FindingCount, finding_cells};
use super::record::TrialRecord;
use crate::effects::{EFFECT_COUNT, EFFECTS, EffectKind, EffectSummary, summarize};
use crate::findings::FINDING_IDS;
use crate::measures::Measure;
use crate::results::study::effect_summary_columns;

/// The findings along the power ladder and the effects of one point's trials.
#[derive(Debug, Clone)]
pub struct PowerEffects {
    ladder: Vec<u64>,
    power: Vec<[FindingCount; 7]>,
    values: [Vec<f64>; EFFECT_COUNT],
    paper_values: [Vec<f64>; EFFECT_COUNT],
}

impl PowerEffects {
    /// Empty, for trials decided at the rungs of `ladder` (increasing, ending with the runs
    /// per policy).
    pub fn new(ladder: Vec<u64>) -> PowerEffects {
        PowerEffects {
            power: vec![Default::default(); ladder.len()],
            ladder,
            values: Default::default(),
            paper_values: Default::default(),
        }
    }

    /// The rungs, in runs per policy.
    pub fn ladder(&self) -> &[u64] {
        &self.ladder
    }

    /// The runs per policy (the last rung).
    pub fn runs(&self) -> u64 {
        *self.ladder.last().expect("a ladder ends with the runs")
    }

    /// Folds in the next trial: its findings at the rungs below the runs per policy, then its
    /// own findings at the last rung.
    pub fn push(&mut self, r: &TrialRecord) {
        let rungs = r.power.iter().chain(std::iter::once(&r.findings));
        for (counts, found) in self.power.iter_mut().zip(rungs) {
            for (c, &f) in counts.iter_mut().zip(found) {
                c.push(f);
            }
        }
        for (i, e) in r.effects.iter().enumerate() {
            if let Some(v) = e.value {
                self.values[i].push(v);
                if r.paper_like {
                    self.paper_values[i].push(v);
                }
            }
        }
    }

    /// Each finding's count at each rung, lowest rung first.
    pub fn power(&self) -> impl Iterator<Item = (u64, &[FindingCount; 7])> {
        self.ladder.iter().copied().zip(&self.power)
    }

    /// `power.csv` rows: `runs, finding, holds, trials, fraction, ci_low, ci_high`.
    pub fn power_rows(&self) -> Vec<Vec<String>> {
        let mut rows = Vec::new();
        for (r, counts) in self.power() {
            for (id, c) in FINDING_IDS.iter().zip(counts) {
                let mut row = vec![r.to_string()];
                row.extend(finding_cells(id, c));
                rows.push(row);
            }
        }
        rows
    }

    /// Every effect over all trials (or the paper-like ones), in the order of [`EFFECTS`];
    /// `None` where no trial has a value.
    pub fn summaries(&self, paper_like: bool) -> Vec<Option<EffectSummary>> {
        let values = if paper_like {
            &self.paper_values
        } else {
            &self.values
        };
        EFFECTS
            .iter()
            .zip(values)
            .map(|(&k, v)| summarize(k, v))
            .collect()
    }

    fn summary(&self, kind: EffectKind) -> Option<EffectSummary> {
        let i = EFFECTS.iter().position(|&k| k == kind).expect("listed");
        summarize(kind, &self.values[i])
    }

    /// The `power` and `effects` parts of `summary.json`.
    pub fn json(&self) -> (Value, Value) {
        let power: Vec<Value> = self
            .power()
            .map(|(r, counts)| {
                let findings: Vec<Value> = FINDING_IDS
                    .iter()
                    .zip(counts)
                    .map(|(id, c)| finding_json(id, c))
                    .collect();
                json!({"runs": r, "findings": findings})
            })
            .collect();
        let effects = json!({
            "all": self.summaries(false),
            "paper_like": self.summaries(true),
        });
        (Value::Array(power), effects)
    }
}

/// One finding's count as JSON.
pub fn finding_json(id: &str, c: &FindingCount) -> Value {
    let ci = c.interval();
    json!({
        "finding": id,
        "holds": c.holds,
        "trials": c.trials,
        "fraction": c.fraction(),
        "ci_low": ci.map(|x| x.0),
        "ci_high": ci.map(|x| x.1),
    })
}

/// One trial's `effects.csv` cells after `trial` (empty where undefined).
pub fn effect_cells(r: &TrialRecord) -> Vec<String> {
    let cell = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
    r.effects
        .iter()
        .flat_map(|e| [cell(e.value), cell(e.se)])
        .collect()
}

/// The cells of [`effect_summary_columns`] (empty without a value).
pub fn summary_cells(kind: EffectKind, s: Option<&EffectSummary>) -> Vec<String> {
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
    match s {
        None => vec![String::new(); effect_summary_columns(kind).len()],
        Some(s) => {
            let mut v = vec![
                s.mean.to_string(),
                opt(s.ci_low),
                opt(s.ci_high),
                s.median.to_string(),
                s.q1.to_string(),
                s.q3.to_string(),
            ];
            v.extend(s.above.iter().map(|b| b.fraction.to_string()));
            v.extend(s.below.iter().map(|b| b.fraction.to_string()));
            v
        }
    }
}

/// How a 95% interval reads: wholly above 0, wholly below, or containing 0.
fn direction(lo: Option<f64>, hi: Option<f64>) -> Option<std::cmp::Ordering> {
    match (lo, hi) {
        (Some(lo), _) if lo > 0.0 => Some(std::cmp::Ordering::Greater),
        (_, Some(hi)) if hi < 0.0 => Some(std::cmp::Ordering::Less),
        (Some(_), Some(_)) => Some(std::cmp::Ordering::Equal),
        _ => None,
    }
}

fn interval(s: &EffectSummary, d: usize) -> String {
    match (s.ci_low, s.ci_high) {
        (Some(lo), Some(hi)) => format!("{:+.d$} [{lo:+.d$}, {hi:+.d$}]", s.mean, d = d),
        _ => format!("{:+.d$}", s.mean, d = d),
    }
}

fn percent(f: f64) -> String {
    format!("{:.1}%", 100.0 * f)
}

fn count_text(c: &FindingCount) -> String {
    match (c.fraction(), c.interval()) {
        (Some(f), Some((lo, hi))) => format!("{} [{}, {}]", percent(f), percent(lo), percent(hi)),
        _ => "n/a".into(),
    }
}

/// How a finding's fraction grows along the ladder: `1 run 12%, 5 runs 40%, …`.
fn curve(pe: &PowerEffects, finding: usize) -> String {
    pe.power()
        .map(|(r, c)| {
            let f = c[finding].fraction().map_or("n/a".into(), percent);
            format!("{r} {} {f}", if r == 1 { "run" } else { "runs" })
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn finding_index(id: &str) -> usize {
    FINDING_IDS
        .iter()
        .position(|&x| x == id)
        .expect("a finding")
}

/// The stated answer: lines of plain text and the `answer` object of `summary.json`, every
/// number taken from `pe` and `findings` (the counts at the runs per policy), every verb from
/// the sign of an interval.
pub fn answer(
    pe: &PowerEffects,
    findings: &[FindingCount; 7],
    trials: u64,
    seed: u64,
) -> (Vec<String>, Value) {
    let runs = pe.runs();
    let mut lines = vec![format!(
        "Does learning imply a decrease in the entropy of behaviour? Over {trials} learning trials (seed {seed}), every policy evaluated by {runs} frozen runs; [95% CIs over trials]:"
    )];
    let mut learning = Vec::new();
    for m in [
        Measure::HState,
        Measure::HAction,
        Measure::HR0,
        Measure::HR1,
        Measure::HR2,
    ] {
        let Some(s) = pe.summary(EffectKind::Learning(m)) else {
            continue;
        };
        let verb = match direction(s.ci_low, s.ci_high) {
            Some(std::cmp::Ordering::Less) => "lowers",
            Some(std::cmp::Ordering::Greater) => "raises",
            _ => "does not clearly change",
        };
        let below = s.below.first().map_or(0.0, |b| b.fraction);
        let above = s.above.get(1).map_or(0.0, |b| b.fraction);
        lines.push(format!(
            "- Learning {verb} {}: final − first policy {} bits; below −0.05 bits in {}, above +0.05 bits in {} of trials.",
            m.label(),
            interval(&s, 3),
            percent(below),
            percent(above)
        ));
        learning.push(json!({
            "measure": m.key(),
            "direction": verb,
            "effect": s,
        }));
    }
    let mut rebounds = Vec::new();
    for (m, id, what) in [
        (Measure::HState, "C2s", "State"),
        (Measure::HAction, "C2a", "Action"),
    ] {
        let f = finding_index(id);
        let Some(s) = pe.summary(EffectKind::Rebound(m)) else {
            continue;
        };
        let verb = match direction(s.ci_low, s.ci_high) {
            Some(std::cmp::Ordering::Greater) => "rebounds",
            Some(std::cmp::Ordering::Less) => "ends below its lowest policy on fresh runs",
            _ => "does not clearly rebound",
        };
        let gt = s.above.get(1).map_or(0.0, |b| b.fraction);
        lines.push(format!(
            "- {what} entropy {verb}: the final policy's {} sits {} bits above the lowest policy's (cross-fitted), by > 0.05 bits in {} of trials; {id} holds in {} at {runs} runs per policy ({}).",
            m.label(),
            interval(&s, 3),
            percent(gt),
            count_text(&findings[f]),
            curve(pe, f)
        ));
        rebounds.push(json!({
            "measure": m.key(),
            "finding": id,
            "direction": verb,
            "effect": s,
            "holds": finding_json(id, &findings[f]),
        }));
    }
    let mut dip = Value::Null;
    let f3 = finding_index("C3");
    if let Some(s) = pe.summary(EffectKind::RewardDip) {
        let verb = match direction(s.ci_low, s.ci_high) {
            Some(std::cmp::Ordering::Greater) => "peaks before the final policy",
            Some(std::cmp::Ordering::Less) => "is highest at the final policy",
            _ => "does not clearly peak before the final policy",
        };
        let gt = s.above.get(1).map_or(0.0, |b| b.fraction);
        lines.push(format!(
            "- Total reward {verb}: the best policy's exceeds the final policy's by {} points (cross-fitted), by > 10 points in {} of trials; C3 holds in {} at {runs} runs per policy ({}).",
            interval(&s, 1),
            percent(gt),
            count_text(&findings[f3]),
            curve(pe, f3)
        ));
        dip = json!({
            "finding": "C3",
            "direction": verb,
            "effect": s,
            "holds": finding_json("C3", &findings[f3]),
        });
    }
    let f6 = finding_index("C6");
    let c6 = &findings[f6];
    lines.push(format!(
        "- The FR switch from About Face to Left lowers total reward and raises state entropy (C6) in {} of the {} of {trials} trials that make it ({}).",
        count_text(c6),
        c6.trials,
        curve(pe, f6)
    ));
    let power: Vec<Value> = pe
        .power()
        .map(|(r, counts)| {
            let fr: serde_json::Map<String, Value> = FINDING_IDS
                .iter()
                .zip(counts)
                .map(|(id, c)| (id.to_string(), json!(c.fraction())))
                .collect();
            json!({"runs": r, "fractions": fr})
        })
        .collect();
    let obj = json!({
        "trials": trials,
        "seed": seed,
        "runs": runs,
        "learning": learning,
        "rebound": rebounds,
        "reward_dip": dip,
        "fr_switch": finding_json("C6", c6),
        "power": power,
        "text": lines,
    });
    (lines, obj)
}

/// The answer as the opening block of `summary.txt`.
pub fn answer_text(lines: &[String]) -> String {
    let mut s = String::new();
    for l in lines {
        let _ = writeln!(s, "{l}");
    }
    s.push('\n');
    s
}

/// The cells of [`point_answer_columns`](crate::results::study::point_answer_columns) for one
/// point (a rung not on its ladder: empty cells).
pub fn point_cells(pe: &PowerEffects, rungs: &[u64]) -> Vec<String> {
    let mut row = vec![pe.runs().to_string()];
    for (k, s) in EFFECTS.iter().zip(pe.summaries(false)) {
        row.extend(summary_cells(*k, s.as_ref()));
    }
    for r in rungs {
        match pe.power().find(|(x, _)| x == r) {
            Some((_, counts)) => row.extend(
                counts
                    .iter()
                    .map(|c| c.fraction().map_or(String::new(), |f| f.to_string())),
            ),
            None => row.extend(std::iter::repeat_n(String::new(), FINDING_IDS.len())),
        }
    }
    row
}

/// A sweep point's answer in one line of its summary: the cross-fitted rebounds and reward
/// dip, the learning effects of H(S) and H(A), and C2s along the ladder.
pub fn point_line(pe: &PowerEffects) -> String {
    let show = |k: EffectKind, d: usize| match pe.summary(k) {
        Some(s) => interval(&s, d),
        None => "n/a".into(),
    };
    format!(
        "    learning H(S) {}, H(A) {} bits; rebound H(S) {}, H(A) {} bits; reward dip {} points; C2s along the ladder: {}\n",
        show(EffectKind::Learning(Measure::HState), 3),
        show(EffectKind::Learning(Measure::HAction), 3),
        show(EffectKind::Rebound(Measure::HState), 3),
        show(EffectKind::Rebound(Measure::HAction), 3),
        show(EffectKind::RewardDip, 1),
        curve(pe, finding_index("C2s")),
    )
}
