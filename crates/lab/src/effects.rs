//! Effect sizes and evaluation power (model §10): the findings decided on the first `r` runs
//! of every policy (the power ladder), the learning effect, the cross-fitted rebound and
//! reward dip with their same-runs (biased) versions, and their statistics over trials.
//!
//! A finding decided by model §9's "higher" rule mixes the size of an effect with the number
//! of runs that measured it; the effects here are sizes, in bits (entropies) or points
//! (total reward).
//!
//! **Why cross-fitting.** The minimum over noisy policy means sits below the true minimum, so
//! "final minus lowest" measured on the runs that chose the lowest policy is biased upwards:
//! it is positive on average even when every policy has the same distribution. The
//! cross-fitted rebound chooses the lowest policy `k*` on the even runs (`0, 2, 4, …`) and
//! measures `X̄_K − X̄_{k*}` on the odd runs (`1, 3, …`), which are independent of the choice,
//! so it averages 0 when no policy differs. The reward dip does the same with the policy of
//! highest total reward.

use serde::{Deserialize, Serialize};

use crate::experiment::EvaluatedPolicy;
use crate::findings::{self, PolicyPoint};
use crate::measures::{Measure, MeasuresFold, RunMeasures};
use crate::stats::{Estimate, Z95};

/// A power ladder that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LadderError {
    /// An entry of `--power-ladder` is not a whole number of runs of at least 1.
    #[error("--power-ladder {text}: {entry:?} is not a number of runs (a whole number >= 1)")]
    NotARunCount {
        /// The whole list as given.
        text: String,
        /// The entry that is not a run count.
        entry: String,
    },
    /// A rung asks for more runs than every policy is evaluated with.
    #[error(
        "--power-ladder: {rung} runs is more than the {runs} runs per policy this study evaluates (--runs, evaluation.runs)"
    )]
    AboveRuns {
        /// The rung.
        rung: u64,
        /// The runs per policy.
        runs: u64,
    },
}

/// model §10's default ladder for `n` runs per policy: 1, 2, 5 per decade below `n`, then `n`
/// itself (`n = 100` → 1, 2, 5, 10, 20, 50, 100; `n = 30` → 1, 2, 5, 10, 20, 30).
///
/// ```
/// use entrobot_lab::effects::default_ladder;
///
/// assert_eq!(default_ladder(100), [1, 2, 5, 10, 20, 50, 100]);
/// assert_eq!(default_ladder(30), [1, 2, 5, 10, 20, 30]);
/// ```
pub fn default_ladder(n: u64) -> Vec<u64> {
    let mut out = Vec::new();
    let mut decade = 1u64;
    'outer: loop {
        for step in [1, 2, 5] {
            match decade.checked_mul(step) {
                Some(r) if r < n => out.push(r),
                _ => break 'outer,
            }
        }
        decade = match decade.checked_mul(10) {
            Some(d) => d,
            None => break,
        };
    }
    out.push(n.max(1));
    out
}

/// Parses `--power-ladder 1,5,20` (commas, optional spaces; order and repeats do not matter).
pub fn parse_ladder(text: &str) -> Result<Vec<u64>, LadderError> {
    let mut out = Vec::new();
    for entry in text.split(',') {
        match entry.trim().parse::<u64>() {
            Ok(r) if r >= 1 => out.push(r),
            _ => {
                return Err(LadderError::NotARunCount {
                    text: text.to_string(),
                    entry: entry.trim().to_string(),
                });
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    Ok(out)
}

/// The ladder a point with `n` runs per policy uses: the requested rungs (refused when one
/// exceeds `n`) or the default, always ending with `n` itself, increasing.
pub fn ladder_for(requested: Option<&[u64]>, n: u64) -> Result<Vec<u64>, LadderError> {
    let Some(req) = requested else {
        return Ok(default_ladder(n));
    };
    if let Some(&rung) = req.iter().find(|&&r| r > n) {
        return Err(LadderError::AboveRuns { rung, runs: n });
    }
    let mut out: Vec<u64> = req.iter().copied().filter(|&r| r >= 1).collect();
    out.push(n);
    out.sort_unstable();
    out.dedup();
    Ok(out)
}

/// One policy's frozen runs (in run order), with what the findings need beyond them.
#[derive(Debug, Clone)]
pub struct PolicyRuns<'a> {
    /// The policy's number in its history, from 1.
    pub number: usize,
    /// The first move it was in effect.
    pub first_move: u64,
    /// The uniform-state prediction of `H(A)` (bits).
    pub predicted_h_action: f64,
    /// The action index of state FR under this policy, `None` for RAND.
    pub fr_action: Option<usize>,
    /// The measures of each run, run 0 first.
    pub runs: &'a [RunMeasures],
}

impl<'a> PolicyRuns<'a> {
    /// The runs of an evaluated policy of a reproduction.
    pub fn of(p: &'a EvaluatedPolicy) -> PolicyRuns<'a> {
        let point = p.point();
        PolicyRuns {
            number: point.number,
            first_move: point.first_move,
            predicted_h_action: point.predicted_h_action,
            fr_action: point.fr_action,
            runs: &p.evaluation.runs,
        }
    }

    /// What the findings need, measured on runs `0 … r−1` (all runs when `r` exceeds them).
    pub fn point_at(&self, r: usize) -> PolicyPoint {
        let runs = &self.runs[..r.min(self.runs.len())];
        PolicyPoint {
            number: self.number,
            first_move: self.first_move,
            // The same fold as `PolicyEvaluation::estimates`, so the point at `r` equals the
            // point of a study with `runs = r` bit for bit.
            measures: RunMeasures::estimates(runs),
            predicted_h_action: self.predicted_h_action,
            fr_action: self.fr_action,
        }
    }

    /// The estimate of `m` over the odd runs (`1, 3, …`).
    fn odd_estimate(&self, m: Measure) -> Estimate {
        Estimate::of(self.runs.iter().map(|x| x.get(m)).skip(1).step_by(2))
    }
}

/// C1, C2s, C2a, C3, C4, C5, C6 decided as in model §9 on runs `0 … r−1` of every policy
/// (`None`: does not apply). At `r` = the runs per policy this is the trial's own findings.
pub fn findings_at(policies: &[PolicyRuns], r: usize) -> [Option<bool>; 7] {
    let points: Vec<PolicyPoint> = policies.iter().map(|p| p.point_at(r)).collect();
    findings::holds(&points)
}

/// The findings at every rung of `ladder` below `n` (the rung `n` is the trial's own
/// findings, kept once in the record).
pub fn power_findings(policies: &[PolicyRuns], ladder: &[u64], n: u64) -> Vec<[Option<bool>; 7]> {
    let rungs: Vec<usize> = ladder
        .iter()
        .filter(|&&r| r < n)
        .map(|&r| r as usize)
        .collect();
    // Every rung's points in one pass over each policy's runs: the estimate of runs
    // `0 … r−1` is the running estimate after `r` runs, the same fold as `point_at`'s.
    let mut points: Vec<Vec<PolicyPoint>> = rungs
        .iter()
        .map(|_| Vec::with_capacity(policies.len()))
        .collect();
    let mut order: Vec<usize> = (0..rungs.len()).collect();
    order.sort_by_key(|&i| rungs[i]);
    for p in policies {
        let mut acc = MeasuresFold::default();
        let mut pushed = 0;
        for &i in &order {
            // Increasing in `order`, so each run is pushed once.
            let r = rungs[i].min(p.runs.len());
            for run in &p.runs[pushed..r] {
                acc.push(run);
            }
            pushed = r;
            points[i].push(PolicyPoint {
                number: p.number,
                first_move: p.first_move,
                measures: acc.estimates(),
                predicted_h_action: p.predicted_h_action,
                fr_action: p.fr_action,
            });
        }
    }
    points.iter().map(|ps| findings::holds(ps)).collect()
}

/// What an effect measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EffectKind {
    /// `X̄_K − X̄_1` over all runs.
    Learning(Measure),
    /// Cross-fitted rebound of H(S) or H(A): final minus the lowest policy (chosen on the
    /// even runs, measured on the odd ones).
    Rebound(Measure),
    /// Cross-fitted reward dip: the best policy's total reward (chosen on the even runs)
    /// minus the final policy's (on the odd runs).
    RewardDip,
    /// The same-runs (biased) rebound `X̄_K − min_k X̄_k`.
    ReboundSameRuns(Measure),
    /// The same-runs (biased) reward dip `max_k TR̄_k − TR̄_K`.
    RewardDipSameRuns,
}

/// The number of effects of a trial.
pub const EFFECT_COUNT: usize = 12;

/// Every effect, in column order: the learning effects of H(S), H(A), H(R0), H(R1), H(R2)
/// and total reward; the cross-fitted rebounds of H(S), H(A) and reward dip; their same-runs
/// versions.
pub const EFFECTS: [EffectKind; EFFECT_COUNT] = [
    EffectKind::Learning(Measure::HState),
    EffectKind::Learning(Measure::HAction),
    EffectKind::Learning(Measure::HR0),
    EffectKind::Learning(Measure::HR1),
    EffectKind::Learning(Measure::HR2),
    EffectKind::Learning(Measure::TotalReward),
    EffectKind::Rebound(Measure::HState),
    EffectKind::Rebound(Measure::HAction),
    EffectKind::RewardDip,
    EffectKind::ReboundSameRuns(Measure::HState),
    EffectKind::ReboundSameRuns(Measure::HAction),
    EffectKind::RewardDipSameRuns,
];

impl EffectKind {
    /// The column and JSON key: `learning_H_state`, `rebound_H_action`, `reward_dip`,
    /// `rebound_H_state_same_runs`, ….
    pub fn key(self) -> String {
        match self {
            EffectKind::Learning(m) => format!("learning_{}", m.key()),
            EffectKind::Rebound(m) => format!("rebound_{}", m.key()),
            EffectKind::RewardDip => "reward_dip".into(),
            EffectKind::ReboundSameRuns(m) => format!("rebound_{}_same_runs", m.key()),
            EffectKind::RewardDipSameRuns => "reward_dip_same_runs".into(),
        }
    }

    /// The measure the effect is a difference of.
    pub fn measure(self) -> Measure {
        match self {
            EffectKind::Learning(m) | EffectKind::Rebound(m) | EffectKind::ReboundSameRuns(m) => m,
            EffectKind::RewardDip | EffectKind::RewardDipSameRuns => Measure::TotalReward,
        }
    }

    /// `bits` or `points`.
    pub fn unit(self) -> &'static str {
        if self.measure() == Measure::TotalReward {
            "points"
        } else {
            "bits"
        }
    }

    /// The thresholds the signed effect is counted strictly above (model §10: 0, 0.05, 0.1
    /// bits; 0, 10, 50 points).
    pub fn above(self) -> [f64; 3] {
        if self.unit() == "points" {
            [0.0, 10.0, 50.0]
        } else {
            [0.0, 0.05, 0.1]
        }
    }

    /// The thresholds a learning effect is also counted strictly below (−0.05, −0.1 bits;
    /// −10, −50 points); none for the other effects.
    pub fn below(self) -> &'static [f64] {
        match (self, self.unit()) {
            (EffectKind::Learning(_), "points") => &[-10.0, -50.0],
            (EffectKind::Learning(_), _) => &[-0.05, -0.1],
            _ => &[],
        }
    }
}

/// One effect of one trial: its value and standard error (`None` where model §10 leaves them
/// empty: the value with fewer than 2 runs, a cross-fitted standard error with fewer than 2
/// odd runs). Serialised as `[value, se]`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(
    from = "(Option<f64>, Option<f64>)",
    into = "(Option<f64>, Option<f64>)"
)]
pub struct Effect {
    /// The effect, in bits or points.
    pub value: Option<f64>,
    /// Its standard error.
    pub se: Option<f64>,
}

impl From<(Option<f64>, Option<f64>)> for Effect {
    fn from((value, se): (Option<f64>, Option<f64>)) -> Self {
        Effect { value, se }
    }
}

impl From<Effect> for (Option<f64>, Option<f64>) {
    fn from(e: Effect) -> Self {
        (e.value, e.se)
    }
}

/// The index of the first extreme mean (the lowest if `lowest`, else the highest).
fn first_extreme(means: impl Iterator<Item = f64>, lowest: bool) -> usize {
    let mut best: Option<(usize, f64)> = None;
    for (i, v) in means.enumerate() {
        match best {
            Some((_, b)) if !((lowest && v < b) || (!lowest && v > b)) => {}
            _ => best = Some((i, v)),
        }
    }
    best.map_or(0, |(i, _)| i)
}

/// `√(s²_a/n + s²_b/n)` of two estimates over the same number of runs.
fn se_of_difference(a: &Estimate, b: &Estimate) -> Option<f64> {
    match (a.sd, b.sd) {
        (Some(sa), Some(sb)) => {
            let n = a.n as f64;
            Some((sa * sa / n + sb * sb / n).sqrt())
        }
        _ => None,
    }
}

/// What the effects read of one policy's runs, computed once: every measure's estimate over
/// all runs and over the even runs (each the same fold as [`Estimate::of`] of those values).
struct Folded {
    all: [Estimate; Measure::COUNT],
    even: [Estimate; Measure::COUNT],
}

impl Folded {
    /// `p`'s estimates, given those over all its runs (`RunMeasures::estimates` of them).
    fn of(p: &PolicyRuns, all: [Estimate; Measure::COUNT]) -> Folded {
        let mut even = MeasuresFold::default();
        for run in p.runs.iter().step_by(2) {
            even.push(run);
        }
        Folded {
            all,
            even: even.estimates(),
        }
    }
}

/// The learning effect `X̄_K − X̄_1` over all runs.
fn learning(folded: &[Folded], m: Measure) -> Effect {
    let (first, last) = (&folded[0], &folded[folded.len() - 1]);
    let (e1, ek) = (&first.all[m.index()], &last.all[m.index()]);
    Effect {
        value: Some(ek.mean - e1.mean),
        // One policy: the final policy is the first, and the difference is exactly 0.
        se: se_of_difference(e1, ek).map(|s| if folded.len() == 1 { 0.0 } else { s }),
    }
}

/// The cross-fitted extreme: choose on the even runs, measure on the odd ones. `lowest`
/// gives `X̄_K − X̄_{k*}` (rebound), otherwise `X̄_{k*} − X̄_K` (dip).
fn cross_fitted(policies: &[PolicyRuns], folded: &[Folded], m: Measure, lowest: bool) -> Effect {
    let n = policies[0].runs.len();
    if n < 2 {
        return Effect::default();
    }
    let n_odd = n / 2;
    let last = policies.len() - 1;
    let chosen = first_extreme(folded.iter().map(|f| f.even[m.index()].mean), lowest);
    if chosen == last {
        return Effect {
            value: Some(0.0),
            se: (n_odd >= 2).then_some(0.0),
        };
    }
    let (ek, ec) = (
        policies[last].odd_estimate(m),
        policies[chosen].odd_estimate(m),
    );
    let value = if lowest {
        ek.mean - ec.mean
    } else {
        ec.mean - ek.mean
    };
    Effect {
        value: Some(value),
        se: se_of_difference(&ek, &ec),
    }
}

/// The same-runs extreme: choose and measure on all runs.
fn same_runs(folded: &[Folded], m: Measure, lowest: bool) -> Effect {
    let last = folded.len() - 1;
    let chosen = first_extreme(folded.iter().map(|f| f.all[m.index()].mean), lowest);
    let (ek, ec) = (&folded[last].all[m.index()], &folded[chosen].all[m.index()]);
    let value = if lowest {
        ek.mean - ec.mean
    } else {
        ec.mean - ek.mean
    };
    let se = se_of_difference(ek, ec).map(|s| if chosen == last { 0.0 } else { s });
    Effect {
        value: Some(value),
        se,
    }
}

/// Every effect of one trial, in the order of [`EFFECTS`], from its policies `1 … K` in
/// history order (at least one), each with the same number of runs.
pub fn trial_effects(policies: &[PolicyRuns]) -> [Effect; EFFECT_COUNT] {
    let all: Vec<_> = policies
        .iter()
        .map(|p| RunMeasures::estimates(p.runs))
        .collect();
    trial_effects_with(policies, &all)
}

/// [`trial_effects`], given every policy's estimates over all its runs (`all[k]` is
/// [`RunMeasures::estimates`] of `policies[k].runs`, as an evaluation holds them): the same
/// effects bit for bit, without folding every run again.
pub(crate) fn trial_effects_with(
    policies: &[PolicyRuns],
    all: &[[Estimate; Measure::COUNT]],
) -> [Effect; EFFECT_COUNT] {
    assert!(!policies.is_empty(), "a trial has at least one policy");
    assert_eq!(policies.len(), all.len(), "one set of estimates per policy");
    let n = policies[0].runs.len();
    debug_assert!(policies.iter().all(|p| p.runs.len() == n));
    let folded: Vec<Folded> = policies
        .iter()
        .zip(all)
        .map(|(p, &a)| Folded::of(p, a))
        .collect();
    let f = &folded[..];
    EFFECTS.map(|kind| match kind {
        EffectKind::Learning(m) => learning(f, m),
        EffectKind::Rebound(m) => cross_fitted(policies, f, m, true),
        EffectKind::RewardDip => cross_fitted(policies, f, Measure::TotalReward, false),
        EffectKind::ReboundSameRuns(m) => same_runs(f, m, true),
        EffectKind::RewardDipSameRuns => same_runs(f, Measure::TotalReward, false),
    })
}

/// The fraction of trials beyond one threshold.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Beyond {
    /// The threshold (bits or points).
    pub threshold: f64,
    /// The fraction of trials whose effect is strictly beyond it.
    pub fraction: f64,
}

/// One effect over trials (model §10): mean with its 95% CI `mean ± 1.96·sd/√N`, median and
/// quartiles (linear interpolation between order statistics), and the fractions of trials
/// strictly above (and, for learning effects, below) the thresholds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EffectSummary {
    /// The effect's key ([`EffectKind::key`]).
    pub effect: String,
    /// `bits` or `points`.
    pub unit: &'static str,
    /// Trials with a value (trials whose policies have fewer than 2 runs have none).
    pub trials: u64,
    /// Mean over trials.
    pub mean: f64,
    /// Standard deviation over trials (`None` with one trial).
    pub sd: Option<f64>,
    /// Lower end of the 95% CI of the mean (`None` with one trial).
    pub ci_low: Option<f64>,
    /// Upper end of the 95% CI of the mean.
    pub ci_high: Option<f64>,
    /// The median.
    pub median: f64,
    /// The first quartile.
    pub q1: f64,
    /// The third quartile.
    pub q3: f64,
    /// Fractions strictly above each of [`EffectKind::above`].
    pub above: Vec<Beyond>,
    /// Fractions strictly below each of [`EffectKind::below`] (learning effects only).
    pub below: Vec<Beyond>,
}

/// The `p`-quantile of sorted values by linear interpolation between order statistics
/// (`h = (N − 1)·p`; R's and numpy's default).
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    assert!(!sorted.is_empty(), "a quantile of no value");
    let h = (sorted.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// `values` (one per trial, in trial order) summarised over trials; `None` without a value.
pub fn summarize(kind: EffectKind, values: &[f64]) -> Option<EffectSummary> {
    if values.is_empty() {
        return None;
    }
    let est = Estimate::of(values.iter().copied());
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = values.len() as f64;
    let frac = |pred: &dyn Fn(f64) -> bool| values.iter().filter(|&&v| pred(v)).count() as f64 / n;
    let half = est.sd.map(|sd| Z95 * sd / n.sqrt());
    Some(EffectSummary {
        effect: kind.key(),
        unit: kind.unit(),
        trials: est.n,
        mean: est.mean,
        sd: est.sd,
        ci_low: half.map(|h| est.mean - h),
        ci_high: half.map(|h| est.mean + h),
        median: quantile(&sorted, 0.5),
        q1: quantile(&sorted, 0.25),
        q3: quantile(&sorted, 0.75),
        above: kind
            .above()
            .iter()
            .map(|&t| Beyond {
                threshold: t,
                fraction: frac(&|v| v > t),
            })
            .collect(),
        below: kind
            .below()
            .iter()
            .map(|&t| Beyond {
                threshold: t,
                fraction: frac(&|v| v < t),
            })
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs whose every measure is `v[i]` for run `i` (only the measure under test matters).
    fn runs(v: &[f64]) -> Vec<RunMeasures> {
        v.iter()
            .map(|&x| RunMeasures([x; Measure::COUNT]))
            .collect()
    }

    fn policies(all: &[Vec<RunMeasures>]) -> Vec<PolicyRuns<'_>> {
        all.iter()
            .enumerate()
            .map(|(i, r)| PolicyRuns {
                number: i + 1,
                first_move: 3 * i as u64,
                predicted_h_action: 2.0,
                fr_action: None,
                runs: r,
            })
            .collect()
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }

    #[test]
    fn default_ladders() {
        assert_eq!(default_ladder(100), [1, 2, 5, 10, 20, 50, 100]);
        assert_eq!(default_ladder(30), [1, 2, 5, 10, 20, 30]);
        assert_eq!(default_ladder(20), [1, 2, 5, 10, 20]);
        assert_eq!(default_ladder(1), [1]);
        assert_eq!(default_ladder(2), [1, 2]);
        assert_eq!(
            default_ladder(1000),
            [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000]
        );
        assert_eq!(*default_ladder(u64::MAX).last().unwrap(), u64::MAX);
    }

    #[test]
    fn requested_ladders() {
        assert_eq!(parse_ladder("20, 1,5,5").unwrap(), [1, 5, 20]);
        for bad in ["", "1,,2", "0", "x", "-1", "2.5"] {
            assert!(
                matches!(parse_ladder(bad), Err(LadderError::NotARunCount { .. })),
                "{bad}"
            );
        }
        assert_eq!(ladder_for(Some(&[1, 5, 20]), 100).unwrap(), [1, 5, 20, 100]);
        assert_eq!(ladder_for(Some(&[1, 5, 20]), 20).unwrap(), [1, 5, 20]);
        assert_eq!(ladder_for(None, 30).unwrap(), default_ladder(30));
        let e = ladder_for(Some(&[1, 50]), 20).unwrap_err();
        assert_eq!(e, LadderError::AboveRuns { rung: 50, runs: 20 });
        assert!(e.to_string().contains("50 runs is more than the 20 runs"));
    }

    /// Policies where the biased and the cross-fitted rebound disagree by construction:
    /// policy 2 looks lowest on the even runs (mean 1.1) but its odd runs (mean 2.2) lie
    /// above the final policy's (1.9).
    fn hand_built() -> Vec<Vec<RunMeasures>> {
        vec![
            runs(&[3.0, 3.0, 3.0, 3.0]),
            runs(&[1.0, 2.0, 1.2, 2.4]),
            runs(&[1.9, 1.8, 1.9, 2.0]),
        ]
    }

    #[test]
    fn cross_fitting_on_hand_built_runs() {
        let all = hand_built();
        let e = trial_effects(&policies(&all));
        let get = |k: EffectKind| e[EFFECTS.iter().position(|&x| x == k).unwrap()];
        // Same runs: the lowest mean is policy 2 (1.65); 1.9 − 1.65 = 0.25, SE from the
        // sample variances over all 4 runs: √(1.31/3/4 + 0.02/3/4).
        let biased = get(EffectKind::ReboundSameRuns(Measure::HState));
        close(biased.value.unwrap(), 0.25);
        close(biased.se.unwrap(), (1.31f64 / 12.0 + 0.02 / 12.0).sqrt());
        // Cross-fitted: policy 2 is chosen on the even runs (1.1) and measured on the odd
        // ones (2.2); the final policy's odd runs average 1.9: 1.9 − 2.2 = −0.3, SE
        // √(0.02/2 + 0.08/2).
        let cf = get(EffectKind::Rebound(Measure::HState));
        close(cf.value.unwrap(), -0.3);
        close(cf.se.unwrap(), 0.05f64.sqrt());
        assert!(biased.value.unwrap() > cf.value.unwrap());
        // The reward dip chooses the highest: policy 1 on both halves, 3 − 1.9 = 1.1 (no
        // spread in policy 1: SE from the final policy alone).
        let dip = get(EffectKind::RewardDip);
        close(dip.value.unwrap(), 3.0 - 1.9);
        close(dip.se.unwrap(), 0.01f64.sqrt());
        close(get(EffectKind::RewardDipSameRuns).value.unwrap(), 3.0 - 1.9);
        // Learning: 1.9 − 3.0 over all runs.
        let l = get(EffectKind::Learning(Measure::HAction));
        close(l.value.unwrap(), 1.9 - 3.0);
        close(l.se.unwrap(), (0.02f64 / 3.0 / 4.0).sqrt());
    }

    #[test]
    fn a_final_minimum_gives_zero_and_few_runs_give_empty_cells() {
        // The final policy is lowest on the even runs: rebound 0 with SE 0.
        let all = vec![runs(&[3.0, 3.1, 2.9, 3.0]), runs(&[1.0, 5.0, 1.0, 5.0])];
        let e = trial_effects(&policies(&all));
        assert_eq!(
            e[6],
            Effect {
                value: Some(0.0),
                se: Some(0.0)
            }
        );
        // Two runs: one odd run, no standard error; one run: no value at all.
        let two = vec![runs(&[3.0, 3.0]), runs(&[1.0, 3.0]), runs(&[2.0, 2.0])];
        let e = trial_effects(&policies(&two));
        assert_eq!(e[6].value, Some(-1.0));
        assert_eq!(e[6].se, None);
        let one = vec![runs(&[3.0]), runs(&[1.0])];
        let e = trial_effects(&policies(&one));
        assert_eq!(e[6], Effect::default());
        assert_eq!(e[0].value, Some(-2.0));
        assert_eq!(e[0].se, None);
        assert_eq!(e[9].value, Some(0.0));
        // One policy: every difference is exactly 0.
        let single = vec![runs(&[1.0, 2.0, 3.0, 4.0])];
        for x in trial_effects(&policies(&single)) {
            assert_eq!(
                x,
                Effect {
                    value: Some(0.0),
                    se: Some(0.0)
                }
            );
        }
    }

    /// A fixed-seed standard normal (splitmix64, Box–Muller): no dependency for a test.
    struct Normal(u64);
    impl Normal {
        fn uniform(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^= z >> 31;
            ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        }
        fn next(&mut self) -> f64 {
            let (u, v) = (self.uniform(), self.uniform());
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        }
    }

    #[test]
    fn cross_fitted_rebound_is_unbiased_when_no_policy_differs() {
        // 2000 trials of 10 policies whose 20 runs all come from one distribution
        // (mean 2 bits, sd 0.1): the true rebound and dip are 0.
        let mut g = Normal(7);
        let (trials, k, n) = (2000, 10, 20);
        let mut cf = Vec::new();
        let mut biased = Vec::new();
        let mut dip = Vec::new();
        let mut learn = Vec::new();
        for _ in 0..trials {
            let all: Vec<Vec<RunMeasures>> = (0..k)
                .map(|_| runs(&(0..n).map(|_| 2.0 + 0.1 * g.next()).collect::<Vec<_>>()))
                .collect();
            let e = trial_effects(&policies(&all));
            cf.push(e[6].value.unwrap());
            dip.push(e[8].value.unwrap());
            biased.push(e[9].value.unwrap());
            learn.push(e[0].value.unwrap());
        }
        let s = |v: &[f64], kind| summarize(kind, v).unwrap();
        for (name, sum) in [
            ("rebound", s(&cf, EffectKind::Rebound(Measure::HState))),
            ("dip", s(&dip, EffectKind::RewardDip)),
            ("learning", s(&learn, EffectKind::Learning(Measure::HState))),
        ] {
            let (lo, hi) = (sum.ci_low.unwrap(), sum.ci_high.unwrap());
            assert!(lo <= 0.0 && 0.0 <= hi, "{name}: 0 outside [{lo}, {hi}]");
        }
        // The same-runs rebound is never negative here (the minimum is at most the final
        // mean) and its CI lies far above 0: E[X̄_K − min] ≈ 1.54 · 0.1/√20 ≈ 0.034 bits.
        let b = s(&biased, EffectKind::ReboundSameRuns(Measure::HState));
        assert!(b.ci_low.unwrap() > 0.02, "{b:?}");
        assert!(biased.iter().all(|&v| v >= 0.0));
    }

    #[test]
    fn power_rungs_decide_on_the_first_runs() {
        // Policy 2 is lower than policy 1 on runs 0–1 only; more runs dilute it.
        let p1 = runs(&[2.0, 2.0, 2.0, 2.0, 2.0, 2.0]);
        let p2 = runs(&[1.0, 1.0, 2.0, 2.0, 2.0, 2.0]);
        let all = vec![p1, p2];
        let ps = policies(&all);
        assert_eq!(findings_at(&ps, 2)[0], Some(true));
        assert_eq!(findings_at(&ps, 6)[0], Some(false));
        // The rung at n is decide() on all runs, exactly.
        let full: Vec<PolicyPoint> = ps.iter().map(|p| p.point_at(6)).collect();
        let holds: Vec<Option<bool>> = findings::decide(&full).iter().map(|f| f.holds).collect();
        assert_eq!(findings_at(&ps, 6).to_vec(), holds);
        let rungs = power_findings(&ps, &[1, 2, 6], 6);
        assert_eq!(rungs.len(), 2);
        assert_eq!(rungs[1], findings_at(&ps, 2));
    }

    #[test]
    fn power_findings_are_the_findings_at_each_rung() {
        // Policies whose measures differ run by run and measure by measure, so that the
        // findings change along the ladder; rungs unsorted, repeated, at and above the runs.
        let mut g = Normal(11);
        for trial in 0..200 {
            let k = 1 + trial % 7;
            let all: Vec<Vec<RunMeasures>> = (0..k)
                .map(|p| {
                    (0..12)
                        .map(|_| {
                            RunMeasures(std::array::from_fn(|m| {
                                2.0 - 0.1 * p as f64 * (m % 3) as f64 + 0.3 * g.next()
                            }))
                        })
                        .collect()
                })
                .collect();
            let mut ps = policies(&all);
            for (i, p) in ps.iter_mut().enumerate() {
                p.fr_action = [Some(3), Some(1), None][i % 3];
                p.predicted_h_action = 1.5 + 0.2 * i as f64;
            }
            let ladder = [5, 1, 12, 2, 5, 11, 3, 20];
            let expected: Vec<[Option<bool>; 7]> = ladder
                .iter()
                .filter(|&&r| r < 12)
                .map(|&r| findings_at(&ps, r as usize))
                .collect();
            assert_eq!(power_findings(&ps, &ladder, 12), expected);
            assert_eq!(power_findings(&ps, &ladder, 40).len(), ladder.len());
            assert_eq!(
                *power_findings(&ps, &ladder, 40).last().unwrap(),
                findings_at(&ps, 12)
            );
        }
    }

    #[test]
    fn over_trial_statistics() {
        let v = [0.3, -0.2, 0.0, 0.06, 0.11, -0.07];
        let s = summarize(EffectKind::Learning(Measure::HState), &v).unwrap();
        assert_eq!(s.trials, 6);
        close(s.mean, 0.2 / 6.0);
        // Sorted: −0.2, −0.07, 0, 0.06, 0.11, 0.3; h = 5p.
        close(s.median, 0.03);
        close(s.q1, -0.07 + 0.25 * 0.07);
        close(s.q3, 0.06 + 0.75 * 0.05);
        let f: Vec<f64> = s.above.iter().map(|b| b.fraction).collect();
        assert_eq!(f, [3.0 / 6.0, 3.0 / 6.0, 2.0 / 6.0]);
        let f: Vec<f64> = s.below.iter().map(|b| b.fraction).collect();
        assert_eq!(f, [2.0 / 6.0, 1.0 / 6.0]);
        let sd = s.sd.unwrap();
        close(s.ci_high.unwrap() - s.mean, 1.96 * sd / 6f64.sqrt());
        // Reward effects use point thresholds; other effects have no "below".
        let r = summarize(EffectKind::RewardDip, &[5.0, 20.0, 60.0]).unwrap();
        let f: Vec<(f64, f64)> = r.above.iter().map(|b| (b.threshold, b.fraction)).collect();
        assert_eq!(f, [(0.0, 1.0), (10.0, 2.0 / 3.0), (50.0, 1.0 / 3.0)]);
        assert!(r.below.is_empty());
        let one = summarize(EffectKind::RewardDip, &[4.0]).unwrap();
        assert_eq!(
            (one.sd, one.ci_low, one.median, one.q3),
            (None, None, 4.0, 4.0)
        );
        assert!(summarize(EffectKind::RewardDip, &[]).is_none());
    }

    #[test]
    fn effects_serialise_as_pairs() {
        let e = Effect {
            value: Some(0.5),
            se: None,
        };
        let text = serde_json::to_string(&e).unwrap();
        assert_eq!(text, "[0.5,null]");
        assert_eq!(serde_json::from_str::<Effect>(&text).unwrap(), e);
    }
}
