//! The SVG backend: the display list as SVG 1.1 elements (pixel units, y already flipped).
//!
//! Needs no cargo feature, so it also works in the wasm build. Text uses a monospace font
//! stretched with `textLength` to the width the bitmap font has in the PNG.

use super::draw::{Canvas, Item, Px};
use super::font;
use super::style::Rgba;
use std::fmt::Write;

/// A coordinate with at most two decimals and no trailing zeros.
fn num(v: f32) -> String {
    let s = format!("{:.2}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// Fill or stroke colour attributes, with opacity only when not opaque.
fn paint(attr: &str, c: Rgba) -> String {
    if c.a == 255 {
        format!("{attr}=\"{}\"", c.hex())
    } else {
        format!(
            "{attr}=\"{}\" {attr}-opacity=\"{}\"",
            c.hex(),
            num(f32::from(c.a) / 255.0)
        )
    }
}

fn path_data(d: &mut String, points: &[Px], closed: bool) {
    for (i, p) in points.iter().enumerate() {
        let cmd = if i == 0 { 'M' } else { 'L' };
        let _ = write!(d, "{cmd}{} {} ", num(p[0]), num(p[1]));
    }
    if closed && !points.is_empty() {
        d.push_str("Z ");
    }
}

/// Serialises a canvas.
pub(crate) fn to_svg(canvas: &Canvas) -> String {
    let (w, h) = (canvas.width, canvas.height);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">"
    );
    if let Some(bg) = canvas.background {
        let _ = writeln!(
            s,
            "<rect width=\"{w}\" height=\"{h}\" {}/>",
            paint("fill", bg)
        );
    }
    for item in &canvas.items {
        match item {
            Item::Fill { rings, color } => {
                let mut d = String::new();
                for r in rings {
                    path_data(&mut d, r, true);
                }
                let _ = writeln!(
                    s,
                    "<path d=\"{}\" {} fill-rule=\"evenodd\" stroke=\"none\"/>",
                    d.trim_end(),
                    paint("fill", *color)
                );
            }
            Item::Stroke {
                paths,
                color,
                width,
                dash,
            } => {
                let mut d = String::new();
                for (p, closed) in paths {
                    path_data(&mut d, p, *closed);
                }
                let dash = dash
                    .map(|(on, off)| format!(" stroke-dasharray=\"{} {}\"", num(on), num(off)))
                    .unwrap_or_default();
                let _ = writeln!(
                    s,
                    "<path d=\"{}\" fill=\"none\" {} stroke-width=\"{}\" stroke-linecap=\"round\" stroke-linejoin=\"round\"{dash}/>",
                    d.trim_end(),
                    paint("stroke", *color),
                    num(*width)
                );
            }
            Item::Dots {
                centers,
                radius,
                fill,
                outline,
            } => {
                let fill = fill
                    .map(|c| paint("fill", c))
                    .unwrap_or_else(|| "fill=\"none\"".into());
                let stroke = outline
                    .map(|(c, w)| format!(" {} stroke-width=\"{}\"", paint("stroke", c), num(w)))
                    .unwrap_or_default();
                let _ = writeln!(s, "<g {fill}{stroke}>");
                for c in centers {
                    let _ = writeln!(
                        s,
                        "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>",
                        num(c[0]),
                        num(c[1]),
                        num(*radius)
                    );
                }
                s.push_str("</g>\n");
            }
            Item::Rect { x, y, w, h, color } => {
                let _ = writeln!(
                    s,
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>",
                    num(*x),
                    num(*y),
                    num(*w),
                    num(*h),
                    paint("fill", *color)
                );
            }
            Item::Text {
                x,
                y,
                text,
                scale,
                color,
            } => {
                let sc = *scale as f32;
                let width = font::text_width(text, *scale) as f32;
                let _ = writeln!(
                    s,
                    "<text x=\"{}\" y=\"{}\" font-family=\"monospace\" font-size=\"{}\" textLength=\"{}\" lengthAdjust=\"spacingAndGlyphs\" {}>{}</text>",
                    num(*x),
                    num(*y + font::GLYPH_HEIGHT as f32 * sc),
                    num(9.5 * sc),
                    num(width.max(1.0)),
                    paint("fill", *color),
                    escape(text)
                );
            }
        }
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::scene::{ShapeScene, SymmetrizationScene};
    use crate::render::{Layout, Legend, RenderOptions, draw, style};
    use crate::shape::{Ring, Shape};
    use glam::DVec2;

    fn square_with_hole() -> Shape {
        let sq = |c: f64, r: f64| {
            Ring::closed(vec![
                DVec2::new(c - r, c - r),
                DVec2::new(c + r, c - r),
                DVec2::new(c + r, c + r),
                DVec2::new(c - r, c + r),
            ])
        };
        Shape::new(vec![sq(0.0, 2.0), sq(0.0, 1.0)])
    }

    #[test]
    fn svg_shape_is_evenodd_and_flipped() {
        let o = RenderOptions {
            margin: 0,
            background: None,
            ..RenderOptions::new(100, 100)
        };
        let svg = to_svg(&draw::shape_canvas(&ShapeScene::new(square_with_hole()), &o).unwrap());
        assert!(svg.contains("fill-rule=\"evenodd\""));
        assert!(
            !svg.contains("<rect width"),
            "no background when transparent"
        );
        // World (-2,-2) (bottom-left) maps to pixel (0,100): y is flipped.
        assert!(
            svg.contains("M0 100 L100 100 L100 0 L0 0 Z M25 75"),
            "{svg}"
        );
        assert_eq!(svg.matches("<path").count(), 2, "one fill, one outline");
    }

    #[test]
    fn svg_symmetrization_uses_pair_colours_and_dashed_axis() {
        let s = square_with_hole();
        let scene = SymmetrizationScene {
            input: s.clone(),
            output: s,
            pairs: vec![[0, 2], [4, 6]],
            axis_point: DVec2::ZERO,
            axis_direction: DVec2::Y,
            contracted_edges: vec![1],
            orbits: vec![],
            extra_axes: vec![],
            center: None,
            draw_axis: true,
            legend: Legend {
                angle_deg: 90.0,
                lambda: 0.5,
                pairs: 2,
                edges: 8,
                deformation: 0.0,
            },
        };
        let svg = to_svg(
            &draw::symmetrization_canvas(&scene, Layout::Overlay, &RenderOptions::new(300, 200))
                .unwrap(),
        );
        for i in 0..2 {
            assert!(svg.contains(&style::pair_color(i).hex()), "pair {i} colour");
        }
        assert!(svg.contains("stroke-dasharray"));
        assert!(svg.contains(&style::AXIS.hex()));
        assert!(svg.contains(&style::CONTRACTED.hex()));
        assert!(svg.contains("λ = 0.5000"));
        assert!(svg.contains("pairs 2 / 8 edges"));
    }

    #[test]
    fn numbers_and_escaping() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(1.256), "1.26");
        assert_eq!(num(-0.001), "0");
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
