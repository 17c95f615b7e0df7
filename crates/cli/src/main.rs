//! `entrobot`: a thin command-line shell over the entrobot library crates.
//!
//! Every error is printed as one line on stderr and exits with code 2; nothing is written
//! when the input is bad. A command that writes, stopped by SIGINT or SIGTERM, leaves nothing
//! partial and exits 130 or 143 ([`signals`]).

mod flags;
mod out_rule;
mod report_cmd;
mod signals;
mod study_cmd;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use entrobot_info::Estimator;
use entrobot_lab::analysis;
use entrobot_lab::config::learner_section;
use entrobot_lab::documents;
use entrobot_lab::experiment::{evaluate_streamed, learning_history, reproduce_checked};
use entrobot_lab::limits;
use entrobot_lab::results::reproduce::stage_reproduction;
use entrobot_lab::results::{Invocation, Transaction};
use entrobot_lab::tables;
use entrobot_sim::{LearnerKind, LearnerParams, Policy};
use flags::{
    ConfigFile, ForceFlag, JsonFlag, KeyFlag, LearnerFlag, RunsFlag, SeedFlag, check_size,
    parse_learner,
};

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

impl Command {
    /// Whether the command writes files (and so handles SIGINT and SIGTERM: see
    /// [`signals`]).
    fn writes(&self) -> bool {
        matches!(
            self,
            Command::Reproduce(_)
                | Command::Report(_)
                | Command::Replay(_)
                | Command::Study(_)
                | Command::Sweep(_)
                | Command::Merge(_)
        )
    }
}

#[derive(Args, Debug)]
struct ReproduceArgs {
    #[command(flatten)]
    config: ConfigFile,
    #[command(flatten)]
    learner: LearnerFlag,
    #[command(flatten)]
    seed: SeedFlag,
    #[command(flatten)]
    runs: RunsFlag,
    /// The learning trial's index: its random streams (trial i of a study with this seed).
    #[arg(long, default_value_t = 0)]
    trial: u64,
    /// Output directory: missing, empty, or an earlier result of reproduce (replaced as a
    /// whole once the new one is written); anything else only with --force.
    #[arg(long, value_name = "DIR", default_value = "results")]
    out: PathBuf,
    #[command(flatten)]
    force: ForceFlag,
    /// Also print the measures beyond the paper's: Miller–Madow entropies, H(A|S), I(S;A),
    /// block entropies and the action sequence's entropy rate and excess entropy.
    #[arg(long, conflicts_with = "json")]
    wide: bool,
    /// Print the policies with their measures, the findings and the comparison with the
    /// paper as JSON instead of text (the files are written all the same).
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
struct LearnArgs {
    #[command(flatten)]
    config: ConfigFile,
    #[command(flatten)]
    learner: LearnerFlag,
    #[command(flatten)]
    seed: SeedFlag,
    /// The learning trial's index: its random streams (trial i of a study with this seed;
    /// `reproduce --trial i` evaluates the same trial).
    #[arg(long, default_value_t = 0)]
    trial: u64,
    /// Moves in the learning trial [default: learning.moves of --config, else 502].
    #[arg(long, value_parser = flags::at_least_one, allow_negative_numbers = true)]
    moves: Option<u64>,
    #[command(flatten)]
    json: JsonFlag,
    #[command(flatten)]
    force: ForceFlag,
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
    #[command(flatten)]
    runs: RunsFlag,
    /// Moves per run [default: evaluation.moves of --config, else 200].
    #[arg(long, value_parser = flags::at_least_one, allow_negative_numbers = true)]
    moves: Option<u64>,
    #[command(flatten)]
    seed: SeedFlag,
    /// Evaluate the policy as checkpoint K (from 1) of trial 0: the streams of
    /// (seed, 0, K, run), as `entrobot.protocol` and `reproduce` with
    /// `evaluation.policies = "checkpoints"` use.
    #[arg(long, value_name = "K", value_parser = flags::at_least_one)]
    checkpoint: Option<u64>,
    #[command(flatten)]
    json: JsonFlag,
    #[command(flatten)]
    force: ForceFlag,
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
    #[arg(long, default_value_t = 20_000_000, value_parser = flags::at_least_one, allow_negative_numbers = true)]
    moves: u64,
    /// Moves per learning trial (trials 0, 1, … are run until --moves moves were learned).
    #[arg(long, default_value_t = 1_000_000, value_parser = flags::at_least_one, allow_negative_numbers = true)]
    learning_moves: u64,
    #[command(flatten)]
    json: JsonFlag,
    #[command(flatten)]
    force: ForceFlag,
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
          value_parser = parse_history, allow_negative_numbers = true)]
    history: u64,
    /// Entropy estimators to report: plugin, miller_madow, jackknife, chao_shen,
    /// grassberger, grassberger1988, zhang, shrinkage, nsb (comma-separated or repeated;
    /// default: all; `-` may stand for `_`).
    #[arg(long, value_name = "NAME", value_delimiter = ',', value_parser = parse_estimator)]
    estimator: Vec<Estimator>,
    /// Also the relative entropy D(P||Q) and cross entropy H(P,Q) of each ordered pair a->b:
    /// P the distribution of a's labels, Q of b's (labels matched by name; inf when b never
    /// shows a label a shows).
    #[arg(long)]
    divergence: bool,
    /// A condition column (repeat for several): also the transfer entropy a->b given the
    /// conditions (each taken at t-1), for each ordered pair of the other columns.
    #[arg(long = "condition", value_name = "NAME")]
    conditions: Vec<String>,
    /// Also the predictive information I(past; future) of each column, with a past block of
    /// P symbols [default with --future: --history].
    #[arg(long, value_name = "P", value_parser = parse_history, allow_negative_numbers = true)]
    past: Option<u64>,
    /// The future block of the predictive information: F symbols [default with --past:
    /// --history].
    #[arg(long, value_name = "F", value_parser = parse_history, allow_negative_numbers = true)]
    future: Option<u64>,
    /// Also the integration (multi-information) of the analysed columns, 2 to 12 of them, and
    /// the evidence of integration of each row over every partitioning of them.
    #[arg(long)]
    integration: bool,
    #[command(flatten)]
    json: JsonFlag,
}

fn parse_history(s: &str) -> Result<u64, String> {
    flags::in_range(s, 1, 63)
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
        divergence: a.divergence,
        conditions: a.conditions,
        predictive: match (a.past, a.future) {
            (None, None) => None,
            (p, f) => Some((
                p.unwrap_or(a.history) as usize,
                f.unwrap_or(a.history) as usize,
            )),
        },
        integration: a.integration,
    };
    let r = analysis::analyze_file(&a.file, &opts)?;
    let file = a.file.display().to_string();
    if a.json.json {
        let doc = documents::analysis_document(&file, &r);
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
    } else {
        write!(out, "{}", r.text(&file))?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let started = Instant::now();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version
        Err(e) => {
            // Clap's message (with its usage lines), user input escaped.
            eprint!("{}", escape_controls(&e.render().to_string(), true));
            return ExitCode::from(2);
        }
    };
    // The commands that write handle SIGINT and SIGTERM (before any thread starts).
    if cli.command.writes()
        && let Err(e) = signals::install()
    {
        eprintln!("error: {e:#}");
        return ExitCode::from(2);
    }
    let mut out = std::io::stdout().lock();
    match run(cli, started, &mut out).and_then(|()| Ok(out.flush()?)) {
        Ok(()) => ExitCode::SUCCESS,
        // A closed pipe (`entrobot … | head`) is the reader's choice, not an error.
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            // One line: the error and its causes.
            let line = one_line(&e);
            eprintln!("error: {}", escape_controls(&line, false));
            ExitCode::from(2)
        }
    }
}

/// The error and its causes on one line, separated by `: ` — a cause that the message
/// before it already ends with (an I/O error quoted by the error that wraps it) is said once.
fn one_line(e: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in e.chain() {
        let text = cause.to_string().replace('\n', " ");
        if line.is_empty() {
            line = text;
        } else if !line.ends_with(&text) {
            line.push_str(": ");
            line.push_str(&text);
        }
    }
    line
}

/// `text` with its control characters (from user input: a file name, a flag's value)
/// escaped as `\u{1b}` and the like, so that a message cannot move the cursor or recolour
/// the terminal; newlines are kept when `keep_newlines`.
fn escape_controls(text: &str, keep_newlines: bool) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() && !(keep_newlines && c == '\n') {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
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
                None => a.config.load(&[])?.to_commented_toml(),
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
    let config = a.config.load(&[&a.seed, &a.runs, &a.learner])?;
    check_config_outside(a.config.config.as_deref(), &a.out)?;
    // Sized before anything is allocated: with the fewest policies the configuration can
    // evaluate, then again with the trial's own once it has learned.
    let size = |policies, known| {
        let estimate = limits::reproduce(&config, policies, known);
        check_size(&estimate, &a.force, Some(&a.out))
    };
    size(limits::policies_at_least(&config), false)?;
    // Held (with the locks of what it replaces) until the new result is in place.
    let accepted = out_rule::check_out(&a.out, out_rule::Writer::Reproduce, a.force.force)?;
    let rep = reproduce_checked(&config, a.trial, true, true, |p| size(p, true))?;
    if !a.json {
        print_reproduction(&rep, a.wide, out)?;
    }
    let invocation = Invocation {
        command_line: std::env::args().collect(),
        wall_time_s: started.elapsed().as_secs_f64(),
    };
    // One transaction: the data files, then the figures, report.html and replay.html read
    // back from them, renamed into place together.
    let mut tx = Transaction::whole(&a.out, accepted.replace)?;
    stage_reproduction(&mut tx, &rep, invocation)?;
    report_cmd::stage_report(&mut tx)?;
    tx.commit()?;
    drop(accepted);
    // The closing lines: how this trial compares with the paper's, and where to look next
    // (the same lines as findings.json's `comparison`, which the report shows).
    let comparison =
        entrobot_lab::comparison::compare(&config, a.trial, &rep.learning.history.records);
    if a.json {
        let doc = documents::reproduction_document(&rep, &comparison, &a.out.display().to_string());
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
        return Ok(());
    }
    writeln!(out, "\nResults written to {}/\n", a.out.display())?;
    for line in &comparison.lines {
        writeln!(out, "{line}")?;
    }
    Ok(())
}

/// `reproduce`'s text before its files are written: the policy table, the measures table
/// (with `--wide` the measures beyond the paper's) and the findings.
fn print_reproduction(
    rep: &entrobot_lab::experiment::Reproduction,
    wide: bool,
    out: &mut dyn Write,
) -> Result<()> {
    let config = &rep.config;
    let trial = if rep.trial == 0 {
        String::new()
    } else {
        format!("trial {}, ", rep.trial)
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
    let (runs, what) = tables::runs_caption(config.evaluation.runs, config.evaluation.moves);
    writeln!(out, "Measures over {runs} per policy\n({what})\n")?;
    writeln!(out, "{}\n", tables::measures_table(rep))?;
    if wide {
        writeln!(
            out,
            "Measures beyond the paper (means over runs, bits; intervals in summary.csv)\n"
        )?;
        writeln!(out, "{}", tables::sequence_tables(rep))?;
    }
    writeln!(out, "Findings (SPEC §9)\n")?;
    write!(out, "{}", tables::findings_text(&rep.findings))?;
    Ok(())
}

/// Refuses a `--config` file inside `--out`: the earlier result there is replaced whole, and
/// the configuration with it.
fn check_config_outside(config: Option<&Path>, dir: &Path) -> Result<()> {
    if let Some(config) = config
        && let (Ok(c), Ok(d)) = (std::fs::canonicalize(config), std::fs::canonicalize(dir))
        && c.starts_with(&d)
    {
        anyhow::bail!(
            "--config {} is inside --out {}, which reproduce replaces as a whole: move the configuration out of it or choose another --out",
            config.display(),
            dir.display()
        );
    }
    Ok(())
}

fn cmd_learn(a: LearnArgs, out: &mut dyn Write) -> Result<()> {
    let moves = KeyFlag("learning.moves", "--moves", a.moves);
    let config = a.config.load(&[&a.seed, &moves, &a.learner])?;
    check_size(&limits::learn(&config), &a.force, None)?;
    // Only the policy history is printed: the moves are streamed, not kept.
    let trial = learning_history(&config, a.trial);
    let history = &trial.history;
    if a.json.json {
        let mut doc = documents::learning_document(&config, &trial);
        doc["trial"] = serde_json::json!(a.trial);
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
    } else {
        let index = if a.trial == 0 {
            String::new()
        } else {
            format!("trial {}, ", a.trial)
        };
        writeln!(
            out,
            "Learning trial (seed {}, {index}{} moves): {} policies\n",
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
    let moves = KeyFlag("evaluation.moves", "--moves", a.moves);
    let mut config = a.config.load(&[&a.seed, &a.runs, &moves])?.into_config();
    // A user's policy is policy number 0 of trial 0 (model §8 streams), or checkpoint K.
    let number = match a.checkpoint {
        Some(k) => {
            config.evaluation.policies = entrobot_lab::EvaluatedPolicies::Checkpoints;
            k
        }
        None => 0,
    };
    check_size(&limits::evaluate(&config), &a.force, None)?;
    // Only aggregates are printed: the runs are aggregated as they finish.
    let eval = evaluate_streamed(&config, 0, number, &policy);
    if a.json.json {
        let doc = documents::evaluation_document(&config, &policy, eval);
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
    } else {
        write!(out, "{}", tables::evaluation_text(&config, &policy, eval))?;
    }
    Ok(())
}

fn cmd_bench(a: BenchArgs, out: &mut dyn Write) -> Result<()> {
    let config = a.config.load(&[&a.learner])?;
    let min = entrobot_lab::bench::min_moves(&config);
    if a.moves < min {
        anyhow::bail!(
            "--moves {}: too few to time; give at least {min} ({} parts of {} runs of {} moves, one run per lane)",
            a.moves,
            entrobot_lab::bench::PARTS,
            entrobot_sim::lanes::LANES,
            config.evaluation.moves
        );
    }
    check_size(
        &limits::bench(&config, a.moves, a.learning_moves),
        &a.force,
        None,
    )?;
    let r = entrobot_lab::bench::measure(&config, a.moves, a.learning_moves);
    let learning_rate = r.learning_moves_per_s;
    let (trials, policies, learned) = (r.learning_trials, r.learning_policies, &r.learned_policy);
    let ratio = r.learning_over_random_evaluation();
    if a.json.json {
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
