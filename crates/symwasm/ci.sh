#!/usr/bin/env bash
# CI for symwasm (called by .ci/run with the log folder): installs what is missing
# (idempotently), builds the page and the Node package, runs the Node test against the native
# CLI and the headless-Chromium page test. Screenshots go to the log folder.
#
#   bash crates/symwasm/ci.sh [LOG_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
logs=$(mkdir -p "${1:-$root/ci-logs}" && cd "${1:-$root/ci-logs}" && pwd)
export SYMWASM_NPM=${SYMWASM_NPM:-$HOME/.cache/symwasm-npm}
target=${CARGO_TARGET_DIR:-$root/target}
cd "$root"

section() { echo "--- $* ($SECONDS s)"; }

section "installs"
rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
# wasm-bindgen-cli must match the wasm-bindgen crate in Cargo.lock exactly.
want=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ]; then
  echo "installing wasm-bindgen-cli $want (have: ${have:-none}); takes ~5 minutes"
  cargo install wasm-bindgen-cli --version "=$want"
fi
echo "wasm-bindgen $want"
if [ ! -x /usr/bin/chromium ]; then
  apt-get update
  apt-get install -y --no-install-recommends chromium
fi
# npm packages in a cache folder outside the repo.
if [ ! -d "$SYMWASM_NPM/node_modules/playwright-core" ] || [ ! -d "$SYMWASM_NPM/node_modules/binaryen" ]; then
  mkdir -p "$SYMWASM_NPM"
  npm install --no-save --no-audit --no-fund --prefix "$SYMWASM_NPM" playwright-core@1.66 binaryen@132
fi

section "build"
bash "$here/build.sh"
# The test profile: `cargo test --workspace` (run before this in .ci/run) has built it already.
cargo build --profile test -p symcli --bin sym
export SYM_BIN=$target/debug/sym SYM_ROOT=$root SYMWASM_NODE=$target/symwasm/node
[ -d "$root/../shared/data" ] && export SYM_SHARED=$root/../shared/data

section "node test"
node --test "$here/tests/wasm_api.test.mjs"

section "browser test"
server_log=$logs/symwasm-http.log
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; fi
}
trap cleanup EXIT
python3 -u -m http.server 0 --bind 127.0.0.1 --directory "$here/www" >"$server_log" 2>&1 &
server_pid=$!
port=""
for _ in $(seq 50); do
  port=$(sed -n 's/.*port \([0-9]*\).*/\1/p' "$server_log" | head -n1)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "http.server did not start"; cat "$server_log"; exit 1; }
# playwright closes Chromium itself (also on failure, in its finally); the timeout bounds a hang.
PLAYWRIGHT_CORE=$SYMWASM_NPM/node_modules/playwright-core \
  timeout 180 node "$here/tests/browser.mjs" "http://127.0.0.1:$port/index.html" "file://$here/www/index.html" "$logs"
echo "screenshots: $logs/symwasm-page.png $logs/symwasm-drawn.png"
section "done"
