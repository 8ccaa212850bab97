//! Pictures compared by pixels, never by PNG bytes: decoding, and counting the pixels where
//! some channel differs by more than a tolerance.

use image::RgbaImage;

/// Decodes a PNG (panics if it is not one: the renderer must write valid PNGs).
pub fn decode(png: &[u8]) -> RgbaImage {
    image::load_from_memory(png)
        .expect("a valid PNG")
        .to_rgba8()
}

/// Pixels where some channel of `a` and `b` differs by more than `tolerance` (the images
/// have the same size).
pub fn differing(a: &RgbaImage, b: &RgbaImage, tolerance: u8) -> usize {
    assert_eq!(a.dimensions(), b.dimensions(), "images of different sizes");
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| {
            p.0.iter()
                .zip(q.0.iter())
                .any(|(x, y)| x.abs_diff(*y) > tolerance)
        })
        .count()
}
