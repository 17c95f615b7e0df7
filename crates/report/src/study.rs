//! Study and sweep figures, and the study page: entropy and total reward against learning
//! time with 95% bands (read from a study directory's `by_time.csv`), the power ladder
//! (`power.csv`: how often each finding holds against the runs per policy, log x), the findings table
//! (`findings.csv`, `findings_paper_like.csv`) in a self-contained `study.html`, and a sweep's
//! chosen measure against its swept key (`points.csv`, `manifest.json`) as `sweep.svg`.
//! Every number is read from the directory's files.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use entrobot_lab::results::study::{self as files, FindingRow, StatRow};
use entrobot_lab::results::table::{Table, read_json, read_text};
use entrobot_lab::results::{MANIFEST, ReadError};

use crate::chart::{Axis, Entry, LineChart, Marker, PALETTE, Series, SeriesKind, inline_svg};
use crate::figures::png_name;
use crate::html::esc;
use crate::png::{PngError, svg_to_png};

/// A failure to read a study or sweep directory or to draw its figures.
#[derive(Debug, thiserror::Error)]
pub enum StudyReportError {
    /// A file of the directory is missing or malformed.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// A figure could not be rendered as PNG.
    #[error("cannot draw figures/{file}: {source}")]
    Draw {
        /// The figure's SVG file.
        file: &'static str,
        /// The renderer's error.
        source: PngError,
    },
}

type Res<T> = Result<T, StudyReportError>;

/// A finite number in the column `key` of a `points.csv` row.
fn num(t: &Table, rec: &csv::StringRecord, key: &str) -> Option<f64> {
    let c = t.col(key).ok()?;
    t.text(rec, c).parse().ok().filter(|v: &f64| v.is_finite())
}

/// A series: name, `(x, mean, low, high)` points (low/high equal to the mean when there is no
/// interval).
struct Curve {
    name: String,
    points: Vec<(f64, f64, f64, f64)>,
}

/// The kind of axis a chart's quantity needs.
#[derive(Clone, Copy)]
struct Scale {
    /// Whole-number ticks (moves, points).
    integer: bool,
    /// The axis starts at 0 (or below, for negative data).
    from_zero: bool,
}

const REAL: Scale = Scale {
    integer: false,
    from_zero: false,
};

/// A chart of curves with bands (`bands`) or error bars, with a legend inside the plot.
fn chart(
    title: &str,
    (x_desc, xs): (&str, Scale),
    (y_desc, ys): (&str, Scale),
    curves: &[Curve],
    bands: bool,
) -> String {
    let all = curves.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, _, lo, hi) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(lo);
        y1 = y1.max(hi);
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if xs.from_zero {
        x0 = x0.min(0.0);
    }
    if ys.from_zero {
        y0 = y0.min(0.0);
    }
    let markers = [
        Marker::Circle,
        Marker::Triangle,
        Marker::Square,
        Marker::Circle,
    ];
    let kind = if bands {
        SeriesKind::BandLine
    } else {
        SeriesKind::ErrorBars
    };
    let series: Vec<Series> = curves
        .iter()
        .enumerate()
        .map(|(i, c)| Series {
            name: c.name.clone(),
            kind,
            color: PALETTE[i % PALETTE.len()],
            marker: markers[i % markers.len()],
            points: c.points.iter().map(|p| (p.0, p.1)).collect(),
            band: c.points.iter().map(|p| (p.0, p.2, p.3)).collect(),
        })
        .collect();
    let legend: Vec<Entry> = series
        .iter()
        .map(|s| Entry::new(s.name.clone(), s.kind, s.color, s.marker))
        .collect();
    LineChart {
        title,
        x_desc,
        y_desc,
        x: Axis::nice(x0, x1, xs.integer, 8),
        y: Axis::nice(y0, y1, ys.integer, 6),
        x_grid: true,
        series: &series,
        legend: &legend,
    }
    .svg()
}

/// A figure of a study or sweep.
#[derive(Debug, Clone)]
pub struct StudyFigure {
    /// Its SVG's file under `figures/` (the PNG's is the same with `.png`).
    pub file: &'static str,
    /// What it shows.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
    /// The same figure as PNG.
    pub png: Vec<u8>,
}

/// A figure whose PNG is not drawn yet.
struct Draft {
    file: &'static str,
    caption: String,
    svg: String,
}

impl Draft {
    fn new(file: &'static str, caption: String, svg: String) -> Draft {
        Draft { file, caption, svg }
    }

    /// The figure, its PNG drawn.
    fn draw(self) -> Res<StudyFigure> {
        let Draft { file, caption, svg } = self;
        let png = svg_to_png(&svg).map_err(|source| StudyReportError::Draw { file, source })?;
        Ok(StudyFigure {
            file,
            caption,
            svg,
            png,
        })
    }
}

/// The figures of `drafts`, their PNGs drawn in parallel; a failure is that of the first
/// draft that fails.
fn draw_all(drafts: Vec<Draft>) -> Res<Vec<StudyFigure>> {
    use rayon::prelude::*;
    let drawn: Vec<Res<StudyFigure>> = drafts.into_par_iter().map(Draft::draw).collect();
    drawn.into_iter().collect()
}

impl StudyFigure {
    fn new(file: &'static str, caption: String, svg: String) -> Res<StudyFigure> {
        Draft::new(file, caption, svg).draw()
    }

    /// The SVG and the PNG, as paths under the directory with their bytes.
    fn files(self) -> [(PathBuf, Vec<u8>); 2] {
        let dir = PathBuf::from("figures");
        [
            (dir.join(png_name(self.file)), self.png),
            (dir.join(self.file), self.svg.into_bytes()),
        ]
    }
}

/// The learning-time series of `measure` from `by_time.csv` rows (checkpoints only).
fn time_series(rows: &[StatRow], measure: &str, name: &str) -> Curve {
    let points = rows
        .iter()
        .filter(|r| r.measure == measure)
        .filter_map(|r| {
            let (t, m) = (r.at()?, r.mean);
            Some((t, m, r.ci_low.unwrap_or(m), r.ci_high.unwrap_or(m)))
        })
        .collect();
    Curve {
        name: name.to_string(),
        points,
    }
}

/// The power figure of a study: how often each finding holds against the runs per policy it
/// is decided on (`power.csv`, log x), with its 95% Wilson band. `None` for a study written
/// before `power.csv` existed.
fn power_figure(dir: &Path) -> Res<Option<Draft>> {
    let path = dir.join(files::POWER);
    if !path.is_file() {
        return Ok(None);
    }
    let rows = files::read_power(&path)?;
    let mut rungs: Vec<u64> = rows.iter().map(|r| r.runs).collect();
    rungs.sort_unstable();
    rungs.dedup();
    let mut ids: Vec<&str> = Vec::new();
    for r in &rows {
        if !ids.contains(&r.finding.as_str()) {
            ids.push(&r.finding);
        }
    }
    let markers = [Marker::Circle, Marker::Triangle, Marker::Square];
    let series: Vec<Series> = ids
        .iter()
        .enumerate()
        .map(|(i, id)| {
            let mine: Vec<_> = rows
                .iter()
                .filter(|r| r.finding == *id)
                .filter_map(|r| Some((r.runs as f64, r.fraction?, r.ci_low?, r.ci_high?)))
                .collect();
            Series {
                name: (*id).to_string(),
                kind: SeriesKind::BandLine,
                color: PALETTE[i % PALETTE.len()],
                marker: markers[i % markers.len()],
                points: mine.iter().map(|p| (p.0, p.1)).collect(),
                band: mine.iter().map(|p| (p.0, p.2, p.3)).collect(),
            }
        })
        .collect();
    let legend: Vec<Entry> = series
        .iter()
        .map(|s| Entry::new(s.name.clone(), s.kind, s.color, s.marker))
        .collect();
    let svg = LineChart {
        title: "How often each finding holds, by the runs it is decided on",
        x_desc: "frozen runs per policy (log scale)",
        y_desc: "fraction of trials where it holds",
        x: Axis::log_integers(&rungs),
        y: Axis::nice(0.0, 1.0, false, 5),
        x_grid: true,
        series: &series,
        legend: &legend,
    }
    .svg();
    let trials = rows.first().map_or(0, |r| r.trials);
    Ok(Some(Draft::new(
        "power.svg",
        format!(
            "The power ladder: each finding decided on the first r frozen runs of every policy of every trial (r on a log scale), the fraction of trials where it holds with its 95% Wilson band; C6 over the trials it applies to ({trials} trials in all for the others)."
        ),
        svg,
    )))
}

/// The study figures of the study directory `dir`: entropy and total reward against
/// learning time, with 95% bands over trials.
pub fn study_figures(dir: &Path) -> Res<Vec<StudyFigure>> {
    let rows = files::read_stats(&dir.join(files::BY_TIME), "t")?;
    let trials = rows.first().map_or(String::new(), |r| r.trials.to_string());
    let entropy = [
        ("H_state", "H(S) state"),
        ("H_action", "H(A) action"),
        ("H_R0", "H(R0) reward, 2 bins"),
        ("H_R2", "H(R2) reward, 11 bins"),
    ]
    .map(|(k, n)| time_series(&rows, k, n));
    let reward = [time_series(&rows, "total_reward", "total reward")];
    let moves = Scale {
        integer: true,
        from_zero: true,
    };
    // The power figure first, as its failure was reported first when the figures were drawn
    // one by one; it is listed last.
    let power = power_figure(dir)?;
    let with_power = power.is_some();
    let mut drafts: Vec<Draft> = power.into_iter().collect();
    drafts.extend([
        Draft::new(
            "study_entropy.svg",
            format!(
                "Entropy of the policy in effect at move t of learning (every 10 moves), mean over {trials} trials with its 95% confidence band; each trial's policy is evaluated by frozen runs."
            ),
            chart(
                "Entropy against learning time",
                ("learning move t", moves),
                (
                    "entropy (bits)",
                    Scale {
                        integer: false,
                        from_zero: true,
                    },
                ),
                &entropy,
                true,
            ),
        ),
        Draft::new(
            "study_reward.svg",
            format!(
                "Total reward over a frozen run of the policy in effect at move t, mean over {trials} trials with its 95% confidence band."
            ),
            chart(
                "Total reward against learning time",
                ("learning move t", moves),
                ("total reward (points)", moves),
                &reward,
                true,
            ),
        ),
    ]);
    let mut figures = draw_all(drafts)?;
    if with_power {
        figures.rotate_left(1);
    }
    Ok(figures)
}

fn findings_table(dir: &Path) -> Res<String> {
    let all = files::read_findings(&dir.join(files::FINDINGS))?;
    let paper = files::read_findings(&dir.join(files::FINDINGS_PAPER_LIKE))?;
    let cell = |r: Option<&FindingRow>| match r {
        Some(r) if r.fraction.is_some() => format!(
            "{:.3} [{:.3}, {:.3}]<span class=\"sub\">{} of {} trials</span>",
            r.fraction.unwrap_or(0.0),
            r.ci_low.unwrap_or(0.0),
            r.ci_high.unwrap_or(0.0),
            r.holds,
            r.trials
        ),
        _ => "n/a (no trial)".to_string(),
    };
    let mut s = String::from(
        "<table><thead><tr><th>finding</th><th>all trials: fraction [95% Wilson]</th><th>paper-like trials</th></tr></thead><tbody>",
    );
    for r in &all {
        let id = &r.finding;
        let p = paper.iter().find(|p| &p.finding == id);
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(id),
            cell(Some(r)),
            cell(p)
        );
    }
    s.push_str("</tbody></table>");
    Ok(s)
}

/// `study.html` (self-contained: inline SVG and CSS) and the study's figures, as paths
/// relative to `dir` with their bytes.
pub fn render_study(dir: &Path) -> Res<Vec<(PathBuf, Vec<u8>)>> {
    let figures = study_figures(dir)?;
    let summary = read_text(&dir.join(files::SUMMARY_TXT))?;
    let mut h = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>entrobot study</title><style>\
         body{font-family:system-ui,sans-serif;max-width:1100px;margin:0 auto;padding:1em 1.5em;color:#222}\
         table{border-collapse:collapse;font-size:.9em}th,td{border:1px solid #ccc;padding:.25em .6em;text-align:center}\
         th{background:#f0f0f0}.sub{display:block;color:#777;font-size:.85em}figure{margin:1.5em 0;border:1px solid #ddd;padding:.6em}\
         figure svg{max-width:100%;height:auto}pre{background:#f6f6f6;padding:.8em;overflow-x:auto;font-size:.85em}\
         </style></head><body>\n<h1>entrobot study: how often do the paper's findings hold?</h1>\n",
    );
    // The stated answer, as summary.json gives it (every number from the study).
    // (A study written before the answer existed has none: the page then opens with the
    // findings.)
    let answer: Vec<String> = files::read_summary(&dir.join(files::SUMMARY_JSON))
        .map(|j| j.answer.text)
        .unwrap_or_default();
    if let Some((head, items)) = answer.split_first() {
        let _ = write!(
            h,
            "<section id=\"answer\"><h2>The answer</h2><p>{}</p><ul>",
            esc(head)
        );
        for l in items {
            let _ = write!(h, "<li>{}</li>", esc(l.trim_start_matches("- ")));
        }
        h.push_str("</ul><p>Effects in <code>effects.csv</code>, findings along the power ladder in <code>power.csv</code>.</p></section>\n");
    }
    h.push_str("<h2>Findings (SPEC §9)</h2>\n");
    h.push_str(&findings_table(dir)?);
    h.push_str(
        "<p>C6 is counted over the trials where FR's action goes from A to L. Paper-like trials change the states none, FL+FR, FR and FL exactly as the paper's Table 1 does.</p>\n<h2>Against learning time</h2>\n",
    );
    for f in &figures {
        let _ = writeln!(
            h,
            "<figure>{}<figcaption>{}</figcaption></figure>",
            inline_svg(&f.svg),
            esc(&f.caption)
        );
    }
    let _ = write!(
        h,
        "<h2>Summary</h2>\n<pre>{}</pre>\n</body></html>\n",
        esc(&summary)
    );
    let mut files: Vec<(PathBuf, Vec<u8>)> =
        figures.into_iter().flat_map(StudyFigure::files).collect();
    files.push((PathBuf::from("study.html"), h.into_bytes()));
    Ok(files)
}

/// The sweep figure of the sweep directory `dir` (`figures/sweep.svg`): the measure its plan
/// chose against the swept key, with 95% intervals, one line per combination of the other
/// swept keys.
pub fn render_sweep(dir: &Path) -> Res<Vec<(PathBuf, Vec<u8>)>> {
    let manifest: serde_json::Value = read_json(&dir.join(MANIFEST))?;
    let fig = &manifest["job"]["figure"];
    let (Some(x), Some(measure)) = (fig["x"].as_str(), fig["measure"].as_str()) else {
        return Ok(Vec::new());
    };
    let keys: Vec<String> = manifest["job"]["points"][0]["params"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|p| p["key"].as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    let table = files::read_points(&dir.join(files::POINTS), &keys)?;
    let is_finding = measure.starts_with('C');
    let (mean, lo, hi) = if is_finding {
        (
            format!("{measure}_fraction"),
            format!("{measure}_ci_low"),
            format!("{measure}_ci_high"),
        )
    } else if measure.starts_with("final_") {
        (
            format!("{measure}_mean"),
            format!("{measure}_ci_low"),
            format!("{measure}_ci_high"),
        )
    } else {
        let m = format!("{measure}_mean");
        (m.clone(), m.clone(), m)
    };
    let mut groups: BTreeMap<String, Vec<(f64, f64, f64, f64)>> = BTreeMap::new();
    for (_, r) in table.rows() {
        let label: Vec<String> = keys
            .iter()
            .filter(|k| k.as_str() != x)
            .map(|k| format!("{k} = {}", table.col(k).map_or("", |c| table.text(r, c))))
            .collect();
        let (Some(xv), Some(m)) = (num(&table, r, x), num(&table, r, &mean)) else {
            continue;
        };
        groups.entry(label.join(", ")).or_default().push((
            xv,
            m,
            num(&table, r, &lo).unwrap_or(m),
            num(&table, r, &hi).unwrap_or(m),
        ));
    }
    let series: Vec<Curve> = groups
        .into_iter()
        .map(|(name, mut points)| {
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            Curve {
                name: if name.is_empty() {
                    measure.to_string()
                } else {
                    name
                },
                points,
            }
        })
        .collect();
    let y = if is_finding {
        format!("fraction of trials where {measure} holds")
    } else {
        measure.to_string()
    };
    let y_scale = Scale {
        integer: false,
        from_zero: is_finding || measure.contains("H_") || measure.contains("reward"),
    };
    let svg = chart(
        &format!("{measure} against {x}"),
        (x, REAL),
        (&y, y_scale),
        &series,
        false,
    );
    let fig = StudyFigure::new(
        "sweep.svg",
        format!("{measure} against {x}, with 95% intervals"),
        svg,
    )?;
    Ok(fig.files().to_vec())
}
