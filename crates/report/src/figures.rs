//! The paper's figures, drawn as SVG with `plotters` from a [`Results`] directory.
//!
//! Text is written as SVG `<text>` elements for the viewer to render (plotters is built
//! without its font features, so no system font library is needed); there is no PNG output.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::data::{MeasureSummary, Move, Results};
use entrobot_sim::SensorState;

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

/// A failure to draw (plotters' backend error, as text).
#[derive(Debug, Clone, thiserror::Error)]
#[error("cannot draw {file}: {message}")]
pub struct DrawError {
    /// The figure's file.
    pub file: &'static str,
    /// The backend's message.
    pub message: String,
}

type Res<T> = Result<T, String>;

fn e<E: std::fmt::Debug>(err: E) -> String {
    format!("{err:?}")
}

fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Colours of distinct lightness (so they stay apart in greyscale), each paired with a
/// distinct marker shape.
const DARK: RGBColor = RGBColor(0x1b, 0x36, 0x6e);
const MID: RGBColor = RGBColor(0xc4, 0x4e, 0x1a);
const LIGHT: RGBColor = RGBColor(0x5f, 0xa8, 0x3a);
const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
const BORDER: RGBColor = RGBColor(0x3a, 0x3a, 0x3a);

#[derive(Clone, Copy)]
enum Marker {
    Circle,
    Triangle,
    Square,
}

/// The outline of a marker of `size` pixels, centred on the origin (closed: the last point is
/// the first).
fn shape(m: Marker, size: i32) -> Vec<(i32, i32)> {
    let mut v: Vec<(i32, i32)> = match m {
        Marker::Circle => (0..12)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 12.0;
                (
                    (size as f64 * a.cos()).round() as i32,
                    (size as f64 * a.sin()).round() as i32,
                )
            })
            .collect(),
        Marker::Triangle => {
            let h = size + 1;
            vec![(0, -h), (h, h * 3 / 4), (-h, h * 3 / 4)]
        }
        Marker::Square => {
            let h = size - 1;
            vec![(-h, -h), (h, -h), (h, h), (-h, h)]
        }
    };
    v.push(v[0]);
    v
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
    let est: Vec<(f64, MeasureSummary)> = r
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
    let runs = r.manifest.config.evaluation.runs;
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
) -> Res<(String, Vec<SeriesInfo>)> {
    let mut svg = String::new();
    let mut infos = Vec::new();
    {
        let root = SVGBackend::with_string(&mut svg, (CHART_W, CHART_H)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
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
            .build_cartesian_2d(0.5f64..k + 0.5, ymin..ytop)
            .map_err(e)?;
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
            .draw()
            .map_err(e)?;

        // Bands first, under the lines.
        for l in lines.iter().filter(|l| l.kind == SeriesKind::Band) {
            let mut poly: Vec<(f64, f64)> = l.band.iter().map(|b| (b.0, b.2)).collect();
            poly.extend(l.band.iter().rev().map(|b| (b.0, b.1)));
            chart
                .draw_series(std::iter::once(Polygon::new(
                    poly,
                    l.color.mix(0.18).filled(),
                )))
                .map_err(e)?;
        }
        for l in lines {
            match l.kind {
                SeriesKind::Band | SeriesKind::Path => {}
                SeriesKind::Solid => {
                    chart
                        .draw_series(LineSeries::new(
                            l.points.iter().copied(),
                            l.color.stroke_width(2),
                        ))
                        .map_err(e)?;
                    chart
                        .draw_series(l.points.iter().map(|&p| {
                            EmptyElement::at(p) + Polygon::new(shape(l.marker, 3), l.color.filled())
                        }))
                        .map_err(e)?;
                }
                SeriesKind::Dashed => {
                    chart
                        .draw_series(DashedLineSeries::new(
                            l.points.iter().copied(),
                            7,
                            5,
                            l.color.stroke_width(2),
                        ))
                        .map_err(e)?;
                }
                SeriesKind::Markers => {
                    chart
                        .draw_series(l.points.iter().map(|&p| {
                            EmptyElement::at(p)
                                + PathElement::new(shape(l.marker, 5), l.color.stroke_width(2))
                        }))
                        .map_err(e)?;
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
            let y = 14 + 24 * i as i32;
            let (x0, x1) = (0, 30);
            match l.kind {
                SeriesKind::Band => legend
                    .draw(&Rectangle::new(
                        [(x0, y - 6), (x1, y + 6)],
                        l.color.mix(0.18).filled(),
                    ))
                    .map_err(e)?,
                SeriesKind::Solid | SeriesKind::Path => {
                    legend
                        .draw(&PathElement::new(
                            vec![(x0, y), (x1, y)],
                            l.color.stroke_width(2),
                        ))
                        .map_err(e)?;
                    legend
                        .draw(
                            &(EmptyElement::at((15, y))
                                + Polygon::new(shape(l.marker, 3), l.color.filled())),
                        )
                        .map_err(e)?;
                }
                SeriesKind::Dashed => {
                    for (a, b) in [(0, 9), (15, 24)] {
                        legend
                            .draw(&PathElement::new(
                                vec![(x0 + a, y), (x0 + b, y)],
                                l.color.stroke_width(2),
                            ))
                            .map_err(e)?;
                    }
                }
                SeriesKind::Markers => legend
                    .draw(
                        &(EmptyElement::at((15, y))
                            + PathElement::new(shape(l.marker, 5), l.color.stroke_width(2))),
                    )
                    .map_err(e)?,
            }
            legend
                .draw(&Text::new(
                    l.name.clone(),
                    (38, y - 7),
                    ("sans-serif", 13).into_font().color(&INK),
                ))
                .map_err(e)?;
        }
        root.present().map_err(e)?;
    }
    Ok((svg, infos))
}

fn entropy_figure(r: &Results) -> Res<Figure> {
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
            r.manifest.config.evaluation.moves,
            runs_phrase(r)
        ),
        svg,
        series,
    })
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

fn reward_entropy_figure(r: &Results) -> Res<Figure> {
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

fn total_reward_figure(r: &Results) -> Res<Figure> {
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
            r.manifest.config.evaluation.moves,
            runs_phrase(r)
        ),
        svg,
        series,
    })
}

fn predicted_figure(r: &Results) -> Res<Figure> {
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

/// The corners of the robot body and its sensors, in world coordinates, for a pose.
struct RobotShape {
    body: Vec<(f64, f64)>,
    /// FL, FR, RL, RR.
    sensors: [(f64, f64); 4],
    nose: [(f64, f64); 2],
}

fn robot_shape(m: &Move, half: f64, inset: f64) -> RobotShape {
    let (s, c) = m.heading.sin_cos();
    let at = |f: f64, l: f64| (m.x + f * c - l * s, m.y + f * s + l * c);
    let h = half;
    let k = half - inset;
    RobotShape {
        body: vec![at(h, h), at(h, -h), at(-h, -h), at(-h, h), at(h, h)],
        sensors: [at(k, k), at(k, -k), at(-k, k), at(-k, -k)],
        nose: [(m.x, m.y), at(h, 0.0)],
    }
}

fn arena_figure(r: &Results) -> Res<Figure> {
    let w = &r.manifest.config.world;
    let (aw, ah) = (w.arena_width, w.arena_height);
    let half = w.robot_width / 2.0;
    let pad = 8.0f64; // cm of dark border drawn around the white area
    let scale = 230.0 / (aw + 2.0 * pad); // pixels per cm
    let plot_w = ((aw + 2.0 * pad) * scale).round() as u32;
    let plot_h = ((ah + 2.0 * pad) * scale).round() as u32;
    let (margin, xl, yl, title_h) = (6u32, 30u32, 38u32, 22u32);
    let panel_w = plot_w + yl + 2 * margin;
    let panel_h = plot_h + xl + 2 * margin + title_h;
    let n = r.trajectories.len().max(1);
    let cols = n.min(3);
    let rows = n.div_ceil(cols);
    let legend_h = 34u32;
    let width = panel_w * cols as u32;
    let height = panel_h * rows as u32 + legend_h;
    let start_c = RGBColor(0x1e, 0x7a, 0x3a);
    let end_c = RGBColor(0xb0, 0x24, 0x24);
    let path_c = RGBColor(0x2b, 0x5c, 0xb8);

    let mut svg = String::new();
    let mut series = Vec::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let (grid, legend) = root.split_vertically(panel_h * rows as u32);
        let panels = grid.split_evenly((rows, cols));
        for ((policy, moves), panel) in r.trajectories.iter().zip(panels) {
            let (title, body) = panel.split_vertically(title_h);
            title
                .draw(&Text::new(
                    format!("policy {policy}: first run, {} moves", moves.len()),
                    (yl as i32 + margin as i32, 5),
                    ("sans-serif", 13).into_font().color(&INK),
                ))
                .map_err(e)?;
            let x_range = -pad..(-pad + plot_w as f64 / scale);
            let y_range = -pad..(-pad + plot_h as f64 / scale);
            let mut chart = ChartBuilder::on(&body)
                .margin(margin)
                .x_label_area_size(xl)
                .y_label_area_size(yl)
                .build_cartesian_2d(x_range.clone(), y_range.clone())
                .map_err(e)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(3)
                .y_labels(4)
                .x_desc("x (cm)")
                .y_desc("y (cm)")
                .axis_desc_style(("sans-serif", 11))
                .label_style(("sans-serif", 10))
                .draw()
                .map_err(e)?;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x_range.start, y_range.start), (x_range.end, y_range.end)],
                    BORDER.filled(),
                )))
                .map_err(e)?;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(0.0, 0.0), (aw, ah)],
                    WHITE.filled(),
                )))
                .map_err(e)?;
            chart
                .draw_series(LineSeries::new(
                    moves.iter().map(|m| (m.x, m.y)),
                    path_c.stroke_width(1),
                ))
                .map_err(e)?;
            series.push(SeriesInfo {
                name: format!("policy {policy} path"),
                kind: SeriesKind::Path,
                color: hex(path_c),
                points: moves.len(),
            });
            for (m, color, width) in [(moves.first(), start_c, 2u32), (moves.last(), end_c, 2u32)] {
                let Some(m) = m else { continue };
                let shape = robot_shape(m, half, w.sensor_inset);
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        shape.body,
                        color.stroke_width(width),
                    )))
                    .map_err(e)?;
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        shape.nose.to_vec(),
                        color.stroke_width(2),
                    )))
                    .map_err(e)?;
                for (i, p) in shape.sensors.iter().enumerate() {
                    let dark = m.state & (1 << i) != 0;
                    let fill = if dark { BLACK.filled() } else { WHITE.filled() };
                    chart
                        .draw_series(std::iter::once(Circle::new(*p, 3, fill)))
                        .map_err(e)?;
                    chart
                        .draw_series(std::iter::once(Circle::new(*p, 3, BLACK.stroke_width(1))))
                        .map_err(e)?;
                }
            }
        }
        // The legend strip.
        let font = ("sans-serif", 13).into_font().color(&INK);
        let y = 16;
        legend
            .draw(&PathElement::new(
                vec![(12, y), (40, y)],
                path_c.stroke_width(2),
            ))
            .map_err(e)?;
        legend
            .draw(&Text::new(
                "path of the robot's centre",
                (46, y - 7),
                font.clone(),
            ))
            .map_err(e)?;
        let mut x = 250;
        for (c, label) in [(start_c, "start pose"), (end_c, "last recorded pose")] {
            legend
                .draw(&Rectangle::new(
                    [(x, y - 7), (x + 14, y + 7)],
                    c.stroke_width(2),
                ))
                .map_err(e)?;
            legend
                .draw(&Text::new(label, (x + 20, y - 7), font.clone()))
                .map_err(e)?;
            x += 170;
        }
        legend
            .draw(&Circle::new((x, y), 4, BLACK.filled()))
            .map_err(e)?;
        legend
            .draw(&Text::new("dark sensor", (x + 8, y - 7), font.clone()))
            .map_err(e)?;
        x += 100;
        legend
            .draw(&Circle::new((x, y), 4, BLACK.stroke_width(1)))
            .map_err(e)?;
        legend
            .draw(&Text::new("light sensor", (x + 8, y - 7), font))
            .map_err(e)?;
        root.present().map_err(e)?;
    }
    Ok(Figure {
        file: "arena.svg",
        title: "Figure 2: the arena and the robot's paths".into(),
        caption: format!(
            "The arena to scale: the white area is {aw} × {ah} cm, surrounded by the dark border. \
             Each panel is the first frozen evaluation run of one policy ({} moves from the \
             start pose): the path of the robot's centre, the start pose and the pose before the \
             last move drawn as the {} cm square body with a line towards its front and its four \
             corner sensors, filled where the sensor reads dark.",
            r.manifest.config.evaluation.moves, w.robot_width
        ),
        svg,
        series,
    })
}

fn states_figure(r: &Results) -> Res<Figure> {
    let counts = r.learning_state_counts();
    let total: u64 = counts.iter().sum();
    let (cell_w, cell_h, cols) = (190i32, 150i32, 4i32);
    let title_h = 40;
    let width = (cell_w * cols) as u32;
    let height = (title_h + cell_h * 4 + 10) as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        root.draw(&Text::new(
            format!(
                "The 16 sensor states (front up) and how often each was met in the learning \
                 trial ({total} moves)"
            ),
            (12, 12),
            ("sans-serif", 15).into_font().color(&INK),
        ))
        .map_err(e)?;
        for s in SensorState::all() {
            let i = s.index() as i32;
            let (cx, cy) = (
                (i % cols) * cell_w + cell_w / 2,
                title_h + (i / cols) * cell_h + 48,
            );
            let seen = counts[s.index()] > 0;
            let body_c = if seen {
                INK
            } else {
                RGBColor(0xb0, 0xb0, 0xb0)
            };
            let h = 30;
            root.draw(&Rectangle::new(
                [(cx - h, cy - h), (cx + h, cy + h)],
                body_c.stroke_width(2),
            ))
            .map_err(e)?;
            // The front: a small arrow on the top edge.
            root.draw(&Polygon::new(
                vec![
                    (cx - 7, cy - h + 12),
                    (cx + 7, cy - h + 12),
                    (cx, cy - h + 2),
                ],
                body_c.filled(),
            ))
            .map_err(e)?;
            // FL top-left, FR top-right, RL bottom-left, RR bottom-right.
            let corners = [
                (cx - h, cy - h),
                (cx + h, cy - h),
                (cx - h, cy + h),
                (cx + h, cy + h),
            ];
            for (b, p) in corners.iter().enumerate() {
                let dark = s.bits() & (1 << b) != 0;
                let fill = if dark { BLACK.filled() } else { WHITE.filled() };
                root.draw(&Circle::new(*p, 8, fill)).map_err(e)?;
                root.draw(&Circle::new(*p, 8, body_c.stroke_width(2)))
                    .map_err(e)?;
            }
            let font = ("sans-serif", 13)
                .into_font()
                .color(&body_c)
                .pos(Pos::new(HPos::Center, VPos::Top));
            let text = format!("{} = {}", s.bits(), s.name());
            root.draw(&Text::new(text.clone(), (cx, cy + h + 14), font.clone()))
                .map_err(e)?;
            let c = counts[s.index()];
            let freq = if total > 0 {
                format!("{c} ({:.1}%)", 100.0 * c as f64 / total as f64)
            } else {
                "0".into()
            };
            let text = if seen { freq } else { "never met".into() };
            root.draw(&Text::new(text.clone(), (cx, cy + h + 32), font))
                .map_err(e)?;
        }
        root.present().map_err(e)?;
    }
    let series = SensorState::all()
        .map(|s| SeriesInfo {
            name: s.name(),
            kind: SeriesKind::Markers,
            color: hex(INK),
            points: counts[s.index()] as usize,
        })
        .collect();
    Ok(Figure {
        file: "states.svg",
        title: "Figure 3: the robot's sensor states".into(),
        caption: format!(
            "The 16 sensor states, numbered by the bitmask FL = 1, FR = 2, RL = 4, RR = 8, each \
             drawn as the robot seen from above with its front up and its dark sensors filled, \
             with how many of the {total} decision points of the learning trial met it (grey: \
             never met)."
        ),
        svg,
        series,
    })
}

/// Every figure of the report, in the paper's order: arena, states, entropy, reward
/// entropy, total reward, predicted.
pub fn all_figures(r: &Results) -> Result<Vec<Figure>, DrawError> {
    type Maker = fn(&Results) -> Res<Figure>;
    let makers: [(&'static str, Maker); 6] = [
        ("arena.svg", arena_figure),
        ("states.svg", states_figure),
        ("entropy.svg", entropy_figure),
        ("reward-entropy.svg", reward_entropy_figure),
        ("total-reward.svg", total_reward_figure),
        ("predicted.svg", predicted_figure),
    ];
    makers
        .iter()
        .map(|(file, f)| f(r).map_err(|message| DrawError { file, message }))
        .collect()
}
