//! What the commands that draw share: the picture format of an output file and the `--size`
//! syntax. Scenes are built by the command that has the result; symcore draws them.

use crate::CliError;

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
    fn formats() {
        assert_eq!(picture_format("a.PNG", None).unwrap(), PictureFormat::Png);
        assert_eq!(
            picture_format("-", Some("svg")).unwrap(),
            PictureFormat::Svg
        );
        assert!(picture_format("a.jpg", None).is_err());
    }
}
