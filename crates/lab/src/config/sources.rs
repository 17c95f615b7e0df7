//! The layers of a configuration, the origin of each key, and the validated result.
//!
//! A [`Sources`] starts from the defaults and stacks layers, each overriding the keys it
//! sets: a configuration file ([`Sources::file`]), TOML tables such as a sweep plan's
//! `[config]` and its points ([`Sources::table`]), and single keys from command-line flags or
//! Python keyword arguments ([`Sources::set`]). Each layer is checked for unknown keys and
//! wrong types when it is added, so its errors name that layer (and the line, for a file);
//! [`Sources::validate`] then checks the values of the merged configuration once.

use std::collections::BTreeMap;
use std::fmt;
use std::ops::Deref;
use std::path::Path;

use serde::{Serialize, Serializer};
use toml::{Table, Value};

use super::{ConfigError, ExperimentConfig, check};

/// Where the value of a configuration key came from (shown in messages, recorded in
/// manifests as its text).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Origin {
    /// The built-in default (the paper's value).
    Default,
    /// A default of one command that differs from the built-in one (`entrobot study` runs
    /// 20 frozen runs per policy): the command's name.
    Command(String),
    /// A configuration file: its path.
    File(String),
    /// A sweep plan: its `[config]` table (`point` is `None`) or one of its points.
    Plan {
        /// The plan file.
        file: String,
        /// The point's index and its swept values (`key = value, …`).
        point: Option<(usize, String)>,
    },
    /// A command-line flag, such as `--seed`.
    Flag(String),
    /// A keyword argument of a Python function.
    Keyword {
        /// The function or class, such as `RobotEnv`.
        caller: String,
        /// The keyword, such as `world_turn_noise_max`.
        name: String,
    },
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::Default => write!(f, "default"),
            Origin::Command(c) => write!(f, "default of entrobot {c}"),
            Origin::File(p) => write!(f, "{p}"),
            Origin::Plan { file, point: None } => write!(f, "{file} [config]"),
            Origin::Plan {
                file,
                point: Some((i, desc)),
            } => write!(f, "{file}: point {i} ({desc})"),
            Origin::Flag(flag) => write!(f, "{flag}"),
            Origin::Keyword { caller, name } => write!(f, "{caller}({name}=…)"),
        }
    }
}

impl Serialize for Origin {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// The layers of one configuration, merged key by key (a later layer wins), with the origin
/// of every key a layer set.
///
/// ```
/// use entrobot_lab::config::{Origin, Sources};
///
/// let mut sources = Sources::new();
/// sources.text("[evaluation]\nruns = 7\n", Origin::File("my.toml".into()))?;
/// sources.set("seed", 3, Origin::Flag("--seed".into()))?;
/// let config = sources.validate()?;
/// assert_eq!((config.evaluation.runs, config.seed), (7, 3));
/// assert_eq!(config.origin("evaluation.runs").to_string(), "my.toml");
/// assert_eq!(config.origin("learning.moves").to_string(), "default");
/// # Ok::<(), entrobot_lab::ConfigError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct Sources {
    merged: Table,
    origins: BTreeMap<String, Origin>,
    name: Option<String>,
}

impl Sources {
    /// The defaults alone.
    pub fn new() -> Sources {
        Sources::default()
    }

    /// Names the configuration in messages about keys no layer set (a value that clashes
    /// with a default, say): the first file's path unless given, else `configuration`.
    pub fn name(&mut self, name: impl Into<String>) -> &mut Sources {
        self.name = Some(name.into());
        self
    }

    /// Adds the TOML file at `path` as a layer.
    pub fn file(&mut self, path: &Path) -> Result<&mut Sources, ConfigError> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| ConfigError::Read {
            path: shown.clone(),
            error,
        })?;
        if self.name.is_none() {
            self.name = Some(shown.clone());
        }
        self.text(&text, Origin::File(shown))
    }

    /// Adds TOML `text` as a layer; its errors give line numbers.
    pub fn text(&mut self, text: &str, origin: Origin) -> Result<&mut Sources, ConfigError> {
        check_text(text, &origin)?;
        let table: Table = text.parse().map_err(|e: toml::de::Error| {
            // Such as an integer above 2^63 − 1, which a key's type accepts but a TOML
            // table cannot hold: name the line and its key.
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            let key = line
                .and_then(|l| key_on_line(text, l))
                .map(|k| format!("{k}: "))
                .unwrap_or_default();
            ConfigError::Parse {
                origin: origin.to_string(),
                line,
                key,
                message: one_line(e.message()),
            }
        })?;
        self.merge(&table, &origin)
    }

    /// Adds a TOML table (sections as sub-tables, or dotted keys) as a layer.
    pub fn table(&mut self, table: &Table, origin: Origin) -> Result<&mut Sources, ConfigError> {
        let mut nested = Table::new();
        for (key, value) in leaves(table) {
            set_dotted(&mut nested, &key, value).map_err(|message| ConfigError::Key {
                origin: origin.to_string(),
                key: key.clone(),
                message,
            })?;
        }
        check_table(&nested, &origin)?;
        self.merge(&nested, &origin)
    }

    /// Sets the dotted `key` (such as `world.turn_noise_max`) to `value`: one layer of one
    /// key, from a flag or a keyword argument.
    pub fn set(
        &mut self,
        key: &str,
        value: impl Serialize,
        origin: Origin,
    ) -> Result<&mut Sources, ConfigError> {
        let value = Value::try_from(value).map_err(|e| ConfigError::Key {
            origin: origin.to_string(),
            key: key.to_string(),
            message: format!("not a configuration value: {}", one_line(&e.to_string())),
        })?;
        let mut table = Table::new();
        set_dotted(&mut table, key, value).map_err(|message| ConfigError::Key {
            origin: origin.to_string(),
            key: key.to_string(),
            message,
        })?;
        check_table(&table, &origin)?;
        self.merge(&table, &origin)
    }

    /// Where the value of `key` comes from.
    pub fn origin(&self, key: &str) -> &Origin {
        self.origins.get(key).unwrap_or(&Origin::Default)
    }

    /// Whether a layer sets `key`.
    pub fn sets(&self, key: &str) -> bool {
        self.origins.contains_key(key)
    }

    /// The merged configuration, its values checked (the one validation), every learner key
    /// resolved to the value it takes.
    pub fn validate(&self) -> Result<Validated, ConfigError> {
        let whole = Origin::File(self.shown_name().to_string());
        let config: ExperimentConfig = deserialize(self.merged.clone(), &whole)?;
        finish(config, self.origins.clone(), |key| self.blame(key))
    }

    fn shown_name(&self) -> &str {
        self.name.as_deref().unwrap_or("configuration")
    }

    /// The source to name for a refused `key`: the layer that set it, else the whole.
    fn blame(&self, key: &str) -> String {
        match self.origins.get(key) {
            Some(o) if *o != Origin::Default => o.to_string(),
            _ => self.shown_name().to_string(),
        }
    }

    fn merge(&mut self, table: &Table, origin: &Origin) -> Result<&mut Sources, ConfigError> {
        for (key, value) in leaves(table) {
            set_dotted(&mut self.merged, &key, value).map_err(|message| ConfigError::Key {
                origin: origin.to_string(),
                key: key.clone(),
                message,
            })?;
            self.origins.insert(key, origin.clone());
        }
        Ok(self)
    }
}

impl ExperimentConfig {
    /// Validates a configuration built in code (every key's origin the default); files,
    /// plans, flags and keyword arguments go through [`Sources`].
    pub fn validate(self) -> Result<Validated, ConfigError> {
        finish(self, BTreeMap::new(), |_| "configuration".to_string())
    }
}

/// The one validation: checks `config`, resolves its learner keys.
fn finish(
    mut config: ExperimentConfig,
    origins: BTreeMap<String, Origin>,
    blame: impl Fn(&str) -> String,
) -> Result<Validated, ConfigError> {
    check(&config).map_err(|param| ConfigError::Range {
        origin: blame(&param.key),
        param,
    })?;
    // Record every learner key with the value it takes.
    let resolved = config.learner.resolved();
    let given_learner = std::mem::replace(&mut config.learner, resolved);
    Ok(Validated {
        config,
        given_learner,
        origins,
    })
}

/// A configuration whose every value was checked, with the origin of each key: what the
/// experiment code takes. Built only by [`Sources::validate`] and
/// [`ExperimentConfig::validate`]; it serialises as the configuration itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Validated {
    config: ExperimentConfig,
    /// The `[learner]` section as the sources gave it, before its keys were resolved.
    given_learner: entrobot_sim::LearnerParams,
    origins: BTreeMap<String, Origin>,
}

impl Validated {
    /// The configuration.
    pub fn config(&self) -> &ExperimentConfig {
        &self.config
    }

    /// The configuration, without its origins.
    pub fn into_config(self) -> ExperimentConfig {
        self.config
    }

    /// The configuration with its `[learner]` section as the sources gave it (keys left
    /// out stay out; they take the same values): the form a sweep's records header has
    /// always held, kept so that its files stay byte-identical.
    pub fn into_config_as_given(self) -> ExperimentConfig {
        ExperimentConfig {
            learner: self.given_learner,
            ..self.config
        }
    }

    /// The keys some layer set, with the layer (keys absent take the default).
    pub fn origins(&self) -> &BTreeMap<String, Origin> {
        &self.origins
    }

    /// Where the value of `key` comes from.
    pub fn origin(&self, key: &str) -> &Origin {
        self.origins.get(key).unwrap_or(&Origin::Default)
    }
}

impl Deref for Validated {
    type Target = ExperimentConfig;

    fn deref(&self) -> &ExperimentConfig {
        &self.config
    }
}

impl Serialize for Validated {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.config.serialize(s)
    }
}

/// Sets the dotted `key` of `table` to `value`, creating sub-tables as needed.
pub(crate) fn set_dotted(table: &mut Table, key: &str, value: Value) -> Result<(), String> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err("not a configuration key".to_string());
    }
    let mut t = table;
    for (i, part) in parts[..parts.len() - 1].iter().enumerate() {
        let entry = t
            .entry(part.to_string())
            .or_insert_with(|| Value::Table(Table::new()));
        t = entry
            .as_table_mut()
            .ok_or_else(|| format!("{} is a value, not a section", parts[..=i].join(".")))?;
    }
    t.insert(parts[parts.len() - 1].to_string(), value);
    Ok(())
}

/// The leaves of `table` as dotted keys, in key order.
pub(crate) fn leaves(table: &Table) -> Vec<(String, Value)> {
    fn walk(prefix: &str, table: &Table, out: &mut Vec<(String, Value)>) {
        for (k, v) in table {
            let key = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                Value::Table(t) => walk(&key, t, out),
                v => out.push((key, v.clone())),
            }
        }
    }
    let mut out = Vec::new();
    walk("", table, &mut out);
    out
}

/// The dotted key set on line `line` (from 1) of TOML `text` (`key = value` under the last
/// `[section]` above it), when the line sets one.
fn key_on_line(text: &str, line: usize) -> Option<String> {
    let lines: Vec<&str> = text.lines().collect();
    let (key, _) = lines.get(line.checked_sub(1)?)?.split_once('=')?;
    let key = key.trim().trim_matches('"');
    let section = lines[..line - 1].iter().rev().find_map(|l| {
        let l = l.trim();
        (l.starts_with('[') && !l.starts_with("[["))
            .then(|| l.trim_matches(['[', ']']).trim().to_string())
    });
    Some(match section {
        Some(s) if !s.is_empty() => format!("{s}.{key}"),
        _ => key.to_string(),
    })
}

fn one_line(m: &str) -> String {
    m.trim().replace('\n', "; ")
}

/// The key of a serde path, with a trailing `: ` (empty for the root).
fn key_of(path: &serde_path_to_error::Path) -> String {
    let path = path.to_string();
    if path == "." || path.is_empty() {
        String::new()
    } else {
        format!("{path}: ")
    }
}

/// Checks a layer of TOML text for syntax, unknown keys and types, with line numbers.
fn check_text(text: &str, origin: &Origin) -> Result<(), ConfigError> {
    let line_of = |span: Option<std::ops::Range<usize>>| {
        span.map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
    };
    let de = toml::Deserializer::parse(text).map_err(|e| ConfigError::Parse {
        origin: origin.to_string(),
        line: Some(line_of(e.span()).unwrap_or(1)),
        key: String::new(),
        message: one_line(e.message()),
    })?;
    serde_path_to_error::deserialize::<_, ExperimentConfig>(de)
        .map(drop)
        .map_err(|e| ConfigError::Parse {
            origin: origin.to_string(),
            line: Some(line_of(e.inner().span()).unwrap_or(0)),
            key: key_of(e.path()),
            message: one_line(e.inner().message()),
        })
}

/// Checks a layer given as a table for unknown keys and types.
fn check_table(table: &Table, origin: &Origin) -> Result<(), ConfigError> {
    deserialize(table.clone(), origin).map(drop)
}

fn deserialize(table: Table, origin: &Origin) -> Result<ExperimentConfig, ConfigError> {
    serde_path_to_error::deserialize(Value::Table(table)).map_err(|e| ConfigError::Parse {
        origin: origin.to_string(),
        line: None,
        key: key_of(e.path()),
        message: one_line(e.inner().message()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn later_layers_win_and_keep_their_origin() {
        let mut s = Sources::new();
        s.text(
            "seed = 4\n[world]\nturn_noise_max = 0.1\n",
            Origin::File("a.toml".into()),
        )
        .unwrap()
        .set("seed", 9u64, Origin::Flag("--seed".into()))
        .unwrap();
        let v = s.validate().unwrap();
        assert_eq!((v.seed, v.world.turn_noise_max), (9, 0.1));
        assert_eq!(v.origin("seed"), &Origin::Flag("--seed".into()));
        assert_eq!(
            v.origin("world.turn_noise_max"),
            &Origin::File("a.toml".into())
        );
        assert_eq!(v.origin("world.arena_width"), &Origin::Default);
        // The learner keys take their values.
        assert_eq!(v.learner, entrobot_sim::LearnerParams::default().resolved());
    }

    #[test]
    fn a_refused_value_names_the_layer_that_set_it() {
        let mut s = Sources::new();
        s.name("base.toml");
        s.set(
            "world.turn_noise_max",
            -1.0,
            Origin::Keyword {
                caller: "RobotEnv".into(),
                name: "world_turn_noise_max".into(),
            },
        )
        .unwrap();
        let e = s.validate().unwrap_err();
        assert_eq!(e.key(), Some("world.turn_noise_max"));
        let m = e.to_string();
        assert!(
            m.starts_with("RobotEnv(world_turn_noise_max=…): world.turn_noise_max = -1"),
            "{m}"
        );
        // A clash with a default names the whole configuration.
        let mut s = Sources::new();
        s.name("base.toml");
        s.set("world.arena_width", 5.0, Origin::Flag("--x".into()))
            .unwrap();
        let m = s.validate().unwrap_err().to_string();
        assert!(m.starts_with("base.toml: world.robot_width"), "{m}");
    }

    #[test]
    fn bad_layers_are_refused_when_added() {
        let mut s = Sources::new();
        let e = s
            .set("world.bogus", 1, Origin::Flag("--b".into()))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("--b: world.bogus: unknown field"), "{e}");
        let e = s
            .set("seed", "x", Origin::Flag("--seed".into()))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("--seed: seed: "), "{e}");
        let e = s
            .set("seed.x", 1, Origin::Flag("--s".into()))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("seed: expected u64") || e.contains("seed"),
            "{e}"
        );
        assert!(s.set("a..b", 1, Origin::Default).is_err());
        // Nothing refused reached the merged configuration.
        assert_eq!(
            s.validate().unwrap().config(),
            &ExperimentConfig::default()
                .validate()
                .unwrap()
                .into_config()
        );
        // A seed a TOML file could not hold is refused, not wrapped.
        let e = s
            .set("seed", u64::MAX, Origin::Flag("--seed".into()))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("--seed: seed: not a configuration value"),
            "{e}"
        );
    }

    #[test]
    fn validated_serialises_as_its_configuration() {
        let v = Sources::new().validate().unwrap();
        assert_eq!(
            serde_json::to_string(&v).unwrap(),
            serde_json::to_string(v.config()).unwrap()
        );
        let o = serde_json::to_string(&Origin::Plan {
            file: "p.toml".into(),
            point: Some((2, "seed = 3".into())),
        })
        .unwrap();
        assert_eq!(o, "\"p.toml: point 2 (seed = 3)\"");
    }
}
