//! The chart toolkit every figure shares: the palette, marker shapes, legend samples, the
//! drawing error type, and inlining an SVG document into HTML.

use plotters::coord::Shift;
use plotters::prelude::*;

/// A drawing failure of plotters' SVG backend.
pub type PlotError = DrawingAreaErrorKind<std::io::Error>;

/// The result of a drawing step.
pub type PlotResult<T> = Result<T, PlotError>;

/// Text and axes.
pub const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
/// The dark floor around the arena.
pub const BORDER: RGBColor = RGBColor(0x3a, 0x3a, 0x3a);
/// Colours of distinct lightness (so they stay apart in greyscale), each paired with a
/// distinct marker shape.
pub const DARK: RGBColor = RGBColor(0x1b, 0x36, 0x6e);
/// The second series colour.
pub const MID: RGBColor = RGBColor(0xc4, 0x4e, 0x1a);
/// The third series colour.
pub const LIGHT: RGBColor = RGBColor(0x5f, 0xa8, 0x3a);
/// The fourth series colour.
pub const PURPLE: RGBColor = RGBColor(0x8a, 0x3f, 0x9e);
/// Series colours in order.
pub const PALETTE: [RGBColor; 4] = [DARK, MID, LIGHT, PURPLE];

/// A colour as `#RRGGBB`, as the SVG backend writes it.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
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

/// The outline of a marker of `size` pixels, centred on the origin (closed: the last point is
/// the first).
pub fn shape(m: Marker, size: i32) -> Vec<(i32, i32)> {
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

/// How a legend entry's sample is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sample {
    /// A translucent box (a confidence band).
    Band,
    /// A line with a small filled marker in its middle.
    LineMarker,
    /// A dashed line.
    Dashed,
    /// One hollow marker.
    Hollow,
    /// A translucent box crossed by a line (a mean with its band).
    BandLine,
}

/// Draws legend entry `i` (one row of 24 px) in `area`: its sample, then its name.
pub fn legend_entry<DB: DrawingBackend<ErrorType = std::io::Error>>(
    area: &DrawingArea<DB, Shift>,
    i: usize,
    sample: Sample,
    color: RGBColor,
    marker: Marker,
    name: &str,
) -> PlotResult<()> {
    let y = 14 + 24 * i as i32;
    let (x0, x1) = (0, 30);
    match sample {
        Sample::Band => area.draw(&Rectangle::new(
            [(x0, y - 6), (x1, y + 6)],
            color.mix(0.18).filled(),
        ))?,
        Sample::LineMarker => {
            area.draw(&PathElement::new(
                vec![(x0, y), (x1, y)],
                color.stroke_width(2),
            ))?;
            area.draw(
                &(EmptyElement::at((15, y)) + Polygon::new(shape(marker, 3), color.filled())),
            )?;
        }
        Sample::Dashed => {
            for (a, b) in [(0, 9), (15, 24)] {
                area.draw(&PathElement::new(
                    vec![(x0 + a, y), (x0 + b, y)],
                    color.stroke_width(2),
                ))?;
            }
        }
        Sample::Hollow => area.draw(
            &(EmptyElement::at((15, y))
                + PathElement::new(shape(marker, 5), color.stroke_width(2))),
        )?,
        Sample::BandLine => {
            area.draw(&Rectangle::new(
                [(x0, y - 6), (x1, y + 6)],
                color.mix(0.18).filled(),
            ))?;
            area.draw(&PathElement::new(
                vec![(x0, y), (x1, y)],
                color.stroke_width(2),
            ))?;
        }
    }
    area.draw(&Text::new(
        name.to_string(),
        (38, y - 7),
        ("sans-serif", 13).into_font().color(&INK),
    ))
}

/// The SVG document without its XML declaration, so that it can sit inline in HTML.
pub fn inline_svg(svg: &str) -> &str {
    svg.find("<svg").map_or(svg, |i| &svg[i..])
}
