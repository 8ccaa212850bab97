//! Rendering speed: a 1000-edge shape at 1024×1024 must draw in < 50 ms (issue 7).
//!
//! `cargo bench --bench render`. Benchmarks the whole path a user waits for — display list,
//! tiny-skia rasterisation and PNG encoding — plus the raster alone, the SVG and a
//! side-by-side symmetrization picture of the same shape with 500 coloured pairs.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec2;
use std::hint::black_box;
use symcore::render::{self, Layout, Legend, RenderOptions, ShapeScene, SymmetrizationScene};
use symcore::{Ring, Shape};

/// A wavy ring of `n` vertices around `c` (a star-like outline, like a detailed building).
fn wavy(n: usize, c: DVec2, r: f64, waves: f64) -> Vec<DVec2> {
    (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            let rr = r * (1.0 + 0.15 * (waves * t).sin() + 0.03 * (7.0 * waves * t).cos());
            c + rr * DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

/// 1000 edges: an outer ring of 800 and two holes of 100 each.
fn shape_1000() -> Shape {
    let s = Shape::new(vec![
        Ring::closed(wavy(800, DVec2::ZERO, 10.0, 12.0)),
        Ring::closed(wavy(100, DVec2::new(-3.0, 0.0), 2.0, 5.0)),
        Ring::closed(wavy(100, DVec2::new(3.0, 0.0), 2.0, 5.0)),
    ]);
    assert_eq!(s.edge_count(), 1000);
    s
}

fn bench(c: &mut Criterion) {
    let shape = shape_1000();
    let options = RenderOptions::new(1024, 1024);
    let scene = ShapeScene {
        show_vertices: true,
        ..ShapeScene::new(shape.clone())
    };
    c.bench_function("shape_png 1000 edges 1024x1024", |b| {
        b.iter(|| render::shape_png(black_box(&scene), &options).unwrap())
    });
    c.bench_function("shape_pixmap 1000 edges 1024x1024", |b| {
        b.iter(|| render::shape_pixmap(black_box(&scene), &options).unwrap())
    });
    c.bench_function("shape_svg 1000 edges", |b| {
        b.iter(|| render::shape_svg(black_box(&scene), &options).unwrap())
    });
    let moved = Shape::new(
        shape
            .rings
            .iter()
            .map(|r| Ring::closed(r.points.iter().map(|p| *p * 1.01).collect()))
            .collect(),
    );
    let sym = SymmetrizationScene {
        input: shape,
        output: moved,
        pairs: (0..500).map(|i| [i, 999 - i]).collect(),
        axis_point: DVec2::ZERO,
        axis_direction: DVec2::Y,
        contracted_edges: vec![0, 400],
        orbits: vec![],
        extra_axes: vec![],
        center: None,
        draw_axis: true,
        legend: Legend {
            angle_deg: 90.0,
            lambda: 0.1,
            pairs: 500,
            edges: 1000,
            deformation: 1.5,
        },
    };
    c.bench_function(
        "symmetrization_png side-by-side 1000 edges 1024x1024",
        |b| {
            b.iter(|| {
                render::symmetrization_png(black_box(&sym), Layout::SideBySide, &options).unwrap()
            })
        },
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
