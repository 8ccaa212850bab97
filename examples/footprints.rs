//! Writes synthetic building footprints as GeoJSON (see `symmetry::footprints`):
//! `cargo run --release --example footprints -- N [--geographic] > city.geojson`.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n = args.first().and_then(|a| a.parse().ok()).unwrap_or(300);
    let geographic = args.iter().any(|a| a == "--geographic");
    println!("{}", symmetry::footprints::collection(n, 17, geographic));
}
