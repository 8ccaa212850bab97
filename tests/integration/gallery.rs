//! The footprint gallery (`docs/img/gallery/`, made by `examples/gallery.rs`) is what the
//! current code renders: every picture is re-rendered and compared pixel by pixel, so that a
//! change in the symmetrizer's output shows as a changed picture someone looks at.

#[path = "../../examples/gallery.rs"]
mod make_gallery;

use crate::support::data::ROOT;
use crate::support::pixels::{decode, differing};

#[test]
fn every_gallery_picture_is_current() {
    let files = make_gallery::footprint_files(ROOT);
    assert_eq!(files.len(), 60);
    let index = std::fs::read_to_string(format!("{ROOT}/{}/README.md", make_gallery::GALLERY))
        .expect("docs/img/gallery/README.md: run `cargo run --release --example gallery`");
    let mut stale = Vec::new();
    for (stem, path) in files {
        let (png, row) = make_gallery::picture(&stem, &path);
        let file = format!("{ROOT}/{}/{stem}.png", make_gallery::GALLERY);
        let on_disk = std::fs::read(&file).unwrap_or_else(|e| panic!("{file}: {e}"));
        // Anti-aliasing may differ in the last bit between platforms; a changed output moves
        // whole edges.
        let (a, b) = (decode(&png), decode(&on_disk));
        if a.dimensions() != b.dimensions() || differing(&a, &b, 8) > 20 || !index.contains(&row) {
            stale.push(stem);
        }
    }
    assert!(
        stale.is_empty(),
        "stale gallery pictures {stale:?}: run `cargo run --release --example gallery` and look at them"
    );
}
