#!/usr/bin/env bash
# Builds the guide (docs/) as a web book with mdBook, into dist/guide/ (or the folder given):
# the same pages the code host shows, with a table of contents, search and print view. The
# window's Help → Guide for this view opens it; scripts/build-web.sh puts it in the site.
#
#   scripts/build-guide.sh [OUT]        # then open dist/guide/index.html
#
# The pages link to pictures and files outside docs/ (../screenshots/, ../techniques/, the
# project's README), which a book only carries when they are inside its sources: so the book
# is built from a copy of docs/ with those beside it, and the links rewritten to them. The
# Markdown in docs/ stays what the code host shows. mdBook is installed from crates.io at the
# version below (without its server and file watcher, which building needs neither of).
set -euo pipefail
cd "$(dirname "$0")/.."

version=0.5.4
out=${1:-dist/guide}

have=$(mdbook --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "v$version" ]; then
    echo "build-guide: installing mdbook $version (found: ${have:-none})" >&2
    # Built as a tool, never linted (see build-web.sh), optimised at level 1: a cold build of
    # about 1¼ minutes on two cores.
    env -u RUSTC_WORKSPACE_WRAPPER -u CLIPPY_ARGS \
        CARGO_PROFILE_RELEASE_OPT_LEVEL=1 CARGO_PROFILE_RELEASE_LTO=false \
        CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 CARGO_PROFILE_RELEASE_DEBUG=false \
        cargo install mdbook --version "$version" --locked --no-default-features --features search
fi

stage=$(mktemp -d)
built=$(mktemp -d "$(dirname "$out")/.guide.XXXXXX" 2>/dev/null || {
    mkdir -p "$(dirname "$out")" && mktemp -d "$(dirname "$out")/.guide.XXXXXX"
})
trap 'rm -rf "$stage" "$built"' EXIT

mkdir -p "$stage/src"
cp docs/*.md "$stage/src/"
cp -r screenshots techniques "$stage/src/"
cp README.md "$stage/src/project.md"
# Links out of docs/ point at the copies beside the pages; the project's README, now a page
# of the book, has its links into docs/ and screenshots/ made relative to it.
sed -i -e 's#](\.\./README\.md#](project.md#g' -e 's#](\.\./\(screenshots\|techniques\)/#](\1/#g' \
    "$stage"/src/*.md
sed -i -e 's#](docs/#](#g' -e 's#](\(ARCHITECTURE\|CONTRIBUTING\)\.md[^)]*)#](\1.md)#g' \
    "$stage/src/project.md"
# The guide's front page, README.md, is the book's index.
sed -i -e 's#](README\.md#](index.md#g' "$stage"/src/*.md
# The developer documents stay on the code host: in the book their links name the file.
sed -i -e 's#\[\([^]]*\)\](\(ARCHITECTURE\|CONTRIBUTING\|python/README\)\.md)#\1 (`\2.md` in the checkout)#g' \
    "$stage/src/project.md"

cat > "$stage/book.toml" <<'TOML'
[book]
title = "terminator-explorer: the guide"
language = "en"
src = "src"

[output.html]
default-theme = "navy"
preferred-dark-theme = "navy"
no-section-label = true
TOML

mdbook build "$stage" --dest-dir "$built/book" >&2
rm -rf "$out"
chmod 755 "$built/book"
mv "$built/book" "$out"
echo "build-guide: wrote $out ($(find "$out" -name '*.html' | wc -l) pages)"
