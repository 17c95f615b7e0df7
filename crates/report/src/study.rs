//! Study and sweep figures, and the study page: entropy and total reward against learning
//! time with 95% bands (read from a study directory's `by_time.csv`), the findings table
//! (`findings.csv`, `findings_paper_like.csv`) in a self-contained `study.html`, and a sweep's
//! chosen measure against its swept key (`points.csv`, `manifest.json`) as `sweep.svg`.
//! Every number is read from the directory's files.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use entrobot_lab::results::study::{self as files, FindingRow, StatRow};
use entrobot_lab::results::table::{Table, read_json, read_text};
use entrobot_lab::results::{MANIFEST, ReadError};
use plotters::prelude::*;

use crate::html::esc;

/// A failure to read a study or sweep directory or to draw its figures.
#[derive(Debug, Clone, thiserror::Error)]
pub enum StudyReportError {
    /// A file of the directory is missing or malformed.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// A figure could not be drawn.
    #[error("cannot draw {title}: {message}")]
    Draw {
        /// The figure's title.
        title: String,
        /// What went wrong.
        message: String,
    },
}

type Res<T> = Result<T, StudyReportError>;

/// A finite number in the column `key` of a `points.csv` row.
fn num(t: &Table, rec: &csv::StringRecord, key: &str) -> Option<f64> {
    let c = t.col(key).ok()?;
    t.text(rec, c).parse().ok().filter(|v: &f64| v.is_finite())
}

const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
const COLORS: [RGBColor; 4] = [
    RGBColor(0x1b, 0x36, 0x6e),
    RGBColor(0xc4, 0x4e, 0x1a),
    RGBColor(0x5f, 0xa8, 0x3a),
    RGBColor(0x8a, 0x3f, 0x9e),
];

/// A series: name, `(x, mean, low, high)` points (low/high equal to the mean when there is no
/// interval).
struct Series {
    name: String,
    points: Vec<(f64, f64, f64, f64)>,
}

/// A chart of series with bands (`bands`) or error bars, with a legend.
fn chart(title: &str, x_desc: &str, y_desc: &str, series: &[Series], bands: bool) -> Res<String> {
    let e = |x: DrawingAreaErrorKind<_>| StudyReportError::Draw {
        title: title.to_string(),
        message: format!("{x:?}"),
    };
    let (w, h, legend_w) = (820u32, 440u32, 230u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let (plot, legend) = root.split_horizontally(w - legend_w);
        let all = series.iter().flat_map(|s| s.points.iter());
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
        let (xs, ys) = ((x1 - x0).max(1e-9), (y1 - y0).max(1e-9));
        let mut c = ChartBuilder::on(&plot)
            .caption(title, ("sans-serif", 18).into_font().color(&INK))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(
                x0 - 0.03 * xs..x1 + 0.03 * xs,
                y0 - 0.08 * ys..y1 + 0.08 * ys,
            )
            .map_err(e)?;
        c.configure_mesh()
            .light_line_style(RGBColor(0xe6, 0xe6, 0xe6))
            .bold_line_style(RGBColor(0xd0, 0xd0, 0xd0))
            .x_desc(x_desc)
            .y_desc(y_desc)
            .axis_desc_style(("sans-serif", 14))
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(e)?;
        for (i, s) in series.iter().enumerate() {
            let col = COLORS[i % COLORS.len()];
            if bands {
                let mut poly: Vec<(f64, f64)> = s.points.iter().map(|p| (p.0, p.3)).collect();
                poly.extend(s.points.iter().rev().map(|p| (p.0, p.2)));
                c.draw_series(std::iter::once(Polygon::new(poly, col.mix(0.18).filled())))
                    .map_err(e)?;
            } else {
                c.draw_series(s.points.iter().map(|&(x, _, lo, hi)| {
                    PathElement::new(vec![(x, lo), (x, hi)], col.stroke_width(2))
                }))
                .map_err(e)?;
            }
            c.draw_series(LineSeries::new(
                s.points.iter().map(|p| (p.0, p.1)),
                col.stroke_width(2),
            ))
            .map_err(e)?;
            if !bands {
                c.draw_series(
                    s.points
                        .iter()
                        .map(|p| Circle::new((p.0, p.1), 4, col.filled())),
                )
                .map_err(e)?;
            }
        }
        let legend = legend.margin(40, 10, 4, 4);
        for (i, s) in series.iter().enumerate() {
            let col = COLORS[i % COLORS.len()];
            let y = 14 + 24 * i as i32;
            legend
                .draw(&Rectangle::new(
                    [(0, y - 6), (30, y + 6)],
                    col.mix(0.18).filled(),
                ))
                .map_err(e)?;
            legend
                .draw(&PathElement::new(
                    vec![(0, y), (30, y)],
                    col.stroke_width(2),
                ))
                .map_err(e)?;
            legend
                .draw(&Text::new(
                    s.name.clone(),
                    (38, y - 7),
                    ("sans-serif", 13).into_font().color(&INK),
                ))
                .map_err(e)?;
        }
        root.present().map_err(e)?;
    }
    Ok(svg)
}

/// A figure of a study or sweep.
#[derive(Debug, Clone)]
pub struct StudyFigure {
    /// Its file under `figures/`.
    pub file: &'static str,
    /// What it shows.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
}

/// The learning-time series of `measure` from `by_time.csv` rows (checkpoints only).
fn time_series(rows: &[StatRow], measure: &str, name: &str) -> Series {
    let points = rows
        .iter()
        .filter(|r| r.measure == measure)
        .filter_map(|r| {
            let (t, m) = (r.at()?, r.mean);
            Some((t, m, r.ci_low.unwrap_or(m), r.ci_high.unwrap_or(m)))
        })
        .collect();
    Series {
        name: name.to_string(),
        points,
    }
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
    Ok(vec![
        StudyFigure {
            file: "study_entropy.svg",
            caption: format!(
                "Entropy of the policy in effect at move t of learning (every 10 moves), mean over {trials} trials with its 95% confidence band; each trial's policy is evaluated by frozen runs."
            ),
            svg: chart(
                "Entropy against learning time",
                "learning move t",
                "entropy (bits)",
                &entropy,
                true,
            )?,
        },
        StudyFigure {
            file: "study_reward.svg",
            caption: format!(
                "Total reward over a frozen run of the policy in effect at move t, mean over {trials} trials with its 95% confidence band."
            ),
            svg: chart(
                "Total reward against learning time",
                "learning move t",
                "total reward (points)",
                &reward,
                true,
            )?,
        },
    ])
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

/// Strips an XML declaration so that the SVG can sit inline in HTML.
fn inline(svg: &str) -> &str {
    svg.find("<svg").map_or(svg, |i| &svg[i..])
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
    h.push_str("<h2>Findings (SPEC §9)</h2>\n");
    h.push_str(&findings_table(dir)?);
    h.push_str(
        "<p>C6 is counted over the trials where FR's action goes from A to L. Paper-like trials change the states none, FL+FR, FR and FL exactly as the paper's Table 1 does.</p>\n<h2>Against learning time</h2>\n",
    );
    for f in &figures {
        let _ = writeln!(
            h,
            "<figure>{}<figcaption>{}</figcaption></figure>",
            inline(&f.svg),
            esc(&f.caption)
        );
    }
    let _ = write!(
        h,
        "<h2>Summary</h2>\n<pre>{}</pre>\n</body></html>\n",
        esc(&summary)
    );
    let mut files: Vec<(PathBuf, Vec<u8>)> = figures
        .into_iter()
        .map(|f| (PathBuf::from("figures").join(f.file), f.svg.into_bytes()))
        .collect();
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
    let series: Vec<Series> = groups
        .into_iter()
        .map(|(name, mut points)| {
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            Series {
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
    let svg = chart(&format!("{measure} against {x}"), x, &y, &series, false)?;
    Ok(vec![(PathBuf::from("figures/sweep.svg"), svg.into_bytes())])
}
