//! PNG copies of the SVG figures, rendered in-process with `resvg` from the same SVG text,
//! with the DejaVu Sans fonts shipped in the crate's `fonts/` (a subset; see its README), so
//! that text renders identically on every machine whatever fonts it has installed.

use std::sync::{Arc, OnceLock};

use resvg::{tiny_skia, usvg};

/// DejaVu Sans (subset), the font of every figure's text.
pub const FONT_REGULAR: &[u8] = include_bytes!("../fonts/DejaVuSans-subset.ttf");
/// DejaVu Sans Bold (subset), for titles.
pub const FONT_BOLD: &[u8] = include_bytes!("../fonts/DejaVuSans-Bold-subset.ttf");

/// Pixels of the PNG per pixel of the SVG (2: about 190 dpi for a chart printed 10 cm wide).
pub const SCALE: u32 = 2;

/// A failure to render an SVG document as PNG.
#[derive(Debug, thiserror::Error)]
pub enum PngError {
    /// The SVG could not be parsed.
    #[error("cannot parse the SVG: {0}")]
    Svg(#[from] usvg::Error),
    /// The SVG has no area to draw.
    #[error("the SVG is {width} × {height} px: nothing to draw")]
    Empty {
        /// Its width (px).
        width: f32,
        /// Its height (px).
        height: f32,
    },
    /// The PNG encoder failed.
    #[error("cannot encode the PNG: {0}")]
    Encode(String),
}

fn fonts() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(FONT_REGULAR.to_vec());
        db.load_font_data(FONT_BOLD.to_vec());
        // Whatever family a figure names, it is drawn in the shipped font.
        db.set_sans_serif_family("DejaVu Sans");
        db.set_serif_family("DejaVu Sans");
        db.set_monospace_family("DejaVu Sans");
        Arc::new(db)
    })
    .clone()
}

/// The PNG of the SVG document `svg`, [`SCALE`] times its pixel size, on its own background.
///
/// ```
/// let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" width="40" height="20">
///   <rect width="40" height="20" fill="#ffffff"/>
///   <text x="2" y="15" font-size="12">Hi</text></svg>"##;
/// let png = entrobot_report::png::svg_to_png(svg).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, PngError> {
    let opt = usvg::Options {
        font_family: "DejaVu Sans".into(),
        fontdb: fonts(),
        ..Default::default()
    };
    let tree = usvg::Tree::from_str(svg, &opt)?;
    let size = tree.size();
    let empty = || PngError::Empty {
        width: size.width(),
        height: size.height(),
    };
    let px = size
        .to_int_size()
        .scale_by(SCALE as f32)
        .ok_or_else(empty)?;
    let mut pixmap = tiny_skia::Pixmap::new(px.width(), px.height()).ok_or_else(empty)?;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(SCALE as f32, SCALE as f32),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| PngError::Encode(e.to_string()))
}
