//! The flags several commands share, each a small clap struct flattened into the commands
//! that take it, and each setting its configuration key as one layer of the configuration
//! pipeline ([`Sources`]): defaults < `--config` file < flags.

use std::path::PathBuf;

use clap::Args;
use entrobot_lab::config::{ConfigError, Origin, Sources, Validated};
use entrobot_sim::LearnerKind;
use serde::Serialize;

/// The largest seed: the largest integer a TOML configuration file holds, so that every
/// configuration run can be written back as a file.
pub(crate) const MAX_SEED: u64 = i64::MAX as u64;

/// The most worker threads a study or sweep takes (`--threads`): far above any machine's
/// cores today, low enough that a typo cannot spawn thousands of threads.
pub(crate) const MAX_THREADS: u64 = 1024;

/// A whole number from `min` to `max`, or a message in words: "must be at least 1" (clap
/// prefixes the flag and the value given).
pub(crate) fn in_range(text: &str, min: u64, max: u64) -> Result<u64, String> {
    let t = text.trim();
    let n: i128 = match t.strip_prefix('+').unwrap_or(t).parse() {
        Ok(n) => n,
        // Too long for i128 (but all digits): far above any bound.
        Err(_)
            if !t.is_empty()
                && t.trim_start_matches('-')
                    .bytes()
                    .all(|b| b.is_ascii_digit()) =>
        {
            if t.starts_with('-') {
                i128::MIN
            } else {
                i128::MAX
            }
        }
        Err(_) => return Err("not a whole number".to_string()),
    };
    if n < min as i128 {
        Err(format!("must be at least {min}"))
    } else if n > max as i128 {
        Err(format!("must be at most {max}"))
    } else {
        Ok(n as u64)
    }
}

/// A count flag: a whole number, at least 1.
pub(crate) fn at_least_one(text: &str) -> Result<u64, String> {
    in_range(text, 1, u64::MAX)
}

/// `--seed`: 0 to [`MAX_SEED`].
pub(crate) fn seed(text: &str) -> Result<u64, String> {
    in_range(text, 0, MAX_SEED)
}

/// `--threads`: 1 to [`MAX_THREADS`].
pub(crate) fn threads(text: &str) -> Result<u64, String> {
    in_range(text, 1, MAX_THREADS)
}

/// `--force` of the commands that write a directory or run a large request.
#[derive(Args, Debug, Clone, Copy, Default)]
pub(crate) struct ForceFlag {
    /// Override the refusals that protect existing directories (what --out holds — a study,
    /// sweep or merge, another command's result, a folder of your own — is replaced as a
    /// whole, deleted only once the new result is in place) and the size limit (a request
    /// over 10^10 simulated moves). A directory a live process is writing (its .lock held) is
    /// refused all the same.
    #[arg(long)]
    pub(crate) force: bool,
}

/// A flag that sets configuration keys.
pub(crate) trait Layer {
    /// Adds this flag's layer (nothing when the flag is absent).
    fn apply(&self, sources: &mut Sources) -> Result<(), ConfigError>;
}

/// Sets `key` to `value` as given by `--flag`, when given.
pub(crate) fn set_flag<T: Serialize>(
    sources: &mut Sources,
    key: &str,
    flag: &str,
    value: Option<T>,
) -> Result<(), ConfigError> {
    if let Some(v) = value {
        sources.set(key, v, Origin::Flag(flag.to_string()))?;
    }
    Ok(())
}

/// `--config FILE`.
#[derive(Args, Debug)]
pub(crate) struct ConfigFile {
    /// A TOML configuration file (see `entrobot config`); flags override it.
    #[arg(long, value_name = "FILE")]
    pub(crate) config: Option<PathBuf>,
}

impl ConfigFile {
    /// The configuration: `base` (the defaults, or a command's own defaults over them),
    /// this file, then `flags`, validated once.
    pub(crate) fn load_over(
        &self,
        mut base: Sources,
        flags: &[&dyn Layer],
    ) -> Result<Validated, ConfigError> {
        if let Some(path) = &self.config {
            base.file(path)?;
        }
        for f in flags {
            f.apply(&mut base)?;
        }
        base.validate()
    }

    /// The configuration: the defaults, this file, then `flags`, validated once.
    pub(crate) fn load(&self, flags: &[&dyn Layer]) -> Result<Validated, ConfigError> {
        self.load_over(Sources::new(), flags)
    }
}

/// `--learner NAME`.
#[derive(Args, Debug)]
pub(crate) struct LearnerFlag {
    /// The learner: paper, monte-carlo, q-learning, sarsa or expected-sarsa (its keys come from the
    /// configuration's `[learner]` section; see `entrobot config --learner NAME`) [default:
    /// learner.kind of --config, else paper].
    #[arg(long, value_name = "NAME", value_parser = parse_learner)]
    pub(crate) learner: Option<LearnerKind>,
}

impl Layer for LearnerFlag {
    fn apply(&self, sources: &mut Sources) -> Result<(), ConfigError> {
        set_flag(
            sources,
            "learner.kind",
            "--learner",
            self.learner.map(|k| k.name()),
        )
    }
}

pub(crate) fn parse_learner(name: &str) -> Result<LearnerKind, String> {
    LearnerKind::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = LearnerKind::ALL.iter().map(|k| k.name()).collect();
        format!("unknown learner `{name}`: use one of {}", names.join(", "))
    })
}

/// `--seed N`.
#[derive(Args, Debug)]
pub(crate) struct SeedFlag {
    /// Master seed (0 to 2^63 − 1) [default: seed of --config, else 1].
    #[arg(long, value_parser = seed, allow_negative_numbers = true)]
    pub(crate) seed: Option<u64>,
}

impl Layer for SeedFlag {
    fn apply(&self, sources: &mut Sources) -> Result<(), ConfigError> {
        set_flag(sources, "seed", "--seed", self.seed)
    }
}

/// `--runs N`.
#[derive(Args, Debug)]
pub(crate) struct RunsFlag {
    /// Frozen evaluation runs per policy (1 is the paper's protocol) [default:
    /// evaluation.runs of --config, else 100].
    #[arg(long, value_parser = at_least_one, allow_negative_numbers = true)]
    pub(crate) runs: Option<u64>,
}

impl Layer for RunsFlag {
    fn apply(&self, sources: &mut Sources) -> Result<(), ConfigError> {
        set_flag(sources, "evaluation.runs", "--runs", self.runs)
    }
}

/// `--json`.
#[derive(Args, Debug)]
pub(crate) struct JsonFlag {
    /// Print JSON instead of text.
    #[arg(long)]
    pub(crate) json: bool,
}

/// A flag given as a configuration key, its flag name and its value.
pub(crate) struct KeyFlag<T>(pub &'static str, pub &'static str, pub Option<T>);

impl<T: Serialize + Copy> Layer for KeyFlag<T> {
    fn apply(&self, sources: &mut Sources) -> Result<(), ConfigError> {
        set_flag(sources, self.0, self.1, self.2)
    }
}

/// Refuses `estimate` when it breaks this machine's limits (moves unless `force`, memory,
/// the free disk of `out` when the command writes there): one line, before any work.
pub(crate) fn check_size(
    estimate: &entrobot_lab::limits::Estimate,
    force: &ForceFlag,
    out: Option<&std::path::Path>,
) -> anyhow::Result<()> {
    use entrobot_lab::limits::{Limits, check};
    Ok(check(estimate, &Limits::here(force.force, out), out)?)
}
