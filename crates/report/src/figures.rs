//! The paper's figures, drawn as SVG with `plotters` from a [`Results`] directory: the
//! per-policy charts (Figures 4a, 4b, 5 and 6) here, the arena and the sensor states
//! (Figures 2 and 3) in [`crate::arena`], on the shared [`crate::chart`] toolkit.
//!
//! Text is written as SVG `<text>` elements for the viewer to render (plotters is built
//! without its font features, so no system font library is needed); there is no PNG output.

use plotters::prelude::*;

use crate::arena;
use crate::chart::{
    DARK, INK, LIGHT, MID, Marker, PlotError, PlotResult, Sample, hex, legend_entry, shape,
};
use crate::data::{Estimate, Results};

/// One drawn figure: its file name under `figures/`, a caption, and what it plots.
#[derive(Debug, Clone)]
pub struct Figure {
    /// The file name (`entropy.svg`, …).
    pub file: &'static str,
    /// A title.
    pub title: String,
    /// What the figure shows, for the report.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
    /// The plotted series, in legend order.
    pub series: Vec<SeriesInfo>,
}

/// A plotted series: its legend name, how it is drawn, and its number of points.
#[derive(Debug, Clone, PartialEq)]
pub struct SeriesInfo {
    /// The name in the legend.
    pub name: String,
    /// How it is drawn.
    pub kind: SeriesKind,
    /// The stroke or fill colour, as `#RRGGBB` (as the SVG writes it).
    pub color: String,
    /// Number of data points.
    pub points: usize,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesKind {
    /// A solid line with small filled markers.
    Solid,
    /// A dashed line.
    Dashed,
    /// Hollow markers, unconnected.
    Markers,
    /// A translucent band (95% confidence interval).
    Band,
    /// A robot path (arena figure).
    Path,
}

/// A figure that could not be drawn: its file and plotters' error.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {file}: {source}")]
pub struct DrawError {
    /// The figure's file.
    pub file: &'static str,
    /// The backend's error.
    #[source]
    pub source: PlotError,
}

/// One measure of a policy chart: mean line with band, first-run markers, or a prediction.
struct Line {
    name: String,
    kind: SeriesKind,
    color: RGBColor,
    marker: Marker,
    points: Vec<(f64, f64)>,
    /// Lower and upper band edges per point (band series only).
    band: Vec<(f64, f64, f64)>,
}

/// The mean with its band (when there are intervals) and the first run, for one measure.
fn measure_lines(
    r: &Results,
    key: &str,
    label: &str,
    color: RGBColor,
    marker: Marker,
) -> Vec<Line> {
    let est: Vec<(f64, Estimate)> = r
        .summary
        .iter()
        .map(|s| (s.policy as f64, s.get(key)))
        .collect();
    let mut lines = Vec::new();
    if est.iter().all(|(_, e)| e.ci95.is_some()) {
        lines.push(Line {
            name: format!("{label} 95% interval"),
            kind: SeriesKind::Band,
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
    let runs = r.manifest.runs;
    lines.push(Line {
        name: if runs == 1 {
            format!("{label} (one run)")
        } else {
            format!("{label} mean of {runs} runs")
        },
        kind: SeriesKind::Solid,
        color,
        marker,
        points: est.iter().map(|(x, e)| (*x, e.mean)).collect(),
        band: Vec::new(),
    });
    if runs > 1 {
        lines.push(Line {
            name: format!("{label} first run"),
            kind: SeriesKind::Markers,
            color,
            marker,
            points: est.iter().map(|(x, e)| (*x, e.first)).collect(),
            band: Vec::new(),
        });
    }
    lines
}

const CHART_W: u32 = 820;
const CHART_H: u32 = 440;
const LEGEND_W: u32 = 230;

/// Draws a chart of values against policy number with a legend on the right.
fn policy_chart(
    title: &str,
    y_desc: &str,
    policies: usize,
    lines: &[Line],
) -> PlotResult<(String, Vec<SeriesInfo>)> {
    let mut svg = String::new();
    let mut infos = Vec::new();
    {
        let root = SVGBackend::with_string(&mut svg, (CHART_W, CHART_H)).into_drawing_area();
        root.fill(&WHITE)?;
        let (plot_area, legend_area) = root.split_horizontally(CHART_W - LEGEND_W);
        let mut ymax = 0f64;
        let mut ymin = 0f64;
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
        let span = (ymax - ymin).max(1e-9);
        let ytop = ymax + 0.08 * span;
        let k = policies as f64;
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(title, ("sans-serif", 18).into_font().color(&INK))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(0.5f64..k + 0.5, ymin..ytop)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .light_line_style(RGBColor(0xe6, 0xe6, 0xe6))
            .bold_line_style(RGBColor(0xd0, 0xd0, 0xd0))
            .x_labels(policies.min(30))
            .x_label_formatter(&|x| {
                if (x - x.round()).abs() < 1e-6 {
                    format!("{}", x.round() as i64)
                } else {
                    String::new()
                }
            })
            .x_desc("policy number")
            .y_desc(y_desc)
            .axis_desc_style(("sans-serif", 14))
            .label_style(("sans-serif", 12))
            .draw()?;

        // Bands first, under the lines.
        for l in lines.iter().filter(|l| l.kind == SeriesKind::Band) {
            let mut poly: Vec<(f64, f64)> = l.band.iter().map(|b| (b.0, b.2)).collect();
            poly.extend(l.band.iter().rev().map(|b| (b.0, b.1)));
            chart.draw_series(std::iter::once(Polygon::new(
                poly,
                l.color.mix(0.18).filled(),
            )))?;
        }
        for l in lines {
            match l.kind {
                SeriesKind::Band | SeriesKind::Path => {}
                SeriesKind::Solid => {
                    chart.draw_series(LineSeries::new(
                        l.points.iter().copied(),
                        l.color.stroke_width(2),
                    ))?;
                    chart.draw_series(l.points.iter().map(|&p| {
                        EmptyElement::at(p) + Polygon::new(shape(l.marker, 3), l.color.filled())
                    }))?;
                }
                SeriesKind::Dashed => {
                    chart.draw_series(DashedLineSeries::new(
                        l.points.iter().copied(),
                        7,
                        5,
                        l.color.stroke_width(2),
                    ))?;
                }
                SeriesKind::Markers => {
                    chart.draw_series(l.points.iter().map(|&p| {
                        EmptyElement::at(p)
                            + PathElement::new(shape(l.marker, 5), l.color.stroke_width(2))
                    }))?;
                }
            }
            infos.push(SeriesInfo {
                name: l.name.clone(),
                kind: l.kind,
                color: hex(l.color),
                points: if l.kind == SeriesKind::Band {
                    l.band.len()
                } else {
                    l.points.len()
                },
            });
        }

        // The legend, in pixel coordinates beside the plot.
        let legend = legend_area.margin(40, 10, 4, 4);
        for (i, l) in lines.iter().enumerate() {
            let sample = match l.kind {
                SeriesKind::Band => Sample::Band,
                SeriesKind::Solid | SeriesKind::Path => Sample::LineMarker,
                SeriesKind::Dashed => Sample::Dashed,
                SeriesKind::Markers => Sample::Hollow,
            };
            legend_entry(&legend, i, sample, l.color, l.marker, &l.name)?;
        }
        root.present()?;
    }
    Ok((svg, infos))
}

fn entropy_figure(r: &Results) -> PlotResult<Figure> {
    let mut lines = measure_lines(r, "H_state", "H(S)", DARK, Marker::Circle);
    lines.extend(measure_lines(r, "H_action", "H(A)", MID, Marker::Triangle));
    let (svg, series) = policy_chart(
        "State and action entropy per policy",
        "entropy (bits)",
        r.summary.len(),
        &lines,
    )?;
    Ok(Figure {
        file: "entropy.svg",
        title: "Figure 4a: state and action entropy".into(),
        caption: format!(
            "Plug-in entropy of the state H(S) and of the action H(A), in bits, for each policy of \
             the learning trial frozen and run {} moves from the start pose: {} (the paper's \
             Figure 4a).",
            r.manifest.evaluation_moves,
            runs_phrase(r)
        ),
        svg,
        series,
    })
}

fn runs_phrase(r: &Results) -> String {
    if r.manifest.runs == 1 {
        "a single run per policy (the paper's protocol), so there is no interval".into()
    } else {
        format!(
            "lines are the mean over {} runs with its 95% confidence band, hollow markers the \
             first run alone (the paper's single-run value)",
            r.manifest.runs
        )
    }
}

fn reward_entropy_figure(r: &Results) -> PlotResult<Figure> {
    let mut lines = measure_lines(r, "H_R0", "H(R0)", DARK, Marker::Circle);
    lines.extend(measure_lines(r, "H_R1", "H(R1)", MID, Marker::Triangle));
    lines.extend(measure_lines(r, "H_R2", "H(R2)", LIGHT, Marker::Square));
    let (svg, series) = policy_chart(
        "Reward entropy per policy under three binnings",
        "entropy (bits)",
        r.summary.len(),
        &lines,
    )?;
    Ok(Figure {
        file: "reward-entropy.svg",
        title: "Figure 4b: reward entropy".into(),
        caption: format!(
            "Entropy of the reward in bits under the binnings R0 (0 · >0), R1 (0 · (0,2] · >2) \
             and R2 (0 · (0,1] · … · (8,9] · >9), per policy: {} (the paper's Figure 4b).",
            runs_phrase(r)
        ),
        svg,
        series,
    })
}

fn total_reward_figure(r: &Results) -> PlotResult<Figure> {
    let lines = measure_lines(r, "total_reward", "total reward", DARK, Marker::Circle);
    let (svg, series) = policy_chart(
        "Total reward per policy",
        "total reward (points)",
        r.summary.len(),
        &lines,
    )?;
    Ok(Figure {
        file: "total-reward.svg",
        title: "Figure 5: total reward".into(),
        caption: format!(
            "Total reward in points of a frozen run of {} moves, per policy: {} (the paper's \
             Figure 5).",
            r.manifest.evaluation_moves,
            runs_phrase(r)
        ),
        svg,
        series,
    })
}

fn predicted_figure(r: &Results) -> PlotResult<Figure> {
    let mut lines = Vec::new();
    let mean_name = |l: &str| {
        if r.manifest.runs == 1 {
            format!("observed {l} (one run)")
        } else {
            format!("observed {l} (mean of {} runs)", r.manifest.runs)
        }
    };
    for (key, label, color, m, pred) in [
        ("H_action", "H(A)", MID, Marker::Triangle, true),
        ("H_state", "H(S)", DARK, Marker::Circle, false),
    ] {
        lines.push(Line {
            name: mean_name(label),
            kind: SeriesKind::Solid,
            color,
            marker: m,
            points: r
                .summary
                .iter()
                .map(|s| (s.policy as f64, s.get(key).mean))
                .collect(),
            band: Vec::new(),
        });
        lines.push(Line {
            name: format!("predicted {label} (uniform states)"),
            kind: SeriesKind::Dashed,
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
    let (svg, series) = policy_chart(
        "Observed and predicted entropy (uniformly met states)",
        "entropy (bits)",
        r.summary.len(),
        &lines,
    )?;
    Ok(Figure {
        file: "predicted.svg",
        title: "Figure 6: observed against predicted entropy".into(),
        caption: "Observed action and state entropy (solid) against the entropy predicted if \
                  the states met in the learning trial were met uniformly (dashed): predicted \
                  H(A) is the entropy of the policy's action distribution averaged over those \
                  states, predicted H(S) is log2 of their number (the paper's Figure 6)."
            .into(),
        svg,
        series,
    })
}

/// Every figure of the report, in the paper's order: arena, states, entropy, reward
/// entropy, total reward, predicted.
pub fn all_figures(r: &Results) -> Result<Vec<Figure>, DrawError> {
    type Maker = fn(&Results) -> PlotResult<Figure>;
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
        .map(|(file, f)| f(r).map_err(|source| DrawError { file, source }))
        .collect()
}
