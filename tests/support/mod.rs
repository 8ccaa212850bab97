//! Helpers shared by the integration tests (`tests/integration/`), one of each:
//!
//! | module | what it is for |
//! |---|---|
//! | [`data`] | where the data folders are, and the project's own readers for their files |
//! | [`cli`] | the `sym` command line run in-process, and scratch files |
//! | [`oracles`] | brute-force answers on small inputs, each independent of the code it checks |
//! | [`planted`] | matrix groups from generators, random rigid motions, planted orbits |
//! | [`compare`] | float closeness and bit-exact views of shapes and point sets |
//! | [`pixels`] | decoding PNGs and counting differing pixels |
//! | [`threads`] | running a closure on a thread pool of a chosen size |
//!
//! The shape generators that benches and examples share too stay in the root package
//! (`symmetry::fixtures`).

pub mod cli;
pub mod compare;
pub mod data;
pub mod oracles;
pub mod pixels;
pub mod planted;
pub mod threads;
