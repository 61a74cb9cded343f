#!/usr/bin/env bash
# Builds the explorer for the browser: a static site in dist/web/ (index.html, the .wasm, its
# JavaScript glue, a favicon and the guide as a web book in guide/) that any static host serves
# as it is.
#
#   scripts/build-web.sh
#   python3 -m http.server -d dist/web 8000    # then open http://127.0.0.1:8000
#
# It installs what it needs from the registries: the wasm32-unknown-unknown target through
# rustup, and wasm-bindgen-cli at exactly the version of the wasm-bindgen crate in Cargo.lock
# (the two must match), through cargo; and binaryen's wasm-opt from npm (see below).
set -euo pipefail
cd "$(dirname "$0")/.."

target=wasm32-unknown-unknown
out=dist/web
name=terminator-explorer

if ! rustup target list --installed | grep -qx "$target"; then
    echo "build-web: installing the $target target" >&2
    rustup target add "$target"
fi

# The wasm-bindgen version Cargo.lock pins: the CLI must be the same.
want=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [ -z "$want" ]; then
    echo "build-web: no wasm-bindgen in Cargo.lock" >&2
    exit 1
fi
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ]; then
    echo "build-web: installing wasm-bindgen-cli $want (found: ${have:-none})" >&2
    # Not --locked: the CLI's own lock file names crate versions a registry mirror may lack.
    # Built as a tool, never linted: a clippy-driver wrapper set for this build (CI sets one)
    # is not handed to it. Optimised at level 1 without link-time optimisation: the same output
    # in the same second, and a cold build of 2½ minutes instead of 3 on two cores.
    env -u RUSTC_WORKSPACE_WRAPPER -u CLIPPY_ARGS \
        CARGO_PROFILE_RELEASE_OPT_LEVEL=1 CARGO_PROFILE_RELEASE_LTO=false \
        CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 CARGO_PROFILE_RELEASE_DEBUG=false \
        cargo install wasm-bindgen-cli --version "$want"
fi

# WEB_PROFILE=web-check builds the same site without link-time optimisation, in a third of the
# time and a fifth larger gzipped: CI's check of how the site behaves (Cargo.toml).
profile=${WEB_PROFILE:-web}
case "$profile" in
    web | web-check) ;;
    *) echo "build-web: WEB_PROFILE is $profile; it may be web (the default) or web-check" >&2; exit 2 ;;
esac
cargo build --profile "$profile" --locked --target "$target" --bin "$name"
wasm="${CARGO_TARGET_DIR:-target}/$target/$profile/$name.wasm"

# Written beside the site and swapped in whole, so a failed build never leaves half a site.
stage=$(mktemp -d dist/.web.XXXXXX 2>/dev/null || { mkdir -p dist && mktemp -d dist/.web.XXXXXX; })
trap 'rm -rf "$stage"' EXIT
wasm-bindgen --target web --no-typescript --out-dir "$stage" --out-name "$name" "$wasm"
# wasm-opt (binaryen, pinned in web/package.json) shrinks the wasm by a tenth in a minute and a
# quarter: -O1, whose output gzips smaller than -Os's, in a third of its time (README). It
# comes from the npm registry: without npm, or with WASM_OPT=0 (a quicker build while working
# on the site), the site is the same, only larger.
if [ "${WASM_OPT:-1}" = 0 ]; then
    echo "build-web: WASM_OPT=0, so no wasm-opt" >&2
elif command -v npm >/dev/null; then
    [ -x web/node_modules/.bin/wasm-opt ] || npm ci --prefix web --no-audit --no-fund >/dev/null
    # The features Rust's wasm32 target enables by default.
    web/node_modules/.bin/wasm-opt -O1 --enable-bulk-memory --enable-nontrapping-float-to-int \
        --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
        "$stage/${name}_bg.wasm" -o "$stage/${name}_bg.wasm"
else
    echo "build-web: npm not found, so no wasm-opt: the wasm is about a tenth larger" >&2
fi
cp web/index.html web/favicon.png "$stage/"
# The guide goes where the site goes: Help → Guide for this view opens guide/ beside the page.
bash scripts/build-guide.sh "$stage/guide" >&2
rm -rf "$out"
chmod 755 "$stage"
mv "$stage" "$out"
trap - EXIT
size=$(stat -c %s "$out/${name}_bg.wasm")
echo "build-web: wrote $out ($(( size / 1024 )) KiB of wasm)"
