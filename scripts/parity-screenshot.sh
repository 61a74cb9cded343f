#!/usr/bin/env bash
# screenshots/parity-cycles.png: the tool and Blender 4.5 LTS's Cycles on the normal-mapped
# sphere of the parity suite (tests/parity), and their difference, at 192² and 128 samples.
# Needs the suite's Python packages: python3 -m pip install -r tests/parity/requirements.txt
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --quiet --bin terminator-explorer
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 tests/parity/run.py target/debug/terminator-explorer --size 192 --spp 128 \
  --only "normal map, grazing, correction on" --pictures --out "$out"
cp "$out"/*-side-by-side.png screenshots/parity-cycles.png
echo "wrote screenshots/parity-cycles.png"
