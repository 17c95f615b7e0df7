//! The experiment protocol: the learning trial (model §5), frozen-policy evaluation of every
//! policy of its history (model §6), the measures and predictions (model §7) and the findings
//! (model §9).

use std::time::Instant;

use entrobot_sim::lanes::{LANES, LaneRun, LaneTallier, rollout_lanes, rollout_lanes_tally};
use entrobot_sim::seeding::RunSeeds;
use entrobot_sim::{
    AnyLearner, Environment, LearningTrial, Policy, PolicyHistory, PolicyRecord, Pose, RobotWorld,
    RolloutStep, SensorState, StreamKind, StreamPath, rollout, stream, stream_seed,
};
use rayon::prelude::*;

use crate::config::{EvaluatedPolicies, ExperimentConfig};
use crate::findings::{self, Finding, PolicyPoint};
use crate::measures::{Measure, Prediction, RunCounts, RunMeasures, predict};
use crate::stats::Welford;

mod evaluation;
mod tally;

pub use evaluation::{EvaluationSummary, PolicyEvaluation};

/// Runs learning trial `trial` of `config` (seeded from `(config.seed, trial)`). The
/// configuration must be valid.
pub fn learning_trial(config: &ExperimentConfig, trial: u64) -> LearningTrial<Pose> {
    let mut world = world(config);
    let mut learner = AnyLearner::new(
        world.n_states(),
        world.n_actions(),
        &config.learner,
        &config.learning,
    );
    let path = StreamPath::Learning { trial };
    let mut agent = stream(config.seed, StreamKind::Agent, path);
    learner.run(
        &mut world,
        &config.learning,
        stream_seed(config.seed, StreamKind::World, path),
        &mut agent,
    )
}

/// The robot world of `config` (which must be valid).
pub fn world(config: &ExperimentConfig) -> RobotWorld {
    RobotWorld::new(&config.world).expect("the configuration was validated")
}

/// Runs `policy` frozen once in `world` (a world of `config`, reset here): evaluation run
/// `run` of policy `number` of trial `trial`, with its own two streams. Calls `on_step` for
/// every move.
#[allow(clippy::too_many_arguments)]
pub fn evaluation_run(
    config: &ExperimentConfig,
    world: &mut RobotWorld,
    policy: &Policy,
    trial: u64,
    number: u64,
    run: u64,
    on_step: impl FnMut(RolloutStep<Pose>),
) {
    let path = evaluation_path(config, trial, number, run);
    let mut agent = stream(config.seed, StreamKind::Agent, path);
    rollout(
        world,
        policy,
        stream_seed(config.seed, StreamKind::World, path),
        &mut agent,
        config.evaluation.moves,
        on_step,
    );
}

/// The policy history and visited states of learning trial `trial` of `config`, its moves
/// streamed and dropped: the same history as [`learning_trial`]'s in memory that does not
/// grow with the moves (the returned trial's `steps` are empty).
pub fn learning_history(config: &ExperimentConfig, trial: u64) -> LearningTrial<Pose> {
    let mut world = world(config);
    let mut learner = AnyLearner::new(
        world.n_states(),
        world.n_actions(),
        &config.learner,
        &config.learning,
    );
    let path = StreamPath::Learning { trial };
    let mut agent = stream(config.seed, StreamKind::Agent, path);
    let (history, visited) = learner.drive(
        &mut world,
        &config.learning,
        stream_seed(config.seed, StreamKind::World, path),
        &mut agent,
        |_| {},
    );
    LearningTrial {
        steps: Vec::new(),
        history,
        visited,
    }
}

/// Runs per block of a streamed evaluation ([`evaluate_streamed`]): a whole number of lane
/// batches, enough to keep every thread busy.
pub const EVALUATION_BLOCK: u64 = LANES as u64 * 1024;

/// Evaluates policy `number` of trial `trial` over `config.evaluation.runs` frozen runs,
/// aggregating the runs as they finish ([`EVALUATION_BLOCK`] at a time): memory does not
/// grow with the runs. The same estimates as [`evaluate_policies`], bit for bit (the runs
/// are the same and pushed in run order).
pub fn evaluate_streamed(
    config: &ExperimentConfig,
    trial: u64,
    number: u64,
    policy: &Policy,
) -> EvaluationSummary {
    let (runs, moves) = (config.evaluation.runs, config.evaluation.moves);
    let world = world(config);
    let mut acc = [Welford::default(); Measure::COUNT];
    let mut state_counts = [0u64; SensorState::COUNT];
    let seeds = RunSeeds::new(config.seed, evaluation_path(config, trial, number, 0));
    let mut start = 0;
    while start < runs {
        let end = runs.min(start + EVALUATION_BLOCK);
        let items: Vec<LaneRun> = (start..end)
            .map(|run| LaneRun {
                policy,
                world_seed: seeds.world(run),
                agent_seed: seeds.agent(run),
            })
            .collect();
        let counts: Vec<_> = items
            .par_chunks(LANES)
            .flat_map_iter(|chunk| {
                let mut counts = Vec::with_capacity(chunk.len());
                rollout_lanes_tally(&world, chunk, moves, RunCounts::tally_bin, |_, t| {
                    counts.push(RunCounts::tally_measures(t))
                });
                counts
            })
            .collect();
        for (m, states) in &counts {
            for (a, &x) in acc.iter_mut().zip(&m.0) {
                a.push(x);
            }
            for (t, x) in state_counts.iter_mut().zip(states) {
                *t += x;
            }
        }
        start = end;
    }
    EvaluationSummary {
        estimates: acc.map(|a| a.estimate()),
        state_counts,
    }
}

/// Learning-time checkpoints are this many moves apart.
pub const CHECKPOINT_EVERY: u64 = 10;

/// The learning-time checkpoints of a trial of `moves` moves: `0, 10, 20, …` below `moves`.
pub fn checkpoints(moves: u64) -> Vec<u64> {
    (0..moves).step_by(CHECKPOINT_EVERY as usize).collect()
}

/// The streams of evaluation run `run` of policy `number` of trial `trial`: indexed by the
/// policy's number in the history, or by its checkpoint when `config` evaluates at
/// checkpoints.
pub fn evaluation_path(config: &ExperimentConfig, trial: u64, number: u64, run: u64) -> StreamPath {
    match config.evaluation.policies {
        EvaluatedPolicies::History => StreamPath::Evaluation {
            trial,
            policy: number,
            run,
        },
        EvaluatedPolicies::Checkpoints => StreamPath::Checkpoint {
            trial,
            checkpoint: number,
            run,
        },
    }
}

/// The policies of `history` that `config` evaluates, as records numbered from 1: the
/// history itself, or one record per checkpoint (first move = the checkpoint, `T` = moves to
/// the next) holding the policy in effect there, and the final policy (first move = the
/// trial length, `T = 0`).
pub fn evaluated_records(config: &ExperimentConfig, history: &PolicyHistory) -> Vec<PolicyRecord> {
    match config.evaluation.policies {
        EvaluatedPolicies::History => history.records.clone(),
        EvaluatedPolicies::Checkpoints => {
            let moves = config.learning.moves;
            let points = checkpoints(moves);
            let mut out: Vec<PolicyRecord> = points
                .iter()
                .enumerate()
                .map(|(i, &t)| PolicyRecord {
                    number: i + 1,
                    first_move: t,
                    moves: points.get(i + 1).copied().unwrap_or(moves) - t,
                    policy: history.at(t).policy.clone(),
                })
                .collect();
            out.push(PolicyRecord {
                number: points.len() + 1,
                first_move: moves,
                moves: 0,
                policy: history.last().policy.clone(),
            });
            out
        }
    }
}

/// Counts of one frozen run (keeping its sequences if `sequences`).
pub fn evaluation_counts(
    config: &ExperimentConfig,
    world: &mut RobotWorld,
    policy: &Policy,
    (trial, number, run): (u64, u64, u64),
    sequences: bool,
) -> RunCounts {
    let mut counts = if sequences {
        RunCounts::with_sequences(config.evaluation.moves as usize)
    } else {
        RunCounts::default()
    };
    evaluation_run(config, world, policy, trial, number, run, |s| {
        counts.push(s.state, s.action, s.reward)
    });
    counts
}

/// Evaluates several policies of trial `trial` (given with their numbers), each over
/// `config.evaluation.runs` runs, in parallel. The result is in input order and does not
/// depend on the number of threads.
pub fn evaluate_policies(
    config: &ExperimentConfig,
    trial: u64,
    policies: &[(u64, &Policy)],
) -> Vec<PolicyEvaluation> {
    evaluate_policies_with(config, trial, policies, false)
}

/// [`evaluate_policies`], also computing every run's
/// [`SequenceMeasures`](crate::measures::SequenceMeasures) if `sequences`.
pub fn evaluate_policies_with(
    config: &ExperimentConfig,
    trial: u64,
    policies: &[(u64, &Policy)],
    sequences: bool,
) -> Vec<PolicyEvaluation> {
    evaluate_and_record(config, trial, policies, sequences, false).0
}

/// The streams of every evaluation run of `policies` (each over `config.evaluation.runs`
/// runs), policy by policy, run by run.
fn lane_runs<'a>(
    config: &ExperimentConfig,
    trial: u64,
    policies: &[(u64, &'a Policy)],
) -> Vec<LaneRun<'a>> {
    let runs = config.evaluation.runs;
    let mut out = Vec::with_capacity(policies.len() * runs as usize);
    for &(number, policy) in policies {
        let seeds = RunSeeds::new(config.seed, evaluation_path(config, trial, number, 0));
        out.extend((0..runs).map(|run| LaneRun {
            policy,
            world_seed: seeds.world(run),
            agent_seed: seeds.agent(run),
        }));
    }
    out
}

/// [`evaluate_policies`] on the calling thread, its lanes set up once per thread: the same
/// evaluations bit for bit (a study, whose trials run in parallel, evaluates this way).
fn evaluate_here(
    config: &ExperimentConfig,
    trial: u64,
    policies: &[(u64, &Policy)],
) -> Vec<PolicyEvaluation> {
    let runs = config.evaluation.runs as usize;
    let items = lane_runs(config, trial, policies);
    let mut out = Vec::with_capacity(policies.len());
    let mut measures = Vec::new();
    let mut state_counts = [0u64; SensorState::COUNT];
    let moves = config.evaluation.moves;
    tally::tally_here(&config.world, &items, moves, |_, m, states| {
        if measures.is_empty() {
            measures.reserve_exact(runs);
        }
        measures.push(m);
        for (t, x) in state_counts.iter_mut().zip(states) {
            *t += x;
        }
        if measures.len() == runs {
            let counts = std::mem::take(&mut state_counts);
            out.push(PolicyEvaluation::new(
                std::mem::take(&mut measures),
                Vec::new(),
                counts,
            ));
        }
    });
    out
}

/// [`evaluate_policies_with`], also returning every move of each policy's first run if
/// `trajectories` (else empty trajectories). The runs go through the lane kernel
/// ([`rollout_lanes`]), whose moves are those of [`evaluation_run`] bit for bit; batches of
/// [`LANES`] runs are spread over the threads, and the result does not depend on their
/// number.
pub fn evaluate_and_record(
    config: &ExperimentConfig,
    trial: u64,
    policies: &[(u64, &Policy)],
    sequences: bool,
    trajectories: bool,
) -> (Vec<PolicyEvaluation>, Vec<Vec<RolloutStep<Pose>>>) {
    let runs = config.evaluation.runs;
    let moves = config.evaluation.moves;
    let items = lane_runs(config, trial, policies);
    let world = world(config);
    let new_counts = || {
        if sequences {
            RunCounts::with_sequences(moves as usize)
        } else {
            RunCounts::default()
        }
    };
    if !sequences && !trajectories {
        // Counts and totals only: tallied inside the lane loop (no call per move), each run
        // reduced at once to its measures and state counts; one tallier per rayon job.
        let batches: Vec<Vec<(RunMeasures, [u64; SensorState::COUNT])>> = items
            .par_chunks(LANES)
            .map_init(
                || LaneTallier::new(&world),
                |tallier, chunk| {
                    let mut out = Vec::with_capacity(chunk.len());
                    tallier.run(chunk, moves, RunCounts::tally_bin, |_, t| {
                        out.push(RunCounts::tally_measures(t));
                    });
                    out
                },
            )
            .collect();
        let per_run: Vec<_> = batches.into_iter().flatten().collect();
        let evaluations = per_run
            .chunks(runs as usize)
            .map(|chunk| {
                let mut state_counts = [0u64; SensorState::COUNT];
                for (_, states) in chunk {
                    for (t, x) in state_counts.iter_mut().zip(states) {
                        *t += x;
                    }
                }
                PolicyEvaluation::new(
                    chunk.iter().map(|(m, _)| *m).collect(),
                    Vec::new(),
                    state_counts,
                )
            })
            .collect();
        return (evaluations, vec![Vec::new(); policies.len()]);
    }
    type Batch = (Vec<RunCounts>, Vec<Vec<RolloutStep<Pose>>>);
    let batches: Vec<Batch> = items
        .par_chunks(LANES)
        .enumerate()
        .map(|(b, chunk)| {
            let mut counts: Vec<RunCounts> = (0..chunk.len()).map(|_| new_counts()).collect();
            // The lanes that carry a policy's first run, when trajectories are recorded.
            let first_runs: Vec<usize> = (0..chunk.len())
                .filter(|&i| trajectories && ((b * LANES + i) as u64).is_multiple_of(runs))
                .collect();
            let mut paths: Vec<Vec<RolloutStep<Pose>>> = first_runs
                .iter()
                .map(|_| Vec::with_capacity(moves as usize))
                .collect();
            rollout_lanes(&world, chunk, moves, |_, m| {
                for (i, c) in counts.iter_mut().enumerate().take(m.count) {
                    c.push(m.states[i] as usize, m.actions[i] as usize, m.rewards[i]);
                }
                for (&i, path) in first_runs.iter().zip(&mut paths) {
                    path.push(RolloutStep {
                        t: m.t,
                        state: m.states[i] as usize,
                        action: m.actions[i] as usize,
                        reward: m.rewards[i],
                        before: Pose {
                            x: m.x[i],
                            y: m.y[i],
                            heading: m.heading[i],
                        },
                    });
                }
            });
            (counts, paths)
        })
        .collect();
    let mut counts = Vec::with_capacity(items.len());
    let mut paths = Vec::new();
    for (c, p) in batches {
        counts.extend(c);
        paths.extend(p);
    }
    let evaluations = counts
        .chunks(runs as usize)
        .map(policy_evaluation)
        .collect();
    if !trajectories {
        paths = vec![Vec::new(); policies.len()];
    }
    (evaluations, paths)
}

/// The evaluation of one policy from the counts of its runs (in run order).
fn policy_evaluation(chunk: &[RunCounts]) -> PolicyEvaluation {
    let mut state_counts = [0u64; SensorState::COUNT];
    for c in chunk {
        for (t, x) in state_counts.iter_mut().zip(c.states()) {
            *t += x;
        }
    }
    PolicyEvaluation::new(
        chunk.iter().map(RunCounts::measures).collect(),
        chunk
            .iter()
            .filter_map(RunCounts::sequence_measures)
            .collect(),
        state_counts,
    )
}

/// One evaluated policy of a reproduction.
#[derive(Debug, Clone)]
pub struct EvaluatedPolicy {
    /// The history entry (number, first move, `T`, policy).
    pub record: PolicyRecord,
    /// Its frozen runs.
    pub evaluation: PolicyEvaluation,
    /// The uniform-state prediction over the learning trial's visited states.
    pub prediction: Prediction,
    /// Every move of its first evaluation run.
    pub trajectory: Vec<RolloutStep<Pose>>,
}

impl EvaluatedPolicy {
    /// What the findings need of this policy.
    pub fn point(&self) -> PolicyPoint {
        PolicyPoint {
            number: self.record.number,
            first_move: self.record.first_move,
            measures: self.evaluation.estimates(),
            predicted_h_action: self.prediction.h_action,
            fr_action: self.record.policy.get(SensorState::FR as usize),
        }
    }
}

/// Wall-clock seconds spent in each stage.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Timings {
    /// The learning trial.
    pub learning_s: f64,
    /// All evaluation runs.
    pub evaluation_s: f64,
}

/// A whole reproduction of the paper's experiment: one learning trial, every policy of its
/// history evaluated, and the findings.
#[derive(Debug, Clone)]
pub struct Reproduction {
    /// The configuration it ran with.
    pub config: ExperimentConfig,
    /// The trial index (0 for `reproduce`).
    pub trial: u64,
    /// The learning trial.
    pub learning: LearningTrial<Pose>,
    /// Every policy of the history, evaluated, in order.
    pub policies: Vec<EvaluatedPolicy>,
    /// The findings of model §9 for this trial.
    pub findings: Vec<Finding>,
    /// Time spent.
    pub timings: Timings,
}

/// Runs learning trial `trial` and evaluates every policy of its history. The configuration
/// must be valid.
///
/// ```
/// use entrobot_lab::{ExperimentConfig, reproduce};
///
/// let mut config = ExperimentConfig::default();
/// config.evaluation.runs = 2; // frozen runs per policy (the default is 100)
/// let r = reproduce(&config, 0);
/// assert_eq!(r.learning.steps.len() as u64, config.learning.moves);
/// assert!(!r.policies.is_empty());
/// ```
pub fn reproduce(config: &ExperimentConfig, trial: u64) -> Reproduction {
    reproduce_with(config, trial, true)
}

/// [`reproduce`], recording each policy's first-run trajectory and every run's sequence
/// measures only if `trajectories` (a study needs neither: its policies then have empty
/// trajectories and sequence measures; every other result is the same).
pub fn reproduce_with(config: &ExperimentConfig, trial: u64, trajectories: bool) -> Reproduction {
    reproduce_inner(config, trial, trajectories, true)
}

/// [`reproduce_with`], with the findings' evidence texts empty unless `explain` (a study
/// keeps only whether each finding holds).
pub(crate) fn reproduce_inner(
    config: &ExperimentConfig,
    trial: u64,
    trajectories: bool,
    explain: bool,
) -> Reproduction {
    if !trajectories && !explain {
        return study_trial(config, trial);
    }
    match reproduce_checked(config, trial, trajectories, explain, |_| Ok::<(), ()>(())) {
        Ok(r) => r,
        Err(()) => unreachable!("the check accepts every trial"),
    }
}

/// [`reproduce_with`], asking `check` with the number of policies to evaluate once the
/// learning trial has run and before any evaluation run is allocated: its error stops the
/// reproduction (`entrobot reproduce` checks the size of the evaluation then).
pub fn reproduce_checked<E>(
    config: &ExperimentConfig,
    trial: u64,
    trajectories: bool,
    explain: bool,
    check: impl FnOnce(u64) -> Result<(), E>,
) -> Result<Reproduction, E> {
    let t0 = Instant::now();
    let learning = learning_trial(config, trial);
    let t1 = Instant::now();
    let records = &evaluated_records(config, &learning.history);
    check(records.len() as u64)?;
    let inputs: Vec<(u64, &Policy)> = records
        .iter()
        .map(|r| (r.number as u64, &r.policy))
        .collect();
    let (evaluations, paths) =
        evaluate_and_record(config, trial, &inputs, trajectories, trajectories);
    let policies = evaluated(records.clone(), evaluations, paths, &learning.visited);
    Ok(assemble(
        config,
        trial,
        learning,
        policies,
        explain,
        [t0, t1],
    ))
}

/// The most runs a study's trial evaluates on its own thread.
const HERE_MAX_RUNS: u64 = 4096;

/// A study's trial: [`reproduce_with`] without trajectories, without the evidence texts of
/// the findings and without the learning trial's moves (`learning.steps` is empty, as from
/// [`learning_history`]), its runs evaluated on the calling thread up to [`HERE_MAX_RUNS`]
/// (a study runs its trials in parallel). Every other result is the same, bit for bit.
fn study_trial(config: &ExperimentConfig, trial: u64) -> Reproduction {
    let t0 = Instant::now();
    let learning = learning_history(config, trial);
    let t1 = Instant::now();
    let records = evaluated_records(config, &learning.history);
    let inputs: Vec<(u64, &Policy)> = records
        .iter()
        .map(|r| (r.number as u64, &r.policy))
        .collect();
    // A large evaluation still spreads over the threads (a study of few trials).
    let evaluations = if inputs.len() as u64 * config.evaluation.runs <= HERE_MAX_RUNS {
        evaluate_here(config, trial, &inputs)
    } else {
        evaluate_and_record(config, trial, &inputs, false, false).0
    };
    let paths = std::iter::repeat_with(Vec::new);
    let policies = evaluated(records, evaluations, paths, &learning.visited);
    assemble(config, trial, learning, policies, false, [t0, t1])
}

/// The evaluated policies of a reproduction, each record with its evaluation and trajectory.
fn evaluated(
    records: Vec<PolicyRecord>,
    evaluations: Vec<PolicyEvaluation>,
    paths: impl IntoIterator<Item = Vec<RolloutStep<Pose>>>,
    visited: &[bool],
) -> Vec<EvaluatedPolicy> {
    records
        .into_iter()
        .zip(evaluations)
        .zip(paths)
        .map(|((record, evaluation), trajectory)| EvaluatedPolicy {
            prediction: predict(&record.policy, visited),
            record,
            evaluation,
            trajectory,
        })
        .collect()
}

/// The reproduction of these evaluated policies, with its findings (evidence texts only if
/// `explain`) and the time since `t0` (learning until `t1`, evaluation since).
fn assemble(
    config: &ExperimentConfig,
    trial: u64,
    learning: LearningTrial<Pose>,
    policies: Vec<EvaluatedPolicy>,
    explain: bool,
    [t0, t1]: [Instant; 2],
) -> Reproduction {
    let points: Vec<PolicyPoint> = policies.iter().map(EvaluatedPolicy::point).collect();
    let findings = findings::decide_with(&points, explain);
    let t2 = Instant::now();
    Reproduction {
        config: config.clone(),
        trial,
        learning,
        policies,
        findings,
        timings: Timings {
            learning_s: (t1 - t0).as_secs_f64(),
            evaluation_s: (t2 - t1).as_secs_f64(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::Estimate;

    #[test]
    fn a_streamed_evaluation_is_the_evaluation_bit_for_bit() {
        let mut config = ExperimentConfig::default();
        // More than one block, the last one partial and not a whole number of lanes.
        config.evaluation.runs = EVALUATION_BLOCK + LANES as u64 + 3;
        config.evaluation.moves = 20;
        let policy = Policy::parse_robot("0=F,1=R,2=L,3=A").unwrap();
        for policies in [EvaluatedPolicies::History, EvaluatedPolicies::Checkpoints] {
            config.evaluation.policies = policies;
            let whole = evaluate_policies(&config, 0, &[(3, &policy)])
                .pop()
                .unwrap();
            let streamed = evaluate_streamed(&config, 0, 3, &policy);
            assert_eq!(streamed, EvaluationSummary::from(&whole));
        }
    }

    /// The results of a reproduction a study keeps, in a comparable form.
    #[allow(clippy::type_complexity)]
    fn kept(
        r: &Reproduction,
    ) -> (
        PolicyHistory,
        Vec<bool>,
        Vec<(
            PolicyRecord,
            Vec<RunMeasures>,
            [u64; 16],
            [Estimate; 6],
            Prediction,
        )>,
        Vec<Option<bool>>,
    ) {
        let policies = r
            .policies
            .iter()
            .map(|p| {
                assert!(p.trajectory.is_empty() && p.evaluation.sequences.is_empty());
                (
                    p.record.clone(),
                    p.evaluation.runs.clone(),
                    p.evaluation.state_counts,
                    p.evaluation.estimates(),
                    p.prediction,
                )
            })
            .collect();
        let holds = r.findings.iter().map(|f| f.holds).collect();
        (
            r.learning.history.clone(),
            r.learning.visited.clone(),
            policies,
            holds,
        )
    }

    #[test]
    fn a_study_trial_is_the_reproduction_bit_for_bit() {
        // Two worlds in turn on one thread (the lanes set up again for each), 0.0 and -0.0
        // told apart, both kinds of evaluated policies, runs not a whole number of lanes.
        let mut configs = Vec::new();
        for policies in [EvaluatedPolicies::History, EvaluatedPolicies::Checkpoints] {
            for (noise, heading) in [(0.06, 0.0), (0.3, -0.0), (0.06, 0.0)] {
                let mut config = ExperimentConfig::default();
                config.evaluation.policies = policies;
                config.evaluation.runs = 7;
                config.evaluation.moves = 50;
                config.world.turn_noise_max = noise;
                config.world.start_heading = heading;
                configs.push(config);
            }
        }
        // And one evaluation too large for one thread.
        let mut large = ExperimentConfig::default();
        large.evaluation.runs = HERE_MAX_RUNS + 1;
        large.evaluation.moves = 3;
        configs.push(large);
        for config in &configs {
            for trial in [0, 5] {
                let whole =
                    match reproduce_checked(config, trial, false, false, |_| Ok::<_, ()>(())) {
                        Ok(r) => r,
                        Err(()) => unreachable!(),
                    };
                let study = reproduce_inner(config, trial, false, false);
                assert!(study.learning.steps.is_empty());
                assert_eq!(kept(&study), kept(&whole));
            }
        }
    }

    #[test]
    fn a_streamed_learning_trial_has_the_same_history() {
        let mut config = ExperimentConfig::default();
        config.learning.moves = 3000;
        let kept = learning_trial(&config, 2);
        let streamed = learning_history(&config, 2);
        assert_eq!(streamed.history, kept.history);
        assert_eq!(streamed.visited, kept.visited);
        assert!(streamed.steps.is_empty() && kept.steps.len() == 3000);
    }
}
