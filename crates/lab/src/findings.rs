//! The paper's findings as checks (model §9), defined by the roles of policies rather than by
//! their numbers. This is the only implementation: `reproduce`, the report and studies all
//! call [`decide`].

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use crate::measures::Measure;
use crate::stats::Estimate;

/// The findings' identifiers, in the order [`decide`] returns them.
pub const FINDING_IDS: [&str; 7] = ["C1", "C2s", "C2a", "C3", "C4", "C5", "C6"];

/// Policies adopted before this move count as "early" in C5 (the paper's first four
/// policies covered moves 0–12).
pub const C5_EARLY_BEFORE: u64 = 13;

/// What the findings need to know of one evaluated policy.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyPoint {
    /// The policy's number in its history, from 1.
    pub number: usize,
    /// The first move it was in effect.
    pub first_move: u64,
    /// Each measure over the policy's runs, indexed by [`Measure::index`].
    pub measures: [Estimate; Measure::COUNT],
    /// The uniform-state prediction of `H(A)` (bits).
    pub predicted_h_action: f64,
    /// The action index of state FR (2) under this policy, `None` for RAND.
    pub fr_action: Option<usize>,
}

impl PolicyPoint {
    fn mean(&self, m: Measure) -> f64 {
        self.measures[m.index()].mean
    }
    fn se(&self, m: Measure) -> f64 {
        self.measures[m.index()].se()
    }
}

/// One finding decided for one trial (as `findings.json` holds it: `Cow`, so that it is
/// also the type read back).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Finding {
    /// `C1`, `C2s`, `C2a`, `C3`, `C4`, `C5` or `C6`.
    pub id: Cow<'static, str>,
    /// What the finding claims.
    pub claim: Cow<'static, str>,
    /// Whether the finding applies to this trial (only C6 can fail to apply).
    pub applies: bool,
    /// Whether it holds; `None` when it does not apply.
    pub holds: Option<bool>,
    /// The numbers that decide it, in words.
    pub evidence: String,
}

/// `X` is higher at `j` than at `k`: `X̄_j − X̄_k > 2·√(SE_j² + SE_k²)`.
pub fn higher(j: &PolicyPoint, k: &PolicyPoint, m: Measure) -> bool {
    j.mean(m) - k.mean(m) > 2.0 * j.se(m).hypot(k.se(m))
}

/// `X` is lower at `j` than at `k`.
pub fn lower(j: &PolicyPoint, k: &PolicyPoint, m: Measure) -> bool {
    higher(k, j, m)
}

fn show(p: &PolicyPoint, m: Measure) -> String {
    let e = &p.measures[m.index()];
    if e.sd.is_some() {
        format!(
            "{} {:.4} (SE {:.4}) at policy {}",
            m.label(),
            e.mean,
            e.se(),
            p.number
        )
    } else {
        format!("{} {:.4} at policy {}", m.label(), e.mean, p.number)
    }
}

fn finding(id: &'static str, claim: &'static str, holds: bool, evidence: String) -> Finding {
    Finding {
        id: id.into(),
        claim: claim.into(),
        applies: true,
        holds: Some(holds),
        evidence,
    }
}

/// The first index of the extreme mean of `m` (the minimum if `min`, else the maximum).
fn extreme(policies: &[PolicyPoint], m: Measure, min: bool) -> usize {
    let mut best = 0;
    for (i, p) in policies.iter().enumerate() {
        let (v, b) = (p.mean(m), policies[best].mean(m));
        if (min && v < b) || (!min && v > b) {
            best = i;
        }
    }
    best
}

/// `format!` when `$explain`, else an empty string (a study decides findings for every
/// trial and rung and never shows their evidence).
macro_rules! text {
    ($explain:expr, $($arg:tt)*) => {
        if $explain { format!($($arg)*) } else { String::new() }
    };
}

fn rebound(
    policies: &[PolicyPoint],
    m: Measure,
    (id, claim): (&'static str, &'static str),
    explain: bool,
) -> Finding {
    let lo = extreme(policies, m, true);
    let at_min = &policies[lo];
    match policies[lo + 1..].iter().find(|p| higher(p, at_min, m)) {
        Some(j) => finding(
            id,
            claim,
            true,
            text!(
                explain,
                "lowest {}; higher later: {}",
                show(at_min, m),
                show(j, m)
            ),
        ),
        None => finding(
            id,
            claim,
            false,
            text!(
                explain,
                "lowest {}; no later policy is higher",
                show(at_min, m)
            ),
        ),
    }
}

/// Decides C1, C2s, C2a, C3, C4, C5 and C6 for one trial's policies `1 … K`, in history
/// order (at least one).
pub fn decide(policies: &[PolicyPoint]) -> Vec<Finding> {
    decide_with(policies, true)
}

/// Whether each finding of [`decide`] holds (`None` where it does not apply), in its order,
/// without building the evidence texts.
pub fn holds(policies: &[PolicyPoint]) -> [Option<bool>; 7] {
    let mut out = [None; 7];
    for (slot, f) in out.iter_mut().zip(decide_with(policies, false)) {
        *slot = f.holds;
    }
    out
}

/// [`decide`], with empty evidence unless `explain`.
pub(crate) fn decide_with(policies: &[PolicyPoint], explain: bool) -> Vec<Finding> {
    assert!(!policies.is_empty(), "a trial has at least one policy");
    let first = &policies[0];
    let last = policies.last().expect("non-empty");
    let (hs, ha) = (Measure::HState, Measure::HAction);
    let mut out = Vec::with_capacity(7);

    const C1: &str = "learning first lowers entropy: some policy k > 1 has both H(S) and H(A) lower than policy 1";
    out.push(
        match policies[1..]
            .iter()
            .find(|k| lower(k, first, hs) && lower(k, first, ha))
        {
            Some(k) => finding(
                "C1",
                C1,
                true,
                text!(
                    explain,
                    "{} < {}; {} < {}",
                    show(k, hs),
                    show(first, hs),
                    show(k, ha),
                    show(first, ha)
                ),
            ),
            None => finding(
                "C1",
                C1,
                false,
                text!(
                    explain,
                    "no policy lowers both below {}, {}",
                    show(first, hs),
                    show(first, ha)
                ),
            ),
        },
    );

    out.push(rebound(
        policies,
        hs,
        (
            "C2s",
            "state entropy rebounds: a policy after the one of lowest H(S) has higher H(S)",
        ),
        explain,
    ));
    out.push(rebound(
        policies,
        ha,
        (
            "C2a",
            "action entropy rebounds: a policy after the one of lowest H(A) has higher H(A)",
        ),
        explain,
    ));

    const C3: &str = "reward peaks before the end: the policy of highest total reward is not the final one, and its reward is higher than the final policy's";
    let tr = Measure::TotalReward;
    let top = &policies[extreme(policies, tr, false)];
    let holds = top.number < last.number && higher(top, last, tr);
    out.push(finding(
        "C3",
        C3,
        holds,
        text!(
            explain,
            "highest {}; final {}",
            show(top, tr),
            show(last, tr)
        ),
    ));

    const C4: &str = "the binning decides the direction: H(R0) is lower and H(R2) higher at the final policy than at policy 1";
    let (r0, r2) = (Measure::HR0, Measure::HR2);
    let holds = lower(last, first, r0) && higher(last, first, r2);
    out.push(finding(
        "C4",
        C4,
        holds,
        text!(
            explain,
            "{} vs {}; {} vs {}",
            show(last, r0),
            show(first, r0),
            show(last, r2),
            show(first, r2)
        ),
    ));

    const C5: &str = "the uniform-state prediction of H(A) holds for the policies adopted before move 13 (within 0.05 + 2 SE) and fails for the final policy (off by more than 0.1 + 2 SE)";
    let gap = |p: &PolicyPoint| (p.mean(ha) - p.predicted_h_action).abs();
    let early: Vec<&PolicyPoint> = policies
        .iter()
        .filter(|p| p.first_move < C5_EARLY_BEFORE)
        .collect();
    let worst_early = early
        .iter()
        .copied()
        .find(|p| gap(p) > 0.05 + 2.0 * p.se(ha));
    let final_off = gap(last) > 0.1 + 2.0 * last.se(ha);
    let early_text = match worst_early {
        Some(p) => text!(
            explain,
            "policy {} (adopted at move {}) is off by {:.4} (> {:.4})",
            p.number,
            p.first_move,
            gap(p),
            0.05 + 2.0 * p.se(ha)
        ),
        None => text!(
            explain,
            "{} early policies within their bounds (largest gap {:.4})",
            early.len(),
            early.iter().map(|p| gap(p)).fold(0.0, f64::max)
        ),
    };
    out.push(finding(
        "C5",
        C5,
        worst_early.is_none() && final_off,
        text!(explain,
            "{early_text}; final policy {}: observed H(A) {:.4}, predicted {:.4}, gap {:.4} vs bound {:.4}",
            last.number,
            last.mean(ha),
            last.predicted_h_action,
            gap(last),
            0.1 + 2.0 * last.se(ha)
        ),
    ));

    const C6: &str = "the FR mechanism: where FR's action first goes from A to L, total reward falls and H(S) rises";
    const A: usize = 3;
    const L: usize = 1;
    let change = policies
        .windows(2)
        .find(|w| w[0].fr_action == Some(A) && w[1].fr_action == Some(L));
    out.push(match change {
        None => Finding {
            id: "C6".into(),
            claim: C6.into(),
            applies: false,
            holds: None,
            evidence: "no change of FR from A to L in this trial".into(),
        },
        Some(w) => {
            let (j, k) = (&w[0], &w[1]);
            finding(
                "C6",
                C6,
                lower(k, j, tr) && higher(k, j, hs),
                text!(
                    explain,
                    "{} -> {}; {} -> {}",
                    show(j, tr),
                    show(k, tr),
                    show(j, hs),
                    show(k, hs)
                ),
            )
        }
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A policy with exact (n = 1) values of H(S), H(A), total reward, H(R0), H(R2).
    fn point(number: usize, first_move: u64, hs: f64, ha: f64, tr: f64) -> PolicyPoint {
        let e = |v: f64| Estimate {
            n: 1,
            mean: v,
            sd: None,
        };
        let mut measures = [e(0.0); Measure::COUNT];
        measures[Measure::HState.index()] = e(hs);
        measures[Measure::HAction.index()] = e(ha);
        measures[Measure::TotalReward.index()] = e(tr);
        PolicyPoint {
            number,
            first_move,
            measures,
            predicted_h_action: ha,
            fr_action: None,
        }
    }

    fn with_se(mut p: PolicyPoint, m: Measure, sd: f64, n: u64) -> PolicyPoint {
        let e = &mut p.measures[m.index()];
        e.n = n;
        e.sd = Some(sd);
        p
    }

    fn get<'a>(f: &'a [Finding], id: &str) -> &'a Finding {
        f.iter().find(|x| x.id == id).unwrap()
    }

    /// A trial shaped like the paper's: entropy falls to policy 5 and rises after; reward
    /// peaks at 6; FR goes A -> L at 6 -> 7.
    fn paper_like() -> Vec<PolicyPoint> {
        let rows = [
            (0, 3.0, 2.32, 20.0),
            (6, 2.8, 2.2, 40.0),
            (8, 2.6, 2.0, 60.0),
            (11, 2.4, 1.8, 80.0),
            (13, 1.5, 1.0, 120.0),
            (14, 1.6, 0.9, 150.0),
            (66, 2.0, 1.2, 110.0),
            (92, 2.1, 1.3, 100.0),
        ];
        let mut v: Vec<PolicyPoint> = rows
            .iter()
            .enumerate()
            .map(|(i, &(m, hs, ha, tr))| point(i + 1, m, hs, ha, tr))
            .collect();
        for p in &mut v[2..6] {
            p.fr_action = Some(3);
        }
        for p in &mut v[6..] {
            p.fr_action = Some(1);
        }
        // R0 falls and R2 rises from first to last.
        v[0].measures[Measure::HR0.index()].mean = 0.9;
        v[7].measures[Measure::HR0.index()].mean = 0.5;
        v[0].measures[Measure::HR2.index()].mean = 1.0;
        v[7].measures[Measure::HR2.index()].mean = 2.5;
        // The final policy departs from its prediction.
        v[7].predicted_h_action = 1.8;
        v
    }

    #[test]
    fn all_hold_on_a_paper_like_trial() {
        let f = decide(&paper_like());
        for x in &f {
            assert_eq!(x.holds, Some(true), "{}: {}", x.id, x.evidence);
        }
    }

    #[test]
    fn c1_fails_when_no_policy_lowers_both() {
        let mut v = paper_like();
        for p in &mut v[1..] {
            p.measures[Measure::HAction.index()].mean = 2.5;
        }
        assert_eq!(get(&decide(&v), "C1").holds, Some(false));
        // Lower H(S) alone is not enough either.
        let v = vec![point(1, 0, 3.0, 2.0, 1.0), point(2, 5, 2.0, 2.0, 1.0)];
        assert_eq!(get(&decide(&v), "C1").holds, Some(false));
    }

    #[test]
    fn c1_respects_standard_errors() {
        let v = vec![
            with_se(
                with_se(point(1, 0, 3.0, 2.0, 1.0), Measure::HState, 1.0, 4),
                Measure::HAction,
                1.0,
                4,
            ),
            point(2, 5, 2.1, 1.1, 1.0),
        ];
        // Differences 0.9 < 2 · 0.5: not lower.
        assert_eq!(get(&decide(&v), "C1").holds, Some(false));
        let v = vec![v[0].clone(), point(2, 5, 1.9, 0.9, 1.0)];
        assert_eq!(get(&decide(&v), "C1").holds, Some(true));
    }

    #[test]
    fn c2_needs_a_later_rise() {
        let mut v = paper_like();
        // Make the minimum of H(S) the final policy: no rebound.
        v[7].measures[Measure::HState.index()].mean = 1.0;
        assert_eq!(get(&decide(&v), "C2s").holds, Some(false));
        assert_eq!(get(&decide(&v), "C2a").holds, Some(true));
        // A rise before the minimum does not count.
        let w = vec![
            point(1, 0, 2.0, 2.0, 0.0),
            point(2, 1, 3.0, 1.5, 0.0),
            point(3, 2, 1.0, 1.0, 0.0),
        ];
        let f = decide(&w);
        assert_eq!(get(&f, "C2s").holds, Some(false));
        assert_eq!(get(&f, "C2a").holds, Some(false));
    }

    #[test]
    fn c3_needs_the_peak_before_the_end() {
        let mut v = paper_like();
        v[7].measures[Measure::TotalReward.index()].mean = 200.0;
        assert_eq!(get(&decide(&v), "C3").holds, Some(false));
        // A peak before the end that is not significantly higher fails too.
        let mut v = paper_like();
        for p in &mut v {
            let m = p.measures[Measure::TotalReward.index()].mean;
            *p = with_se(p.clone(), Measure::TotalReward, 100.0, 4);
            p.measures[Measure::TotalReward.index()].mean = m;
        }
        assert_eq!(get(&decide(&v), "C3").holds, Some(false));
    }

    #[test]
    fn c4_needs_both_directions() {
        let mut v = paper_like();
        v[7].measures[Measure::HR2.index()].mean = 0.5;
        assert_eq!(get(&decide(&v), "C4").holds, Some(false));
        let mut v = paper_like();
        v[7].measures[Measure::HR0.index()].mean = 0.95;
        assert_eq!(get(&decide(&v), "C4").holds, Some(false));
    }

    #[test]
    fn c5_early_and_late() {
        let mut v = paper_like();
        // An early policy (adopted at move 11) off its prediction by 0.06 > 0.05.
        v[3].predicted_h_action += 0.06;
        assert_eq!(get(&decide(&v), "C5").holds, Some(false));
        // ... but within 0.05 + 2 SE when its SE is 0.01.
        let mut w = paper_like();
        w[3].predicted_h_action += 0.06;
        w[3] = with_se(w[3].clone(), Measure::HAction, 0.02, 4);
        assert_eq!(get(&decide(&w), "C5").holds, Some(true));
        // The final policy matching its prediction fails C5.
        let mut v = paper_like();
        v[7].predicted_h_action = v[7].measures[Measure::HAction.index()].mean + 0.09;
        assert_eq!(get(&decide(&v), "C5").holds, Some(false));
    }

    #[test]
    fn c6_applies_only_with_an_a_to_l_change() {
        let mut v = paper_like();
        for p in &mut v {
            p.fr_action = Some(3);
        }
        let f = decide(&v);
        let c6 = get(&f, "C6");
        assert!(!c6.applies);
        assert_eq!(c6.holds, None);
        // The change applies but reward rises: fails.
        let mut v = paper_like();
        v[6].measures[Measure::TotalReward.index()].mean = 160.0;
        let f = decide(&v);
        assert!(get(&f, "C6").applies);
        assert_eq!(get(&f, "C6").holds, Some(false));
        // State entropy falls instead of rising: fails.
        let mut v = paper_like();
        v[6].measures[Measure::HState.index()].mean = 1.55;
        assert_eq!(get(&decide(&v), "C6").holds, Some(false));
    }

    #[test]
    fn a_single_policy_trial_is_decided_without_panic() {
        let f = decide(&[point(1, 0, 2.0, 2.3, 10.0)]);
        assert_eq!(f.len(), 7);
        assert_eq!(get(&f, "C1").holds, Some(false));
        assert_eq!(get(&f, "C3").holds, Some(false));
    }
}
