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
# A caption strip over each panel (ImageMagick from .ci/install-deps.sh, DejaVu Sans).
pic=$(ls "$out"/*-side-by-side.png)
third=$(( ($(identify -format %w "$pic") + 8) / 3 ))
convert "$pic" -background 'rgb(40,40,40)' -gravity north -splice 0x28 \
  -font DejaVu-Sans -fill white -pointsize 15 -gravity northwest \
  -annotate +8+6 'terminator-explorer, --renderer cycles' \
  -annotate +$((third + 8))+6 "Blender 4.5 LTS's Cycles" \
  -annotate +$((2 * third + 8))+6 'difference: red tool, blue Cycles (full at 5 %%)' \
  screenshots/parity-cycles.png
echo "wrote screenshots/parity-cycles.png"
