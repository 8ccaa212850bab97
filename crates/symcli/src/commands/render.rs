//! `sym render`: draw a shape to PNG or SVG (chosen by the output's extension).

use crate::{CliError, Diag, io};
use clap::Args;
use std::io::Write;
use symcore::render::{self, RenderError, RenderOptions, Rgba, ShapeScene};

/// Arguments of `sym render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Input file (`-` = stdin, needs --from).
    pub input: String,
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
}

/// Parses `W` or `WxH` (also `W×H`, `W,H`).
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{s}` is not a size: use W or WxH, e.g. 1024 or 800x600");
    let parse = |t: &str| t.trim().parse::<u32>().map_err(|_| bad());
    match s.split_once(['x', 'X', '×', ',']) {
        Some((w, h)) => Ok((parse(w)?, parse(h)?)),
        None => {
            let w = parse(s)?;
            Ok((w, w))
        }
    }
}

/// Parses `--background`.
pub fn parse_background(s: &str) -> Result<Option<Rgba>, CliError> {
    if s.eq_ignore_ascii_case("none") || s.eq_ignore_ascii_case("transparent") {
        return Ok(None);
    }
    Rgba::parse(s).map(Some).ok_or_else(|| {
        CliError::Usage(format!(
            "--background `{s}`: use #rrggbb, white, black or none"
        ))
    })
}

/// The output kind of a picture file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PictureFormat {
    /// Raster PNG.
    Png,
    /// Vector SVG.
    Svg,
}

/// The picture format from `--to` or the file extension.
pub fn picture_format(path: &str, explicit: Option<&str>) -> Result<PictureFormat, CliError> {
    let name = match explicit {
        Some(n) => n.to_ascii_lowercase(),
        None => path
            .rsplit_once('.')
            .map(|(_, e)| e.to_ascii_lowercase())
            .unwrap_or_default(),
    };
    match name.as_str() {
        "png" => Ok(PictureFormat::Png),
        "svg" => Ok(PictureFormat::Svg),
        _ => Err(CliError::Usage(format!(
            "cannot tell the picture format of `{path}`: name it .png or .svg, or pass --to png|svg"
        ))),
    }
}

/// Maps a render error to the CLI's exit-code classes.
pub fn render_error(e: RenderError) -> CliError {
    match e {
        RenderError::Option(o) => CliError::Usage(o.to_string()),
        RenderError::Allocation { .. } | RenderError::Encode { .. } => CliError::Io(e.to_string()),
        other => CliError::Geometry(other.to_string()),
    }
}

/// Writes picture bytes to a file, or to `out` for `-`.
pub fn write_bytes(path: &str, bytes: &[u8], out: &mut dyn Write) -> Result<(), CliError> {
    if path == "-" {
        out.write_all(bytes)
            .map_err(|e| CliError::Io(format!("stdout: {e}")))
    } else {
        std::fs::write(path, bytes).map_err(|e| CliError::Io(format!("{path}: {e}")))
    }
}

/// Runs `sym render`.
pub fn run(args: RenderArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    let format = picture_format(&args.output, args.to.as_deref())?;
    let options = RenderOptions {
        margin: args.margin,
        background: parse_background(&args.background)?,
        ..RenderOptions::new(args.size.0, args.size.1)
    };
    options.validate()?;
    let loaded = io::load_shape(&args.input, args.from.as_deref())?;
    for w in &loaded.warnings {
        diag.warn(w);
    }
    let scene = ShapeScene {
        shape: loaded.shape,
        show_vertices: args.vertices,
        show_labels: args.labels,
    };
    let bytes = match format {
        PictureFormat::Png => render::shape_png(&scene, &options).map_err(render_error)?,
        PictureFormat::Svg => render::shape_svg(&scene, &options)
            .map_err(render_error)?
            .into_bytes(),
    };
    write_bytes(&args.output, &bytes, out)?;
    diag.info(format!(
        "wrote {} ({}×{}, {} bytes)",
        args.output,
        options.width,
        options.height,
        bytes.len()
    ));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes() {
        assert_eq!(parse_size("1024"), Ok((1024, 1024)));
        assert_eq!(parse_size("800x600"), Ok((800, 600)));
        assert_eq!(parse_size("640×480"), Ok((640, 480)));
        assert!(parse_size("x600").is_err());
        assert!(parse_size("-3").is_err());
    }

    #[test]
    fn formats_and_backgrounds() {
        assert_eq!(picture_format("a.PNG", None).unwrap(), PictureFormat::Png);
        assert_eq!(
            picture_format("-", Some("svg")).unwrap(),
            PictureFormat::Svg
        );
        assert!(picture_format("a.jpg", None).is_err());
        assert_eq!(parse_background("none").unwrap(), None);
        assert!(parse_background("#12345").is_err());
    }
}
