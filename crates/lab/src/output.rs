//! Result files: CSV tables, JSON findings and the manifest, written so that a failure
//! leaves no partial output (every file goes to a temporary file first and is renamed into
//! place only once all of them are written).

use std::io::Write;
use std::path::{Path, PathBuf};

use entrobot_sim::{Action, SensorState, wrap_angle};
use serde::Serialize;

use crate::config::ExperimentConfig;
use crate::experiment::{Reproduction, Timings};
use crate::measures::{Measure, SequenceMeasure};

/// A failure to write results.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// An I/O error on a file or directory.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// A CSV error.
    #[error("cannot write {path}: {source}")]
    Csv {
        /// The path.
        path: String,
        /// The error.
        source: csv::Error,
    },
}

/// The invocation facts recorded in a manifest.
#[derive(Debug, Clone, Serialize)]
pub struct Invocation {
    /// The command line, as given.
    pub command_line: Vec<String>,
    /// Total wall time of the command so far (seconds).
    pub wall_time_s: f64,
}

/// `manifest.json`: what produced a results directory.
#[derive(Debug, Clone, Serialize)]
pub struct Manifest<'a> {
    /// The tool's name.
    pub tool: &'static str,
    /// The version of entrobot.
    pub version: &'static str,
    /// What built it: `git_describe`, `rustc`, `target`.
    #[serde(flatten)]
    pub build: crate::provenance::Build,
    /// The master seed.
    pub seed: u64,
    /// The trial index (SPEC §8: its stream index; 0 unless `--trial`).
    pub trial: u64,
    /// The full configuration, every key.
    pub config: &'a ExperimentConfig,
    /// Command line and wall time (the only fields that differ between identical runs).
    pub invocation: Invocation,
    /// Time per stage (seconds).
    pub timings: Timings,
}

/// Files staged in a directory, renamed into place together by [`Staged::commit`].
pub struct Staged {
    dir: PathBuf,
    created_dir: bool,
    files: Vec<(tempfile::NamedTempFile, PathBuf)>,
}

impl Staged {
    /// Starts staging files for `dir` (created if missing).
    pub fn new(dir: &Path) -> Result<Staged, OutputError> {
        let created_dir = !dir.exists();
        std::fs::create_dir_all(dir).map_err(|source| OutputError::Io {
            path: dir.display().to_string(),
            source,
        })?;
        Ok(Staged {
            dir: dir.to_path_buf(),
            created_dir,
            files: Vec::new(),
        })
    }

    fn io(&self, name: &str) -> impl Fn(std::io::Error) -> OutputError + use<> {
        let path = self.dir.join(name).display().to_string();
        move |source| OutputError::Io {
            path: path.clone(),
            source,
        }
    }

    /// Stages `bytes` as `name`.
    pub fn bytes(&mut self, name: &str, bytes: &[u8]) -> Result<(), OutputError> {
        let mut f = tempfile::NamedTempFile::new_in(&self.dir).map_err(self.io(name))?;
        f.write_all(bytes).map_err(self.io(name))?;
        self.files.push((f, self.dir.join(name)));
        Ok(())
    }

    /// Stages `name` as a file the caller writes in a stream (for files too large to build
    /// in memory): returns a handle to its temporary file, renamed into place by
    /// [`Staged::commit`] like the others. Flush any buffer over it before committing.
    pub fn stream(&mut self, name: &str) -> Result<std::fs::File, OutputError> {
        let f = tempfile::NamedTempFile::new_in(&self.dir).map_err(self.io(name))?;
        let handle = f.reopen().map_err(self.io(name))?;
        self.files.push((f, self.dir.join(name)));
        Ok(handle)
    }

    /// Stages a CSV file built by `fill`.
    pub fn csv(
        &mut self,
        name: &str,
        fill: impl FnOnce(&mut csv::Writer<&mut Vec<u8>>) -> csv::Result<()>,
    ) -> Result<(), OutputError> {
        let mut buf = Vec::new();
        let path = self.dir.join(name).display().to_string();
        let err = |source| OutputError::Csv {
            path: path.clone(),
            source,
        };
        {
            let mut w = csv::Writer::from_writer(&mut buf);
            fill(&mut w).map_err(err)?;
            w.flush().map_err(|e| err(e.into()))?;
        }
        self.bytes(name, &buf)
    }

    /// Stages `value` as pretty JSON.
    pub fn json(&mut self, name: &str, value: &impl Serialize) -> Result<(), OutputError> {
        let mut s = serde_json::to_string_pretty(value).expect("results serialise");
        s.push('\n');
        self.bytes(name, s.as_bytes())
    }

    /// Renames every staged file into place.
    pub fn commit(self) -> Result<(), OutputError> {
        for (file, path) in self.files {
            let p = path.display().to_string();
            file.persist(&path).map_err(|e| OutputError::Io {
                path: p,
                source: e.error,
            })?;
        }
        Ok(())
    }

    /// Drops every staged file, and the directory if this created it and it is empty.
    pub fn abandon(self) {
        let (dir, created) = (self.dir.clone(), self.created_dir);
        drop(self.files);
        if created {
            let _ = std::fs::remove_dir(dir);
        }
    }
}

/// Whether every run of every policy has its sequence measures (a reproduction does, unless
/// a run is shorter than two moves).
fn has_sequences(rep: &Reproduction) -> bool {
    rep.policies
        .iter()
        .all(|p| p.evaluation.sequences.len() == p.evaluation.runs.len())
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

/// Writes every result file of `rep` into `dir`: `manifest.json`, `policies.csv`,
/// `learning.csv`, `trajectories.csv`, `runs.csv`, `summary.csv` and `findings.json`.
pub fn write_reproduction(
    dir: &Path,
    rep: &Reproduction,
    invocation: Invocation,
) -> Result<(), OutputError> {
    let mut staged = Staged::new(dir)?;
    match stage_reproduction(&mut staged, rep, invocation) {
        Ok(()) => staged.commit(),
        Err(e) => {
            staged.abandon();
            Err(e)
        }
    }
}

fn stage_reproduction(
    st: &mut Staged,
    rep: &Reproduction,
    invocation: Invocation,
) -> Result<(), OutputError> {
    st.json(
        "manifest.json",
        &Manifest {
            tool: "entrobot",
            version: env!("CARGO_PKG_VERSION"),
            build: crate::provenance::BUILD,
            seed: rep.config.seed,
            trial: rep.trial,
            config: &rep.config,
            invocation,
            timings: rep.timings,
        },
    )?;

    st.csv("policies.csv", |w| {
        let mut header = vec!["policy".to_string(), "first_move".into(), "T".into()];
        header.extend(SensorState::all().map(|s| s.name()));
        w.write_record(&header)?;
        for p in &rep.policies {
            let r = &p.record;
            let mut row = vec![
                r.number.to_string(),
                r.first_move.to_string(),
                r.moves.to_string(),
            ];
            row.extend(SensorState::all().map(|s| r.policy.robot_label(s).to_string()));
            w.write_record(&row)?;
        }
        Ok(())
    })?;

    st.csv("learning.csv", |w| {
        w.write_record([
            "t",
            "x",
            "y",
            "heading",
            "state",
            "state_name",
            "explore",
            "action",
            "reward",
            "policy",
        ])?;
        for s in &rep.learning.steps {
            let state = SensorState::from_bits(s.state as u8);
            w.write_record([
                s.t.to_string(),
                s.before.x.to_string(),
                s.before.y.to_string(),
                wrap_angle(s.before.heading).to_string(),
                s.state.to_string(),
                state.name(),
                (s.explore as u8).to_string(),
                Action::ALL[s.action].letter().to_string(),
                s.reward.to_string(),
                s.policy.to_string(),
            ])?;
        }
        Ok(())
    })?;

    st.csv("trajectories.csv", |w| {
        w.write_record([
            "policy",
            "t",
            "x",
            "y",
            "heading",
            "state",
            "state_name",
            "action",
            "reward",
        ])?;
        for p in &rep.policies {
            for s in &p.trajectory {
                w.write_record([
                    p.record.number.to_string(),
                    s.t.to_string(),
                    s.before.x.to_string(),
                    s.before.y.to_string(),
                    wrap_angle(s.before.heading).to_string(),
                    s.state.to_string(),
                    SensorState::from_bits(s.state as u8).name(),
                    Action::ALL[s.action].letter().to_string(),
                    s.reward.to_string(),
                ])?;
            }
        }
        Ok(())
    })?;

    st.csv("runs.csv", |w| {
        let sequences = has_sequences(rep);
        let mut header = vec!["policy".to_string(), "run".into()];
        header.extend(Measure::ALL.iter().map(|m| m.key().to_string()));
        if sequences {
            header.extend(SequenceMeasure::ALL.iter().map(|m| m.key()));
        }
        w.write_record(&header)?;
        for p in &rep.policies {
            for (i, r) in p.evaluation.runs.iter().enumerate() {
                let mut row = vec![p.record.number.to_string(), i.to_string()];
                row.extend(r.0.iter().map(f64::to_string));
                if sequences {
                    row.extend(p.evaluation.sequences[i].0.iter().map(f64::to_string));
                }
                w.write_record(&row)?;
            }
        }
        Ok(())
    })?;

    st.csv("summary.csv", |w| {
        let mut header = vec![
            "policy".to_string(),
            "first_move".into(),
            "T".into(),
            "runs".into(),
        ];
        for m in Measure::ALL {
            for suffix in ["first", "mean", "ci95"] {
                header.push(format!("{}_{suffix}", m.key()));
            }
        }
        let sequences = has_sequences(rep);
        if sequences {
            for m in SequenceMeasure::ALL {
                for suffix in ["first", "mean", "ci95"] {
                    header.push(format!("{}_{suffix}", m.key()));
                }
            }
        }
        header.extend([
            "predicted_H_action".into(),
            "predicted_H_state".into(),
            "spec".into(),
        ]);
        w.write_record(&header)?;
        for p in &rep.policies {
            let r = &p.record;
            let mut row = vec![
                r.number.to_string(),
                r.first_move.to_string(),
                r.moves.to_string(),
                p.evaluation.runs.len().to_string(),
            ];
            for m in Measure::ALL {
                let e = p.evaluation.estimate(m);
                row.push(p.evaluation.first().get(m).to_string());
                row.push(e.mean.to_string());
                row.push(opt(e.half_width()));
            }
            if sequences {
                for (i, m) in SequenceMeasure::ALL.into_iter().enumerate() {
                    let e = p
                        .evaluation
                        .sequence_estimate(m)
                        .expect("sequences computed");
                    row.push(p.evaluation.sequences[0].0[i].to_string());
                    row.push(e.mean.to_string());
                    row.push(opt(e.half_width()));
                }
            }
            row.push(p.prediction.h_action.to_string());
            row.push(p.prediction.h_state.to_string());
            row.push(r.policy.robot_spec());
            w.write_record(&row)?;
        }
        Ok(())
    })?;

    #[derive(Serialize)]
    struct FindingsFile<'a> {
        seed: u64,
        trial: u64,
        policies: usize,
        runs: u64,
        findings: &'a [crate::findings::Finding],
        /// How the trial compares with the paper's, and the seed's first paper-like trial.
        comparison: crate::comparison::Comparison,
    }
    st.json(
        "findings.json",
        &FindingsFile {
            seed: rep.config.seed,
            trial: rep.trial,
            policies: rep.policies.len(),
            runs: rep.config.evaluation.runs,
            findings: &rep.findings,
            comparison: crate::comparison::compare(
                &rep.config,
                rep.trial,
                &rep.learning.history.records,
            ),
        },
    )?;
    Ok(())
}
