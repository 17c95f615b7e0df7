//! "Nice" axes (integer ticks for integer quantities), chart series, and the line chart with
//! confidence bands, markers, a light major grid and a compact legend inside the plot.

use super::svg::{
    Anchor, BAND_OPACITY, GRID, INK, Marker, Rgb, Svg, WHITE, marker, num, text_width,
};

/// An axis: its range and the values of its ticks (and gridlines), with the decimals their
/// labels need.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The lowest value shown.
    pub lo: f64,
    /// The highest value shown.
    pub hi: f64,
    /// Tick values, ascending.
    pub ticks: Vec<f64>,
    /// Decimals of the tick labels.
    pub decimals: usize,
    /// Whether values sit on a log10 scale (`lo > 0`), as a power ladder's runs per policy.
    pub log: bool,
}

impl Axis {
    /// An axis over `[min, max]` extended to whole ticks of a round step (1, 2, 2.5 or 5 times
    /// a power of ten, about `target` of them); `integer` forces whole-number steps, for
    /// quantities that are integers (moves, points, policy numbers, cm).
    pub fn nice(min: f64, max: f64, integer: bool, target: usize) -> Axis {
        let (min, max) = if min.is_finite() && max.is_finite() && max >= min {
            (min, max)
        } else {
            (0.0, 1.0)
        };
        let span = if max > min {
            max - min
        } else {
            min.abs().max(1.0)
        };
        let raw = span / target.max(1) as f64;
        let mag = 10f64.powf(raw.log10().floor());
        let steps: &[f64] = if integer && mag < 10.0 {
            &[1.0, 2.0, 5.0, 10.0]
        } else {
            &[1.0, 2.0, 2.5, 5.0, 10.0]
        };
        let f = steps
            .iter()
            .copied()
            .find(|s| s * mag >= raw * 0.999)
            .unwrap_or(10.0);
        let mut step = f * mag;
        if integer {
            step = step.max(1.0).round();
        }
        let lo = (min / step + 1e-9).floor() * step;
        let mut hi = (max / step - 1e-9).ceil() * step;
        if hi <= lo {
            hi = lo + step;
        }
        let n = ((hi - lo) / step).round() as usize;
        let ticks = (0..=n).map(|i| lo + i as f64 * step).collect();
        let decimals = if integer {
            0
        } else {
            let d = (-step.log10().floor()).max(0.0) as usize;
            if f == 2.5 { d + 1 } else { d }
        };
        Axis {
            lo,
            hi,
            ticks,
            decimals,
            log: false,
        }
    }

    /// An axis over `[lo, hi]` with ticks at the given integers.
    pub fn integers(lo: f64, hi: f64, ticks: impl IntoIterator<Item = i64>) -> Axis {
        Axis {
            lo,
            hi,
            ticks: ticks.into_iter().map(|t| t as f64).collect(),
            decimals: 0,
            log: false,
        }
    }

    /// A log10 axis over the positive whole numbers `ticks` (ascending), ticked at each: the
    /// rungs of a power ladder. A little room is left at either end.
    pub fn log_integers(ticks: &[u64]) -> Axis {
        let lo = ticks.first().copied().unwrap_or(1).max(1) as f64;
        let hi = (ticks.last().copied().unwrap_or(10) as f64).max(lo * 10.0);
        Axis {
            lo: lo / 1.25,
            hi: hi * 1.25,
            ticks: ticks.iter().map(|&t| t as f64).collect(),
            decimals: 0,
            log: true,
        }
    }

    /// Where `v` sits between `lo` (0) and `hi` (1), on this axis's scale.
    pub fn frac(&self, v: f64) -> f64 {
        if self.log {
            (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }

    /// The label of tick value `v`.
    pub fn label(&self, v: f64) -> String {
        let d = self.decimals;
        let s = format!("{v:.d$}");
        if s.starts_with('-') && s.trim_start_matches(['-', '0', '.']).is_empty() {
            s[1..].to_string()
        } else {
            s
        }
    }
}

/// How a chart series is drawn.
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
    /// A solid line without markers over its own band (a mean against learning time).
    BandLine,
    /// A solid line with filled markers and vertical error bars (a sweep).
    ErrorBars,
}

/// One series of a [`LineChart`].
pub struct Series {
    /// The legend's name.
    pub name: String,
    /// How it is drawn.
    pub kind: SeriesKind,
    /// Its colour.
    pub color: Rgb,
    /// Its marker shape.
    pub marker: Marker,
    /// `(x, y)` points (not for [`SeriesKind::Band`]).
    pub points: Vec<(f64, f64)>,
    /// `(x, low, high)` per point ([`SeriesKind::Band`], [`SeriesKind::BandLine`],
    /// [`SeriesKind::ErrorBars`]).
    pub band: Vec<(f64, f64, f64)>,
}

/// A chart of series against a numeric x axis.
pub struct LineChart<'a> {
    /// The title above the plot.
    pub title: &'a str,
    /// The x axis's description, with its unit.
    pub x_desc: &'a str,
    /// The y axis's description, with its unit.
    pub y_desc: &'a str,
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// Vertical gridlines at the x ticks too (else horizontal ones only).
    pub x_grid: bool,
    /// The series, drawn in order.
    pub series: &'a [Series],
    /// The legend's entries, top to bottom.
    pub legend: &'a [Entry],
}

/// One legend entry: a sample drawn as a series of `sample` kind would be, and its name.
pub struct Entry {
    /// The text.
    pub name: String,
    /// How the sample is drawn.
    pub sample: SeriesKind,
    /// Its colour.
    pub color: Rgb,
    /// Its marker.
    pub marker: Marker,
}

impl Entry {
    /// An entry.
    pub fn new(name: impl Into<String>, sample: SeriesKind, color: Rgb, marker: Marker) -> Entry {
        Entry {
            name: name.into(),
            sample,
            color,
            marker,
        }
    }
}

/// Width of every chart (px).
pub const CHART_W: f64 = 760.0;
/// Height of every chart (px).
pub const CHART_H: f64 = 440.0;

const TICK_FONT: f64 = 12.0;
const DESC_FONT: f64 = 13.0;
const TITLE_FONT: f64 = 15.0;
const LEGEND_FONT: f64 = 12.0;

impl LineChart<'_> {
    /// The SVG document.
    pub fn svg(&self) -> String {
        let (w, h) = (CHART_W, CHART_H);
        let label_w = self
            .y
            .ticks
            .iter()
            .map(|&t| text_width(&self.y.label(t), TICK_FONT))
            .fold(0.0, f64::max);
        let left = 14.0 + DESC_FONT + 10.0 + label_w + 8.0;
        let (top, right, bottom) = (40.0, 18.0, 52.0);
        let (x0, x1, y0, y1) = (left, w - right, h - bottom, top);
        let px = |v: f64| x0 + self.x.frac(v) * (x1 - x0);
        let py = |v: f64| y0 - self.y.frac(v) * (y0 - y1);
        let mut svg = Svg::new(w, h);
        svg.text(
            ((x0 + x1) / 2.0, 24.0),
            TITLE_FONT,
            Anchor::Middle,
            INK,
            " font-weight=\"bold\"",
            self.title,
        );
        // The light major grid, then the axes over it.
        for &t in &self.y.ticks {
            svg.line((x0, py(t)), (x1, py(t)), GRID, 1.0, "");
        }
        if self.x_grid {
            for &t in &self.x.ticks {
                svg.line((px(t), y0), (px(t), y1), GRID, 1.0, "");
            }
        }
        svg.line((x0, y0), (x1, y0), INK, 1.0, "");
        svg.line((x0, y0), (x0, y1), INK, 1.0, "");
        for &t in &self.x.ticks {
            svg.line((px(t), y0), (px(t), y0 + 5.0), INK, 1.0, "");
            svg.text(
                (px(t), y0 + 19.0),
                TICK_FONT,
                Anchor::Middle,
                INK,
                "",
                &self.x.label(t),
            );
        }
        for &t in &self.y.ticks {
            svg.line((x0 - 5.0, py(t)), (x0, py(t)), INK, 1.0, "");
            svg.text(
                (x0 - 8.0, py(t) + 4.0),
                TICK_FONT,
                Anchor::End,
                INK,
                "",
                &self.y.label(t),
            );
        }
        svg.text(
            ((x0 + x1) / 2.0, h - 12.0),
            DESC_FONT,
            Anchor::Middle,
            INK,
            "",
            self.x_desc,
        );
        let (dx, dy) = (14.0 + DESC_FONT - 2.0, (y0 + y1) / 2.0);
        svg.text(
            (dx, dy),
            DESC_FONT,
            Anchor::Middle,
            INK,
            &format!(" transform=\"rotate(-90 {} {})\"", num(dx), num(dy)),
            self.y_desc,
        );

        // Bands under everything, then lines, then markers on top.
        let to_px = |pts: &[(f64, f64)]| -> Vec<(f64, f64)> {
            pts.iter().map(|&(x, y)| (px(x), py(y))).collect()
        };
        let band_fill = format!(" fill-opacity=\"{BAND_OPACITY}\"");
        for s in self.series {
            if matches!(s.kind, SeriesKind::Band | SeriesKind::BandLine) && !s.band.is_empty() {
                let mut poly: Vec<(f64, f64)> = s.band.iter().map(|b| (px(b.0), py(b.2))).collect();
                poly.extend(s.band.iter().rev().map(|b| (px(b.0), py(b.1))));
                svg.polygon(&poly, &s.color.hex(), &band_fill);
            }
        }
        for s in self.series {
            match s.kind {
                SeriesKind::Solid
                | SeriesKind::BandLine
                | SeriesKind::ErrorBars
                | SeriesKind::Path => svg.polyline(&to_px(&s.points), s.color, 2.0, ""),
                SeriesKind::Dashed => {
                    svg.polyline(&to_px(&s.points), s.color, 2.0, " stroke-dasharray=\"7 5\"")
                }
                SeriesKind::Markers | SeriesKind::Band => {}
            }
            if s.kind == SeriesKind::ErrorBars {
                for b in &s.band {
                    svg.line((px(b.0), py(b.1)), (px(b.0), py(b.2)), s.color, 1.5, "");
                }
            }
        }
        for s in self.series {
            let (r, hollow) = match s.kind {
                SeriesKind::Solid => (3.0, false),
                SeriesKind::ErrorBars => (3.5, false),
                SeriesKind::Markers => (4.5, true),
                _ => continue,
            };
            for p in to_px(&s.points) {
                marker(&mut svg, s.marker, p, r, s.color, hollow);
            }
        }
        let occupied: Vec<(f64, f64)> = self
            .series
            .iter()
            .flat_map(|s| {
                s.points
                    .iter()
                    .map(|&(x, y)| (px(x), py(y)))
                    .chain(
                        s.band
                            .iter()
                            .flat_map(|b| [(px(b.0), py(b.1)), (px(b.0), py(b.2))]),
                    )
                    .collect::<Vec<_>>()
            })
            .collect();
        legend(&mut svg, self.legend, (x0, y1, x1, y0), &occupied);
        svg.finish()
    }
}

/// Draws the legend of `series` in a box inside the plot area `(left, top, right, bottom)`,
/// in the corner that covers the fewest of the `occupied` pixels.
fn legend(
    svg: &mut Svg,
    series: &[Entry],
    (l, t, r, b): (f64, f64, f64, f64),
    occupied: &[(f64, f64)],
) {
    if series.is_empty() {
        return;
    }
    let row = 18.0;
    let sample = 26.0;
    let pad = 8.0;
    let text_w = series
        .iter()
        .map(|s| text_width(&s.name, LEGEND_FONT))
        .fold(0.0, f64::max);
    let bw = pad + sample + 6.0 + text_w + pad;
    let bh = pad + row * series.len() as f64 + pad - 4.0;
    let inset = 8.0;
    let corners = [
        (r - inset - bw, t + inset),
        (l + inset, t + inset),
        (r - inset - bw, b - inset - bh),
        (l + inset, b - inset - bh),
    ];
    let covered = |(x, y): (f64, f64)| {
        occupied
            .iter()
            .filter(|p| {
                p.0 >= x - 4.0 && p.0 <= x + bw + 4.0 && p.1 >= y - 4.0 && p.1 <= y + bh + 4.0
            })
            .count()
    };
    // The first corner with the fewest covered points (top right preferred).
    let (bx, by) = corners
        .iter()
        .copied()
        .min_by_key(|&c| covered(c))
        .unwrap_or(corners[0]);
    svg.rect(
        bx,
        by,
        bw,
        bh,
        WHITE,
        " fill-opacity=\"0.9\" stroke=\"#BBBBBB\" stroke-width=\"0.8\" rx=\"3\"",
    );
    for (i, s) in series.iter().enumerate() {
        let y = by + pad + row * i as f64 + row / 2.0 - 2.0;
        let (a, z) = (bx + pad, bx + pad + sample);
        let mid = (a + z) / 2.0;
        let band_fill = format!(" fill-opacity=\"{BAND_OPACITY}\"");
        match s.sample {
            SeriesKind::Band => svg.rect(a, y - 6.0, sample, 12.0, s.color, &band_fill),
            SeriesKind::BandLine => {
                svg.rect(a, y - 6.0, sample, 12.0, s.color, &band_fill);
                svg.line((a, y), (z, y), s.color, 2.0, "");
            }
            SeriesKind::Solid | SeriesKind::Path => {
                svg.line((a, y), (z, y), s.color, 2.0, "");
                if s.sample == SeriesKind::Solid {
                    marker(svg, s.marker, (mid, y), 3.0, s.color, false);
                }
            }
            SeriesKind::ErrorBars => {
                svg.line((a, y), (z, y), s.color, 2.0, "");
                svg.line((mid, y - 6.0), (mid, y + 6.0), s.color, 1.5, "");
                marker(svg, s.marker, (mid, y), 3.5, s.color, false);
            }
            SeriesKind::Dashed => {
                svg.line((a, y), (z, y), s.color, 2.0, " stroke-dasharray=\"7 5\"")
            }
            SeriesKind::Markers => marker(svg, s.marker, (mid, y), 4.5, s.color, true),
        }
        svg.text(
            (z + 6.0, y + 4.0),
            LEGEND_FONT,
            Anchor::Start,
            INK,
            "",
            &s.name,
        );
    }
}

/// The SVG document without its XML declaration, so that it can sit inline in HTML.
pub fn inline_svg(svg: &str) -> &str {
    svg.find("<svg").map_or(svg, |i| &svg[i..])
}

/// A plotted series: its name, how it is drawn, and its number of points.
#[derive(Debug, Clone, PartialEq)]
pub struct SeriesInfo {
    /// Its name (the legend names its measure).
    pub name: String,
    /// How it is drawn.
    pub kind: SeriesKind,
    /// The stroke or fill colour, as `#RRGGBB` (as the SVG writes it).
    pub color: String,
    /// Number of data points.
    pub points: usize,
}

/// A figure before its PNG is rendered.
pub(crate) struct Drawn {
    pub(crate) title: String,
    pub(crate) caption: String,
    pub(crate) svg: String,
    pub(crate) series: Vec<SeriesInfo>,
}
