//! Polygon symmetrization (Huang, Stoter, Nan, CAD 2023): make a shape exactly mirror
//! symmetric while changing it as little as possible.
pub mod frame;
pub mod hypotheses;
pub mod oracle;
pub mod solve;
