//! The paper's figures from a [`Results`] directory, each as SVG and as PNG: the per-policy
//! charts (Figures 4a, 4b, 5 and 6) here, the arena and the sensor states (Figures 2 and 3)
//! in `arena`, all on the shared `chart` toolkit and rendered to PNG by [`crate::png`].

use crate::arena;
use crate::chart::{
    Axis, DARK, Entry, INK, LIGHT, LineChart, MID, Marker, Rgb, Series, SeriesKind as Kind,
};
use crate::data::{MeasureSummary, Results};
use crate::png::{PngError, svg_to_png};

use crate::chart::Drawn;
pub use crate::chart::{SeriesInfo, SeriesKind};

/// One drawn figure: its file name under `figures/`, a caption, and what it plots.
#[derive(Debug, Clone)]
pub struct Figure {
    /// The SVG's file name (`entropy.svg`, …); the PNG's is the same with `.png`.
    pub file: &'static str,
    /// A title.
    pub title: String,
    /// What the figure shows, for the report.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
    /// The same figure as PNG ([`crate::png::SCALE`] times the SVG's pixel size).
    pub png: Vec<u8>,
    /// The plotted series, in drawing order.
    pub series: Vec<SeriesInfo>,
}

impl Figure {
    /// The PNG's file name (`entropy.png`, …).
    pub fn png_file(&self) -> String {
        png_name(self.file)
    }
}

/// `name.svg` → `name.png`.
pub(crate) fn png_name(svg_file: &str) -> String {
    format!("{}.png", svg_file.trim_end_matches(".svg"))
}

/// A figure that could not be rendered: its file and the renderer's error.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {file}: {source}")]
pub struct DrawError {
    /// The figure's file.
    pub file: &'static str,
    /// The PNG renderer's error.
    #[source]
    pub source: PngError,
}

/// The series of one measure: its band (when there are intervals), its mean and, with more
/// than one run, its first run.
fn measure_lines(r: &Results, key: &str, label: &str, color: Rgb, marker: Marker) -> Vec<Series> {
    let est: Vec<(f64, MeasureSummary)> = r
        .summary
        .iter()
        .map(|s| (s.policy as f64, s.get(key)))
        .collect();
    let mut lines = Vec::new();
    if est.iter().all(|(_, e)| e.ci95.is_some()) {
        lines.push(Series {
            name: format!("{label} 95% interval"),
            kind: Kind::Band,
            color,
            marker,
            points: Vec::new(),
            band: est
                .iter()
                .map(|(x, e)| {
                    let h = e.ci95.unwrap_or(0.0);
                    (*x, e.mean - h, e.mean + h)
                })
                .collect(),
        });
    }
    let runs = r.manifest.config.evaluation.runs;
    lines.push(Series {
        name: if runs == 1 {
            format!("{label} (one run)")
        } else {
            format!("{label} mean of {runs} runs")
        },
        kind: Kind::Solid,
        color,
        marker,
        points: est.iter().map(|(x, e)| (*x, e.mean)).collect(),
        band: Vec::new(),
    });
    if runs > 1 {
        lines.push(Series {
            name: format!("{label} first run"),
            kind: Kind::Markers,
            color,
            marker,
            points: est.iter().map(|(x, e)| (*x, e.first)).collect(),
            band: Vec::new(),
        });
    }
    lines
}

/// The legend of measure charts: one entry per measure (its colour and marker), then one per
/// way of drawing (in ink): mean and band, first run.
fn measure_legend(r: &Results, measures: &[(&str, Rgb, Marker)]) -> Vec<Entry> {
    let mut e: Vec<Entry> = measures
        .iter()
        .map(|&(l, c, m)| Entry::new(l, Kind::Solid, c, m))
        .collect();
    let runs = r.manifest.config.evaluation.runs;
    if runs == 1 {
        e.push(Entry::new(
            "one run per policy",
            Kind::Solid,
            INK,
            Marker::Circle,
        ));
    } else {
        e.push(Entry::new(
            format!("mean of {runs} runs, 95% interval"),
            Kind::BandLine,
            INK,
            Marker::Circle,
        ));
        e.push(Entry::new("first run", Kind::Markers, INK, Marker::Circle));
    }
    e
}

/// The x axis of policy numbers 1…k: a tick at every policy up to 25 policies, at a round
/// step beyond.
fn policy_axis(k: usize) -> Axis {
    let k = k.max(1) as i64;
    let step = if k <= 25 {
        1
    } else {
        Axis::nice(0.0, k as f64, true, 12).ticks[1] as i64
    };
    let first = if step == 1 { 1 } else { step };
    let mut ticks: Vec<i64> = (0..)
        .map(|i| first + i * step)
        .take_while(|&t| t <= k)
        .collect();
    if step > 1 {
        ticks.insert(0, 1);
    }
    Axis::integers(0.5, k as f64 + 0.5, ticks)
}

/// A chart against policy number whose y axis runs from 0 (or below, for negative data) to
/// a round value above the data; `integer` for quantities that are integers.
fn policy_chart(
    title: &str,
    y_desc: &str,
    policies: usize,
    lines: &[Series],
    legend: &[Entry],
    integer: bool,
) -> (String, Vec<SeriesInfo>) {
    let (mut ymin, mut ymax) = (0f64, 0f64);
    for l in lines {
        for p in &l.points {
            ymax = ymax.max(p.1);
            ymin = ymin.min(p.1);
        }
        for b in &l.band {
            ymax = ymax.max(b.2);
            ymin = ymin.min(b.1);
        }
    }
    let chart = LineChart {
        title,
        x_desc: "policy number",
        y_desc,
        x: policy_axis(policies),
        y: Axis::nice(ymin, ymax, integer, 6),
        x_grid: false,
        series: lines,
        legend,
    };
    let infos = lines
        .iter()
        .map(|l| SeriesInfo {
            name: l.name.clone(),
            kind: l.kind,
            color: l.color.hex(),
            points: if l.kind == Kind::Band {
                l.band.len()
            } else {
                l.points.len()
            },
        })
        .collect();
    (chart.svg(), infos)
}

fn entropy_figure(r: &Results) -> Drawn {
    let mut lines = measure_lines(r, "H_state", "H(S)", DARK, Marker::Circle);
    lines.extend(measure_lines(r, "H_action", "H(A)", MID, Marker::Triangle));
    let legend = measure_legend(
        r,
        &[
            ("H(S) state", DARK, Marker::Circle),
            ("H(A) action", MID, Marker::Triangle),
        ],
    );
    let (svg, series) = policy_chart(
        "State and action entropy per policy",
        "entropy (bits)",
        r.summary.len(),
        &lines,
        &legend,
        false,
    );
    Drawn {
        title: "Figure 4a: state and action entropy".into(),
        caption: format!(
            "Plug-in entropy of the state H(S) and of the action H(A), in bits, for each policy of \
             the learning trial: {} (the paper's Figure 4a).",
            runs_phrase(r)
        ),
        svg,
        series,
    }
}

fn runs_phrase(r: &Results) -> String {
    if r.manifest.config.evaluation.runs == 1 {
        "a single run per policy (the paper's protocol), so there is no interval".into()
    } else {
        format!(
            "lines are the mean over {} runs with its 95% confidence band, hollow markers the \
             first run alone (the paper's single-run value)",
            r.manifest.config.evaluation.runs
        )
    }
}

fn reward_entropy_figure(r: &Results) -> Drawn {
    let mut lines = measure_lines(r, "H_R0", "H(R0)", DARK, Marker::Circle);
    lines.extend(measure_lines(r, "H_R1", "H(R1)", MID, Marker::Triangle));
    lines.extend(measure_lines(r, "H_R2", "H(R2)", LIGHT, Marker::Square));
    let legend = measure_legend(
        r,
        &[
            ("H(R0), 2 bins", DARK, Marker::Circle),
            ("H(R1), 3 bins", MID, Marker::Triangle),
            ("H(R2), 11 bins", LIGHT, Marker::Square),
        ],
    );
    let (svg, series) = policy_chart(
        "Reward entropy per policy under three binnings",
        "entropy (bits)",
        r.summary.len(),
        &lines,
        &legend,
        false,
    );
    Drawn {
        title: "Figure 4b: reward entropy".into(),
        caption: format!(
            "Entropy of the reward in bits under the binnings R0 (0 · >0), R1 (0 · (0,2] · >2) \
             and R2 (0 · (0,1] · … · (8,9] · >9), per policy: {} (the paper's Figure 4b).",
            runs_phrase(r)
        ),
        svg,
        series,
    }
}

fn total_reward_figure(r: &Results) -> Drawn {
    let lines = measure_lines(r, "total_reward", "total reward", DARK, Marker::Circle);
    let legend = measure_legend(r, &[("total reward", DARK, Marker::Circle)]);
    let (svg, series) = policy_chart(
        "Total reward per policy",
        "total reward (points)",
        r.summary.len(),
        &lines,
        &legend,
        true,
    );
    Drawn {
        title: "Figure 5: total reward".into(),
        caption: format!(
            "Total reward in points of a frozen run of {} moves, per policy: {} (the paper's \
             Figure 5).",
            r.manifest.config.evaluation.moves,
            runs_phrase(r)
        ),
        svg,
        series,
    }
}

fn predicted_figure(r: &Results) -> Drawn {
    let mut lines = Vec::new();
    let mean_name = |l: &str| {
        if r.manifest.config.evaluation.runs == 1 {
            format!("observed {l} (one run)")
        } else {
            format!(
                "observed {l} (mean of {} runs)",
                r.manifest.config.evaluation.runs
            )
        }
    };
    for (key, label, color, m, pred) in [
        ("H_action", "H(A)", MID, Marker::Triangle, true),
        ("H_state", "H(S)", DARK, Marker::Circle, false),
    ] {
        lines.push(Series {
            name: mean_name(label),
            kind: Kind::Solid,
            color,
            marker: m,
            points: r
                .summary
                .iter()
                .map(|s| (s.policy as f64, s.get(key).mean))
                .collect(),
            band: Vec::new(),
        });
        lines.push(Series {
            name: format!("predicted {label} (uniform states)"),
            kind: Kind::Dashed,
            color,
            marker: m,
            points: r
                .summary
                .iter()
                .map(|s| {
                    let v = if pred {
                        s.predicted_h_action
                    } else {
                        s.predicted_h_state
                    };
                    (s.policy as f64, v)
                })
                .collect(),
            band: Vec::new(),
        });
    }
    let observed = if r.manifest.config.evaluation.runs == 1 {
        "observed (one run)".to_string()
    } else {
        format!(
            "observed (mean of {} runs)",
            r.manifest.config.evaluation.runs
        )
    };
    let legend = [
        Entry::new("H(A) action", Kind::Solid, MID, Marker::Triangle),
        Entry::new("H(S) state", Kind::Solid, DARK, Marker::Circle),
        Entry::new(observed, Kind::Path, INK, Marker::Circle),
        Entry::new(
            "predicted (uniform states)",
            Kind::Dashed,
            INK,
            Marker::Circle,
        ),
    ];
    let (svg, series) = policy_chart(
        "Observed and predicted entropy (uniformly met states)",
        "entropy (bits)",
        r.summary.len(),
        &lines,
        &legend,
        false,
    );
    Drawn {
        title: "Figure 6: observed against predicted entropy".into(),
        caption: "Observed action and state entropy (solid) against the entropy predicted if \
                  the states met in the learning trial were met uniformly (dashed): predicted \
                  H(A) is the entropy of the policy's action distribution averaged over those \
                  states, predicted H(S) is log2 of their number (the paper's Figure 6)."
            .into(),
        svg,
        series,
    }
}

/// Every figure of the report, in the paper's order: arena, states, entropy, reward
/// entropy, total reward, predicted; each as SVG and PNG.
pub fn all_figures(r: &Results) -> Result<Vec<Figure>, DrawError> {
    type Maker = fn(&Results) -> Drawn;
    let makers: [(&'static str, Maker); 6] = [
        ("arena.svg", arena::arena_figure),
        ("states.svg", arena::states_figure),
        ("entropy.svg", entropy_figure),
        ("reward-entropy.svg", reward_entropy_figure),
        ("total-reward.svg", total_reward_figure),
        ("predicted.svg", predicted_figure),
    ];
    makers
        .iter()
        .map(|&(file, f)| {
            let d = f(r);
            let png = svg_to_png(&d.svg).map_err(|source| DrawError { file, source })?;
            Ok(Figure {
                file,
                title: d.title,
                caption: d.caption,
                svg: d.svg,
                png,
                series: d.series,
            })
        })
        .collect()
}
