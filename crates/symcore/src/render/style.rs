//! Colours shared by the PNG and SVG renderers, and the pair palette.

/// An sRGB colour with straight (not premultiplied) alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rgba {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Alpha (255 = opaque).
    pub a: u8,
}

impl Rgba {
    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b, a: 255 }
    }

    /// The same colour with another alpha.
    pub const fn with_alpha(self, a: u8) -> Self {
        Self { a, ..self }
    }

    /// `#rrggbb` (alpha is written separately in SVG).
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }

    /// Parses `#rrggbb`, `rrggbb`, `white`, `black` (for the CLI).
    pub fn parse(s: &str) -> Option<Rgba> {
        match s.to_ascii_lowercase().as_str() {
            "white" => return Some(WHITE),
            "black" => return Some(BLACK),
            _ => {}
        }
        let h = s.strip_prefix('#').unwrap_or(s);
        if h.len() != 6 || !h.is_ascii() {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(h.get(i..i + 2)?, 16).ok();
        Some(Rgba::rgb(byte(0)?, byte(2)?, byte(4)?))
    }
}

/// White.
pub const WHITE: Rgba = Rgba::rgb(255, 255, 255);
/// Black: outlines and unpaired edges.
pub const BLACK: Rgba = Rgba::rgb(0, 0, 0);
/// Fill of a shape's interior (light blue-grey).
pub const FILL: Rgba = Rgba::rgb(200, 214, 229);
/// Fill of the symmetrized output: translucent, so the ghosted input shows through.
pub const FILL_TRANSLUCENT: Rgba = Rgba::rgb(200, 214, 229).with_alpha(140);
/// The ghosted input under a symmetrization (thin grey).
pub const GHOST: Rgba = Rgba::rgb(150, 150, 150);
/// Symmetry axes (dashed).
pub const AXIS: Rgba = Rgba::rgb(220, 20, 60);
/// Contracted-edge markers.
pub const CONTRACTED: Rgba = Rgba::rgb(255, 140, 0);
/// Vertex dots.
pub const VERTEX: Rgba = Rgba::rgb(40, 40, 40);
/// Points of a point set.
pub const POINT: Rgba = Rgba::rgb(31, 80, 160);
/// Rectified points (open circles).
pub const RECTIFIED: Rgba = Rgba::rgb(0, 0, 0);
/// The centre marker.
pub const CENTER: Rgba = Rgba::rgb(100, 20, 140);
/// Legend band background.
pub const LEGEND_BG: Rgba = Rgba::rgb(244, 244, 244);
/// Legend text and panel titles.
pub const TEXT: Rgba = Rgba::rgb(30, 30, 30);
/// Separator lines (legend border, panel divider).
pub const RULE: Rgba = Rgba::rgb(200, 200, 200);

/// The colour of pair `i`: hues step by the golden angle (so consecutive pairs are far
/// apart and no two of the first few hundred coincide), lightness and saturation cycle
/// through three levels each, so hues that come back close together differ in brightness.
/// The palette stays away from black (unpaired edges) and grey (the ghost).
///
/// # Examples
/// ```
/// use symcore::render::{pair_color, BLACK};
/// assert_ne!(pair_color(0), pair_color(1));
/// assert_eq!(pair_color(7), pair_color(7));
/// assert_ne!(pair_color(3), BLACK);
/// ```
pub fn pair_color(i: usize) -> Rgba {
    const GOLDEN_ANGLE_DEG: f64 = 137.507_764_050_037_85;
    let hue = (i as f64 * GOLDEN_ANGLE_DEG) % 360.0;
    let lightness = [0.45, 0.32, 0.58][i % 3];
    let saturation = [0.85, 0.65, 1.0][(i / 3) % 3];
    hsl_to_rgb(hue, saturation, lightness)
}

/// The colour of a rotation axis of this fold in 3D pictures (`None` = ∞): 2 blue, 3 green,
/// 4 orange, 5 purple, 6 brown, higher folds from [`pair_color`], ∞ black.
///
/// # Examples
/// ```
/// use symcore::render::{fold_color, BLACK};
/// assert_ne!(fold_color(Some(2)), fold_color(Some(3)));
/// assert_eq!(fold_color(None), BLACK);
/// ```
pub fn fold_color(fold: Option<usize>) -> Rgba {
    match fold {
        None => BLACK,
        Some(2) => Rgba::rgb(31, 119, 180),
        Some(3) => Rgba::rgb(44, 160, 44),
        Some(4) => Rgba::rgb(255, 127, 14),
        Some(5) => Rgba::rgb(148, 103, 189),
        Some(6) => Rgba::rgb(140, 86, 75),
        Some(k) => pair_color(k),
    }
}

/// HSL (hue in degrees, saturation and lightness in 0..=1) to an opaque colour.
fn hsl_to_rgb(h: f64, s: f64, l: f64) -> Rgba {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let hp = h / 60.0;
    let x = c * (1.0 - ((hp % 2.0) - 1.0).abs());
    let (r, g, b) = match hp as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    let to = |v: f64| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    Rgba::rgb(to(r), to(g), to(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(a: Rgba, b: Rgba) -> f64 {
        let d = |x: u8, y: u8| (x as f64 - y as f64).powi(2);
        (d(a.r, b.r) + d(a.g, b.g) + d(a.b, b.b)).sqrt()
    }

    #[test]
    fn palette_is_distinguishable_for_128_pairs() {
        let colors: Vec<Rgba> = (0..128).map(pair_color).collect();
        let mut min = f64::INFINITY;
        for i in 0..colors.len() {
            for j in 0..i {
                min = min.min(dist(colors[i], colors[j]));
            }
            // Far from the unpaired black and from the ghost grey.
            assert!(dist(colors[i], BLACK) > 60.0, "pair {i} too dark");
            assert!(dist(colors[i], GHOST) > 40.0, "pair {i} too grey");
        }
        assert!(
            min > 8.0,
            "two of the first 128 pair colours are {min} apart"
        );
        // Neighbouring pairs (the ones most often next to each other) differ strongly.
        for i in 1..colors.len() {
            assert!(
                dist(colors[i], colors[i - 1]) > 80.0,
                "pairs {i} and {}",
                i - 1
            );
        }
    }

    #[test]
    fn hsl_primaries() {
        assert_eq!(hsl_to_rgb(0.0, 1.0, 0.5), Rgba::rgb(255, 0, 0));
        assert_eq!(hsl_to_rgb(120.0, 1.0, 0.5), Rgba::rgb(0, 255, 0));
        assert_eq!(hsl_to_rgb(240.0, 1.0, 0.5), Rgba::rgb(0, 0, 255));
        assert_eq!(hsl_to_rgb(0.0, 0.0, 1.0), WHITE);
    }

    #[test]
    fn parse_colors() {
        assert_eq!(Rgba::parse("#ff0080"), Some(Rgba::rgb(255, 0, 128)));
        assert_eq!(Rgba::parse("white"), Some(WHITE));
        assert_eq!(Rgba::parse("#ff00"), None);
        assert_eq!(Rgba::parse("#ééé"), None);
        assert_eq!(WHITE.hex(), "#ffffff");
    }
}
