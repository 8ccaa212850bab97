//! The integration tests that live in one binary, one module per area (add a new area as a
//! module here, not as a new `tests/*.rs` file).

// Feature layers: batches, GeoJSONSeq, GeoPackage, geographic frames.
mod gis;
