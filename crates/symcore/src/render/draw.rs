//! From scenes to a backend-neutral display list in pixel coordinates.
//!
//! Everything a picture shows — the fit to the canvas, the y flip, the panels, the colours,
//! the legend layout — is decided here, once; the PNG and SVG backends only translate
//! [`Item`]s to their own primitives. That is what keeps the two outputs in step.

use super::font;
use super::scene::{DetectionScene, Layout, ShapeScene, SymmetrizationScene};
use super::style::{self, Rgba, pair_color};
use super::{RenderError, RenderOptions};
use crate::geometry::BBox;
use crate::shape::Shape;
use glam::DVec2;

/// A point in pixel coordinates (x right, y down).
pub(crate) type Px = [f32; 2];

/// One drawing primitive, in pixel coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Item {
    /// Rings filled together under the even-odd rule (so inner rings are holes).
    Fill { rings: Vec<Vec<Px>>, color: Rgba },
    /// Polylines stroked with one pen; `closed` joins the last point to the first.
    Stroke {
        paths: Vec<(Vec<Px>, bool)>,
        color: Rgba,
        width: f32,
        /// Dash pattern `(on, off)` in pixels.
        dash: Option<(f32, f32)>,
    },
    /// Discs: filled and/or outlined circles of one radius.
    Dots {
        centers: Vec<Px>,
        radius: f32,
        fill: Option<Rgba>,
        outline: Option<(Rgba, f32)>,
    },
    /// An axis-aligned rectangle (not anti-aliased).
    Rect {
        x: f32,
        y: f32,
        w: f32,
        h: f32,
        color: Rgba,
    },
    /// Bitmap-font text with its top-left corner at `(x, y)`.
    Text {
        x: f32,
        y: f32,
        text: String,
        scale: u32,
        color: Rgba,
    },
}

/// A finished picture: size, background and items in painting order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Canvas {
    pub width: u32,
    pub height: u32,
    pub background: Option<Rgba>,
    pub items: Vec<Item>,
}

/// A pixel rectangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    /// The rectangle shrunk by `d` on every side, but by at most a quarter of the smaller
    /// side, so a large margin on a small picture still leaves room to draw.
    pub(super) fn inset(self, d: f64) -> Rect {
        let d = d.min(self.w.min(self.h) / 4.0).max(0.0);
        let (dx, dy) = (d, d);
        Rect {
            x: self.x + dx,
            y: self.y + dy,
            w: self.w - 2.0 * dx,
            h: self.h - 2.0 * dy,
        }
    }
}

/// World → pixel map: uniform scale (aspect ratio kept), y flipped, content centred.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Fit {
    scale: f64,
    world_center: DVec2,
    px_center: DVec2,
}

impl Fit {
    /// Fits `bbox` into `area`. An empty box or one of zero extent is centred at scale 1
    /// (any scale shows a single point the same way).
    pub(super) fn new(bbox: Option<BBox>, area: Rect) -> Fit {
        let px_center = DVec2::new(area.x + area.w / 2.0, area.y + area.h / 2.0);
        let Some(b) = bbox else {
            return Fit {
                scale: 1.0,
                world_center: DVec2::ZERO,
                px_center,
            };
        };
        let size = b.size();
        let along = |avail: f64, extent: f64| {
            let s = avail / extent;
            if extent > 0.0 && s.is_finite() && s > 0.0 {
                s
            } else {
                f64::INFINITY
            }
        };
        let s = along(area.w, size.x).min(along(area.h, size.y));
        Fit {
            scale: if s.is_finite() { s } else { 1.0 },
            world_center: b.center(),
            px_center,
        }
    }

    pub(super) fn map(&self, p: DVec2) -> DVec2 {
        let d = (p - self.world_center) * self.scale;
        DVec2::new(self.px_center.x + d.x, self.px_center.y - d.y)
    }

    pub(super) fn px(&self, p: DVec2) -> Px {
        let q = self.map(p);
        [q.x as f32, q.y as f32]
    }
}

/// Sizes derived from the options and the canvas.
#[derive(Clone, Copy, Debug)]
pub(super) struct Pens {
    pub line: f32,
    pub text_scale: u32,
}

impl Pens {
    fn of(o: &RenderOptions) -> Pens {
        let side = o.width.min(o.height) as f32;
        let line = if o.line_width > 0.0 {
            o.line_width
        } else {
            (side / 450.0).clamp(1.0, 6.0)
        };
        let text_scale = if o.text_scale > 0 {
            o.text_scale
        } else {
            ((o.width.min(o.height) + 300) / 600).max(1)
        };
        Pens { line, text_scale }
    }
}

/// Fails on the first non-finite coordinate of `shape`, naming the scene part and vertex.
fn check_shape(shape: &Shape, what: &'static str) -> Result<(), RenderError> {
    match shape.vertices().position(|p| !p.is_finite()) {
        Some(vertex) => Err(RenderError::NonFinite {
            what,
            index: vertex,
        }),
        None => Ok(()),
    }
}

fn check_points<'a>(
    points: impl IntoIterator<Item = &'a DVec2>,
    what: &'static str,
) -> Result<(), RenderError> {
    match points.into_iter().position(|p| !p.is_finite()) {
        Some(index) => Err(RenderError::NonFinite { what, index }),
        None => Ok(()),
    }
}

fn check_direction(d: DVec2, index: usize) -> Result<(), RenderError> {
    if d.is_finite() && d.length_squared() > 0.0 {
        Ok(())
    } else {
        Err(RenderError::BadAxis { index })
    }
}

fn check_edge(edge: usize, edge_count: usize) -> Result<(), RenderError> {
    if edge < edge_count {
        Ok(())
    } else {
        Err(RenderError::EdgeOutOfRange { edge, edge_count })
    }
}

/// Numbers for legends: about four significant digits, exponent form when tiny or huge.
pub(crate) fn fmt_num(x: f64) -> String {
    if !x.is_finite() {
        return "n/a".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).clamp(0, 6) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.3e}")
    }
}

/// Canvas under construction, with the shared layout steps.
pub(super) struct Builder {
    pub canvas: Canvas,
    pub pens: Pens,
    pub margin: f64,
}

impl Builder {
    pub(super) fn new(o: &RenderOptions) -> Result<Builder, RenderError> {
        o.validate()?;
        Ok(Builder {
            canvas: Canvas {
                width: o.width,
                height: o.height,
                background: o.background,
                items: Vec::new(),
            },
            pens: Pens::of(o),
            margin: f64::from(o.margin),
        })
    }

    pub(super) fn push(&mut self, item: Item) {
        self.canvas.items.push(item);
    }

    /// Lays out `entries` in a legend band at the bottom (wrapping greedily) and returns the
    /// rectangle left above it for the panels.
    pub(super) fn legend(&mut self, entries: &[String], show: bool) -> Rect {
        let full = Rect {
            x: 0.0,
            y: 0.0,
            w: f64::from(self.canvas.width),
            h: f64::from(self.canvas.height),
        };
        if !show || entries.is_empty() {
            return full;
        }
        let ts = self.pens.text_scale;
        let pad = 4 * ts;
        let max_w = self.canvas.width.saturating_sub(2 * pad);
        let mut lines: Vec<String> = Vec::new();
        for e in entries {
            match lines.last_mut() {
                Some(l) if font::text_width(&format!("{l}   {e}"), ts) <= max_w => {
                    l.push_str("   ");
                    l.push_str(e);
                }
                _ => lines.push(e.clone()),
            }
        }
        let line_h = font::LINE_HEIGHT * ts;
        let band = (lines.len() as u32 * line_h + 2 * pad - 2 * ts).min(self.canvas.height / 2);
        let top = f64::from(self.canvas.height - band);
        self.push(Item::Rect {
            x: 0.0,
            y: top as f32,
            w: self.canvas.width as f32,
            h: band as f32,
            color: style::LEGEND_BG,
        });
        self.push(Item::Rect {
            x: 0.0,
            y: top as f32,
            w: self.canvas.width as f32,
            h: ts as f32,
            color: style::RULE,
        });
        for (i, l) in lines.into_iter().enumerate() {
            self.push(Item::Text {
                x: pad as f32,
                y: (top + f64::from(pad + i as u32 * line_h)) as f32,
                text: l,
                scale: ts,
                color: style::TEXT,
            });
        }
        Rect { h: top, ..full }
    }

    fn title(&mut self, panel: Rect, text: &str) {
        let ts = self.pens.text_scale;
        self.push(Item::Text {
            x: (panel.x + f64::from(3 * ts)) as f32,
            y: (panel.y + f64::from(3 * ts)) as f32,
            text: text.into(),
            scale: ts,
            color: style::TEXT,
        });
    }

    fn fill_shape(&mut self, shape: &Shape, fit: &Fit, color: Rgba) {
        let rings: Vec<Vec<Px>> = shape
            .rings
            .iter()
            .filter(|r| r.closed && r.len() >= 3)
            .map(|r| r.points.iter().map(|&p| fit.px(p)).collect())
            .collect();
        if !rings.is_empty() {
            self.push(Item::Fill { rings, color });
        }
    }

    fn outline_shape(&mut self, shape: &Shape, fit: &Fit, color: Rgba, width: f32) {
        let paths: Vec<(Vec<Px>, bool)> = shape
            .rings
            .iter()
            .filter(|r| r.len() >= 2)
            .map(|r| (r.points.iter().map(|&p| fit.px(p)).collect(), r.closed))
            .collect();
        if !paths.is_empty() {
            self.push(Item::Stroke {
                paths,
                color,
                width,
                dash: None,
            });
        }
    }

    /// Strokes every edge in the colour of its pair, unpaired ones in black.
    /// The axis (unless the scene has none), a group's further mirror axes and its centre.
    fn group_marks(&mut self, scene: &SymmetrizationScene, fit: &Fit, area: Rect, width: f32) {
        if scene.draw_axis {
            self.axis(
                fit,
                area,
                scene.axis_point,
                scene.axis_direction,
                style::AXIS,
            );
        }
        for &(p, d) in &scene.extra_axes {
            self.axis(fit, area, p, d, style::AXIS);
        }
        if let Some(c) = scene.center {
            self.push(Item::Dots {
                centers: vec![fit.px(c)],
                radius: 2.0 * width + 1.5,
                fill: Some(style::CENTER),
                outline: None,
            });
        }
    }

    fn pair_edges(&mut self, shape: &Shape, fit: &Fit, pair_of: &[Option<usize>], width: f32) {
        let mut unpaired = Vec::new();
        let mut by_pair: Vec<Vec<(Vec<Px>, bool)>> = Vec::new();
        for e in shape.edges() {
            let seg = (vec![fit.px(e.a), fit.px(e.b)], false);
            match pair_of.get(e.id).copied().flatten() {
                Some(p) => {
                    if by_pair.len() <= p {
                        by_pair.resize(p + 1, Vec::new());
                    }
                    by_pair[p].push(seg);
                }
                None => unpaired.push(seg),
            }
        }
        if !unpaired.is_empty() {
            self.push(Item::Stroke {
                paths: unpaired,
                color: style::BLACK,
                width,
                dash: None,
            });
        }
        for (p, paths) in by_pair.into_iter().enumerate() {
            if !paths.is_empty() {
                self.push(Item::Stroke {
                    paths,
                    color: pair_color(p),
                    width: width * 1.5,
                    dash: None,
                });
            }
        }
    }

    /// A dashed line through `point` along `dir`, clipped to `area`.
    fn axis(&mut self, fit: &Fit, area: Rect, point: DVec2, dir: DVec2, color: Rgba) {
        let p = fit.map(point);
        let d = DVec2::new(dir.x, -dir.y);
        if let Some((a, b)) = clip_line(p, d, area) {
            let w = self.pens.line;
            self.push(Item::Stroke {
                paths: vec![(
                    vec![[a.x as f32, a.y as f32], [b.x as f32, b.y as f32]],
                    false,
                )],
                color,
                width: w,
                dash: Some((6.0 * w, 4.0 * w)),
            });
        }
    }

    fn vertex_dots(&mut self, shape: &Shape, fit: &Fit) {
        let centers: Vec<Px> = shape.vertices().map(|p| fit.px(p)).collect();
        if !centers.is_empty() {
            self.push(Item::Dots {
                centers,
                radius: self.pens.line * 1.3 + 1.0,
                fill: Some(style::VERTEX),
                outline: None,
            });
        }
    }

    /// Global edge ids beside the edge midpoints, pushed off the edge along its normal.
    fn edge_labels(&mut self, shape: &Shape, fit: &Fit) {
        let ts = self.pens.text_scale;
        let h = f64::from(font::GLYPH_HEIGHT * ts);
        for e in shape.edges() {
            let a = fit.map(e.a);
            let b = fit.map(e.b);
            let n = (b - a).perp().normalize_or_zero();
            let m = 0.5 * (a + b) - n * (h * 0.5 + f64::from(self.pens.line) + 2.0);
            let text = e.id.to_string();
            let w = f64::from(font::text_width(&text, ts));
            self.push(Item::Text {
                x: (m.x - w / 2.0).round() as f32,
                y: (m.y - h / 2.0).round() as f32,
                text,
                scale: ts,
                color: style::TEXT,
            });
        }
    }

    fn contracted_marks(&mut self, shape: &Shape, fit: &Fit, edges: &[usize]) {
        let mids: Vec<DVec2> = shape.edges().map(|e| 0.5 * (e.a + e.b)).collect();
        let centers: Vec<Px> = edges
            .iter()
            .filter_map(|&e| mids.get(e))
            .map(|&m| fit.px(m))
            .collect();
        if !centers.is_empty() {
            let w = self.pens.line;
            self.push(Item::Dots {
                centers,
                radius: 3.0 * w + 2.0,
                fill: None,
                outline: Some((style::CONTRACTED, w.max(1.5))),
            });
        }
    }
}

/// Liang–Barsky: the part of the infinite line `p + t d` inside `r`, if any.
fn clip_line(p: DVec2, d: DVec2, r: Rect) -> Option<(DVec2, DVec2)> {
    let mut t0 = f64::NEG_INFINITY;
    let mut t1 = f64::INFINITY;
    for (dd, lo, hi, pp) in [(d.x, r.x, r.x + r.w, p.x), (d.y, r.y, r.y + r.h, p.y)] {
        if dd == 0.0 {
            if pp < lo || pp > hi {
                return None;
            }
        } else {
            let a = (lo - pp) / dd;
            let b = (hi - pp) / dd;
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
        }
    }
    (t0.is_finite() && t1.is_finite() && t0 < t1).then(|| (p + d * t0, p + d * t1))
}

/// The display list of a [`ShapeScene`].
pub(crate) fn shape_canvas(scene: &ShapeScene, o: &RenderOptions) -> Result<Canvas, RenderError> {
    check_shape(&scene.shape, "shape")?;
    let mut b = Builder::new(o)?;
    let full = b.legend(&[], false);
    let area = full.inset(b.margin);
    let fit = Fit::new(scene.shape.bbox(), area);
    b.fill_shape(&scene.shape, &fit, style::FILL);
    let w = b.pens.line;
    b.outline_shape(&scene.shape, &fit, style::BLACK, w);
    if scene.show_vertices {
        b.vertex_dots(&scene.shape, &fit);
    }
    if scene.show_labels {
        b.edge_labels(&scene.shape, &fit);
    }
    Ok(b.canvas)
}

/// The display list of a [`SymmetrizationScene`].
pub(crate) fn symmetrization_canvas(
    scene: &SymmetrizationScene,
    layout: Layout,
    o: &RenderOptions,
) -> Result<Canvas, RenderError> {
    check_shape(&scene.input, "input")?;
    check_shape(&scene.output, "output")?;
    let shape_of = |s: &Shape| {
        s.rings
            .iter()
            .map(|r| (r.len(), r.closed))
            .collect::<Vec<_>>()
    };
    if shape_of(&scene.input) != shape_of(&scene.output) {
        return Err(RenderError::ShapeMismatch {
            input_edges: scene.input.edge_count(),
            output_edges: scene.output.edge_count(),
        });
    }
    if !scene.axis_point.is_finite() {
        return Err(RenderError::NonFinite {
            what: "axis point",
            index: 0,
        });
    }
    check_direction(scene.axis_direction, 0)?;
    let edge_count = scene.output.edge_count();
    let mut pair_of = vec![None; edge_count];
    for (i, pair) in scene.pairs.iter().enumerate() {
        for &e in pair {
            check_edge(e, edge_count)?;
            pair_of[e] = Some(i);
        }
    }
    if !scene.orbits.is_empty() {
        pair_of = vec![None; edge_count];
        for (i, orbit) in scene.orbits.iter().enumerate() {
            for &e in orbit {
                check_edge(e, edge_count)?;
                pair_of[e] = Some(i);
            }
        }
    }
    for (i, &(p, d)) in scene.extra_axes.iter().enumerate() {
        if !p.is_finite() {
            return Err(RenderError::NonFinite {
                what: "axis point",
                index: i + 1,
            });
        }
        check_direction(d, i + 1)?;
    }
    if let Some(c) = scene.center
        && !c.is_finite()
    {
        return Err(RenderError::NonFinite {
            what: "center",
            index: 0,
        });
    }
    for &e in &scene.contracted_edges {
        check_edge(e, edge_count)?;
    }

    let mut b = Builder::new(o)?;
    let l = &scene.legend;
    let entries = [
        format!("axis {}°", fmt_num(l.angle_deg)),
        format!("λ = {}", fmt_num(l.lambda)),
        format!("pairs {} / {} edges", l.pairs, l.edges),
        format!("deformation {}", fmt_num(l.deformation)),
        format!("contracted {}", scene.contracted_edges.len()),
    ];
    let full = b.legend(&entries, o.legend);
    // One scale for both panels, so before and after compare at a glance.
    let bbox = BBox::of(scene.input.vertices().chain(scene.output.vertices()));
    let w = b.pens.line;
    let panels: Vec<(Rect, bool)> = match layout {
        Layout::Overlay => vec![(full, true)],
        Layout::SideBySide => {
            let half = full.w / 2.0;
            b.push(Item::Rect {
                x: (half - f64::from(b.pens.text_scale) / 2.0) as f32,
                y: full.y as f32,
                w: b.pens.text_scale as f32,
                h: full.h as f32,
                color: style::RULE,
            });
            vec![
                (Rect { w: half, ..full }, false),
                (
                    Rect {
                        x: half,
                        w: full.w - half,
                        ..full
                    },
                    true,
                ),
            ]
        }
    };
    let fits: Vec<Fit> = panels
        .iter()
        .map(|(p, _)| p.inset(b.margin))
        .map(|a| Fit::new(bbox, a))
        .collect();
    // Same scale in both panels (the smaller one).
    let scale = fits.iter().map(|f| f.scale).fold(f64::INFINITY, f64::min);
    for ((panel, after), fit) in panels.into_iter().zip(fits) {
        let fit = Fit { scale, ..fit };
        let axis_area = panel.inset(b.margin / 2.0);
        if after {
            b.fill_shape(&scene.output, &fit, style::FILL_TRANSLUCENT);
            b.outline_shape(&scene.input, &fit, style::GHOST, (w * 0.6).max(1.0));
            b.pair_edges(&scene.output, &fit, &pair_of, w);
            b.group_marks(scene, &fit, axis_area, w);
            b.contracted_marks(&scene.output, &fit, &scene.contracted_edges);
            if layout == Layout::SideBySide {
                b.title(panel, "after");
            }
        } else {
            b.fill_shape(&scene.input, &fit, style::FILL);
            b.pair_edges(&scene.input, &fit, &pair_of, w);
            b.group_marks(scene, &fit, axis_area, w);
            b.contracted_marks(&scene.input, &fit, &scene.contracted_edges);
            b.title(panel, "before");
        }
    }
    Ok(b.canvas)
}

/// The display list of a [`DetectionScene`].
pub(crate) fn detection_canvas(
    scene: &DetectionScene,
    o: &RenderOptions,
) -> Result<Canvas, RenderError> {
    if let Some(s) = &scene.shape {
        check_shape(s, "shape")?;
    }
    check_points(&scene.points, "points")?;
    check_points(scene.grouped_points.iter().flatten(), "grouped points")?;
    check_points(&scene.rectified_points, "rectified points")?;
    check_points(scene.center.iter(), "center")?;
    for (i, (p, d)) in scene.reflection_axes.iter().enumerate() {
        check_points([p], "axis point")?;
        check_direction(*d, i)?;
    }

    let mut b = Builder::new(o)?;
    let n_axes = scene.reflection_axes.len();
    let order = scene.rotation_order.max(1);
    let group = if n_axes > 0 {
        format!("D{order}")
    } else {
        format!("C{order}")
    };
    let mut entries = vec![
        format!("group {group}"),
        format!("rotation order {order}"),
        format!("reflection axes {n_axes}"),
    ];
    if let Some(c) = scene.center {
        entries.push(format!("centre ({}, {})", fmt_num(c.x), fmt_num(c.y)));
    }
    if !scene.caption.is_empty() {
        entries.push(scene.caption.clone());
    }
    let full = b.legend(&entries, o.legend);
    let area = full.inset(b.margin);
    let shape_pts = scene.shape.iter().flat_map(|s| s.vertices());
    let all = shape_pts
        .chain(scene.points.iter().copied())
        .chain(scene.grouped_points.iter().flatten().copied())
        .chain(scene.rectified_points.iter().copied())
        .chain(scene.center);
    let fit = Fit::new(BBox::of(all), area);
    let w = b.pens.line;
    if let Some(s) = &scene.shape {
        b.fill_shape(s, &fit, style::FILL);
        b.outline_shape(s, &fit, style::BLACK, w);
    }
    let dot = w * 1.5 + 1.5;
    if !scene.points.is_empty() {
        b.push(Item::Dots {
            centers: scene.points.iter().map(|&p| fit.px(p)).collect(),
            radius: dot,
            fill: Some(style::POINT),
            outline: None,
        });
    }
    for (g, pts) in scene.grouped_points.iter().enumerate() {
        if !pts.is_empty() {
            b.push(Item::Dots {
                centers: pts.iter().map(|&p| fit.px(p)).collect(),
                radius: dot * 1.4,
                fill: Some(pair_color(g)),
                outline: None,
            });
        }
    }
    if !scene.rectified_points.is_empty() {
        b.push(Item::Dots {
            centers: scene.rectified_points.iter().map(|&p| fit.px(p)).collect(),
            radius: dot * 2.0,
            fill: None,
            outline: Some((style::RECTIFIED, (w * 0.7).max(1.0))),
        });
    }
    let axis_area = full.inset(b.margin / 2.0);
    for &(p, d) in &scene.reflection_axes {
        b.axis(&fit, axis_area, p, d, style::AXIS);
    }
    if let Some(c) = scene.center {
        let cp = fit.map(c);
        let r = 4.0 * f64::from(w) + 3.0;
        b.push(Item::Dots {
            centers: vec![fit.px(c)],
            radius: r as f32 * 0.5,
            fill: Some(style::CENTER),
            outline: None,
        });
        // Rotation order marker: `order` ticks on a circle around the centre, and `C<n>`.
        if order >= 2 {
            let ring_r = 3.0 * r;
            let ticks: Vec<Px> = (0..order.min(360))
                .map(|k| {
                    let t = std::f64::consts::TAU * k as f64 / order as f64;
                    let q = cp + ring_r * DVec2::new(t.cos(), -t.sin());
                    [q.x as f32, q.y as f32]
                })
                .collect();
            b.push(Item::Dots {
                centers: ticks,
                radius: (r * 0.35) as f32,
                fill: Some(style::CENTER),
                outline: None,
            });
            let ts = b.pens.text_scale;
            b.push(Item::Text {
                x: (cp.x + ring_r + r) as f32,
                y: (cp.y - ring_r - r) as f32,
                text: group,
                scale: ts,
                color: style::CENTER,
            });
        }
    }
    Ok(b.canvas)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_keeps_aspect_and_flips_y() {
        let area = Rect {
            x: 10.0,
            y: 10.0,
            w: 200.0,
            h: 100.0,
        };
        let bbox = BBox::of([DVec2::ZERO, DVec2::new(1.0, 1.0)]);
        let f = Fit::new(bbox, area);
        assert_eq!(f.scale, 100.0);
        assert_eq!(f.map(DVec2::ZERO), DVec2::new(60.0, 110.0));
        assert_eq!(f.map(DVec2::ONE), DVec2::new(160.0, 10.0));
    }

    #[test]
    fn zero_extent_and_empty_are_centred() {
        let area = Rect {
            x: 0.0,
            y: 0.0,
            w: 100.0,
            h: 50.0,
        };
        let point = Fit::new(BBox::of([DVec2::new(5.0, 5.0)]), area);
        assert_eq!(point.map(DVec2::new(5.0, 5.0)), DVec2::new(50.0, 25.0));
        let empty = Fit::new(None, area);
        assert_eq!(empty.map(DVec2::ZERO), DVec2::new(50.0, 25.0));
        // A horizontal segment: the scale comes from its width alone.
        let seg = Fit::new(BBox::of([DVec2::ZERO, DVec2::new(10.0, 0.0)]), area);
        assert_eq!(seg.scale, 10.0);
    }

    #[test]
    fn clip_line_cases() {
        let r = Rect {
            x: 0.0,
            y: 0.0,
            w: 10.0,
            h: 10.0,
        };
        let (a, b) = clip_line(DVec2::new(5.0, 5.0), DVec2::X, r).unwrap();
        assert_eq!((a, b), (DVec2::new(0.0, 5.0), DVec2::new(10.0, 5.0)));
        let (a, b) = clip_line(DVec2::ZERO, DVec2::ONE, r).unwrap();
        assert_eq!((a, b), (DVec2::ZERO, DVec2::new(10.0, 10.0)));
        assert!(clip_line(DVec2::new(5.0, 20.0), DVec2::X, r).is_none());
        assert!(clip_line(DVec2::new(50.0, 0.0), DVec2::new(1.0, 1.0), r).is_none());
    }

    #[test]
    fn numbers_for_legends() {
        assert_eq!(fmt_num(0.0), "0");
        assert_eq!(fmt_num(30.0), "30.00");
        assert_eq!(fmt_num(0.1), "0.1000");
        assert_eq!(fmt_num(-123.456), "-123.5");
        assert_eq!(fmt_num(1.5e-7), "1.500e-7");
        assert_eq!(fmt_num(f64::NAN), "n/a");
    }
}
