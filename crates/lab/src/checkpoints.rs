//! The "checkpoints" result kind (issue 17): a sequence of frozen policies of one training
//! run — any agent's, on any environment with discrete states and actions — each evaluated
//! by `runs` frozen runs of `moves` moves, analysed as a study of one trial: per-run measures,
//! the summary per checkpoint, the effects of model §10 and the generalised findings C1–C4 of
//! model §9 (C5 and C6 name moves and states of the robot, and are left out).
//!
//! The runs themselves come from the caller (the Python protocol steps the environment) or,
//! for robot policies on the robot's world, from [`evaluate_robot`], the lab's own
//! evaluation kernel. Either way checkpoint `c` (from 1; checkpoint 1 is the untrained
//! policy) and run `r` draw from the streams of `(seed, trial, c, r)`
//! ([`StreamPath::Checkpoint`], model §8), so the numbers do not depend on how the policies
//! were produced. The files are written and read back by [`crate::results::checkpoints`].

use std::collections::BTreeMap;

use entrobot_sim::{Policy, SensorState, Stream, StreamKind, StreamPath, stream_seed};
use rand::Rng;
use rand_xoshiro::rand_core::SeedableRng;
use serde::{Deserialize, Serialize};

use crate::config::{EvaluatedPolicies, ExperimentConfig};
use crate::effects::{EFFECT_COUNT, EFFECTS, Effect, PolicyRuns, trial_effects};
use crate::experiment::evaluate_policies;
use crate::findings::{self, Finding, PolicyPoint};
use crate::measures::{Measure, RunMeasures, predict};

/// The result kind written in `manifest.json`.
pub const KIND: &str = "checkpoints";

/// The findings that generalise beyond the robot, in order.
pub const GENERAL_FINDINGS: [&str; 5] = ["C1", "C2s", "C2a", "C3", "C4"];

/// One checkpoint: a frozen policy and its runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckpointRuns {
    /// The checkpoint's number, from 1 (1 is the untrained policy).
    pub checkpoint: u64,
    /// The training step at which the policy was frozen (0 for checkpoint 1).
    pub step: u64,
    /// The robot policy spec when the policy is one (`none=F,FL=R,…`), else `None`.
    #[serde(default)]
    pub spec: Option<String>,
    /// The uniform-state prediction of `H(A)` over the states met by any checkpoint (bits).
    pub predicted_h_action: f64,
    /// `log2` of the number of those states.
    pub predicted_h_state: f64,
    /// The measures of each run, run 0 first, in the order of [`Measure::ALL`]; `None` for a
    /// measure that is not measured (`H_R1` outside the robot's world).
    pub runs: Vec<[Option<f64>; Measure::COUNT]>,
}

/// A whole checkpoints result: what was run and every run's measures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Checkpoints {
    /// The master seed.
    pub seed: u64,
    /// The trial index of the streams (0 unless given).
    pub trial: u64,
    /// Frozen runs per checkpoint.
    pub runs: u64,
    /// Moves (environment steps) per run.
    pub moves: u64,
    /// What the environment was (its id or class name).
    pub env: String,
    /// How states and rewards were made discrete, by name (`state`, `R0`, `R2`, …).
    pub binnings: BTreeMap<String, String>,
    /// How many distinct states the runs of all checkpoints met.
    pub states_met: u64,
    /// The checkpoints in order.
    pub checkpoints: Vec<CheckpointRuns>,
}

/// A checkpoints result that cannot be analysed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct CheckpointsError(pub String);

fn bad(msg: impl Into<String>) -> CheckpointsError {
    CheckpointsError(msg.into())
}

impl Checkpoints {
    /// Which measures are measured (the same in every run of every checkpoint).
    pub fn measured(&self) -> [bool; Measure::COUNT] {
        let first = self.checkpoints.first().and_then(|c| c.runs.first());
        std::array::from_fn(|i| first.is_some_and(|r| r[i].is_some()))
    }

    /// Checks what the analysis relies on; the message names the checkpoint, run and measure.
    pub fn validate(&self) -> Result<(), CheckpointsError> {
        if self.runs == 0 {
            return Err(bad("runs = 0: every checkpoint needs at least one run"));
        }
        if self.moves == 0 {
            return Err(bad("moves = 0: a run needs at least one move"));
        }
        if self.checkpoints.is_empty() {
            return Err(bad(
                "no checkpoints: the protocol needs at least one policy",
            ));
        }
        let measured = self.measured();
        for required in [Measure::TotalReward, Measure::HState, Measure::HAction] {
            if !measured[required.index()] {
                return Err(bad(format!("{} is not measured", required.key())));
            }
        }
        let mut last_step = 0;
        for (i, c) in self.checkpoints.iter().enumerate() {
            let at = format!("checkpoint {}", c.checkpoint);
            if c.checkpoint != i as u64 + 1 {
                return Err(bad(format!(
                    "{at}: checkpoints must be numbered 1, 2, … in order (expected {})",
                    i + 1
                )));
            }
            if c.step < last_step {
                return Err(bad(format!(
                    "{at}: step {} is before the previous checkpoint's step {last_step}",
                    c.step
                )));
            }
            last_step = c.step;
            if c.runs.len() as u64 != self.runs {
                return Err(bad(format!(
                    "{at}: {} runs, expected runs = {}",
                    c.runs.len(),
                    self.runs
                )));
            }
            for (name, v) in [
                ("predicted_H_action", c.predicted_h_action),
                ("predicted_H_state", c.predicted_h_state),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(bad(format!("{at}: {name} = {v} is not a finite entropy")));
                }
            }
            for (r, run) in c.runs.iter().enumerate() {
                for m in Measure::ALL {
                    let v = run[m.index()];
                    if v.is_some() != measured[m.index()] {
                        return Err(bad(format!(
                            "{at}, run {r}: {} is measured in some runs and not in others",
                            m.key()
                        )));
                    }
                    let Some(v) = v else { continue };
                    let ok = v.is_finite() && (m == Measure::TotalReward || v >= 0.0);
                    if !ok {
                        return Err(bad(format!(
                            "{at}, run {r}: {} = {v} is not a finite {}",
                            m.key(),
                            if m == Measure::TotalReward {
                                "number"
                            } else {
                                "entropy"
                            }
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    /// The runs as the lab's [`RunMeasures`] (an unmeasured measure reads 0; its effects and
    /// summary cells are dropped by [`Analysis`]).
    fn run_measures(&self) -> Vec<Vec<RunMeasures>> {
        self.checkpoints
            .iter()
            .map(|c| {
                c.runs
                    .iter()
                    .map(|r| RunMeasures(r.map(|v| v.unwrap_or(0.0))))
                    .collect()
            })
            .collect()
    }
}

/// The analysis of a checkpoints result.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Which measures were measured.
    pub measured: [bool; Measure::COUNT],
    /// Every measure of every checkpoint, over its runs (`None` where not measured).
    pub points: Vec<PolicyPoint>,
    /// The effects of model §10 in the order of [`EFFECTS`] (empty for unmeasured measures).
    pub effects: [Effect; EFFECT_COUNT],
    /// C1, C2s, C2a, C3 and C4, decided by model §9's "higher" rule.
    pub findings: Vec<Finding>,
}

/// Analyses a valid checkpoints result.
pub fn analyse(c: &Checkpoints) -> Result<Analysis, CheckpointsError> {
    c.validate()?;
    let measured = c.measured();
    let runs = c.run_measures();
    let policies: Vec<PolicyRuns> = c
        .checkpoints
        .iter()
        .zip(&runs)
        .map(|(cp, runs)| PolicyRuns {
            number: cp.checkpoint as usize,
            first_move: cp.step,
            predicted_h_action: cp.predicted_h_action,
            fr_action: None,
            runs,
        })
        .collect();
    let points: Vec<PolicyPoint> = policies.iter().map(|p| p.point_at(p.runs.len())).collect();
    let mut effects = trial_effects(&policies);
    for (e, kind) in effects.iter_mut().zip(EFFECTS) {
        if !measured[kind.measure().index()] {
            *e = Effect::default();
        }
    }
    let c4_measured = measured[Measure::HR0.index()] && measured[Measure::HR2.index()];
    let findings = findings::decide(&points)
        .into_iter()
        .filter(|f| GENERAL_FINDINGS.contains(&f.id.as_ref()))
        .filter(|f| f.id != "C4" || c4_measured)
        .collect();
    Ok(Analysis {
        measured,
        points,
        effects,
        findings,
    })
}

/// The seed of episode `episode` (from 0) of run `run` of checkpoint `checkpoint`: the
/// successive draws of the run's world stream ([`StreamPath::Checkpoint`]), halved to
/// `[0, 2^63)` so that any environment takes them as `reset(seed=…)`.
pub fn episode_seeds(seed: u64, trial: u64, checkpoint: u64, run: u64, count: usize) -> Vec<u64> {
    let path = StreamPath::Checkpoint {
        trial,
        checkpoint,
        run,
    };
    let mut s = Stream::seed_from_u64(stream_seed(seed, StreamKind::World, path));
    (0..count).map(|_| s.next_u64() >> 1).collect()
}

/// The seed of the agent stream (a stochastic policy's own draws) of run `run` of
/// checkpoint `checkpoint`.
pub fn agent_seed(seed: u64, trial: u64, checkpoint: u64, run: u64) -> u64 {
    let path = StreamPath::Checkpoint {
        trial,
        checkpoint,
        run,
    };
    stream_seed(seed, StreamKind::Agent, path)
}

/// Evaluates robot policies as checkpoints `1 … K` of trial `trial` by the lab's evaluation
/// kernel, `config.evaluation.runs` runs of `config.evaluation.moves` moves each (exactly the
/// runs `entrobot reproduce` makes with `evaluation.policies = "checkpoints"`), with the
/// uniform-state prediction over the states met by any checkpoint's runs.
pub fn evaluate_robot(
    config: &ExperimentConfig,
    trial: u64,
    policies: &[(u64, Policy)],
    env: &str,
) -> Checkpoints {
    let mut config = config.clone();
    config.evaluation.policies = EvaluatedPolicies::Checkpoints;
    let numbered: Vec<(u64, &Policy)> = policies
        .iter()
        .enumerate()
        .map(|(i, (_, p))| (i as u64 + 1, p))
        .collect();
    let evals = evaluate_policies(&config, trial, &numbered);
    let mut visited = vec![false; SensorState::COUNT];
    for e in &evals {
        for (v, &n) in visited.iter_mut().zip(&e.state_counts) {
            *v |= n > 0;
        }
    }
    let checkpoints = policies
        .iter()
        .zip(&evals)
        .enumerate()
        .map(|(i, ((step, policy), e))| {
            let p = predict(policy, &visited);
            CheckpointRuns {
                checkpoint: i as u64 + 1,
                step: *step,
                spec: Some(policy.robot_spec()),
                predicted_h_action: p.h_action,
                predicted_h_state: p.h_state,
                runs: e.runs.iter().map(|r| r.0.map(Some)).collect(),
            }
        })
        .collect();
    let binnings = [
        ("state", "the robot's sensor state (SPEC §2)"),
        ("R0", "SPEC §7 R0: 0 | > 0"),
        ("R1", "SPEC §7 R1: 0 | (0, 2] | > 2"),
        ("R2", "SPEC §7 R2: 0 | (0,1] | … | (8,9] | > 9"),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.to_string()))
    .collect();
    Checkpoints {
        seed: config.seed,
        trial,
        runs: config.evaluation.runs,
        moves: config.evaluation.moves,
        env: env.to_string(),
        binnings,
        states_met: visited.iter().filter(|&&v| v).count() as u64,
        checkpoints,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::reproduce;

    /// A result of two measured-by-hand checkpoints, `runs` runs each: H(S), H(A) and the
    /// reward entropies `a` at checkpoint 1 and `b` at 2, total reward `ra` and `rb`.
    fn two(runs: usize, a: f64, b: f64, ra: f64, rb: f64) -> Checkpoints {
        let run = |h: f64, r: f64| [Some(r), Some(h), Some(h), Some(h), None, Some(h)];
        Checkpoints {
            seed: 1,
            trial: 0,
            runs: runs as u64,
            moves: 10,
            env: "test".into(),
            binnings: BTreeMap::new(),
            states_met: 3,
            checkpoints: vec![
                CheckpointRuns {
                    checkpoint: 1,
                    step: 0,
                    spec: None,
                    predicted_h_action: 1.0,
                    predicted_h_state: 1.5,
                    runs: vec![run(a, ra); runs],
                },
                CheckpointRuns {
                    checkpoint: 2,
                    step: 100,
                    spec: None,
                    predicted_h_action: 0.0,
                    predicted_h_state: 1.5,
                    runs: vec![run(b, rb); runs],
                },
            ],
        }
    }

    #[test]
    fn effects_and_findings_by_hand() {
        let a = analyse(&two(4, 2.0, 0.5, -10.0, 5.0)).unwrap();
        let get = |key: &str| a.effects[EFFECTS.iter().position(|k| k.key() == key).unwrap()];
        assert_eq!(
            get("learning_H_state"),
            Effect::from((Some(-1.5), Some(0.0)))
        );
        assert_eq!(
            get("learning_total_reward"),
            Effect::from((Some(15.0), Some(0.0)))
        );
        assert_eq!(get("learning_H_R1"), Effect::default()); // not measured
        // Lowest H(S) is the final checkpoint: no rebound; best reward is final: no dip.
        assert_eq!(get("rebound_H_state"), Effect::from((Some(0.0), Some(0.0))));
        assert_eq!(get("reward_dip"), Effect::from((Some(0.0), Some(0.0))));
        let ids: Vec<(&str, Option<bool>)> = a
            .findings
            .iter()
            .map(|f| (f.id.as_ref(), f.holds))
            .collect();
        assert_eq!(
            ids,
            [
                ("C1", Some(true)),
                ("C2s", Some(false)),
                ("C2a", Some(false)),
                ("C3", Some(false)),
                ("C4", Some(false)) // H(R0) is lower at the end, but so is H(R2)
            ]
        );
        // Entropy rises again and reward falls: C2 and C3 hold, the rebound is b − a.
        let a = analyse(&two(4, 0.5, 2.0, 5.0, -10.0)).unwrap();
        let get = |key: &str| a.effects[EFFECTS.iter().position(|k| k.key() == key).unwrap()];
        assert_eq!(
            get("rebound_H_action"),
            Effect::from((Some(1.5), Some(0.0)))
        );
        assert_eq!(get("reward_dip"), Effect::from((Some(15.0), Some(0.0))));
        let holds: Vec<Option<bool>> = a.findings.iter().map(|f| f.holds).collect();
        assert_eq!(
            holds,
            [Some(false), Some(true), Some(true), Some(true), Some(false)]
        );
        // One run: no standard errors, no cross-fitted effects.
        let a = analyse(&two(1, 2.0, 0.5, 0.0, 0.0)).unwrap();
        assert_eq!(a.effects[0], Effect::from((Some(-1.5), None)));
        assert_eq!(a.effects[6], Effect::default());
    }

    #[test]
    fn invalid_results_are_refused_with_where() {
        let mut c = two(2, 1.0, 1.0, 0.0, 0.0);
        c.checkpoints[1].checkpoint = 3;
        assert!(analyse(&c).unwrap_err().0.contains("checkpoint 3"));
        let mut c = two(2, 1.0, 1.0, 0.0, 0.0);
        c.checkpoints[1].runs.pop();
        assert!(
            analyse(&c)
                .unwrap_err()
                .0
                .contains("1 runs, expected runs = 2")
        );
        let mut c = two(2, 1.0, 1.0, 0.0, 0.0);
        c.checkpoints[1].runs[1][1] = Some(f64::NAN);
        assert!(
            analyse(&c)
                .unwrap_err()
                .0
                .contains("checkpoint 2, run 1: H_state")
        );
        let mut c = two(2, 1.0, 1.0, 0.0, 0.0);
        c.checkpoints[0].runs[1][4] = Some(1.0);
        assert!(
            analyse(&c)
                .unwrap_err()
                .0
                .contains("H_R1 is measured in some runs")
        );
        let mut c = two(2, 1.0, 1.0, 0.0, 0.0);
        c.checkpoints[1].step = 0;
        c.checkpoints[0].step = 5;
        assert!(analyse(&c).unwrap_err().0.contains("before the previous"));
        let mut c = two(2, 1.0, 1.0, 0.0, 0.0);
        c.runs = 0;
        assert!(analyse(&c).unwrap_err().0.contains("runs = 0"));
    }

    #[test]
    fn episode_seeds_are_one_stream_per_run() {
        let a = episode_seeds(1, 0, 2, 3, 5);
        assert_eq!(&episode_seeds(1, 0, 2, 3, 2)[..], &a[..2]);
        assert!(a.iter().all(|&s| s < 1 << 63));
        let mut all: Vec<u64> = a.clone();
        for (c, r) in [(1, 3), (2, 2), (3, 2)] {
            all.extend(episode_seeds(1, 0, c, r, 5));
        }
        all.extend(episode_seeds(2, 0, 2, 3, 5));
        all.extend(episode_seeds(1, 1, 2, 3, 5));
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n);
    }

    #[test]
    fn robot_checkpoints_are_the_runs_of_reproduce() {
        let mut config = ExperimentConfig::default();
        config.evaluation.policies = EvaluatedPolicies::Checkpoints;
        config.evaluation.runs = 3;
        config.learning.moves = 40;
        config.seed = 11;
        let rep = reproduce(&config, 0);
        let policies: Vec<(u64, Policy)> = rep
            .policies
            .iter()
            .map(|p| (p.record.first_move, p.record.policy.clone()))
            .collect();
        let c = evaluate_robot(&config, 0, &policies, "RobotEnv");
        assert_eq!(c.checkpoints.len(), rep.policies.len());
        for (cp, p) in c.checkpoints.iter().zip(&rep.policies) {
            assert_eq!(cp.step, p.record.first_move);
            let theirs: Vec<[Option<f64>; Measure::COUNT]> =
                p.evaluation.runs.iter().map(|r| r.0.map(Some)).collect();
            assert_eq!(cp.runs, theirs);
        }
        analyse(&c).unwrap();
    }
}
