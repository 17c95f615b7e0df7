//! The chart toolkit every figure shares: a small SVG writer with sub-pixel coordinates, the
//! palette and marker shapes, "nice" axes (integer ticks for integer quantities), and a line
//! chart with confidence bands, markers, a light major grid and a compact legend inside the
//! plot.
//!
//! Text is measured with the font the PNGs are rendered with ([`crate::png`]), so a legend
//! box fits its labels; the SVG names that font first and falls back to the viewer's
//! sans-serif.

use std::fmt::Write as _;

/// The `font-family` of every text element.
pub const FONT_FAMILY: &str = "DejaVu Sans, sans-serif";

/// An sRGB colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// As `#RRGGBB`.
    pub fn hex(self) -> String {
        format!("#{:02X}{:02X}{:02X}", self.0, self.1, self.2)
    }
}

/// Text and axes.
pub const INK: Rgb = Rgb(0x22, 0x22, 0x22);
/// The dark floor around the arena.
pub const BORDER: Rgb = Rgb(0x3a, 0x3a, 0x3a);
/// Gridlines: light enough to read past.
pub const GRID: Rgb = Rgb(0xe4, 0xe4, 0xe4);
/// White.
pub const WHITE: Rgb = Rgb(0xff, 0xff, 0xff);
/// Black.
pub const BLACK: Rgb = Rgb(0, 0, 0);
/// Series colours of distinct lightness (so they stay apart in greyscale), each paired
/// with a distinct marker shape.
pub const DARK: Rgb = Rgb(0x1b, 0x36, 0x6e);
/// The second series colour.
pub const MID: Rgb = Rgb(0xc4, 0x4e, 0x1a);
/// The third series colour.
pub const LIGHT: Rgb = Rgb(0x5f, 0xa8, 0x3a);
/// The fourth series colour.
pub const PURPLE: Rgb = Rgb(0x8a, 0x3f, 0x9e);
/// Series colours in order.
pub const PALETTE: [Rgb; 4] = [DARK, MID, LIGHT, PURPLE];
/// Opacity of a confidence band.
pub const BAND_OPACITY: f64 = 0.18;

/// A number for an SVG attribute: at most two decimals (a hundredth of a pixel), no trailing
/// zeros.
pub fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Escapes text for XML content and attributes.
pub fn xml(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The width in pixels of `text` at `size` px in the shipped regular font (an estimate of
/// 0.6 em per character if the font cannot be read).
pub fn text_width(text: &str, size: f64) -> f64 {
    match ttf_parser::Face::parse(crate::png::FONT_REGULAR, 0) {
        Ok(face) => {
            let em = f64::from(face.units_per_em());
            let units: f64 = text
                .chars()
                .map(|c| {
                    face.glyph_index(c)
                        .and_then(|g| face.glyph_hor_advance(g))
                        .map_or(0.6 * em, f64::from)
                })
                .sum();
            units / em * size
        }
        Err(_) => 0.6 * size * text.chars().count() as f64,
    }
}

/// Horizontal anchor of a text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// Left-aligned at x.
    Start,
    /// Centred on x.
    Middle,
    /// Right-aligned at x.
    End,
}

/// An SVG document being written. Coordinates are pixels, y down.
pub struct Svg {
    s: String,
}

impl Svg {
    /// A `width` × `height` px document with a white background.
    pub fn new(width: f64, height: f64) -> Svg {
        let mut s = String::with_capacity(64 * 1024);
        let _ = write!(
            s,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" \
             width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{FONT_FAMILY}\">\n",
            w = num(width),
            h = num(height)
        );
        let mut svg = Svg { s };
        svg.rect(0.0, 0.0, width, height, WHITE, "");
        svg
    }

    /// A filled rectangle; `extra` holds further attributes.
    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, fill: Rgb, extra: &str) {
        let _ = writeln!(
            self.s,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"{extra}/>",
            num(x),
            num(y),
            num(w),
            num(h),
            fill.hex()
        );
    }

    /// A straight line.
    pub fn line(
        &mut self,
        (x1, y1): (f64, f64),
        (x2, y2): (f64, f64),
        stroke: Rgb,
        width: f64,
        extra: &str,
    ) {
        let _ = writeln!(
            self.s,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"{extra}/>",
            num(x1),
            num(y1),
            num(x2),
            num(y2),
            stroke.hex(),
            num(width)
        );
    }

    fn points(points: &[(f64, f64)]) -> String {
        let mut p = String::with_capacity(points.len() * 12);
        for (i, (x, y)) in points.iter().enumerate() {
            if i > 0 {
                p.push(' ');
            }
            let _ = write!(p, "{},{}", num(*x), num(*y));
        }
        p
    }

    /// An open line through `points`.
    pub fn polyline(&mut self, points: &[(f64, f64)], stroke: Rgb, width: f64, extra: &str) {
        let _ = writeln!(
            self.s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" \
             stroke-linejoin=\"round\" stroke-linecap=\"round\"{extra}/>",
            Svg::points(points),
            stroke.hex(),
            num(width)
        );
    }

    /// A closed shape; `fill` is an attribute value (`#RRGGBB` or `none`).
    pub fn polygon(&mut self, points: &[(f64, f64)], fill: &str, extra: &str) {
        let _ = writeln!(
            self.s,
            "<polygon points=\"{}\" fill=\"{fill}\"{extra}/>",
            Svg::points(points)
        );
    }

    /// A circle; `fill` is an attribute value (`#RRGGBB` or `none`).
    pub fn circle(&mut self, (cx, cy): (f64, f64), r: f64, fill: &str, extra: &str) {
        let _ = writeln!(
            self.s,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{fill}\"{extra}/>",
            num(cx),
            num(cy),
            num(r)
        );
    }

    /// A text whose baseline starts, is centred or ends at `(x, y)`.
    pub fn text(
        &mut self,
        (x, y): (f64, f64),
        size: f64,
        anchor: Anchor,
        fill: Rgb,
        extra: &str,
        text: &str,
    ) {
        let a = match anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        };
        let _ = writeln!(
            self.s,
            "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{a}\" fill=\"{}\"{extra}>{}</text>",
            num(x),
            num(y),
            num(size),
            fill.hex(),
            xml(text)
        );
    }

    /// The finished document.
    pub fn finish(mut self) -> String {
        self.s.push_str("</svg>\n");
        self.s
    }
}

/// A marker shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    /// A circle.
    Circle,
    /// A triangle, point up.
    Triangle,
    /// A square.
    Square,
}

/// Draws marker `m` of radius `r` px centred on `at`: filled with `color`, or hollow (white
/// inside, a `color` outline) so that it reads over a line.
pub fn marker(svg: &mut Svg, m: Marker, at: (f64, f64), r: f64, color: Rgb, hollow: bool) {
    let (fill, extra) = if hollow {
        (
            "none".to_string(),
            format!(" stroke=\"{}\" stroke-width=\"1.5\"", color.hex()),
        )
    } else {
        (color.hex(), String::new())
    };
    match m {
        Marker::Circle => svg.circle(at, r, &fill, &extra),
        Marker::Triangle => {
            // Equilateral, centred on its centroid; a little larger than the circle so that
            // both look the same size.
            let r = r * 1.3;
            let pts: Vec<(f64, f64)> = [-90.0f64, 30.0, 150.0]
                .iter()
                .map(|a| {
                    let a = a.to_radians();
                    (at.0 + r * a.cos(), at.1 + r * a.sin())
                })
                .collect();
            svg.polygon(&pts, &fill, &extra);
        }
        Marker::Square => {
            let h = r * 0.9;
            let pts = [
                (at.0 - h, at.1 - h),
                (at.0 + h, at.1 - h),
                (at.0 + h, at.1 + h),
                (at.0 - h, at.1 + h),
            ];
            svg.polygon(&pts, &fill, &extra);
        }
    }
}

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
        }
    }

    /// An axis over `[lo, hi]` with ticks at the given integers.
    pub fn integers(lo: f64, hi: f64, ticks: impl IntoIterator<Item = i64>) -> Axis {
        Axis {
            lo,
            hi,
            ticks: ticks.into_iter().map(|t| t as f64).collect(),
            decimals: 0,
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
        let px = |v: f64| x0 + (v - self.x.lo) / (self.x.hi - self.x.lo) * (x1 - x0);
        let py = |v: f64| y0 - (v - self.y.lo) / (self.y.hi - self.y.lo) * (y0 - y1);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_axes_have_whole_ticks() {
        let a = Axis::nice(0.0, 500.0, true, 6);
        assert_eq!(a.ticks, vec![0.0, 100.0, 200.0, 300.0, 400.0, 500.0]);
        assert_eq!(a.label(300.0), "300");
        let a = Axis::nice(0.0, 3.0, true, 6);
        assert!(a.ticks.iter().all(|t| t.fract() == 0.0), "{a:?}");
        let a = Axis::nice(0.0, 1.7, false, 6);
        assert_eq!(a.ticks, vec![0.0, 0.5, 1.0, 1.5, 2.0], "{a:?}");
        assert_eq!(a.label(a.ticks[1]), "0.5");
        let a = Axis::nice(0.0, 0.9, false, 4);
        assert_eq!(a.label(a.ticks[1]), "0.25", "{a:?}");
        let a = Axis::nice(0.0, 2.3, false, 5);
        assert_eq!(a.label(a.ticks[1]), "0.5");
        assert_eq!(a.hi, 2.5);
    }

    #[test]
    fn numbers_are_short_and_sub_pixel() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(12.345), "12.35");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(3.10), "3.1");
    }

    #[test]
    fn the_shipped_font_measures_text() {
        let w = text_width("policy number", 12.0);
        assert!(w > 60.0 && w < 100.0, "{w}");
        assert!(text_width("WWW", 12.0) > text_width("iii", 12.0));
    }
}
