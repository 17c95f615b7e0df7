//! Aggregates over trials, folded record by record in unit order: learning-time and
//! policy-stage curves, distributions, final policies, paper-like trials and the findings'
//! fractions with Wilson intervals.

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;

use super::answer::{PowerEffects, answer, answer_text, finding_json};
use super::finding_count::{FindingCount, finding_cells};
use super::record::{TrialRecord, checkpoints, policy_at};
use crate::measures::Measure;
use crate::stats::Estimate;

pub use crate::findings::FINDING_IDS;

/// How many first paper-like trial indices are kept.
const FIRST_PAPER_LIKE: usize = 10;

/// Mean and spread of a value folded one at a time (Welford, the same update as
/// [`Estimate::of`], so the order of folding fixes the result exactly).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Accumulator {
    n: u64,
    mean: f64,
    m2: f64,
}

impl Accumulator {
    /// Adds `x`.
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }

    /// The estimate so far (`None` before any value).
    pub fn estimate(&self) -> Option<Estimate> {
        (self.n > 0).then(|| Estimate {
            n: self.n,
            mean: self.mean,
            sd: (self.n > 1).then(|| (self.m2 / (self.n - 1) as f64).max(0.0).sqrt()),
        })
    }
}

type Measures = [Accumulator; Measure::COUNT];

fn push_all(acc: &mut Measures, means: &[f64; Measure::COUNT]) {
    for (a, &x) in acc.iter_mut().zip(means) {
        a.push(x);
    }
}

/// Every aggregate of one point's trials, folded in unit order.
#[derive(Debug, Clone)]
pub struct Aggregator {
    checkpoints: Vec<u64>,
    by_time: Vec<Measures>,
    final_measures: Measures,
    by_stage: Vec<Measures>,
    n_policies: BTreeMap<usize, u64>,
    settle_moves: BTreeMap<u64, u64>,
    n_policies_acc: Accumulator,
    settle_acc: Accumulator,
    final_policies: HashMap<String, u64>,
    findings: [FindingCount; 7],
    paper_findings: [FindingCount; 7],
    trials: u64,
    paper_like: u64,
    paper_like_8: u64,
    first_paper_like: Vec<u64>,
    first_paper_like_8: Vec<u64>,
    answer: PowerEffects,
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

/// `mean, sd, ci_low, ci_high` cells of an estimate (empty where undefined).
fn estimate_cells(e: &Estimate) -> [String; 4] {
    let hw = e.half_width();
    [
        e.mean.to_string(),
        fmt_opt(e.sd),
        fmt_opt(hw.map(|h| e.mean - h)),
        fmt_opt(hw.map(|h| e.mean + h)),
    ]
}

impl Aggregator {
    /// An empty aggregate for trials of `moves` learning moves whose findings are also
    /// decided at the rungs of `ladder` (increasing, ending with the runs per policy).
    pub fn new(moves: u64, ladder: Vec<u64>) -> Aggregator {
        let checkpoints = checkpoints(moves);
        Aggregator {
            by_time: vec![Measures::default(); checkpoints.len()],
            checkpoints,
            final_measures: Measures::default(),
            by_stage: Vec::new(),
            n_policies: BTreeMap::new(),
            settle_moves: BTreeMap::new(),
            n_policies_acc: Accumulator::default(),
            settle_acc: Accumulator::default(),
            final_policies: HashMap::new(),
            findings: Default::default(),
            paper_findings: Default::default(),
            trials: 0,
            paper_like: 0,
            paper_like_8: 0,
            first_paper_like: Vec::new(),
            first_paper_like_8: Vec::new(),
            answer: PowerEffects::new(ladder),
        }
    }

    /// Folds in the next trial.
    pub fn push(&mut self, r: &TrialRecord) {
        self.trials += 1;
        self.answer.push(r);
        for (acc, &t) in self.by_time.iter_mut().zip(&self.checkpoints) {
            push_all(acc, &r.policies[policy_at(&r.policies, t)].means);
        }
        push_all(&mut self.final_measures, &r.last().means);
        if self.by_stage.len() < r.policies.len() {
            self.by_stage.resize(r.policies.len(), Measures::default());
        }
        for (acc, p) in self.by_stage.iter_mut().zip(&r.policies) {
            push_all(acc, &p.means);
        }
        *self.n_policies.entry(r.n_policies()).or_default() += 1;
        *self.settle_moves.entry(r.settle_move).or_default() += 1;
        self.n_policies_acc.push(r.n_policies() as f64);
        self.settle_acc.push(r.settle_move as f64);
        *self
            .final_policies
            .entry(r.final_policy.clone())
            .or_default() += 1;
        for (c, &f) in self.findings.iter_mut().zip(&r.findings) {
            c.push(f);
        }
        if r.paper_like {
            self.paper_like += 1;
            if self.first_paper_like.len() < FIRST_PAPER_LIKE {
                self.first_paper_like.push(r.trial);
            }
            if r.n_policies() == 8 {
                self.paper_like_8 += 1;
                if self.first_paper_like_8.len() < FIRST_PAPER_LIKE {
                    self.first_paper_like_8.push(r.trial);
                }
            }
            for (c, &f) in self.paper_findings.iter_mut().zip(&r.findings) {
                c.push(f);
            }
        }
    }

    /// The number of trials folded.
    pub fn trials(&self) -> u64 {
        self.trials
    }

    /// The number of paper-like trials.
    pub fn paper_like_trials(&self) -> u64 {
        self.paper_like
    }

    /// The findings along the power ladder and the effects.
    pub fn power_effects(&self) -> &PowerEffects {
        &self.answer
    }

    /// The runs per policy the findings are decided with.
    pub fn runs(&self) -> u64 {
        self.answer.runs()
    }

    /// The stated answer (lines of text and the `answer` object) for a study of `seed`.
    pub fn answer(&self, seed: u64) -> (Vec<String>, serde_json::Value) {
        answer(&self.answer, &self.findings, self.trials, seed)
    }

    /// Each finding over all trials.
    pub fn findings(&self) -> &[FindingCount; 7] {
        &self.findings
    }

    /// Each finding over the paper-like trials.
    pub fn paper_findings(&self) -> &[FindingCount; 7] {
        &self.paper_findings
    }

    /// The estimate of measure `m` of the final policy over trials.
    pub fn final_estimate(&self, m: Measure) -> Option<Estimate> {
        self.final_measures[m.index()].estimate()
    }

    /// Mean number of policies and mean settle move.
    pub fn n_policies_estimate(&self) -> Option<Estimate> {
        self.n_policies_acc.estimate()
    }

    /// Mean settle move.
    pub fn settle_estimate(&self) -> Option<Estimate> {
        self.settle_acc.estimate()
    }

    /// The final policies by decreasing frequency (ties by specification).
    pub fn final_policies(&self) -> Vec<(&str, u64)> {
        let mut v: Vec<(&str, u64)> = self
            .final_policies
            .iter()
            .map(|(k, &n)| (k.as_str(), n))
            .collect();
        v.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(b.0)));
        v
    }

    /// `by_time.csv` rows: `t, measure, trials, mean, sd, ci_low, ci_high` (t is `final` for
    /// the final policy).
    pub fn by_time_rows(&self) -> Vec<Vec<String>> {
        let mut rows = Vec::new();
        let labelled = self
            .checkpoints
            .iter()
            .map(|t| t.to_string())
            .zip(&self.by_time)
            .chain(std::iter::once(("final".to_string(), &self.final_measures)));
        for (t, acc) in labelled {
            for m in Measure::ALL {
                if let Some(e) = acc[m.index()].estimate() {
                    let mut row = vec![t.clone(), m.key().to_string(), e.n.to_string()];
                    row.extend(estimate_cells(&e));
                    rows.push(row);
                }
            }
        }
        rows
    }

    /// `by_stage.csv` rows: `stage, measure, trials, mean, sd, ci_low, ci_high` (stage from 1;
    /// then `final`).
    pub fn by_stage_rows(&self) -> Vec<Vec<String>> {
        let mut rows = Vec::new();
        let labelled = self
            .by_stage
            .iter()
            .enumerate()
            .map(|(i, a)| ((i + 1).to_string(), a))
            .chain(std::iter::once(("final".to_string(), &self.final_measures)));
        for (stage, acc) in labelled {
            for m in Measure::ALL {
                if let Some(e) = acc[m.index()].estimate() {
                    let mut row = vec![stage.clone(), m.key().to_string(), e.n.to_string()];
                    row.extend(estimate_cells(&e));
                    rows.push(row);
                }
            }
        }
        rows
    }

    /// `findings.csv` rows (`finding, holds, trials, fraction, ci_low, ci_high, runs`), over
    /// all trials or over the paper-like ones.
    pub fn findings_rows(&self, paper_like: bool) -> Vec<Vec<String>> {
        let counts = if paper_like {
            &self.paper_findings
        } else {
            &self.findings
        };
        FINDING_IDS
            .iter()
            .zip(counts)
            .map(|(id, c)| {
                let mut row = finding_cells(id, c);
                row.push(self.runs().to_string());
                row
            })
            .collect()
    }

    /// `distributions.csv` rows: `quantity, value, trials, fraction` for `n_policies` and
    /// `settle_move`.
    pub fn distribution_rows(&self) -> Vec<Vec<String>> {
        let n = self.trials as f64;
        let row = |q: &str, v: String, c: u64| {
            vec![q.to_string(), v, c.to_string(), (c as f64 / n).to_string()]
        };
        let mut rows: Vec<Vec<String>> = self
            .n_policies
            .iter()
            .map(|(v, &c)| row("n_policies", v.to_string(), c))
            .collect();
        rows.extend(
            self.settle_moves
                .iter()
                .map(|(v, &c)| row("settle_move", v.to_string(), c)),
        );
        rows
    }

    /// `final_policies.csv` rows: `rank, policy, trials, fraction`.
    pub fn final_policy_rows(&self) -> Vec<Vec<String>> {
        let n = self.trials as f64;
        self.final_policies()
            .iter()
            .enumerate()
            .map(|(i, (p, c))| {
                vec![
                    (i + 1).to_string(),
                    p.to_string(),
                    c.to_string(),
                    (*c as f64 / n).to_string(),
                ]
            })
            .collect()
    }

    fn quantile<K: Copy + std::fmt::Display>(hist: &BTreeMap<K, u64>, total: u64, q: f64) -> K {
        // The smallest value whose cumulative count reaches q·n (nearest rank).
        let rank = ((q * total as f64).ceil() as u64).max(1);
        let mut seen = 0;
        for (&k, &c) in hist {
            seen += c;
            if seen >= rank {
                return k;
            }
        }
        *hist.keys().next_back().expect("non-empty")
    }

    /// The summary as JSON: the stated answer of a study of `seed`, the runs per policy, the
    /// findings over all and over paper-like trials, along the power ladder, the effects,
    /// paper-like counts, distributions' summaries and the most frequent final policies.
    pub fn summary_json(&self, seed: u64) -> serde_json::Value {
        let findings = |counts: &[FindingCount; 7]| -> Vec<serde_json::Value> {
            FINDING_IDS
                .iter()
                .zip(counts)
                .map(|(id, c)| finding_json(id, c))
                .collect()
        };
        let (power, effects) = self.answer.json();
        let est = |e: Option<Estimate>| e.map(|e| serde_json::json!({"mean": e.mean, "sd": e.sd}));
        let tops: Vec<serde_json::Value> = self
            .final_policies()
            .iter()
            .take(10)
            .map(|(p, c)| serde_json::json!({"policy": p, "trials": c}))
            .collect();
        serde_json::json!({
            "answer": self.answer(seed).1,
            "trials": self.trials,
            "runs": self.runs(),
            "findings": findings(&self.findings),
            "power": power,
            "effects": effects,
            "paper_like": {
                "trials": self.paper_like,
                "with_8_policies": self.paper_like_8,
                "first_trials": self.first_paper_like,
                "first_trials_with_8_policies": self.first_paper_like_8,
                "findings": findings(&self.paper_findings),
            },
            "n_policies": est(self.n_policies_estimate()),
            "settle_move": est(self.settle_estimate()),
            "final_policies": tops,
        })
    }

    /// The printed summary (deterministic: no timing).
    pub fn summary_text(&self, seed: u64, runs: u64) -> String {
        let n = self.trials;
        let mut s = if n == 0 {
            String::new()
        } else {
            answer_text(&self.answer(seed).0)
        };
        let _ = writeln!(
            s,
            "Study: {n} learning trials (seed {seed}), every policy evaluated by {runs} frozen runs\n"
        );
        if n == 0 {
            return s;
        }
        let np = self.n_policies_estimate().expect("trials");
        let sm = self.settle_estimate().expect("trials");
        let _ = writeln!(
            s,
            "Policies per trial: mean {:.2}, sd {:.2}; min {}, quartiles {} / {} / {}, max {}",
            np.mean,
            np.sd.unwrap_or(0.0),
            Self::quantile(&self.n_policies, n, 0.0),
            Self::quantile(&self.n_policies, n, 0.25),
            Self::quantile(&self.n_policies, n, 0.5),
            Self::quantile(&self.n_policies, n, 0.75),
            Self::quantile(&self.n_policies, n, 1.0),
        );
        let _ = writeln!(
            s,
            "Settle move (first move of the final policy): mean {:.1}, median {}, 90th percentile {}, max {}",
            sm.mean,
            Self::quantile(&self.settle_moves, n, 0.5),
            Self::quantile(&self.settle_moves, n, 0.9),
            Self::quantile(&self.settle_moves, n, 1.0),
        );
        let _ = writeln!(s, "\nMost frequent final policies:");
        for (p, c) in self.final_policies().iter().take(5) {
            let _ = writeln!(s, "  {:>6.2}%  {p}", 100.0 * *c as f64 / n as f64);
        }
        let _ = writeln!(
            s,
            "\nMeasures against learning time (policy in effect at move t; mean over trials ± 95% CI):"
        );
        let _ = writeln!(
            s,
            "  {:>6} {:>17} {:>17} {:>19}",
            "t", "H(S)", "H(A)", "reward"
        );
        let cell = |e: Option<Estimate>, d: usize| match e {
            Some(e) => format!(
                "{:.d$} ± {:.d$}",
                e.mean,
                e.half_width().unwrap_or(0.0),
                d = d
            ),
            None => String::new(),
        };
        let labelled = self
            .checkpoints
            .iter()
            .zip(&self.by_time)
            .filter(|(t, _)| **t % 50 == 0)
            .map(|(t, a)| (t.to_string(), a))
            .chain(std::iter::once(("final".to_string(), &self.final_measures)));
        for (t, a) in labelled {
            let _ = writeln!(
                s,
                "  {:>6} {:>17} {:>17} {:>19}",
                t,
                cell(a[Measure::HState.index()].estimate(), 4),
                cell(a[Measure::HAction.index()].estimate(), 4),
                cell(a[Measure::TotalReward.index()].estimate(), 2),
            );
        }
        let _ = writeln!(
            s,
            "\nTrials like the paper's (none→F, FL+FR→A, FR→A, FL→R, then FR A→L): {} ({:.2}%), {} of them with exactly 8 policies",
            self.paper_like,
            100.0 * self.paper_like as f64 / n as f64,
            self.paper_like_8
        );
        let list = |v: &[u64]| v.iter().map(u64::to_string).collect::<Vec<_>>().join(", ");
        if !self.first_paper_like.is_empty() {
            let _ = writeln!(
                s,
                "  first trials: {}   (replay: entrobot reproduce --seed {seed} --trial I)",
                list(&self.first_paper_like)
            );
        }
        if !self.first_paper_like_8.is_empty() {
            let _ = writeln!(
                s,
                "  first with 8 policies: {}",
                list(&self.first_paper_like_8)
            );
        }
        let _ = writeln!(
            s,
            "\nFindings (SPEC §9): fraction of trials where each holds, 95% Wilson interval"
        );
        let _ = writeln!(
            s,
            "  {:<4} {:>30}   {:>30}",
            "", "all trials", "paper-like trials"
        );
        let show = |c: &FindingCount| match (c.fraction(), c.interval()) {
            (Some(f), Some((lo, hi))) => {
                format!("{:.3} [{:.3}, {:.3}] of {}", f, lo, hi, c.trials)
            }
            _ => "n/a (no trial)".to_string(),
        };
        for (i, id) in FINDING_IDS.iter().enumerate() {
            let _ = writeln!(
                s,
                "  {:<4} {:>30}   {:>30}",
                id,
                show(&self.findings[i]),
                show(&self.paper_findings[i])
            );
        }
        let _ = writeln!(
            s,
            "  (C6 counts only the trials where FR's action goes from A to L: {} of {n})",
            self.findings[6].trials
        );
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accumulator_matches_estimate() {
        let xs = [1.0, 2.5, -3.0, 7.25, 0.1];
        let mut a = Accumulator::default();
        xs.iter().for_each(|&x| a.push(x));
        assert_eq!(a.estimate().unwrap(), Estimate::of(xs));
        assert_eq!(Accumulator::default().estimate(), None);
    }
}
