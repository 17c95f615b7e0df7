//! The chart toolkit every figure shares: a small SVG writer with sub-pixel coordinates, the
//! palette and marker shapes, "nice" axes (integer ticks for integer quantities), and a line
//! chart with confidence bands, markers, a light major grid and a compact legend inside the
//! plot.
//!
//! Text is measured with the font the PNGs are rendered with ([`crate::png`]), so a legend
//! box fits its labels; the SVG names that font first and falls back to the viewer's
//! sans-serif.
//!
//! | module | what |
//! |---|---|
//! | `svg` | the SVG writer, the palette, text measurement and the marker shapes |
//! | `line` | "nice" axes, series and the line chart with its bands, grid and legend |

mod line;
mod svg;

pub use line::*;
pub use svg::*;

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
