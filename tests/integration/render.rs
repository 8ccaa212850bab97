//! Golden-image and feature tests of the renderer (`symcore::render`).
//!
//! Every picture is decoded (with the `image` crate) and compared by pixels, never by PNG
//! bytes: against a golden image in `tests/golden/` with a per-pixel tolerance, and by
//! features computed from the scene geometry (where a filled square must be, that a hole is
//! transparent, the angle of the axis, the colours of paired and unpaired edges).
//!
//! Regenerate the golden images after an intended change of the pictures with
//! `SYM_REGEN_GOLDEN=1 cargo test --test integration render::` and look at them before
//! committing.

use crate::support::data::{GOLDEN, PAPER, read_shape_file, valid};
use crate::support::pixels::{decode, differing};
use glam::DVec2;
use image::RgbaImage;
use symcore::render::{
    self, DetectionScene, Layout, Legend, RenderOptions, Rgba, ShapeScene, SymmetrizationScene,
};
use symcore::{Ring, Shape};

/// A channel may differ by this much (anti-aliasing differences between SIMD paths).
const CHANNEL_TOLERANCE: u8 = 24;
/// This fraction of pixels may exceed the channel tolerance.
const MAX_BAD_FRACTION: f64 = 0.002;

/// Compares with `tests/golden/<name>.png`, or rewrites it when `SYM_REGEN_GOLDEN` is set.
fn golden(name: &str, png: &[u8]) -> RgbaImage {
    let path = format!("{GOLDEN}/{name}.png");
    let got = decode(png);
    if std::env::var_os("SYM_REGEN_GOLDEN").is_some() {
        std::fs::create_dir_all(GOLDEN).unwrap();
        std::fs::write(&path, png).unwrap();
        return got;
    }
    let bytes = std::fs::read(&path).unwrap_or_else(|e| {
        panic!("{path}: {e}; run `SYM_REGEN_GOLDEN=1 cargo test --test integration render::`")
    });
    let want = decode(&bytes);
    assert_eq!(got.dimensions(), want.dimensions(), "{name}: size");
    let bad = bad_pixels(&got, &want);
    let total = (got.width() * got.height()) as f64;
    assert!(
        bad as f64 <= MAX_BAD_FRACTION * total,
        "{name}: {bad} of {total} pixels differ from the golden image by more than {CHANNEL_TOLERANCE}"
    );
    got
}

/// Pixels where some channel differs by more than [`CHANNEL_TOLERANCE`].
fn bad_pixels(got: &RgbaImage, want: &RgbaImage) -> usize {
    differing(got, want, CHANNEL_TOLERANCE)
}

fn px(img: &RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, y).0
}

fn close(p: [u8; 4], c: Rgba, tol: u8) -> bool {
    p[3] > 200
        && p[0].abs_diff(c.r) <= tol
        && p[1].abs_diff(c.g) <= tol
        && p[2].abs_diff(c.b) <= tol
}

fn square(c: DVec2, r: f64) -> Ring {
    Ring::closed(vec![
        c + DVec2::new(-r, -r),
        c + DVec2::new(r, -r),
        c + DVec2::new(r, r),
        c + DVec2::new(-r, r),
    ])
}

/// Options without margin surprises: `margin` px border, transparent, fixed pens.
fn opts(w: u32, h: u32, margin: u32) -> RenderOptions {
    let mut o = RenderOptions::new(w, h);
    (o.margin, o.background, o.line_width, o.text_scale, o.legend) = (margin, None, 2.0, 1, false);
    o
}

#[test]
fn filled_square_with_hole_is_where_it_should_be() {
    // World square [-2, 2]² with a hole [-1, 1]², 120×120 with a 10 px margin:
    // scale 25 px per unit, world x = -2 at px 10, x = 2 at px 110, y flipped.
    let shape = Shape::new(vec![square(DVec2::ZERO, 2.0), square(DVec2::ZERO, 1.0)]);
    let png = render::shape_png(&ShapeScene::new(shape), &opts(120, 120, 10)).unwrap();
    let img = golden("square_hole", &png);
    assert_eq!(px(&img, 60, 60)[3], 0, "the hole is transparent");
    assert_eq!(px(&img, 3, 3)[3], 0, "outside is transparent");
    assert_eq!(
        px(&img, 116, 60)[3],
        0,
        "right of the square is transparent"
    );
    for (x, y) in [(22, 60), (98, 60), (60, 22), (60, 98), (20, 20), (100, 100)] {
        assert!(close(px(&img, x, y), render::FILL, 2), "fill at ({x}, {y})");
    }
    for (x, y) in [(10, 60), (110, 60), (60, 10), (60, 35), (35, 60)] {
        assert!(
            close(px(&img, x, y), render::BLACK, 40),
            "outline at ({x}, {y})"
        );
    }
    // With the default white background the hole shows white, not fill.
    let mut white = opts(120, 120, 10);
    white.background = Some(render::WHITE);
    let shape = Shape::new(vec![square(DVec2::ZERO, 2.0), square(DVec2::ZERO, 1.0)]);
    let img = decode(&render::shape_png(&ShapeScene::new(shape), &white).unwrap());
    assert_eq!(px(&img, 60, 60), [255, 255, 255, 255]);
}

#[test]
fn y_axis_points_up_and_aspect_is_kept() {
    // A wide triangle with its apex up: the apex must be near the top of the image.
    let tri = Shape::polygon(vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(4.0, 0.0),
        DVec2::new(2.0, 1.0),
    ]);
    let img = decode(&render::shape_png(&ShapeScene::new(tri), &opts(200, 200, 0)).unwrap());
    // Scale 50 px/unit: the 4×1 box is 200×50 px, centred vertically: y in 75..125.
    let inked_rows: Vec<u32> = (0..200)
        .filter(|&y| (0..200).any(|x| px(&img, x, y)[3] > 128))
        .collect();
    let (top, bottom) = (inked_rows[0], *inked_rows.last().unwrap());
    assert!(
        (73..=76).contains(&top) && (124..=127).contains(&bottom),
        "{top}..{bottom}"
    );
    // The row just under the apex is inked only near the middle; the base row across.
    let width_at = |y: u32| (0..200).filter(|&x| px(&img, x, y)[3] > 128).count();
    assert!(width_at(80) < 40, "apex at the top: {}", width_at(80));
    assert!(width_at(120) > 150, "base at the bottom: {}", width_at(120));
}

/// The paper-like test figure: a noisy house with a window, its symmetrized version, five
/// self/mirror pairs and one contracted edge (the apex).
fn house_scene() -> SymmetrizationScene {
    let out = vec![
        DVec2::new(-2.0, 0.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(2.0, 2.0),
        DVec2::new(2.5, 2.0),
        DVec2::new(0.0, 4.0),
        DVec2::new(0.0, 4.0),
        DVec2::new(-2.5, 2.0),
        DVec2::new(-2.0, 2.0),
    ];
    let inp = vec![
        DVec2::new(-2.1, 0.05),
        DVec2::new(1.9, -0.1),
        DVec2::new(2.15, 1.9),
        DVec2::new(2.4, 2.15),
        DVec2::new(-0.2, 3.85),
        DVec2::new(0.25, 4.1),
        DVec2::new(-2.6, 1.9),
        DVec2::new(-1.85, 2.1),
    ];
    let win_out = square(DVec2::new(0.0, 1.0), 0.5);
    let win_in = Ring::closed(vec![
        DVec2::new(-0.4, 0.6),
        DVec2::new(0.6, 0.45),
        DVec2::new(0.55, 1.5),
        DVec2::new(-0.5, 1.4),
    ]);
    SymmetrizationScene {
        input: Shape::new(vec![Ring::closed(inp), win_in]),
        output: Shape::new(vec![Ring::closed(out), win_out]),
        pairs: vec![
            [0, 0],
            [1, 7],
            [2, 6],
            [3, 5],
            [4, 4],
            [8, 8],
            [9, 11],
            [10, 10],
        ],
        axis_point: DVec2::ZERO,
        axis_direction: DVec2::Y,
        contracted_edges: vec![4],
        orbits: vec![],
        extra_axes: vec![],
        center: None,
        draw_axis: true,
        legend: Legend {
            angle_deg: 90.0,
            lambda: 0.25,
            pairs: 8,
            edges: 12,
            deformation: 0.1234,
        },
    }
}

#[test]
fn paired_edges_share_a_colour_and_unpaired_edges_are_black() {
    // A rectangle [-2, 2] × [0, 2]; pair the two walls (edges 1 and 3), leave the bottom
    // (0) and the top (2) unpaired.
    let rect = Shape::polygon(vec![
        DVec2::new(-2.0, 0.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(2.0, 2.0),
        DVec2::new(-2.0, 2.0),
    ]);
    let scene = SymmetrizationScene {
        input: rect.clone(),
        output: rect,
        pairs: vec![[1, 3]],
        axis_point: DVec2::ZERO,
        axis_direction: DVec2::Y,
        contracted_edges: vec![],
        orbits: vec![],
        extra_axes: vec![],
        center: None,
        draw_axis: true,
        legend: Legend::default(),
    };
    // 220×120, margin 10: scale 50 px/unit; x = -2 → 10, x = 2 → 210; y = 0 → 110, y = 2 → 10.
    let png = render::symmetrization_png(&scene, Layout::Overlay, &opts(220, 120, 10)).unwrap();
    let img = golden("pairs_overlay", &png);
    let left = px(&img, 10, 60);
    let right = px(&img, 210, 60);
    assert!(close(left, render::pair_color(0), 8), "left wall {left:?}");
    assert!(
        close(right, render::pair_color(0), 8),
        "right wall {right:?}"
    );
    assert!(
        close(px(&img, 160, 110), render::BLACK, 30),
        "bottom edge is black"
    );
    assert!(
        close(px(&img, 60, 10), render::BLACK, 30),
        "top edge is black"
    );
}

#[test]
fn axis_crosses_the_image_at_the_right_angle() {
    for angle_deg in [30.0_f64, 90.0, 135.0] {
        let t = angle_deg.to_radians();
        let scene = SymmetrizationScene {
            input: Shape::new(vec![square(DVec2::ZERO, 1.0)]),
            output: Shape::new(vec![square(DVec2::ZERO, 1.0)]),
            pairs: vec![],
            axis_point: DVec2::ZERO,
            axis_direction: DVec2::new(t.cos(), t.sin()),
            contracted_edges: vec![],
            orbits: vec![],
            extra_axes: vec![],
            center: None,
            draw_axis: true,
            legend: Legend::default(),
        };
        let png = render::symmetrization_png(&scene, Layout::Overlay, &opts(200, 200, 20)).unwrap();
        let img = decode(&png);
        if angle_deg == 30.0 {
            golden("axis_30deg", &png);
        }
        // Fit a line (principal direction) through the axis-coloured pixels, in y-up pixels.
        let pts: Vec<DVec2> = img
            .enumerate_pixels()
            .filter(|(_, _, p)| close(p.0, render::AXIS, 40))
            .map(|(x, y, _)| DVec2::new(x as f64, -(y as f64)))
            .collect();
        assert!(
            pts.len() > 100,
            "{angle_deg}°: only {} axis pixels",
            pts.len()
        );
        let mean = pts.iter().copied().sum::<DVec2>() / pts.len() as f64;
        let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
        for p in &pts {
            let d = *p - mean;
            sxx += d.x * d.x;
            sxy += d.x * d.y;
            syy += d.y * d.y;
        }
        let fitted = (0.5 * (2.0 * sxy).atan2(sxx - syy))
            .to_degrees()
            .rem_euclid(180.0);
        assert!(
            (fitted - angle_deg).abs() < 1.5,
            "axis drawn at {fitted}°, expected {angle_deg}°"
        );
        // Through the centre of the picture (the axis passes through the shape's centre).
        assert!(mean.distance(DVec2::new(100.0, -100.0)) < 6.0, "{mean}");
        // Dashed: along the line there are gaps.
        let along: Vec<bool> = (-60..=60)
            .map(|s| {
                let q = DVec2::new(100.0, 100.0) + f64::from(s) * DVec2::new(t.cos(), -t.sin());
                close(
                    px(&img, q.x.round() as u32, q.y.round() as u32),
                    render::AXIS,
                    60,
                )
            })
            .collect();
        assert!(
            along.iter().any(|&b| b) && along.iter().any(|&b| !b),
            "dashed"
        );
    }
}

#[test]
fn side_by_side_shows_before_and_after_panels_and_a_legend() {
    let scene = house_scene();
    let mut options = RenderOptions::new(400, 220);
    (options.text_scale, options.line_width, options.margin) = (1, 2.0, 16);
    let png = render::symmetrization_png(&scene, Layout::SideBySide, &options).unwrap();
    let img = golden("house_side_by_side", &png);
    let count = |x0: u32, x1: u32, c: Rgba| {
        (x0..x1)
            .flat_map(|x| (0..img.height()).map(move |y| (x, y)))
            .filter(|&(x, y)| close(px(&img, x, y), c, 6))
            .count()
    };
    // Every pair colour appears in both panels; the ghost grey only in the "after" panel.
    // (Pair 4 is the apex edge, contracted to a point in the output: no stroke there.)
    for (p, pair) in scene.pairs.iter().enumerate() {
        let c = render::pair_color(p);
        assert!(count(0, 200, c) > 5, "pair {p} before");
        if !scene.contracted_edges.contains(&pair[0]) {
            assert!(count(200, 400, c) > 5, "pair {p} after");
        }
    }
    assert!(count(0, 198, render::GHOST) == 0, "no ghost before");
    assert!(count(202, 400, render::GHOST) > 20, "ghost after");
    assert!(
        count(0, 400, render::CONTRACTED) > 10,
        "contracted edge marked"
    );
    // The legend band at the bottom: its background and dark text.
    let last = img.height() - 3;
    assert!(
        close(px(&img, 399, last), render::LEGEND_BG, 0),
        "legend band"
    );
    let text_px = (0..400)
        .flat_map(|x| (img.height() - 20..img.height()).map(move |y| (x, y)))
        .filter(|&(x, y)| close(px(&img, x, y), render::TEXT, 0))
        .count();
    assert!(text_px > 200, "legend text: {text_px} pixels");
    // The SVG of the same scene carries the same colours and legend.
    let svg = render::symmetrization_svg(&scene, Layout::SideBySide, &options).unwrap();
    for p in 0..scene.pairs.len() {
        assert!(svg.contains(&render::pair_color(p).hex()));
    }
    assert!(svg.contains("deformation 0.1234") && svg.contains(">before<"));
}

#[test]
fn overlay_and_side_by_side_differ_and_are_deterministic() {
    let scene = house_scene();
    let o = RenderOptions::new(300, 200);
    let a = render::symmetrization_png(&scene, Layout::Overlay, &o).unwrap();
    let b = render::symmetrization_png(&scene, Layout::Overlay, &o).unwrap();
    let c = render::symmetrization_png(&scene, Layout::SideBySide, &o).unwrap();
    assert_eq!(a, b, "same scene, same bytes");
    // Also from other threads at once.
    let others: Vec<Vec<u8>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..4)
            .map(|_| s.spawn(|| render::symmetrization_png(&scene, Layout::Overlay, &o).unwrap()))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!(others.iter().all(|x| *x == a), "same bytes on every thread");
    assert_ne!(decode(&a), decode(&c));
    golden("house_overlay", &a);
}

#[test]
fn detection_shows_centre_axes_and_rotation_marker() {
    let n = 5;
    let pts: Vec<DVec2> = (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64 + std::f64::consts::FRAC_PI_2;
            DVec2::new(t.cos(), t.sin()) * 3.0 + DVec2::new(10.0, 5.0)
        })
        .collect();
    let noisy: Vec<DVec2> = pts
        .iter()
        .enumerate()
        .map(|(i, p)| *p + DVec2::new(0.07 * (i as f64 - 2.0), 0.05 * ((i * 3 % 5) as f64 - 2.0)))
        .collect();
    let scene = DetectionScene {
        shape: Some(Shape::polygon(pts.clone())),
        points: vec![],
        center: Some(DVec2::new(10.0, 5.0)),
        reflection_axes: (0..n)
            .map(|k| {
                let t = std::f64::consts::PI * k as f64 / n as f64 + std::f64::consts::FRAC_PI_2;
                (DVec2::new(10.0, 5.0), DVec2::new(t.cos(), t.sin()))
            })
            .collect(),
        rotation_order: n,
        grouped_points: vec![noisy],
        rectified_points: pts,
        caption: "tolerance 0.1".into(),
    };
    let mut options = RenderOptions::new(240, 240);
    options.text_scale = 1;
    let png = render::detection_png(&scene, &options).unwrap();
    let img = golden("pentagon_detection", &png);
    // The centre is drawn where the fit puts (10, 5): the pentagon's bounding box (x ±3 sin 72°,
    // y from -3 cos 36° to +3 around the centre) fills the area above the legend band, inset
    // by the 24 px margin, with y up.
    let legend_top = (0..240)
        .find(|&y| close(px(&img, 0, y), render::LEGEND_BG, 0))
        .expect("legend band")
        - 1; // the band starts with a 1 px rule
    let (bw, bh) = (
        6.0 * 72f64.to_radians().sin(),
        3.0 + 3.0 * 36f64.to_radians().cos(),
    );
    let (aw, ah) = (240.0 - 48.0, f64::from(legend_top) - 48.0);
    let scale = (aw / bw).min(ah / bh);
    let box_mid_y = 5.0 + (3.0 - 3.0 * 36f64.to_radians().cos()) / 2.0;
    let cy = 24.0 + ah / 2.0 + (box_mid_y - 5.0) * scale;
    let (cx, cy) = (120, cy.round() as u32);
    assert!(
        close(px(&img, cx, cy), render::CENTER, 10),
        "centre at ({cx}, {cy}): {:?}",
        px(&img, cx, cy)
    );
    // The rotation-order marker: five ticks on a circle around the centre, in the centre's
    // colour, none on the opposite side of a tick (5 is odd).
    let tick_r = (9..60u32)
        .find(|&d| close(px(&img, cx + d, cy), render::CENTER, 10))
        .expect("a tick on the +x side");
    assert!(
        !close(px(&img, cx - tick_r, cy), render::CENTER, 10),
        "no tick at 180°"
    );
    let svg = render::detection_svg(&scene, &options).unwrap();
    assert!(svg.contains("group D5") && svg.contains("tolerance 0.1"));
}

#[test]
fn paper_shape_golden() {
    let shape = valid(&read_shape_file(&format!("{PAPER}/building_2_windows.obj")));
    let scene = ShapeScene {
        shape,
        show_vertices: true,
        show_labels: false,
    };
    let png = render::shape_png(&scene, &RenderOptions::new(240, 200)).unwrap();
    let img = golden("building_2_windows", &png);
    assert_eq!(img.dimensions(), (240, 200));
}

#[test]
fn bad_scenes_and_options_are_errors() {
    let o = RenderOptions::new(100, 100);
    assert!(matches!(
        render::shape_png(&ShapeScene::default(), &RenderOptions::new(0, 10)),
        Err(render::RenderError::Option(_))
    ));
    assert!(render::shape_png(&ShapeScene::default(), &RenderOptions::new(16385, 10)).is_err());
    let mut scene = house_scene();
    scene.axis_direction = DVec2::ZERO;
    assert!(matches!(
        render::symmetrization_png(&scene, Layout::Overlay, &o),
        Err(render::RenderError::BadAxis { index: 0 })
    ));
    let mut scene = house_scene();
    scene.contracted_edges = vec![12];
    assert!(matches!(
        render::symmetrization_svg(&scene, Layout::Overlay, &o),
        Err(render::RenderError::EdgeOutOfRange {
            edge: 12,
            edge_count: 12
        })
    ));
    let mut scene = house_scene();
    scene.output.rings.pop();
    assert!(matches!(
        render::symmetrization_png(&scene, Layout::SideBySide, &o),
        Err(render::RenderError::ShapeMismatch { .. })
    ));
    // An empty detection draws an empty picture, not an error.
    let empty = render::detection_png(&DetectionScene::default(), &o).unwrap();
    assert_eq!(decode(&empty).dimensions(), (100, 100));
}

#[test]
fn golden_comparison_catches_a_moved_or_thickened_shape() {
    // The tolerance absorbs anti-aliasing noise but not a real change of the picture.
    let draw = |c: DVec2, o: &RenderOptions| {
        let shape = Shape::new(vec![square(c, 2.0), square(DVec2::new(-6.0, -6.0), 0.01)]);
        decode(&render::shape_png(&ShapeScene::new(shape), o).unwrap())
    };
    let o = opts(120, 120, 10);
    let base = draw(DVec2::ZERO, &o);
    assert_eq!(bad_pixels(&base, &draw(DVec2::ZERO, &o)), 0);
    let moved = draw(DVec2::new(0.3, 0.0), &o);
    let limit = MAX_BAD_FRACTION * 120.0 * 120.0;
    assert!(bad_pixels(&base, &moved) as f64 > limit, "a 0.3-unit move");
    let mut thicker = o.clone();
    thicker.line_width = 4.0;
    let thick = draw(DVec2::ZERO, &thicker);
    assert!(bad_pixels(&base, &thick) as f64 > limit, "thicker outlines");
}
