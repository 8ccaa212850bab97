//! The shared corpus of issue 19 (placeholder filled in below).
