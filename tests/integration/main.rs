//! The integration tests of the workspace, one binary with one module per area (add a new
//! area as a module here, not as a new `tests/*.rs` file). Shared helpers live in
//! `tests/support/` (one of each: readers, CLI runner, oracles, pixel compare, ...); the
//! data in `tests/bad_inputs/`, `tests/golden/`, `assets/` and `../shared/`.
//!
//! Run one area with a filter: `cargo test --test integration approx::`.
//!
//! Two test targets stay outside this binary: symcore's `symmetrize_reference` (the slow
//! reference optima, run in release by `scripts/test.sh` on symcore alone) and symcli's
//! `stdin` (it starts the `sym` binary, which only symcli's own tests can name).

#[path = "../support/mod.rs"]
mod support;

// Input: formats, validation, the bundled assets.
mod assets;
mod bad_input;
mod formats;
mod formats_fuzz;

// The command line around every engine.
mod cli;

// Exact and approximate detection, and where they agree.
mod approx;
mod approx_cli;
mod detectors_agree;
mod exact3d;
mod exact3d_cli;
mod exact_cli;
mod labels_cli;
mod molecules;

// Symmetrization and the MIQP solver under it.
mod groups;
mod miqp;
mod miqp_cli;
mod sweep;
mod symmetrize;
mod symmetrize_cli;

// Feature layers: batches, GeoJSONSeq, GeoPackage, geographic frames.
mod gis;

// Valid output on building footprints.
mod footprints;
mod valid_output;

// The footprint gallery's pictures are current.
mod gallery;

// Pictures.
mod render;
mod render_cli;
