//! SVG: reads `<polygon>`, `<polyline>` and `<path>` (and `<circle>` centres as points),
//! writes `<path>`/`<polyline>` (and `<circle>`s for point sets).
//!
//! # Reading
//! - A small tag scanner of our own (no XML dependency) walks the document; comments,
//!   processing instructions, `DOCTYPE` and CDATA are skipped, and the contents of `defs`,
//!   `clipPath`, `mask`, `symbol`, `marker`, `pattern` and other non-rendered containers are
//!   ignored. Attribute values are used verbatim (no entity decoding).
//! - `transform` attributes (parsed by svgtypes) are composed down nested groups, at most
//!   [`MAX_NESTING`] elements deep, and applied to every point. `viewBox`, `width` and
//!   `height` are ignored: coordinates are user units of the root.
//! - Path data (svgtypes) may use every command, absolute and relative: `M L H V Z` are
//!   exact; `C S Q T` and arcs `A` (converted to cubics by svgtypes) are flattened so that
//!   the polyline stays within [`FLATTEN_TOLERANCE`] × (diagonal of the path's
//!   control-point bounding box) of the curve, before transforms. Each subpath is a ring:
//!   closed if it ends with `Z`, open otherwise; subpaths of one point draw nothing and are
//!   skipped.
//! - SVG's y axis points down; we flip it (`y ↦ −y`) after the transforms so that a shape
//!   that looks upright in a browser is upright in our reports (counter-clockwise means the
//!   same as on screen).
//!
//! # Writing
//! `y ↦ −y` again, so write → read is exact (negation is exact). Consecutive closed rings
//! share one `<path fill-rule="evenodd">` (holes render as holes), open rings become
//! `<polyline>`s, and the `viewBox` frames the shape.

use super::{MAX_NESTING, error_at, line_col, num, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{PointCloud, Ring, Shape};
use glam::{DAffine2, DMat2, DVec2};

const NAME: &str = "svg";

/// Curve flattening tolerance, relative to the diagonal of the path's control-point
/// bounding box: 0.1 % keeps arcs and curves visually exact while adding few vertices
/// (a quarter circle becomes ~10 segments).
pub const FLATTEN_TOLERANCE: f64 = 1e-3;

/// Upper bound on the segments one curve is cut into (guards degenerate huge curves).
const MAX_CURVE_SEGMENTS: usize = 1024;

/// Containers whose children are not rendered directly.
const SKIPPED: [&str; 14] = [
    "defs",
    "clipPath",
    "mask",
    "symbol",
    "marker",
    "pattern",
    "metadata",
    "title",
    "desc",
    "style",
    "script",
    "linearGradient",
    "radialGradient",
    "filter",
];

fn err(text: &str, offset: usize, kind: FormatErrorKind, msg: impl Into<String>) -> FormatError {
    let (line, col) = line_col(text, offset);
    error_at(NAME, line, col, kind, msg)
}

// ---------------------------------------------------------------- tag scanner

struct Attr<'a> {
    name: &'a str,
    value: &'a str,
    /// Byte offset of the value in the document.
    offset: usize,
}

struct Tag<'a> {
    name: &'a str,
    attrs: Vec<Attr<'a>>,
    self_closing: bool,
    start: usize,
}

enum Event<'a> {
    Start(Tag<'a>),
    End { name: &'a str, start: usize },
}

impl<'a> Tag<'a> {
    fn attr(&self, name: &str) -> Option<&Attr<'a>> {
        self.attrs.iter().find(|a| local(a.name) == name)
    }
}

/// The name without a namespace prefix.
fn local(name: &str) -> &str {
    name.rsplit(':').next().unwrap_or(name)
}

fn is_name_end(b: u8) -> bool {
    b.is_ascii_whitespace() || b == b'/' || b == b'>' || b == b'='
}

/// Returns the next tag event at or after `*pos`, skipping text, comments, PIs, DOCTYPE
/// and CDATA.
fn next_event<'a>(text: &'a str, pos: &mut usize) -> Result<Option<Event<'a>>, FormatError> {
    let b = text.as_bytes();
    loop {
        let Some(rel) = text.get(*pos..).and_then(|t| t.find('<')) else {
            return Ok(None);
        };
        let start = *pos + rel;
        let rest = text.get(start..).unwrap_or("");
        let skip_to = |close: &str, what: &str| -> Result<usize, FormatError> {
            rest.find(close)
                .map(|i| start + i + close.len())
                .ok_or_else(|| {
                    err(
                        text,
                        start,
                        FormatErrorKind::Syntax,
                        format!("unterminated {what}"),
                    )
                })
        };
        if rest.starts_with("<!--") {
            *pos = skip_to("-->", "comment")?;
            continue;
        }
        if rest.starts_with("<![CDATA[") {
            *pos = skip_to("]]>", "CDATA section")?;
            continue;
        }
        if rest.starts_with("<?") {
            *pos = skip_to("?>", "processing instruction")?;
            continue;
        }
        if rest.starts_with("<!") {
            // DOCTYPE, possibly with an internal subset in brackets.
            let mut depth = 0usize;
            let mut i = start + 2;
            loop {
                match b.get(i) {
                    None => {
                        return Err(err(
                            text,
                            start,
                            FormatErrorKind::Syntax,
                            "unterminated `<!`",
                        ));
                    }
                    Some(b'[') => depth += 1,
                    Some(b']') => depth = depth.saturating_sub(1),
                    Some(b'>') if depth == 0 => break,
                    _ => {}
                }
                i += 1;
            }
            *pos = i + 1;
            continue;
        }
        if rest.starts_with("</") {
            let end = skip_to(">", "end tag")?;
            let name = text.get(start + 2..end - 1).unwrap_or("").trim();
            *pos = end;
            return Ok(Some(Event::End { name, start }));
        }
        // Start tag.
        let mut i = start + 1;
        while i < b.len() && !is_name_end(b[i]) {
            i += 1;
        }
        let name = text.get(start + 1..i).unwrap_or("");
        if name.is_empty() {
            return Err(err(
                text,
                start,
                FormatErrorKind::Syntax,
                "`<` without a tag name",
            ));
        }
        let mut attrs = Vec::new();
        loop {
            while i < b.len() && b[i].is_ascii_whitespace() {
                i += 1;
            }
            match b.get(i) {
                None => {
                    return Err(err(
                        text,
                        start,
                        FormatErrorKind::Syntax,
                        format!("unterminated tag <{name}>"),
                    ));
                }
                Some(b'>') => {
                    *pos = i + 1;
                    return Ok(Some(Event::Start(Tag {
                        name,
                        attrs,
                        self_closing: false,
                        start,
                    })));
                }
                Some(b'/') if b.get(i + 1) == Some(&b'>') => {
                    *pos = i + 2;
                    return Ok(Some(Event::Start(Tag {
                        name,
                        attrs,
                        self_closing: true,
                        start,
                    })));
                }
                Some(_) => {}
            }
            let name_start = i;
            while i < b.len() && !is_name_end(b[i]) {
                i += 1;
            }
            let attr_name = text.get(name_start..i).unwrap_or("");
            while i < b.len() && b[i].is_ascii_whitespace() {
                i += 1;
            }
            if attr_name.is_empty() || b.get(i) != Some(&b'=') {
                return Err(err(
                    text,
                    name_start,
                    FormatErrorKind::Syntax,
                    format!("attribute `{attr_name}` of <{name}> has no `=\"value\"`"),
                ));
            }
            i += 1;
            while i < b.len() && b[i].is_ascii_whitespace() {
                i += 1;
            }
            let quote = match b.get(i) {
                Some(&q @ (b'"' | b'\'')) => q,
                _ => {
                    return Err(err(
                        text,
                        i,
                        FormatErrorKind::Syntax,
                        format!("value of `{attr_name}` must be quoted"),
                    ));
                }
            };
            let vstart = i + 1;
            let Some(vlen) = b
                .get(vstart..)
                .and_then(|r| r.iter().position(|&c| c == quote))
            else {
                return Err(err(
                    text,
                    i,
                    FormatErrorKind::Syntax,
                    format!("unterminated value of `{attr_name}`"),
                ));
            };
            attrs.push(Attr {
                name: attr_name,
                value: text.get(vstart..vstart + vlen).unwrap_or(""),
                offset: vstart,
            });
            i = vstart + vlen + 1;
        }
    }
}

// ---------------------------------------------------------------- geometry

#[derive(Default)]
struct Collected {
    rings: Vec<Ring>,
    circles: Vec<DVec2>,
}

/// Maps user coordinates to ours: the element's transform, then the y flip.
fn place(t: &DAffine2, p: DVec2) -> DVec2 {
    // Skip the identity so that -0.0 and exact values survive untouched.
    let q = if *t == DAffine2::IDENTITY {
        p
    } else {
        t.transform_point2(p)
    };
    DVec2::new(q.x, -q.y)
}

fn parse_transform(text: &str, a: &Attr) -> Result<DAffine2, FormatError> {
    let t: svgtypes::Transform = a.value.parse().map_err(|e: svgtypes::Error| {
        err(
            text,
            a.offset,
            FormatErrorKind::Syntax,
            format!("bad transform `{}`: {e}", a.value),
        )
    })?;
    let m = DAffine2::from_mat2_translation(
        DMat2::from_cols_array(&[t.a, t.b, t.c, t.d]),
        DVec2::new(t.e, t.f),
    );
    if !m.is_finite() {
        return Err(err(
            text,
            a.offset,
            FormatErrorKind::NonFinite,
            "transform is not finite",
        ));
    }
    Ok(m)
}

/// Byte offset in the document of svgtypes' 1-based character position inside `a`.
fn svgtypes_offset(a: &Attr, e: &svgtypes::Error) -> usize {
    let pos = match e {
        svgtypes::Error::UnexpectedData(p)
        | svgtypes::Error::InvalidChar(_, p)
        | svgtypes::Error::InvalidString(_, p)
        | svgtypes::Error::InvalidNumber(p) => *p,
        _ => return a.offset,
    };
    let within = a
        .value
        .char_indices()
        .nth(pos.saturating_sub(1))
        .map_or(a.value.len(), |(i, _)| i);
    a.offset + within
}

fn finite_or_err(text: &str, at: usize, v: f64) -> Result<f64, FormatError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(err(
            text,
            at,
            FormatErrorKind::NonFinite,
            format!("coordinate {v} is not finite"),
        ))
    }
}

/// `points="x,y x,y …"` of polygon/polyline.
fn points_attr(text: &str, a: &Attr) -> Result<Vec<DVec2>, FormatError> {
    let mut nums = Vec::new();
    for n in svgtypes::NumberListParser::from(a.value) {
        let v = n.map_err(|e| {
            err(
                text,
                svgtypes_offset(a, &e),
                FormatErrorKind::BadNumber,
                format!("bad number in `points`: {e}"),
            )
        })?;
        nums.push(finite_or_err(text, a.offset, v)?);
    }
    if nums.len() % 2 != 0 {
        return Err(err(
            text,
            a.offset,
            FormatErrorKind::Syntax,
            format!("`points` has an odd number of coordinates ({})", nums.len()),
        ));
    }
    Ok(nums
        .chunks_exact(2)
        .map(|c| DVec2::new(c[0], c[1]))
        .collect())
}

/// Number of chords for a curve with second-difference vectors `d` so that the chordal
/// deviation stays below `tol`: uniform steps of a curve with |B''| ≤ M deviate at most
/// M/(8n²), and M ≤ `factor`·max|d|.
fn chords(d: &[DVec2], factor: f64, tol: f64) -> usize {
    let m = factor * d.iter().map(|v| v.length()).fold(0.0, f64::max);
    if m.is_nan() || m <= 0.0 || tol.is_nan() || tol <= 0.0 {
        return 1;
    }
    let n = (m / (8.0 * tol)).sqrt().ceil();
    if n.is_finite() {
        (n as usize).clamp(1, MAX_CURVE_SEGMENTS)
    } else {
        MAX_CURVE_SEGMENTS
    }
}

/// Subpaths of path data as `(points, closed)`, curves flattened (before transforms).
fn path_data(text: &str, a: &Attr) -> Result<Vec<(Vec<DVec2>, bool)>, FormatError> {
    use svgtypes::SimplePathSegment as S;
    let mut segs = Vec::new();
    for s in svgtypes::SimplifyingPathParser::from(a.value) {
        let s = s.map_err(|e| {
            let kind = if matches!(e, svgtypes::Error::InvalidNumber(_)) {
                FormatErrorKind::BadNumber
            } else {
                FormatErrorKind::Syntax
            };
            err(
                text,
                svgtypes_offset(a, &e),
                kind,
                format!("bad path data: {e}"),
            )
        })?;
        segs.push(s);
    }
    // Size of the path for the relative flattening tolerance.
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    let mut see = |x: f64, y: f64| -> Result<(), FormatError> {
        let p = DVec2::new(
            finite_or_err(text, a.offset, x)?,
            finite_or_err(text, a.offset, y)?,
        );
        lo = lo.min(p);
        hi = hi.max(p);
        Ok(())
    };
    for s in &segs {
        match *s {
            S::MoveTo { x, y } | S::LineTo { x, y } => see(x, y)?,
            S::CurveTo {
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => {
                see(x1, y1)?;
                see(x2, y2)?;
                see(x, y)?;
            }
            S::Quadratic { x1, y1, x, y } => {
                see(x1, y1)?;
                see(x, y)?;
            }
            S::ClosePath => {}
        }
    }
    let tol = FLATTEN_TOLERANCE * (hi - lo).length();
    let mut out = Vec::new();
    let mut cur: Vec<DVec2> = Vec::new();
    let flush = |cur: &mut Vec<DVec2>, closed: bool, out: &mut Vec<(Vec<DVec2>, bool)>| {
        if cur.len() > 1 {
            out.push((std::mem::take(cur), closed));
        } else {
            cur.clear();
        }
    };
    for s in segs {
        let last = cur.last().copied().unwrap_or_default();
        match s {
            S::MoveTo { x, y } => {
                flush(&mut cur, false, &mut out);
                cur.push(DVec2::new(x, y));
            }
            S::LineTo { x, y } => cur.push(DVec2::new(x, y)),
            S::CurveTo {
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => {
                let (p0, p1, p2, p3) = (
                    last,
                    DVec2::new(x1, y1),
                    DVec2::new(x2, y2),
                    DVec2::new(x, y),
                );
                let n = chords(&[p0 - 2.0 * p1 + p2, p1 - 2.0 * p2 + p3], 6.0, tol);
                for k in 1..n {
                    let t = k as f64 / n as f64;
                    let u = 1.0 - t;
                    cur.push(
                        p0 * (u * u * u)
                            + p1 * (3.0 * u * u * t)
                            + p2 * (3.0 * u * t * t)
                            + p3 * (t * t * t),
                    );
                }
                cur.push(p3);
            }
            S::Quadratic { x1, y1, x, y } => {
                let (p0, p1, p2) = (last, DVec2::new(x1, y1), DVec2::new(x, y));
                let n = chords(&[p0 - 2.0 * p1 + p2], 2.0, tol);
                for k in 1..n {
                    let t = k as f64 / n as f64;
                    let u = 1.0 - t;
                    cur.push(p0 * (u * u) + p1 * (2.0 * u * t) + p2 * (t * t));
                }
                cur.push(p2);
            }
            S::ClosePath => flush(&mut cur, true, &mut out),
        }
    }
    flush(&mut cur, false, &mut out);
    Ok(out)
}

fn number_attr(text: &str, tag: &Tag, name: &str) -> Result<f64, FormatError> {
    let Some(a) = tag.attr(name) else {
        return Ok(0.0);
    };
    let v: f64 = a.value.trim().parse().map_err(|_| {
        err(
            text,
            a.offset,
            FormatErrorKind::BadNumber,
            format!("`{name}` = `{}` is not a number", a.value),
        )
    })?;
    finite_or_err(text, a.offset, v)
}

fn element(text: &str, tag: &Tag, t: &DAffine2, out: &mut Collected) -> Result<(), FormatError> {
    match local(tag.name) {
        kind @ ("polygon" | "polyline") => {
            let Some(a) = tag.attr("points") else {
                return Ok(());
            };
            let pts: Vec<DVec2> = points_attr(text, a)?
                .into_iter()
                .map(|p| place(t, p))
                .collect();
            if pts.is_empty() {
                return Ok(());
            }
            out.rings.push(if kind == "polygon" {
                Ring::closed(pts)
            } else {
                Ring::open(pts)
            });
        }
        "path" => {
            let Some(a) = tag.attr("d") else {
                return Ok(());
            };
            for (pts, closed) in path_data(text, a)? {
                let pts = pts.into_iter().map(|p| place(t, p)).collect();
                out.rings.push(if closed {
                    Ring::closed(pts)
                } else {
                    Ring::open(pts)
                });
            }
        }
        "circle" => {
            let c = DVec2::new(number_attr(text, tag, "cx")?, number_attr(text, tag, "cy")?);
            out.circles.push(place(t, c));
        }
        _ => {}
    }
    Ok(())
}

struct Frame<'a> {
    name: &'a str,
    transform: DAffine2,
    skip: bool,
    start: usize,
}

fn scan(text: &str) -> Result<Collected, FormatError> {
    let text = strip_bom(text);
    if text.trim().is_empty() {
        return Err(error_at(NAME, 0, 0, FormatErrorKind::Empty, "empty input"));
    }
    let mut out = Collected::default();
    let mut stack: Vec<Frame> = Vec::new();
    let mut pos = 0;
    while let Some(ev) = next_event(text, &mut pos)? {
        match ev {
            Event::Start(tag) => {
                let (parent_t, parent_skip) = stack
                    .last()
                    .map_or((DAffine2::IDENTITY, false), |f| (f.transform, f.skip));
                let skip = parent_skip || SKIPPED.contains(&local(tag.name));
                let transform = match tag.attr("transform") {
                    Some(a) if !skip => parent_t * parse_transform(text, a)?,
                    _ => parent_t,
                };
                if !skip {
                    element(text, &tag, &transform, &mut out)?;
                }
                if !tag.self_closing {
                    if stack.len() >= MAX_NESTING {
                        return Err(err(
                            text,
                            tag.start,
                            FormatErrorKind::TooDeep,
                            format!("elements nested deeper than {MAX_NESTING}"),
                        ));
                    }
                    stack.push(Frame {
                        name: tag.name,
                        transform,
                        skip,
                        start: tag.start,
                    });
                }
            }
            Event::End { name, start } => match stack.pop() {
                Some(f) if f.name == name => {}
                Some(f) => {
                    return Err(err(
                        text,
                        start,
                        FormatErrorKind::Syntax,
                        format!("</{name}> closes <{}>", f.name),
                    ));
                }
                None => {
                    return Err(err(
                        text,
                        start,
                        FormatErrorKind::Syntax,
                        format!("</{name}> without a start tag"),
                    ));
                }
            },
        }
    }
    if let Some(f) = stack.last() {
        return Err(err(
            text,
            f.start,
            FormatErrorKind::Syntax,
            format!("<{}> is never closed", f.name),
        ));
    }
    Ok(out)
}

/// Reads the polygons, polylines and paths as a shape.
///
/// # Examples
/// ```
/// let s = symcore::read_shape(
///     r#"<svg><g transform="translate(10 0)"><path d="M0 0 h4 v-3 z"/></g></svg>"#,
///     symcore::Format::Svg,
/// ).unwrap();
/// // y is flipped: the path goes up the screen, so up in our coordinates.
/// assert_eq!(s.rings[0].points[2], glam::DVec2::new(14.0, 3.0));
/// ```
pub fn read_shape(text: &str) -> Result<Shape, FormatError> {
    let c = scan(text)?;
    if c.rings.is_empty() {
        return Err(error_at(
            NAME,
            0,
            0,
            FormatErrorKind::Empty,
            "no <polygon>, <polyline> or <path> with points",
        ));
    }
    Ok(Shape::new(c.rings))
}

/// Reads a planar point set: the `<circle>` centres, or else the vertices of the shape.
pub fn read_points(text: &str) -> Result<PointCloud, FormatError> {
    let c = scan(text)?;
    if !c.circles.is_empty() {
        return Ok(PointCloud::planar(c.circles));
    }
    if c.rings.is_empty() {
        return Err(error_at(
            NAME,
            0,
            0,
            FormatErrorKind::Empty,
            "no shapes or circles",
        ));
    }
    Ok(PointCloud::from_shape(&Shape::new(c.rings)))
}

/// `<svg …>` header framing `points` (already flipped to SVG's y-down).
fn header(points: impl Iterator<Item = DVec2>) -> (String, f64) {
    let bb = crate::geometry::BBox::of(points);
    let (min, size) = bb.map_or((DVec2::ZERO, DVec2::ONE), |b| (b.min, b.size()));
    let diag = size.length().max(f64::MIN_POSITIVE);
    let margin = 0.05 * diag;
    let (w, h) = (size.x + 2.0 * margin, size.y + 2.0 * margin);
    let head = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{} {} {} {}\" width=\"{}\" height=\"{}\">\n\
         <!-- written by sym; SVG y points down, so y here is the negated y of the shape -->\n",
        num(min.x - margin),
        num(min.y - margin),
        num(w),
        num(h),
        (400.0 * w / w.max(h)).round(),
        (400.0 * h / w.max(h)).round(),
    );
    (head, 0.004 * diag)
}

/// Writes a shape (see the module docs).
pub fn write_shape(shape: &Shape) -> String {
    let flip = |p: &DVec2| DVec2::new(p.x, -p.y);
    let (mut out, stroke) = header(shape.vertices().map(|p| flip(&p)));
    let mut i = 0;
    while i < shape.rings.len() {
        if shape.rings[i].closed {
            let mut d = Vec::new();
            while let Some(r) = shape.rings.get(i).filter(|r| r.closed) {
                let pts: Vec<String> = r
                    .points
                    .iter()
                    .map(|p| format!("{} {}", num(p.x), num(-p.y)))
                    .collect();
                if !pts.is_empty() {
                    d.push(format!("M {} Z", pts.join(" L ")));
                }
                i += 1;
            }
            out.push_str(&format!(
                "<path fill=\"#d8d8e8\" fill-rule=\"evenodd\" stroke=\"#202040\" stroke-width=\"{}\" d=\"{}\"/>\n",
                num(stroke),
                d.join(" ")
            ));
        } else {
            let r = &shape.rings[i];
            let pts: Vec<String> = r
                .points
                .iter()
                .map(|p| format!("{},{}", num(p.x), num(-p.y)))
                .collect();
            out.push_str(&format!(
                "<polyline fill=\"none\" stroke=\"#202040\" stroke-width=\"{}\" points=\"{}\"/>\n",
                num(stroke),
                pts.join(" ")
            ));
            i += 1;
        }
    }
    out.push_str("</svg>\n");
    out
}

/// Writes a planar point set as `<circle>`s (z is dropped; the caller rejects 3D sets).
pub fn write_points(cloud: &PointCloud) -> String {
    let pts = cloud.points_2d();
    let (mut out, stroke) = header(pts.iter().map(|p| DVec2::new(p.x, -p.y)));
    for p in &pts {
        out.push_str(&format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#202040\"/>\n",
            num(p.x),
            num(-p.y),
            num(2.0 * stroke)
        ));
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_and_absolute_straight_commands_agree() {
        let abs = read_shape(r#"<svg><path d="M 1 1 L 5 1 H 7 V 4 L 1 4 Z"/></svg>"#).unwrap();
        let rel = read_shape(r#"<svg><path d="m1 1 l4 0 h2 v3 l-6 0 z"/></svg>"#).unwrap();
        assert_eq!(abs, rel);
        assert_eq!(abs.rings[0].points.len(), 5);
        assert!(abs.rings[0].closed);
    }

    #[test]
    fn arcs_are_flattened_within_tolerance() {
        // Half circle of radius 10 centred at the origin, closed by its diameter.
        let s = read_shape(r#"<svg><path d="M -10 0 A 10 10 0 0 1 10 0 Z"/></svg>"#).unwrap();
        let pts = &s.rings[0].points;
        assert!(pts.len() > 10, "{}", pts.len());
        // svgtypes approximates arcs by cubics (error ~1e-4 r); our flattening adds at most
        // FLATTEN_TOLERANCE * diagonal.
        let tol = FLATTEN_TOLERANCE * (20f64.powi(2) + 10f64.powi(2)).sqrt() + 1e-3;
        for p in pts {
            assert!((p.length() - 10.0).abs() < tol, "{p}");
            assert!(
                p.y >= -1e-9,
                "y flipped: arc is above the diameter on screen"
            );
        }
        // Chords stay close to the arc at their midpoints.
        for w in pts.windows(2) {
            let m = 0.5 * (w[0] + w[1]);
            assert!(10.0 - m.length() < tol);
        }
    }

    #[test]
    fn nested_transforms_compose() {
        let text = r#"<?xml version="1.0"?><!-- c --><!DOCTYPE svg [<!ENTITY x "y">]>
<svg xmlns="http://www.w3.org/2000/svg"><g transform="translate(10,20)">
  <g transform="scale(2)"><polygon points="0,0 1,0 1,1"/></g></g>
  <defs><path d="M 100 100 L 200 200"/></defs>
</svg>"#;
        let s = read_shape(text).unwrap();
        assert_eq!(s.rings.len(), 1);
        assert_eq!(
            s.rings[0].points,
            vec![
                DVec2::new(10.0, -20.0),
                DVec2::new(12.0, -20.0),
                DVec2::new(12.0, -22.0)
            ]
        );
    }

    #[test]
    fn errors() {
        let e = read_shape("<svg>\n<path d=\"M 0 0 L 1 x\"/></svg>").unwrap_err();
        assert_eq!(e.position.line, 2);
        assert!(e.position.column > 9, "{e}");
        let e = read_shape("<svg><polygon points=\"0,0 1,0 1\"/></svg>").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Syntax);
        let e = read_shape("<svg><g></svg>").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Syntax);
        let e = read_shape("<svg><path d=\"M 0 0 L 1 1\"").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Syntax);
        let deep = format!("<svg>{}{}</svg>", "<g>".repeat(100), "</g>".repeat(100));
        assert_eq!(
            read_shape(&deep).unwrap_err().kind,
            FormatErrorKind::TooDeep
        );
        assert_eq!(
            read_shape("<svg></svg>").unwrap_err().kind,
            FormatErrorKind::Empty
        );
        let e = read_shape("<svg><path transform=\"rotate(\" d=\"M0 0 L1 1\"/></svg>").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Syntax);
    }
}
