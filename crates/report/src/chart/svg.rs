//! The SVG writer every figure draws with: sub-pixel coordinates, the palette, text
//! measured with the PNGs' font, and true marker shapes.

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
