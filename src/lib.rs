//! Root package of the workspace: it owns the integration tests (one binary,
//! `tests/integration/`, with its helpers in `tests/support/`) and the criterion benches in
//! `benches/`. The library itself is `symcore`; the CLI is `symcli`.
//!
//! [`fixtures`] holds the shapes those tests, benches and examples share; [`fixtures3d`] the
//! polyhedra and 3D point sets of the exact 3D detector's tests and benches; [`footprints`]
//! makes synthetic building footprints for the GIS batch tests and benches; [`molecules`] the
//! small molecules with textbook point groups.

pub mod fixtures;
pub mod fixtures3d;
pub mod footprints;
pub mod molecules;
