//! # entrobot-report
//!
//! Figures, an HTML report and a replay viewer, made from a results directory that the lab
//! wrote (`entrobot reproduce --out DIR`).
//!
//! What it is for: reading the directory's CSV and JSON files ([`data::Results`]), drawing the
//! paper's Figures 2–6 as SVG and PNG, laying out a self-contained `report.html` and a
//! self-contained `replay.html` that animates a recorded trajectory. [`render`] returns every
//! file's bytes; the caller writes them (the command line stages them atomically).
//!
//! What it is **not** for: it runs no simulation and recomputes no measure or finding — every
//! number it shows is read from the directory, so the report always agrees with the files. It
//! writes no files itself.
//!
//! ## Modules
//!
//! | module | role |
//! | --- | --- |
//! | [`data`] | reads a results directory into [`Results`] |
//! | `error` | [`ReportError`], what can keep the report from being made |
//! | `chart` | the toolkit every figure shares: an SVG writer, palette, markers, axes, line charts |
//! | [`figures`] | the per-policy charts (Figures 4a, 4b, 5, 6) and [`figures::all_figures`] |
//! | `arena` | Figures 2 and 3: the arena with the robot's paths, the 16 sensor states |
//! | [`png`] | PNG copies of the SVGs, rendered with `resvg` and the shipped DejaVu Sans |
//! | [`html`] | `report.html` |
//! | [`replay`] | `replay.html`, the animated trajectory |
//! | [`study`] | a study's or sweep's figures and `study.html` |
//! | [`checkpoints`] | a checkpoints result's figures (entropy, reward against training steps) |
//!
//! ## Example
//!
//! ```
//! use entrobot_lab::config::ExperimentConfig;
//! use entrobot_lab::experiment::reproduce;
//! use entrobot_lab::results::Invocation;
//! use entrobot_lab::results::reproduce::write_reproduction;
//!
//! let dir = tempfile::tempdir().unwrap();
//! let config = ExperimentConfig { seed: 1, ..Default::default() };
//! let invocation = Invocation { command_line: vec![], wall_time_s: 0.0 };
//! write_reproduction(dir.path(), &reproduce(&config, 0), invocation).unwrap();
//!
//! let rendered = entrobot_report::render(dir.path()).unwrap();
//! let names: Vec<String> = rendered.files.iter().map(|(p, _)| p.display().to_string()).collect();
//! assert!(names.contains(&"figures/entropy.svg".to_string()));
//! assert!(names.contains(&"figures/entropy.png".to_string()));
//! assert!(names.contains(&"report.html".to_string()));
//! assert_eq!(rendered.figures.len(), 6);
//! ```

mod arena;
mod chart;
pub mod checkpoints;
pub mod data;
mod error;
pub mod figures;
pub mod html;
pub mod png;
pub mod replay;
pub mod study;

use std::path::PathBuf;

pub use data::{ReadError, Results};
pub use error::ReportError;
pub use figures::{DrawError, Figure, SeriesInfo, SeriesKind};
pub use replay::ReplaySource;

/// The files derived from a results directory, as paths relative to it and their bytes.
#[derive(Debug, Clone)]
pub struct Rendered {
    /// `figures/*.svg`, `figures/*.png`, `report.html` and `replay.html` (of the learning
    /// trial).
    pub files: Vec<(PathBuf, Vec<u8>)>,
    /// The figures, with what they plot.
    pub figures: Vec<Figure>,
}

/// Reads the results directory `dir` and renders every figure, `report.html` and the replay
/// of the learning trial.
pub fn render(dir: &std::path::Path) -> Result<Rendered, ReportError> {
    let results = Results::read(dir)?;
    render_results(&results)
}

/// Renders every figure, `report.html` and the learning trial's `replay.html` from results
/// already read.
pub fn render_results(results: &Results) -> Result<Rendered, ReportError> {
    let figures = figures::all_figures(results)?;
    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    for f in &figures {
        let dir = PathBuf::from("figures");
        files.push((dir.join(f.file), f.svg.clone().into_bytes()));
        files.push((dir.join(f.png_file()), f.png.clone()));
    }
    files.push((
        PathBuf::from("report.html"),
        html::report_html(results, &figures).into_bytes(),
    ));
    files.push((
        PathBuf::from("replay.html"),
        replay::replay_html(results, ReplaySource::Learning)?.into_bytes(),
    ));
    Ok(Rendered { files, figures })
}
