//! `sym render`: draw shapes to PNG or SVG (chosen by the output's extension).
//!
//! One input fills the picture. Several inputs (`sym render a.obj b.obj -o ab.png`) are drawn
//! side by side, left to right, each fitted to its own panel of `W / n × H` and titled with
//! its file name: the PNG panels are rasterised separately and composed with the `image`
//! crate, the SVG panels are nested `<svg>` elements.

use crate::error::render_error;
use crate::picture::{PictureFormat, parse_size, picture_format};
use crate::{CliError, Diag, io};
use clap::Args;
use std::io::Write;
use symcore::render::{self, RenderOptions, ShapeScene, parse_background};

/// Arguments of `sym render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Input files, drawn side by side left to right (`-` = stdin, needs --from).
    #[arg(required = true, num_args = 1..)]
    pub input: Vec<String>,
    /// Input format (obj, txt, ...); default: from the extension.
    #[arg(long)]
    pub from: Option<String>,
    /// Output file: `.png` or `.svg` (`-` = stdout, needs --to).
    #[arg(short, long)]
    pub output: String,
    /// Output format when it cannot be told from the name: png or svg.
    #[arg(long)]
    pub to: Option<String>,
    /// Image size in pixels: `W` (square) or `WxH`.
    #[arg(long, default_value = "800x600", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Empty border in pixels.
    #[arg(long, default_value_t = 24)]
    pub margin: u32,
    /// Background colour (`#rrggbb`, `white`, `black`) or `none` for transparent.
    #[arg(long, default_value = "white")]
    pub background: String,
    /// Draw a dot on every vertex.
    #[arg(long)]
    pub vertices: bool,
    /// Write the global edge id next to every edge.
    #[arg(long)]
    pub labels: bool,
    /// Outline width in pixels; 0 = automatic from the image size.
    #[arg(long, default_value_t = 0.0)]
    pub line_width: f32,
}

/// Runs `sym render`.
pub fn run(args: RenderArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    let format = picture_format(&args.output, args.to.as_deref())?;
    let (width, height) = args.size;
    let mut options = RenderOptions::new(width, height);
    options.margin = args.margin;
    options.background = parse_background(&args.background)?;
    options.line_width = args.line_width;
    options.validate()?;
    let n = args.input.len() as u32;
    if n > width {
        return Err(CliError::Usage(format!(
            "{n} inputs do not fit side by side in {width} pixels: pass a larger --size"
        )));
    }
    let mut panels = Vec::with_capacity(args.input.len());
    for (i, path) in args.input.iter().enumerate() {
        let loaded = io::load_shape(path, args.from.as_deref())?;
        for w in &loaded.warnings {
            diag.warn(format!("{path}: {w}"));
        }
        let (x0, x1) = (i as u32 * width / n, (i as u32 + 1) * width / n);
        let mut panel_options = options.clone();
        panel_options.width = x1 - x0;
        panels.push(Panel {
            x: x0,
            options: panel_options,
            scene: ShapeScene {
                shape: loaded.shape,
                show_vertices: args.vertices,
                show_labels: args.labels,
            },
            title: title_of(path),
        });
    }
    let bytes = match (format, panels.as_slice()) {
        (PictureFormat::Png, [one]) => {
            render::shape_png(&one.scene, &one.options).map_err(render_error)?
        }
        (PictureFormat::Svg, [one]) => render::shape_svg(&one.scene, &one.options)
            .map_err(render_error)?
            .into_bytes(),
        (PictureFormat::Png, many) => compose_png(many, width, height)?,
        (PictureFormat::Svg, many) => compose_svg(many, width, height)?.into_bytes(),
    };
    io::write_bytes(&args.output, &bytes, out)?;
    diag.info(format!(
        "wrote {} ({width}×{height}, {} panel(s), {} bytes)",
        args.output,
        panels.len(),
        bytes.len()
    ));
    Ok(())
}

/// One input's panel of a side-by-side picture.
struct Panel {
    /// Left edge in the whole picture.
    x: u32,
    /// The panel's own size and pens.
    options: RenderOptions,
    scene: ShapeScene,
    title: String,
}

/// The file name of `path` (without directories), `stdin` for `-`.
fn title_of(path: &str) -> String {
    if path == "-" {
        return "stdin".into();
    }
    std::path::Path::new(path)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.to_string())
}

/// The font scale the renderer picks for a panel of this size.
fn text_scale(o: &RenderOptions) -> u32 {
    ((o.width.min(o.height) + 300) / 600).max(1)
}

/// Rasterises every panel, pastes them side by side with a 1 px rule between neighbours and
/// writes the panel titles, then encodes the whole as PNG.
fn compose_png(panels: &[Panel], width: u32, height: u32) -> Result<Vec<u8>, CliError> {
    let mut canvas = image::RgbaImage::new(width, height);
    for (i, p) in panels.iter().enumerate() {
        let pm = render::shape_pixmap(&p.scene, &p.options).map_err(render_error)?;
        let mut raw = Vec::with_capacity(pm.data().len());
        for px in pm.pixels() {
            let c = px.demultiply();
            raw.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
        }
        let panel = image::RgbaImage::from_raw(pm.width(), pm.height(), raw)
            .ok_or_else(|| CliError::Io("panel raster has the wrong size".into()))?;
        image::imageops::replace(&mut canvas, &panel, i64::from(p.x), 0);
        if i > 0 {
            let rule = image::Rgba([render::RULE.r, render::RULE.g, render::RULE.b, 255]);
            for y in 0..height {
                canvas.put_pixel(p.x, y, rule);
            }
        }
        let ts = text_scale(&p.options);
        let (tx, ty) = (p.x + 4 * ts, 3 * ts);
        let ink = image::Rgba([render::TEXT.r, render::TEXT.g, render::TEXT.b, 255]);
        render::for_each_ink(&p.title, ts, |x, y| {
            for dy in 0..ts {
                for dx in 0..ts {
                    let (cx, cy) = (tx + x + dx, ty + y + dy);
                    if cx < p.x + p.options.width && cy < height {
                        canvas.put_pixel(cx, cy, ink);
                    }
                }
            }
        });
    }
    let mut bytes = Vec::new();
    canvas
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| CliError::Io(format!("PNG encoding failed: {e}")))?;
    Ok(bytes)
}

/// Nests every panel's SVG in one document, offset to its column, with rules and titles.
fn compose_svg(panels: &[Panel], width: u32, height: u32) -> Result<String, CliError> {
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\">\n"
    );
    for (i, p) in panels.iter().enumerate() {
        let inner = render::shape_svg(&p.scene, &p.options).map_err(render_error)?;
        let inner = inner
            .strip_prefix("<svg ")
            .ok_or_else(|| CliError::Io("renderer SVG does not start with <svg".into()))?;
        s.push_str(&format!("<svg x=\"{}\" y=\"0\" {inner}", p.x));
        if i > 0 {
            s.push_str(&format!(
                "<rect x=\"{}\" y=\"0\" width=\"1\" height=\"{height}\" fill=\"{}\"/>\n",
                p.x,
                render::RULE.hex()
            ));
        }
        let ts = text_scale(&p.options);
        s.push_str(&format!(
            "<text x=\"{}\" y=\"{}\" font-family=\"monospace\" font-size=\"{}\" fill=\"{}\">{}</text>\n",
            p.x + 4 * ts,
            3 * ts + render::GLYPH_HEIGHT * ts,
            9.5 * ts as f32,
            render::TEXT.hex(),
            xml_escape(&p.title)
        ));
    }
    s.push_str("</svg>\n");
    Ok(s)
}

fn xml_escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
