//! Exact 3D symmetry (polyhedra and 3D point sets without an axis), one test binary:
//! [`acceptance`] — known groups under random motions and rounding, perturbations, the
//! brute-force oracle, bad input; [`cli`] — `sym detect` and `sym info` on 3D input;
//! [`corpus`] — the approximate detector agrees with the exact one on the same vertex sets.

mod acceptance;
mod cli;
mod corpus;
