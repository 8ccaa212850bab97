//! Pictures of shapes, symmetrizations and detected symmetries, as PNG and SVG.
//!
//! People judge a symmetrization by looking at it, so this module draws the figures the
//! paper draws: the input ghosted in thin grey under the output, each selected edge pair in
//! its own colour, unpaired edges black, the axis dashed across the shape, contracted edges
//! circled, and a legend band with the numbers. It works on plain-data scenes
//! ([`ShapeScene`], [`SymmetrizationScene`], [`DetectionScene`], [`Detection3dScene`]), so
//! any engine's result can
//! be drawn by filling in a few fields.
//!
//! | entry point | output |
//! |---|---|
//! | [`shape_png`] / [`shape_svg`] | a shape: even-odd fill (windows are holes), outlines, optional vertex dots and edge ids |
//! | [`symmetrization_png`] / [`symmetrization_svg`] | before \| after side by side, or an overlay ([`Layout`]) |
//! | [`detection_png`] / [`detection_svg`] | centre, reflection axes, rotation-order marker, grouped and rectified points |
//! | [`detection3d_png`] / [`detection3d_svg`] | a polyhedron or 3D point set in an orthographic view with its rotation axes (by fold) and mirror planes |
//!
//! The PNG functions need the `render` cargo feature (tiny-skia); SVG needs nothing and works
//! on wasm. Both come from one display list (`draw.rs`), so they show the same thing in the
//! same colours (the palette: [`FILL`], [`AXIS`], [`pair_color`], ...). The picture fits the
//! requested size with margins, keeps the aspect ratio and has y pointing up. PNG pixels are anti-aliased and deterministic: the
//! same scene and options give the same bytes. Text is drawn with a built-in bitmap
//! font ([`for_each_ink`], [`text_width`]).
//!
//! # Errors
//! Absurd options ([`RenderOptions::validate`]) and malformed scenes (non-finite
//! coordinates, zero axis directions, edge ids out of range, input/output of different
//! shape) are [`RenderError`]s; no input panics. Empty shapes give an empty picture and
//! shapes of zero extent are centred.
//!
//! # Examples
//! ```
//! use glam::DVec2;
//! use symcore::render::{self, RenderOptions, ShapeScene};
//! use symcore::Shape;
//!
//! let square = Shape::polygon(vec![
//!     DVec2::new(0.0, 0.0),
//!     DVec2::new(1.0, 0.0),
//!     DVec2::new(1.0, 1.0),
//!     DVec2::new(0.0, 1.0),
//! ]);
//! let options = RenderOptions::new(120, 80);
//! let svg = render::shape_svg(&ShapeScene::new(square.clone()), &options).unwrap();
//! assert!(svg.starts_with("<svg") && svg.contains("fill-rule=\"evenodd\""));
//! # #[cfg(feature = "render")] {
//! let png = render::shape_png(&ShapeScene::new(square), &options).unwrap();
//! assert_eq!(&png[1..4], b"PNG");
//! # }
//! assert!(RenderOptions::new(0, 80).validate().is_err());
//! ```

mod draw;
mod font;
#[cfg(feature = "render")]
mod png;
mod scene;
mod style;
mod svg;
mod view3d;

pub use font::{GLYPH_HEIGHT, GLYPH_WIDTH, for_each_ink, text_width};
pub use scene::{
    Detection3dScene, DetectionScene, Layout, Legend, ShapeScene, SymmetrizationScene,
};
pub use style::{
    AXIS, BLACK, CENTER, CONTRACTED, FILL, FILL_TRANSLUCENT, GHOST, LEGEND_BG, POINT, RECTIFIED,
    RULE, Rgba, TEXT, VERTEX, WHITE, fold_color, pair_color,
};
pub use view3d::MAX_PAINTED_FACES;

#[cfg(feature = "render")]
pub use png::{detection_pixmap, detection3d_pixmap, shape_pixmap, symmetrization_pixmap};

use crate::error::OptionError;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The largest width or height accepted, in pixels.
pub const MAX_SIDE: u32 = 16384;

/// Why a picture could not be drawn.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum RenderError {
    /// An option is out of range (size, margin, line width, text scale).
    #[error(transparent)]
    Option(#[from] OptionError),
    /// A coordinate of the scene is NaN or infinite.
    #[error("{what}, index {index}: coordinate is not finite")]
    NonFinite {
        /// Which part of the scene (`shape`, `input`, `output`, `points`, ...).
        what: &'static str,
        /// Global vertex id or point index.
        index: usize,
    },
    /// An axis direction is zero or not finite.
    #[error("axis {index}: direction is zero or not finite")]
    BadAxis {
        /// Index of the axis in the scene.
        index: usize,
    },
    /// A face names a vertex the scene does not have.
    #[error("vertex {vertex} does not exist: the scene has {vertex_count} vertices")]
    VertexOutOfRange {
        /// The vertex index given.
        vertex: usize,
        /// Number of vertices of the scene.
        vertex_count: usize,
    },
    /// A pair or contracted edge names an edge the shape does not have.
    #[error("edge {edge} does not exist: the shape has {edge_count} edges")]
    EdgeOutOfRange {
        /// The edge id given.
        edge: usize,
        /// Number of edges of the shape.
        edge_count: usize,
    },
    /// Input and output of a symmetrization do not have the same rings.
    #[error(
        "input ({input_edges} edges) and output ({output_edges} edges) do not have the same rings and vertex counts"
    )]
    ShapeMismatch {
        /// Edges of the input.
        input_edges: usize,
        /// Edges of the output.
        output_edges: usize,
    },
    /// The raster could not be allocated (out of memory).
    #[error("cannot allocate a {width}×{height} raster")]
    Allocation {
        /// Width asked for.
        width: u32,
        /// Height asked for.
        height: u32,
    },
    /// PNG encoding failed.
    #[error("PNG encoding failed: {message}")]
    Encode {
        /// The encoder's message.
        message: String,
    },
}

impl RenderError {
    /// Stable name of the variant (e.g. `"Allocation"`), for JSON reports and the wasm API.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Self::Option(_) => "Option",
            Self::NonFinite { .. } => "NonFinite",
            Self::BadAxis { .. } => "BadAxis",
            Self::VertexOutOfRange { .. } => "VertexOutOfRange",
            Self::EdgeOutOfRange { .. } => "EdgeOutOfRange",
            Self::ShapeMismatch { .. } => "ShapeMismatch",
            Self::Allocation { .. } => "Allocation",
            Self::Encode { .. } => "Encode",
        }
    }
}

/// Size and pens of a picture. Every field has a default (see [`Default`]); in JSON a
/// missing field takes its default, and `background` is a colour name (`#rrggbb`, `white`,
/// `black`) or `none`.
///
/// # Examples
/// ```
/// use symcore::RenderOptions;
/// let o: RenderOptions = serde_json::from_str(r#"{"width": 320, "background": "none"}"#).unwrap();
/// assert_eq!((o.width, o.height, o.background), (320, 600, None));
/// assert!(serde_json::from_str::<RenderOptions>(r#"{"background": "mauve"}"#).is_err());
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct RenderOptions {
    /// Image width in pixels, `1..=MAX_SIDE` (default 800).
    pub width: u32,
    /// Image height in pixels, `1..=MAX_SIDE` (default 600).
    pub height: u32,
    /// Empty border around the drawing in each panel, in pixels, `0..=MAX_SIDE`
    /// (default 24). Small pictures use at most a quarter of the panel's smaller side.
    pub margin: u32,
    /// Background colour; `None` = transparent (default white).
    #[serde(with = "background")]
    pub background: Option<Rgba>,
    /// Outline width in pixels, `0..=64`; 0 = automatic from the image size (default 0).
    pub line_width: f32,
    /// Integer scale of the bitmap font, `0..=16`; 0 = automatic (default 0).
    pub text_scale: u32,
    /// Draw the legend band of symmetrization and detection pictures (default `true`).
    pub legend: bool,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 800,
            height: 600,
            margin: 24,
            background: Some(style::WHITE),
            line_width: 0.0,
            text_scale: 0,
            legend: true,
        }
    }
}

impl RenderOptions {
    /// Default options at `width × height`.
    pub fn new(width: u32, height: u32) -> Self {
        Self {
            width,
            height,
            ..Self::default()
        }
    }

    /// Checks every field; the error names the field and what is allowed.
    ///
    /// # Examples
    /// ```
    /// use symcore::render::RenderOptions;
    /// assert!(RenderOptions::new(640, 480).validate().is_ok());
    /// let err = RenderOptions::new(20_000, 480).validate().unwrap_err();
    /// assert_eq!(err.name, "width");
    /// ```
    pub fn validate(&self) -> Result<(), OptionError> {
        for (name, v) in [("width", self.width), ("height", self.height)] {
            if v == 0 || v > MAX_SIDE {
                return Err(OptionError::new(
                    name,
                    v,
                    format!("must be between 1 and {MAX_SIDE} pixels"),
                ));
            }
        }
        if self.margin > MAX_SIDE {
            return Err(OptionError::new(
                "margin",
                self.margin,
                format!("must be at most {MAX_SIDE} pixels"),
            ));
        }
        if !(self.line_width.is_finite() && (0.0..=64.0).contains(&self.line_width)) {
            return Err(OptionError::new(
                "line_width",
                self.line_width,
                "must be between 0 (automatic) and 64 pixels",
            ));
        }
        if self.text_scale > 16 {
            return Err(OptionError::new(
                "text_scale",
                self.text_scale,
                "must be between 0 (automatic) and 16",
            ));
        }
        Ok(())
    }
}

/// Parses a background: `none` or `transparent` (no background), or a colour `#rrggbb`,
/// `white`, `black`.
///
/// # Errors
/// An [`OptionError`] naming `background` for anything else.
///
/// # Examples
/// ```
/// use symcore::render::{Rgba, parse_background};
/// assert_eq!(parse_background("none").unwrap(), None);
/// assert_eq!(parse_background("#ff0000").unwrap(), Some(Rgba::rgb(255, 0, 0)));
/// assert_eq!(parse_background("mauve").unwrap_err().name, "background");
/// ```
pub fn parse_background(s: &str) -> Result<Option<Rgba>, OptionError> {
    let t = s.trim();
    if t.eq_ignore_ascii_case("none") || t.eq_ignore_ascii_case("transparent") {
        return Ok(None);
    }
    Rgba::parse(t)
        .map(Some)
        .ok_or_else(|| OptionError::new("background", t, "use #rrggbb, white, black or none"))
}

/// Serde form of [`RenderOptions::background`]: the names [`parse_background`] reads.
mod background {
    use super::{Rgba, parse_background};
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(c: &Option<Rgba>, s: S) -> Result<S::Ok, S::Error> {
        match c {
            None => s.serialize_str("none"),
            Some(c) => s.serialize_str(&c.hex()),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Rgba>, D::Error> {
        match Option::<String>::deserialize(d)? {
            None => Ok(None),
            Some(t) => parse_background(&t).map_err(serde::de::Error::custom),
        }
    }
}

/// A shape as SVG text.
///
/// # Errors
/// [`RenderError::Option`] for bad options, [`RenderError::NonFinite`] for NaN coordinates.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{RenderOptions, Shape, ShapeScene, shape_svg};
/// let tri = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::Y]);
/// let mut scene = ShapeScene::new(tri);
/// scene.show_labels = true;
/// let svg = shape_svg(&scene, &RenderOptions::new(200, 100)).unwrap();
/// assert!(svg.starts_with("<svg") && svg.contains(">2</text>")); // edge 2 is labelled
/// let nan = ShapeScene::new(Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::NAN]));
/// assert!(shape_svg(&nan, &RenderOptions::default()).is_err());
/// ```
pub fn shape_svg(scene: &ShapeScene, options: &RenderOptions) -> Result<String, RenderError> {
    Ok(svg::to_svg(&draw::shape_canvas(scene, options)?))
}

/// A symmetrization as SVG text, side by side or overlaid (see [`symmetrization_png`] for an
/// example scene).
///
/// # Errors
/// Bad options, non-finite coordinates, a zero axis direction, pair or contracted edge ids
/// out of range, or an output whose rings differ from the input's.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Layout, RenderOptions, Shape, SymmetrizationScene, symmetrization_svg};
/// let square = Shape::polygon(vec![-DVec2::ONE, DVec2::new(1.0, -1.0), DVec2::ONE, DVec2::new(-1.0, 1.0)]);
/// let scene = SymmetrizationScene {
///     input: square.clone(),
///     output: square,
///     pairs: vec![[0, 2], [1, 1], [3, 3]],
///     axis_point: DVec2::ZERO,
///     axis_direction: DVec2::X,
///     contracted_edges: vec![],
///     orbits: vec![],
///     extra_axes: vec![],
///     center: None,
///     draw_axis: true,
///     legend: Default::default(),
/// };
/// let svg = symmetrization_svg(&scene, Layout::Overlay, &RenderOptions::new(300, 200)).unwrap();
/// assert!(svg.starts_with("<svg"));
/// ```
pub fn symmetrization_svg(
    scene: &SymmetrizationScene,
    layout: Layout,
    options: &RenderOptions,
) -> Result<String, RenderError> {
    Ok(svg::to_svg(&draw::symmetrization_canvas(
        scene, layout, options,
    )?))
}

/// A detection result as SVG text.
///
/// # Errors
/// Bad options, non-finite coordinates, or a zero axis direction.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{DetectionScene, RenderOptions, detection_svg};
/// let scene = DetectionScene {
///     points: vec![DVec2::X, DVec2::Y, -DVec2::X, -DVec2::Y],
///     center: Some(DVec2::ZERO),
///     reflection_axes: vec![(DVec2::ZERO, DVec2::X), (DVec2::ZERO, DVec2::Y)],
///     rotation_order: 4,
///     caption: "D4".into(),
///     ..DetectionScene::default()
/// };
/// let svg = detection_svg(&scene, &RenderOptions::new(300, 300)).unwrap();
/// assert!(svg.contains("<circle"));
/// let bad = DetectionScene { reflection_axes: vec![(DVec2::ZERO, DVec2::ZERO)], ..scene };
/// assert!(detection_svg(&bad, &RenderOptions::new(300, 300)).is_err());
/// ```
pub fn detection_svg(
    scene: &DetectionScene,
    options: &RenderOptions,
) -> Result<String, RenderError> {
    Ok(svg::to_svg(&draw::detection_canvas(scene, options)?))
}

/// A 3D detection result as SVG text: the orthographic view of [`Detection3dScene`] — the
/// principal axis (the scene's first) upright, seen from 20° above, from the azimuth at which
/// no axis is seen end-on; faces painted back to front and translucent (edges only beyond
/// [`MAX_PAINTED_FACES`] faces), or the points; the rotation axes over 2.6 R through the
/// centre, coloured by fold ([`fold_color`]) and labelled `Cn`; each mirror plane as its
/// dashed circle of radius 1.15 R (R = the largest distance of a vertex from the centre).
///
/// # Errors
/// Bad options, non-finite coordinates, a zero axis direction or mirror normal
/// ([`RenderError::BadAxis`], axes numbered first, then normals), or a face naming a vertex
/// that does not exist ([`RenderError::VertexOutOfRange`]).
///
/// # Examples
/// ```
/// use glam::DVec3;
/// use symcore::{Detection3dScene, RenderOptions, detection3d_svg};
/// // A regular tetrahedron: three 2-fold axes and four 3-fold ones, six mirror planes.
/// let v = vec![DVec3::new(1., 1., 1.), DVec3::new(1., -1., -1.), DVec3::new(-1., 1., -1.), DVec3::new(-1., -1., 1.)];
/// let scene = Detection3dScene {
///     faces: vec![vec![0, 1, 2], vec![0, 3, 1], vec![0, 2, 3], vec![1, 3, 2]],
///     rotation_axes: v.iter().map(|&d| (d, Some(3))).collect(),
///     mirror_normals: vec![DVec3::new(1., -1., 0.)],
///     vertices: v,
///     group: "Td".into(),
///     ..Detection3dScene::default()
/// };
/// let svg = detection3d_svg(&scene, &RenderOptions::new(300, 300)).unwrap();
/// assert!(svg.starts_with("<svg") && svg.contains(">C3</text>"));
/// let bad = Detection3dScene { faces: vec![vec![0, 1, 9]], ..scene };
/// assert!(detection3d_svg(&bad, &RenderOptions::new(300, 300)).is_err());
/// ```
pub fn detection3d_svg(
    scene: &Detection3dScene,
    options: &RenderOptions,
) -> Result<String, RenderError> {
    Ok(svg::to_svg(&view3d::detection3d_canvas(scene, options)?))
}

/// A 3D detection result as PNG bytes. See [`detection3d_svg`] for the picture, the errors
/// and an example scene.
#[cfg(feature = "render")]
pub fn detection3d_png(
    scene: &Detection3dScene,
    options: &RenderOptions,
) -> Result<Vec<u8>, RenderError> {
    png::encode(&detection3d_pixmap(scene, options)?)
}

/// A shape as PNG bytes. See [`shape_svg`] for the errors.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{RenderOptions, Shape, ShapeScene, shape_png};
/// let tri = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::Y]);
/// let png = shape_png(&ShapeScene::new(tri), &RenderOptions::new(64, 48)).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// assert!(shape_png(&ShapeScene::default(), &RenderOptions::new(0, 48)).is_err());
/// ```
#[cfg(feature = "render")]
pub fn shape_png(scene: &ShapeScene, options: &RenderOptions) -> Result<Vec<u8>, RenderError> {
    png::encode(&shape_pixmap(scene, options)?)
}

/// A symmetrization as PNG bytes. See [`symmetrization_svg`] for the errors.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::render::{self, Layout, Legend, RenderOptions, SymmetrizationScene};
/// use symcore::Shape;
///
/// let input = Shape::polygon(vec![
///     DVec2::new(-1.0, 0.0), DVec2::new(1.1, 0.0), DVec2::new(0.9, 1.0), DVec2::new(-1.0, 1.0),
/// ]);
/// let output = Shape::polygon(vec![
///     DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(-1.0, 1.0),
/// ]);
/// let scene = SymmetrizationScene {
///     input,
///     output,
///     pairs: vec![[1, 3], [0, 0], [2, 2]],
///     axis_point: DVec2::ZERO,
///     axis_direction: DVec2::Y,
///     contracted_edges: vec![],
///     orbits: vec![],
///     extra_axes: vec![],
///     center: None,
///     draw_axis: true,
///     legend: Legend { angle_deg: 90.0, lambda: 0.1, pairs: 3, edges: 4, deformation: 0.02 },
/// };
/// let png = render::symmetrization_png(&scene, Layout::SideBySide, &RenderOptions::new(400, 200))
///     .unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// // An edge id the shape does not have is an error, not a panic.
/// let bad = SymmetrizationScene { pairs: vec![[0, 9]], ..scene };
/// assert!(render::symmetrization_png(&bad, Layout::Overlay, &RenderOptions::new(400, 200)).is_err());
/// ```
#[cfg(feature = "render")]
pub fn symmetrization_png(
    scene: &SymmetrizationScene,
    layout: Layout,
    options: &RenderOptions,
) -> Result<Vec<u8>, RenderError> {
    png::encode(&symmetrization_pixmap(scene, layout, options)?)
}

/// A detection result as PNG bytes. See [`detection_svg`] for the errors and an example
/// scene.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{DetectionScene, RenderOptions, detection_png};
/// let scene = DetectionScene { points: vec![DVec2::X, -DVec2::X], ..DetectionScene::default() };
/// let png = detection_png(&scene, &RenderOptions::new(100, 100)).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
#[cfg(feature = "render")]
pub fn detection_png(
    scene: &DetectionScene,
    options: &RenderOptions,
) -> Result<Vec<u8>, RenderError> {
    png::encode(&detection_pixmap(scene, options)?)
}
