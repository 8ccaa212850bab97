//! The raster backend: the display list painted with tiny-skia (anti-aliased), encoded as PNG.

use super::draw::{self, Canvas, Item, Px};
use super::font;
use super::scene::{Detection3dScene, DetectionScene, Layout, ShapeScene, SymmetrizationScene};
use super::style::Rgba;
use super::{RenderError, RenderOptions};
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, StrokeDash, Transform,
};

fn paint(c: Rgba, anti_alias: bool) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(Color::from_rgba8(c.r, c.g, c.b, c.a));
    p.anti_alias = anti_alias;
    p
}

fn add_polyline(pb: &mut PathBuilder, points: &[Px], closed: bool) {
    let mut it = points.iter();
    if let Some(first) = it.next() {
        pb.move_to(first[0], first[1]);
        for p in it {
            pb.line_to(p[0], p[1]);
        }
        if closed {
            pb.close();
        }
    }
}

/// Paints a canvas into a new pixmap.
fn rasterize(canvas: &Canvas) -> Result<Pixmap, RenderError> {
    let mut pm = Pixmap::new(canvas.width, canvas.height).ok_or(RenderError::Allocation {
        width: canvas.width,
        height: canvas.height,
    })?;
    if let Some(bg) = canvas.background {
        pm.fill(Color::from_rgba8(bg.r, bg.g, bg.b, bg.a));
    }
    let id = Transform::identity();
    for item in &canvas.items {
        match item {
            Item::Fill { rings, color } => {
                let mut pb = PathBuilder::new();
                for r in rings {
                    add_polyline(&mut pb, r, true);
                }
                // `finish` is None for degenerate paths (nothing to paint).
                if let Some(path) = pb.finish() {
                    pm.fill_path(&path, &paint(*color, true), FillRule::EvenOdd, id, None);
                }
            }
            Item::Stroke {
                paths,
                color,
                width,
                dash,
            } => {
                let mut pb = PathBuilder::new();
                for (p, closed) in paths {
                    add_polyline(&mut pb, p, *closed);
                }
                let Some(path) = pb.finish() else { continue };
                let stroke = Stroke {
                    width: *width,
                    line_cap: LineCap::Round,
                    line_join: LineJoin::Round,
                    dash: dash.and_then(|(on, off)| StrokeDash::new(vec![on, off], 0.0)),
                    ..Stroke::default()
                };
                pm.stroke_path(&path, &paint(*color, true), &stroke, id, None);
            }
            Item::Dots {
                centers,
                radius,
                fill,
                outline,
            } => {
                let mut pb = PathBuilder::new();
                for c in centers {
                    pb.push_circle(c[0], c[1], *radius);
                }
                let Some(path) = pb.finish() else { continue };
                if let Some(f) = fill {
                    // Winding, so overlapping dots do not cancel each other out.
                    pm.fill_path(&path, &paint(*f, true), FillRule::Winding, id, None);
                }
                if let Some((c, w)) = outline {
                    let stroke = Stroke {
                        width: *w,
                        ..Stroke::default()
                    };
                    pm.stroke_path(&path, &paint(*c, true), &stroke, id, None);
                }
            }
            Item::Rect { x, y, w, h, color } => {
                if let Some(r) = tiny_skia::Rect::from_xywh(*x, *y, *w, *h) {
                    pm.fill_rect(r, &paint(*color, false), id, None);
                }
            }
            Item::Text {
                x,
                y,
                text,
                scale,
                color,
            } => {
                let p = paint(*color, false);
                let s = *scale as f32;
                let (x0, y0) = (x.round(), y.round());
                font::for_each_ink(text, *scale, |dx, dy| {
                    if let Some(r) =
                        tiny_skia::Rect::from_xywh(x0 + dx as f32, y0 + dy as f32, s, s)
                    {
                        pm.fill_rect(r, &p, id, None);
                    }
                });
            }
        }
    }
    Ok(pm)
}

/// PNG bytes of a pixmap: straight (demultiplied) 8-bit RGBA, with the png crate's
/// `Fastest` setting (fdeflate with the `Up` filter). tiny-skia's own `encode_png` uses
/// `Balanced` (zlib level 6, adaptive filters), which takes three times as long as the
/// rasterisation at 1024×1024; for line art with large flat areas `Fastest` files are
/// barely larger. Deterministic: same pixels, same bytes.
pub(crate) fn encode(pm: &Pixmap) -> Result<Vec<u8>, RenderError> {
    let encode_error = |e: png::EncodingError| RenderError::Encode {
        message: e.to_string(),
    };
    let mut rgba = Vec::with_capacity(pm.data().len());
    for p in pm.pixels() {
        let c = p.demultiply();
        rgba.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, pm.width(), pm.height());
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fastest);
    let mut writer = encoder.write_header().map_err(encode_error)?;
    writer.write_image_data(&rgba).map_err(encode_error)?;
    writer.finish().map_err(encode_error)?;
    Ok(bytes)
}

/// A shape painted into a tiny-skia pixmap (premultiplied RGBA), before PNG encoding.
///
/// # Errors
/// As [`super::shape_svg`], plus [`RenderError::Allocation`].
pub fn shape_pixmap(scene: &ShapeScene, options: &RenderOptions) -> Result<Pixmap, RenderError> {
    rasterize(&draw::shape_canvas(scene, options)?)
}

/// A symmetrization painted into a pixmap. See [`super::symmetrization_svg`] for the errors.
pub fn symmetrization_pixmap(
    scene: &SymmetrizationScene,
    layout: Layout,
    options: &RenderOptions,
) -> Result<Pixmap, RenderError> {
    rasterize(&draw::symmetrization_canvas(scene, layout, options)?)
}

/// A detection result painted into a pixmap. See [`super::detection_svg`] for the errors.
pub fn detection_pixmap(
    scene: &DetectionScene,
    options: &RenderOptions,
) -> Result<Pixmap, RenderError> {
    rasterize(&draw::detection_canvas(scene, options)?)
}

/// A 3D detection result as a pixmap (see [`super::detection3d_svg`]).
///
/// # Errors
/// As [`super::detection3d_svg`]; [`RenderError::Allocation`] if the raster cannot be
/// allocated.
pub fn detection3d_pixmap(
    scene: &Detection3dScene,
    options: &RenderOptions,
) -> Result<Pixmap, RenderError> {
    rasterize(&super::view3d::detection3d_canvas(scene, options)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::style;
    use crate::shape::{Ring, Shape};
    use glam::DVec2;

    fn rgba(pm: &Pixmap, x: u32, y: u32) -> [u8; 4] {
        let c = pm.pixel(x, y).map(|p| p.demultiply()).unwrap();
        [c.red(), c.green(), c.blue(), c.alpha()]
    }

    #[test]
    fn degenerate_ladder_never_panics() {
        let o = RenderOptions::new(64, 48);
        let shapes = [
            Shape::default(),
            Shape::new(vec![Ring::closed(vec![])]),
            Shape::new(vec![Ring::closed(vec![DVec2::new(3.0, 3.0)])]),
            Shape::new(vec![Ring::open(vec![DVec2::ZERO, DVec2::X])]),
            Shape::polygon(vec![DVec2::ONE; 4]),
            Shape::polygon(vec![
                DVec2::ZERO,
                DVec2::new(1e-300, 0.0),
                DVec2::new(0.0, 1e-300),
            ]),
            Shape::polygon(vec![
                DVec2::ZERO,
                DVec2::new(1e300, 0.0),
                DVec2::new(0.0, 1e300),
            ]),
        ];
        for (i, s) in shapes.into_iter().enumerate() {
            let scene = ShapeScene {
                shape: s,
                show_vertices: true,
                show_labels: true,
            };
            let pm = shape_pixmap(&scene, &o).unwrap_or_else(|e| panic!("shape {i}: {e}"));
            assert_eq!((pm.width(), pm.height()), (64, 48));
        }
        let nan = ShapeScene::new(Shape::polygon(vec![DVec2::ZERO, DVec2::NAN, DVec2::X]));
        assert_eq!(
            shape_pixmap(&nan, &o).unwrap_err(),
            RenderError::NonFinite {
                what: "shape",
                index: 1
            }
        );
    }

    #[test]
    fn zero_extent_point_is_centred() {
        let o = RenderOptions {
            background: None,
            ..RenderOptions::new(41, 41)
        };
        let scene = ShapeScene {
            shape: Shape::new(vec![Ring::closed(vec![DVec2::new(7.0, -2.0)])]),
            show_vertices: true,
            show_labels: false,
        };
        let pm = shape_pixmap(&scene, &o).unwrap();
        assert_eq!(rgba(&pm, 20, 20)[3], 255, "dot at the centre");
        assert_eq!(rgba(&pm, 2, 2)[3], 0, "corner is empty");
    }

    #[test]
    fn text_is_drawn_pixel_exact() {
        let canvas = Canvas {
            width: 12,
            height: 9,
            background: None,
            items: vec![Item::Text {
                x: 1.0,
                y: 1.0,
                text: "1".into(),
                scale: 1,
                color: style::BLACK,
            }],
        };
        let pm = rasterize(&canvas).unwrap();
        // Glyph '1', bottom row ".###." sits at y = 1 + 6, x = 1 + 1..=3.
        for x in 0..12 {
            let inked = rgba(&pm, x, 7)[3] == 255;
            assert_eq!(inked, (2..=4).contains(&x), "x = {x}");
        }
    }
}
