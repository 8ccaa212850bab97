//! One module per subcommand.

pub mod convert;
pub mod detect;
pub mod detect_approx;
pub mod detect_exact;
pub mod detect_exact3d;
pub mod info;
pub mod miqp;
pub mod rectify;
pub mod render;
pub mod symmetrize;
