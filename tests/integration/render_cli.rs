//! `sym render` from the command line: options reach the renderer, several inputs are
//! composed side by side, and bad arguments are typed errors with the documented exit codes.

use crate::support::cli::{scratch_path, sym_bytes as sym};
use crate::support::data::{read_shape_file, valid};
use crate::support::pixels::decode;
use image::RgbaImage;
use symcore::render::{self, RenderOptions, ShapeScene};

/// A channel may differ by this much between the CLI's picture and the library's.
const CHANNEL_TOLERANCE: u8 = 8;

const BUILDING: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/data/paper/building_2_windows.obj"
);
const TREE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/paper/tree.obj");

fn tmp(name: &str) -> String {
    scratch_path("render_cli", name)
}

fn load(path: &str) -> symcore::Shape {
    valid(&read_shape_file(path))
}

fn differing(a: &RgbaImage, b: &RgbaImage) -> usize {
    crate::support::pixels::differing(a, b, CHANNEL_TOLERANCE)
}

#[test]
fn png_matches_the_library_rendering_with_the_same_options() {
    let out = tmp("one.png");
    let render = |flags: &[&str]| {
        sym(&[&["render", BUILDING, "-o", out.as_str()][..], flags].concat()).unwrap();
        decode(&std::fs::read(&out).unwrap())
    };
    let got = render(&["--size", "300x200", "--vertices"]);
    assert_eq!(got.dimensions(), (300, 200));
    let scene = ShapeScene {
        show_vertices: true,
        ..ShapeScene::new(load(BUILDING))
    };
    let want = decode(&render::shape_png(&scene, &RenderOptions::new(300, 200)).unwrap());
    assert_eq!(differing(&got, &want), 0);
    // Without --vertices the picture differs (the dots are gone).
    let plain = render(&["--size", "300x200"]);
    assert!(differing(&plain, &want) > 50);
    // --size W is square; --background none is transparent in the corners.
    let sq = render(&["--size", "128", "--background", "none"]);
    assert_eq!(sq.dimensions(), (128, 128));
    assert_eq!(sq.get_pixel(0, 0).0[3], 0);
}

#[test]
fn svg_to_stdout_with_labels() {
    let svg = sym(&["render", BUILDING, "-o", "-", "--to", "svg", "--labels"]).unwrap();
    let svg = String::from_utf8(svg).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    let edges = load(BUILDING).edge_count();
    assert!(
        svg.contains(&format!(">{}</text>", edges - 1)),
        "last edge id"
    );
    assert!(svg.contains(&render::FILL.hex()));
}

#[test]
fn several_inputs_are_composed_side_by_side() {
    let out = tmp("two.png");
    sym(&["render", BUILDING, TREE, "-o", &out, "--size", "400x200"]).unwrap();
    let got = decode(&std::fs::read(&out).unwrap());
    assert_eq!(got.dimensions(), (400, 200));
    // Each half is the shape rendered alone at 200×200, except the title and the rule.
    for (i, path) in [BUILDING, TREE].into_iter().enumerate() {
        let alone = decode(
            &render::shape_png(&ShapeScene::new(load(path)), &RenderOptions::new(200, 200))
                .unwrap(),
        );
        let half = image::imageops::crop_imm(&got, 200 * i as u32, 0, 200, 200).to_image();
        let d = differing(&half, &alone);
        assert!(
            (20..600).contains(&d),
            "panel {i}: {d} pixels differ (title + rule only)"
        );
        // The titles are the file names, in the text colour, at the top left.
        let title_ink = (0..100)
            .flat_map(|x| (0..16).map(move |y| (x, y)))
            .filter(|&(x, y)| {
                half.get_pixel(x, y).0[..3] == [render::TEXT.r, render::TEXT.g, render::TEXT.b]
            })
            .count();
        assert!(title_ink > 30, "panel {i} title: {title_ink} pixels");
    }
    let svg =
        String::from_utf8(sym(&["render", BUILDING, TREE, "-o", "-", "--to", "svg"]).unwrap())
            .unwrap();
    assert_eq!(svg.matches("<svg").count(), 3, "outer + two panels");
    assert!(svg.contains("<svg x=\"0\" y=\"0\"") && svg.contains("<svg x=\"400\" y=\"0\""));
    assert!(svg.contains(">building_2_windows.obj</text>") && svg.contains(">tree.obj</text>"));
}

#[test]
fn bad_arguments_are_typed_errors() {
    let code = |args: &[&str]| sym(args).map(|_| 0).unwrap_or_else(|e| e.exit_code());
    assert_eq!(
        code(&["render", BUILDING, "-o", &tmp("x.jpg")]),
        2,
        "unknown extension"
    );
    assert_eq!(
        code(&["render", BUILDING, "-o", &tmp("x.png"), "--size", "0x10"]),
        2
    );
    assert_eq!(
        code(&["render", BUILDING, "-o", &tmp("x.png"), "--size", "big"]),
        2
    );
    assert_eq!(
        code(&[
            "render",
            BUILDING,
            "-o",
            &tmp("x.png"),
            "--line-width",
            "99"
        ]),
        2
    );
    assert_eq!(
        code(&[
            "render",
            BUILDING,
            TREE,
            BUILDING,
            "-o",
            &tmp("x.png"),
            "--size",
            "2"
        ]),
        2
    );
    assert_eq!(
        code(&["render", "/nonexistent/a.obj", "-o", &tmp("x.png")]),
        5
    );
    assert_eq!(
        code(&["render", BUILDING, "-o", "/nonexistent/dir/x.png"]),
        5
    );
}
