#!/usr/bin/env bash
# The project's test command (named in the README): every unit, integration and doc test.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace "$@"
