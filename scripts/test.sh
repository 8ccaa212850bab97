#!/usr/bin/env bash
# The project's test command (named in the README): every unit, integration and doc test.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace "$@"
# The reference optima of the shapes that take seconds to solve (Great_bell, sofa, building,
# the 192-edge gear): the reference test in release, where those run (debug builds skip them).
cargo test --release -p symcore --test symmetrize_reference
