#!/usr/bin/env bash
# Builds the browser page and the Node test package of symwasm.
#
#   crates/symwasm/build.sh            # -> crates/symwasm/www/pkg/ (page), target/symwasm/node/ (Node)
# (target/ is $CARGO_TARGET_DIR when set.)
#
# Needs wasm-bindgen-cli at exactly the wasm-bindgen version in Cargo.lock (ci.sh installs it).
# wasm-opt runs only from npm's binaryen (SYMWASM_NPM/node_modules/.bin/wasm-opt): Debian's
# binaryen package silently breaks wasm-bindgen output, so it is never used.
#
# The page uses `--target no-modules` plus the wasm inlined as base64 in a classic script,
# so it also works when index.html is opened from file:// (ES modules and fetch() of a .wasm
# are blocked there).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
npm_dir=${SYMWASM_NPM:-$HOME/.cache/symwasm-npm}
target=${CARGO_TARGET_DIR:-$root/target}
cd "$root"

cargo build -p symwasm --target wasm32-unknown-unknown --profile wasm-release
wasm=$target/wasm32-unknown-unknown/wasm-release/symwasm.wasm
pkg=$here/www/pkg
node_pkg=$target/symwasm/node
rm -rf "$pkg" "$node_pkg"
mkdir -p "$pkg" "$node_pkg"
wasm-bindgen --target no-modules --no-typescript --out-dir "$pkg" "$wasm"
wasm-bindgen --target nodejs --no-typescript --out-dir "$node_pkg" "$wasm"

opt="$npm_dir/node_modules/.bin/wasm-opt"
if [ -x "$opt" ]; then
  # npm's wasm-opt is slow (~1 minute here): run it once per distinct input, cached by hash
  # under target/ (both wasm-bindgen targets emit the same module; checked below).
  cache=$target/symwasm/wasm-opt-cache
  mkdir -p "$cache"
  for f in "$pkg/symwasm_bg.wasm" "$node_pkg/symwasm_bg.wasm"; do
    key=$(cat "$f" <("$opt" --version) | sha256sum | cut -c1-32)
    if [ ! -f "$cache/$key.wasm" ]; then
      # The features rustc enables by default for wasm32-unknown-unknown.
      "$opt" -Oz --enable-bulk-memory --enable-sign-ext --enable-nontrapping-float-to-int \
        --enable-mutable-globals --enable-multivalue --enable-reference-types -o "$cache/$key.tmp" "$f"
      mv "$cache/$key.tmp" "$cache/$key.wasm"
    fi
    cp "$cache/$key.wasm" "$f"
  done
  echo "wasm-opt: $("$opt" --version)"
else
  echo "wasm-opt: not found at $opt (npm binaryen), skipped"
fi

# The wasm as base64 in a classic script, and the bundled samples, for file:// use.
# The paper's shapes come along when the shared data folder is next to the repo.
node "$here/tools/embed.mjs" "$pkg/symwasm_bg.wasm" "$pkg/symwasm_bg.wasm.js" "$pkg/samples.js" \
  "$root/assets" "$root/../shared/data/paper"

raw=$(stat -c %s "$pkg/symwasm_bg.wasm")
gz=$(gzip -9 -c "$pkg/symwasm_bg.wasm" | wc -c)
echo "symwasm_bg.wasm: $raw bytes raw, $gz bytes gzipped"
