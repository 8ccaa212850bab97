#!/usr/bin/env bash
# CI for the Python package (called by .ci/run; runnable by hand): a venv of its own
# (created once, reused: idempotent), the package installed the way users do
# (`pip install ./crates/sympy`), then its pytest suite (with the `sym` binary for the
# GeoPackage/GeoJSONSeq round trips) and fmt/clippy of the Rust half (it is outside the
# cargo workspace, so the workspace's checks do not see it).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
venv=${SYM_PY_VENV:-$root/target/venv-sympy}
py=$venv/bin/python
if [ ! -x "$py" ]; then
  python3 -m venv "$venv"
fi
"$py" -m pip install -q --upgrade pip
# Its dependencies and the tests' (no-ops when present), then the package itself, rebuilt
# from this checkout (one wheel build; --no-deps: they are all there).
"$py" -m pip install -q shapely numpy pytest geopandas pyogrio dask-geopandas distributed
"$py" -m pip install -q --force-reinstall --no-deps ./crates/sympy
cargo fmt --manifest-path crates/sympy/Cargo.toml -- --check
cargo clippy --manifest-path crates/sympy/Cargo.toml -- -D warnings
# The CLI the layer tests run: the release binary (the GeoJSONSeq test symmetrizes 17,000
# features).
cargo build --release -p symcli
export SYM_BIN=$root/target/release/sym
cd crates/sympy
"$py" -m pytest -q tests
