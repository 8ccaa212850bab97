//! A wasm-safe clock for time limits (`std::time::Instant` panics on wasm32-unknown-unknown).
//!
//! Time limits are never the only limit: every long computation also takes a deterministic
//! node or iteration limit, so tests do not depend on machine speed.

use web_time::Instant;

/// Measures elapsed time and tells whether an optional time limit has passed.
#[derive(Clone, Copy, Debug)]
pub struct Deadline {
    start: Instant,
    limit_s: Option<f64>,
}

impl Deadline {
    /// Starts now; `limit_s = None` never expires.
    pub fn new(limit_s: Option<f64>) -> Self {
        Self {
            start: Instant::now(),
            limit_s,
        }
    }

    /// No limit.
    pub fn unlimited() -> Self {
        Self::new(None)
    }

    /// Seconds since start.
    pub fn elapsed_s(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }

    /// Milliseconds since start.
    pub fn elapsed_ms(&self) -> f64 {
        self.elapsed_s() * 1e3
    }

    /// Whether the limit has passed.
    pub fn expired(&self) -> bool {
        self.limit_s.is_some_and(|l| self.elapsed_s() >= l)
    }

    /// Seconds left (`None` = unlimited), never negative.
    pub fn remaining_s(&self) -> Option<f64> {
        self.limit_s.map(|l| (l - self.elapsed_s()).max(0.0))
    }
}
