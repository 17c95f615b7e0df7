//! `entrobot`: a thin command-line shell over the entrobot library crates.
//!
//! Every error is printed as one line on stderr and exits with code 2; nothing is written
//! when the input is bad.

mod report_cmd;
mod study_cmd;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use entrobot_info::Estimator;
use entrobot_lab::analysis;
use entrobot_lab::config::{ExperimentConfig, learner_section};
use entrobot_lab::documents;
use entrobot_lab::experiment::{evaluate_policies, learning_trial, reproduce};
use entrobot_lab::measures::Measure;
use entrobot_lab::output::{Invocation, write_reproduction};
use entrobot_lab::tables;
use entrobot_sim::{LearnerKind, LearnerParams, Policy, SensorState};
use serde_json::{Map, Value, json};

/// entrobot: does learning imply a decrease in the entropy of behaviour?
///
/// A simulated robot learns to move in an arena by Monte Carlo control; the Shannon entropy of
/// its states, actions and rewards is measured for every policy it learns.
#[derive(Parser, Debug)]
#[command(name = "entrobot", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run the paper's experiment: one learning trial, every policy evaluated, the findings.
    Reproduce(ReproduceArgs),
    /// Run one learning trial and print its policy history (the paper's Table 1).
    Learn(LearnArgs),
    /// Evaluate one given policy by frozen runs.
    Evaluate(EvaluateArgs),
    /// Print the configuration (defaults, or the file given) as commented TOML.
    Config(ConfigArgs),
    /// Measure simulated moves per second on one thread.
    Bench(BenchArgs),
    /// Information measures of the discrete columns of a CSV or TSV file.
    Analyze(AnalyzeArgs),
    /// Redraw the figures, report.html and replay.html of a results directory from its files.
    Report(report_cmd::ReportArgs),
    /// Write a self-contained HTML replay of the learning trial or of a policy's first run.
    Replay(report_cmd::ReplayArgs),
    /// Run many learning trials and say how often each of the paper's findings holds.
    Study(study_cmd::StudyArgs),
    /// Run a study at every point of a grid over configuration keys.
    Sweep(study_cmd::SweepArgs),
    /// Merge the shard directories of one study or sweep into the files of a single run.
    Merge(study_cmd::MergeArgs),
}

#[derive(Args, Debug)]
struct ConfigFile {
    /// A TOML configuration file (see `entrobot config`); flags override it.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub(crate) struct LearnerFlag {
    /// The learner: paper, monte-carlo, q-learning, sarsa or expected-sarsa (its keys come from the
    /// configuration's `[learner]` section; see `entrobot config --learner NAME`).
    #[arg(long, value_name = "NAME", value_parser = parse_learner)]
    pub(crate) learner: Option<LearnerKind>,
}

impl LearnerFlag {
    pub(crate) fn apply(&self, config: &mut ExperimentConfig) {
        if let Some(kind) = self.learner {
            config.learner.kind = kind;
        }
    }
}

fn parse_learner(name: &str) -> Result<LearnerKind, String> {
    LearnerKind::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = LearnerKind::ALL.iter().map(|k| k.name()).collect();
        format!("unknown learner `{name}`: use one of {}", names.join(", "))
    })
}

#[derive(Args, Debug)]
struct ReproduceArgs {
    #[command(flatten)]
    config: ConfigFile,
    #[command(flatten)]
    learner: LearnerFlag,
    /// Master seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Frozen evaluation runs per policy (1 is the paper's protocol).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    runs: Option<u64>,
    /// The learning trial's index: its random streams (trial i of a study with this seed).
    #[arg(long, default_value_t = 0)]
    trial: u64,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "results")]
    out: PathBuf,
    /// Also print the measures beyond the paper's: Miller–Madow entropies, H(A|S), I(S;A),
    /// block entropies and the action sequence's entropy rate and excess entropy.
    #[arg(long)]
    wide: bool,
}

#[derive(Args, Debug)]
struct LearnArgs {
    #[command(flatten)]
    config: ConfigFile,
    #[command(flatten)]
    learner: LearnerFlag,
    /// Master seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Moves in the learning trial.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    moves: Option<u64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct EvaluateArgs {
    #[command(flatten)]
    config: ConfigFile,
    /// The policy: comma-separated STATE=ACTION pairs (STATE 0-15 or a name such as FR+RR,
    /// ACTION one of F L R A N); unlisted states are RAND; `rand` is all-RAND.
    /// Example: 0=F,1=R,2=L,3=A,FR+RR=L
    #[arg(long, value_name = "SPEC")]
    policy: String,
    /// Frozen runs.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    runs: Option<u64>,
    /// Moves per run.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    moves: Option<u64>,
    /// Master seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Evaluate the policy as checkpoint K (from 1) of trial 0: the streams of
    /// (seed, 0, K, run), as `entrobot.protocol` and `reproduce` with
    /// `evaluation.policies = "checkpoints"` use.
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u64).range(1..))]
    checkpoint: Option<u64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct ConfigArgs {
    #[command(flatten)]
    config: ConfigFile,
    /// Print only this learner's `[learner]` section, every key with its default.
    #[arg(long, value_name = "NAME", value_parser = parse_learner)]
    learner: Option<LearnerKind>,
}

#[derive(Args, Debug)]
struct BenchArgs {
    #[command(flatten)]
    config: ConfigFile,
    #[command(flatten)]
    learner: LearnerFlag,
    /// Moves per measurement of each loop (evaluation in 5 parts; learning in trials of
    /// --learning-moves).
    #[arg(long, default_value_t = 20_000_000, value_parser = clap::value_parser!(u64).range(1..))]
    moves: u64,
    /// Moves per learning trial (trials 0, 1, … are run until --moves moves were learned).
    #[arg(long, default_value_t = 1_000_000, value_parser = clap::value_parser!(u64).range(1..))]
    learning_moves: u64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct AnalyzeArgs {
    /// A CSV or TSV file of discrete observations: one column per variable, labels of any
    /// kind (entrobot's learning.csv, or data from elsewhere).
    file: PathBuf,
    /// A column to analyse (repeat for several); default: every column of labels.
    #[arg(long = "column", value_name = "NAME")]
    columns: Vec<String>,
    /// A column naming the run of each row: the runs form an ensemble (counts pool over runs,
    /// windows never cross from one run into the next).
    #[arg(long, value_name = "NAME")]
    run_column: Option<String>,
    /// Block lengths of the block entropies: `1..L` (or just `L`).
    #[arg(long, value_name = "1..L", default_value = "1..4", value_parser = parse_block)]
    block: usize,
    /// History k of the entropy rate, active information, excess entropy and transfer
    /// entropy.
    #[arg(long, value_name = "K", default_value_t = 1,
          value_parser = clap::value_parser!(u64).range(1..64))]
    history: u64,
    /// Entropy estimators to report: plugin, miller-madow, jackknife, chao-shen,
    /// grassberger, grassberger1988, zhang, shrinkage, nsb (comma-separated or repeated;
    /// default: all).
    #[arg(long, value_name = "NAME", value_delimiter = ',', value_parser = parse_estimator)]
    estimator: Vec<Estimator>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

fn parse_block(s: &str) -> Result<usize, String> {
    let upper = s.strip_prefix("1..").unwrap_or(s);
    match upper.parse::<usize>() {
        Ok(l) if (1..=32).contains(&l) => Ok(l),
        _ => Err(format!("`{s}` is not 1..L with L from 1 to 32")),
    }
}

fn parse_estimator(s: &str) -> Result<Estimator, String> {
    analysis::parse_estimator(s).ok_or_else(|| {
        let names: Vec<&str> = Estimator::ALL
            .iter()
            .map(|&e| analysis::estimator_name(e))
            .collect();
        format!("unknown estimator `{s}`: use one of {}", names.join(", "))
    })
}

fn cmd_analyze(a: AnalyzeArgs, out: &mut dyn Write) -> Result<()> {
    let opts = analysis::AnalysisOptions {
        columns: a.columns,
        run_column: a.run_column,
        max_block: a.block,
        history: a.history as usize,
        estimators: a.estimator,
    };
    let r = analysis::analyze_file(&a.file, &opts)?;
    if a.json {
        let columns: Map<String, Value> = r
            .columns
            .iter()
            .map(|(name, c)| {
                (
                    name.clone(),
                    json!({
                        "alphabet": c.alphabet,
                        "entropy": c.entropy,
                        "block_entropy": c.block_entropy,
                        "entropy_rate": c.entropy_rate,
                        "active_information": c.active_information,
                        "excess_entropy": c.excess_entropy,
                    }),
                )
            })
            .collect();
        let doc = json!({
            "file": a.file.display().to_string(),
            "rows": r.rows,
            "runs": r.runs,
            "history": r.history,
            "columns": columns,
            "pairs": r.pairs,
            "skipped": r.skipped,
        });
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
        return Ok(());
    }
    writeln!(
        out,
        "{}: {} rows, {} run(s); history k = {}; every value in bits",
        a.file.display(),
        r.rows,
        r.runs,
        r.history
    )?;
    if !r.skipped.is_empty() {
        writeln!(out, "skipped (continuous): {}", r.skipped.join(", "))?;
    }
    for name in &r.order {
        let c = &r.columns[name];
        writeln!(out, "\n{name} ({} labels)", c.alphabet)?;
        let est: Vec<String> = c
            .entropy
            .iter()
            .map(|(k, v)| format!("{k} {v:.4}"))
            .collect();
        writeln!(out, "  H            {}", est.join(", "))?;
        let blocks: Vec<String> = c.block_entropy.iter().map(|v| format!("{v:.4}")).collect();
        writeln!(
            out,
            "  H(1..{})      {}",
            c.block_entropy.len(),
            blocks.join(" ")
        )?;
        writeln!(out, "  entropy rate {:.4}", c.entropy_rate)?;
        writeln!(out, "  active info  {:.4}", c.active_information)?;
        writeln!(out, "  excess       {:.4}", c.excess_entropy)?;
    }
    if !r.pairs.is_empty() {
        writeln!(out, "\npair        I(a;b)   H(b|a)   TE(a->b)")?;
        for (name, p) in &r.pairs {
            writeln!(
                out,
                "{name:<11} {:.4}   {:.4}   {:.4}",
                p.mutual_information, p.conditional_entropy, p.transfer_entropy
            )?;
        }
    }
    Ok(())
}

/// Reads the configuration (file or defaults), applies `overrides`, validates.
fn load(
    file: &ConfigFile,
    overrides: impl FnOnce(&mut ExperimentConfig),
) -> Result<ExperimentConfig> {
    let (mut config, origin) = match &file.config {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read configuration {}", path.display()))?;
            let origin = path.display().to_string();
            (ExperimentConfig::from_toml_str(&text, &origin)?, origin)
        }
        None => (ExperimentConfig::default(), "configuration".to_string()),
    };
    overrides(&mut config);
    config.validate(&origin)?;
    // Record every learner key with the value it takes.
    config.learner = config.learner.resolved();
    Ok(config)
}

fn main() -> ExitCode {
    let started = Instant::now();
    let cli = Cli::parse();
    let mut out = std::io::stdout().lock();
    match run(cli, started, &mut out).and_then(|()| Ok(out.flush()?)) {
        Ok(()) => ExitCode::SUCCESS,
        // A closed pipe (`entrobot … | head`) is the reader's choice, not an error.
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            // One line: the error and its causes.
            eprintln!("error: {}", format!("{e:#}").replace('\n', " "));
            ExitCode::from(2)
        }
    }
}

fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

fn run(cli: Cli, started: Instant, out: &mut dyn Write) -> Result<()> {
    match cli.command {
        Command::Reproduce(a) => cmd_reproduce(a, started, out),
        Command::Learn(a) => cmd_learn(a, out),
        Command::Evaluate(a) => cmd_evaluate(a, out),
        Command::Config(a) => {
            let text = match a.learner {
                Some(kind) => learner_section(&LearnerParams::of_kind(kind)),
                None => load(&a.config, |_| {})?.to_commented_toml(),
            };
            write!(out, "{text}")?;
            Ok(())
        }
        Command::Bench(a) => cmd_bench(a, out),
        Command::Analyze(a) => cmd_analyze(a, out),
        Command::Report(a) => report_cmd::cmd_report(a, out),
        Command::Replay(a) => report_cmd::cmd_replay(a, out),
        Command::Study(a) => study_cmd::cmd_study(a, started, out),
        Command::Sweep(a) => study_cmd::cmd_sweep(a, started, out),
        Command::Merge(a) => study_cmd::cmd_merge(a, started, out),
    }
}

fn cmd_reproduce(a: ReproduceArgs, started: Instant, out: &mut dyn Write) -> Result<()> {
    let config = load(&a.config, |c| {
        if let Some(s) = a.seed {
            c.seed = s;
        }
        if let Some(r) = a.runs {
            c.evaluation.runs = r;
        }
        a.learner.apply(c);
    })?;
    check_out_dir(&a.out)?;
    let rep = reproduce(&config, a.trial);
    let trial = if a.trial == 0 {
        String::new()
    } else {
        format!("trial {}, ", a.trial)
    };
    writeln!(
        out,
        "Learning trial (seed {}, {trial}{} moves): {} policies\n",
        config.seed,
        config.learning.moves,
        rep.policies.len()
    )?;
    writeln!(
        out,
        "{}\n",
        tables::policy_table(&rep.learning.history, &rep.learning.visited)
    )?;
    writeln!(
        out,
        "Measures over {} frozen runs of {} moves per policy\n(mean ± 95% half-width; entropies in bits, total reward in points)\n",
        config.evaluation.runs, config.evaluation.moves
    )?;
    writeln!(out, "{}\n", tables::measures_table(&rep))?;
    if a.wide {
        writeln!(
            out,
            "Measures beyond the paper (means over runs, bits; intervals in summary.csv)\n"
        )?;
        writeln!(out, "{}", tables::sequence_tables(&rep))?;
    }
    writeln!(out, "Findings (SPEC §9)\n")?;
    write!(out, "{}", tables::findings_text(&rep.findings))?;
    let invocation = Invocation {
        command_line: std::env::args().collect(),
        wall_time_s: started.elapsed().as_secs_f64(),
    };
    write_reproduction(&a.out, &rep, invocation)?;
    // Figures, report.html and replay.html, read back from the files just written.
    report_cmd::write_report(&a.out)?;
    writeln!(out, "\nResults written to {}/\n", a.out.display())?;
    // The closing lines: how this trial compares with the paper's, and where to look next
    // (the same lines as findings.json's `comparison`, which the report shows).
    let comparison =
        entrobot_lab::comparison::compare(&config, a.trial, &rep.learning.history.records);
    for line in &comparison.lines {
        writeln!(out, "{line}")?;
    }
    Ok(())
}

/// Refuses an output path that exists and is not a directory, before any work.
fn check_out_dir(dir: &Path) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!("--out {}: exists and is not a directory", dir.display());
    }
    Ok(())
}

fn cmd_learn(a: LearnArgs, out: &mut dyn Write) -> Result<()> {
    let config = load(&a.config, |c| {
        if let Some(s) = a.seed {
            c.seed = s;
        }
        if let Some(m) = a.moves {
            c.learning.moves = m;
        }
        a.learner.apply(c);
    })?;
    let trial = learning_trial(&config, 0);
    let history = &trial.history;
    if a.json {
        let doc = documents::learning_document(&config, &trial);
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
    } else {
        writeln!(
            out,
            "Learning trial (seed {}, {} moves): {} policies\n",
            config.seed,
            config.learning.moves,
            history.records.len()
        )?;
        writeln!(out, "{}", tables::policy_table(history, &trial.visited))?;
    }
    Ok(())
}

fn cmd_evaluate(a: EvaluateArgs, out: &mut dyn Write) -> Result<()> {
    let policy =
        Policy::parse_robot(&a.policy).with_context(|| format!("--policy {}", a.policy))?;
    let config = load(&a.config, |c| {
        if let Some(s) = a.seed {
            c.seed = s;
        }
        if let Some(r) = a.runs {
            c.evaluation.runs = r;
        }
        if let Some(m) = a.moves {
            c.evaluation.moves = m;
        }
    })?;
    // A user's policy is policy number 0 of trial 0 (SPEC §8 streams), or checkpoint K.
    let mut config = config;
    let number = match a.checkpoint {
        Some(k) => {
            config.evaluation.policies = entrobot_lab::EvaluatedPolicies::Checkpoints;
            k
        }
        None => 0,
    };
    let eval = evaluate_policies(&config, 0, &[(number, &policy)])
        .pop()
        .expect("one policy in, one out");
    let total: u64 = eval.state_counts.iter().sum();
    if a.json {
        let doc = documents::evaluation_document(&config, &policy, &eval);
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
    } else {
        writeln!(
            out,
            "Policy {} over {} frozen runs of {} moves (seed {}): mean ± 95% half-width\n",
            policy.robot_spec(),
            config.evaluation.runs,
            config.evaluation.moves,
            config.seed
        )?;
        for m in Measure::ALL {
            let d = if m == Measure::TotalReward { 2 } else { 4 };
            writeln!(
                out,
                "  {:<8} {}",
                m.label(),
                tables::mean_pm(&eval.estimate(m), d)
            )?;
        }
        writeln!(out, "\nState frequencies:")?;
        for s in SensorState::all().filter(|s| eval.state_counts[s.index()] > 0) {
            writeln!(
                out,
                "  {:<12} {:.4}",
                s.name(),
                eval.state_counts[s.index()] as f64 / total as f64
            )?;
        }
    }
    Ok(())
}

fn cmd_bench(a: BenchArgs, out: &mut dyn Write) -> Result<()> {
    let config = load(&a.config, |c| a.learner.apply(c))?;
    let r = entrobot_lab::bench::measure(&config, a.moves, a.learning_moves);
    let learning_rate = r.learning_moves_per_s;
    let (trials, policies, learned) = (r.learning_trials, r.learning_policies, &r.learned_policy);
    let ratio = r.learning_over_random_evaluation();
    if a.json {
        writeln!(out, "{}", serde_json::to_string_pretty(&r.json())?)?;
    } else {
        writeln!(
            out,
            "frozen-policy evaluation loop, one thread, {} moves in {} parts (median part):",
            a.moves, r.parts
        )?;
        writeln!(
            out,
            "  random policy:  {:>8.1} M moves/s scalar, {:>8.1} M moves/s in lanes ({}, {:.2}x)",
            r.scalar_random_moves_per_s / 1e6,
            r.lanes_random_moves_per_s / 1e6,
            r.isa.name(),
            r.lanes_random_moves_per_s / r.scalar_random_moves_per_s,
        )?;
        writeln!(
            out,
            "  learned policy: {:>8.1} M moves/s scalar, {:>8.1} M moves/s in lanes ({:.2}x; {})",
            r.scalar_learned_moves_per_s / 1e6,
            r.lanes_learned_moves_per_s / 1e6,
            r.lanes_learned_moves_per_s / r.scalar_learned_moves_per_s,
            learned.robot_spec()
        )?;
        writeln!(
            out,
            "learning trials of {} moves, learner {}, {trials} trials (median trial):",
            a.learning_moves,
            config.learner.kind.name(),
        )?;
        writeln!(
            out,
            "                  {:>8.1} M moves/s   ({ratio:.2}x the random-policy lanes; {policies} policies in trial 0)",
            learning_rate / 1e6
        )?;
    }
    Ok(())
}
