#!/usr/bin/env bash
# screenshots/parity-cycles.png and screenshots/parity-mitsuba.png: the tool beside Blender 4.5
# LTS's Cycles, and beside Mitsuba 3.9, on the normal-mapped sphere of the parity suite
# (tests/parity) under grazing light, with their difference, at 192² and 128 and 256 samples;
# screenshots/parity-cycles-scene.png: a file scene (its camera, sun, base colour texture and
# normal map, read by `render --scene` and by Blender's glTF importer) in colour.
# Needs the suite's Python packages: python3 -m pip install -r tests/parity/requirements.txt
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --quiet --bin terminator-explorer
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# shot RENDERER SPP SCENE LABEL FILE [TOOL]: one scene of the suite at SPP (which the suite scales
# per renderer: Mitsuba's rows render at 4×), captioned, into screenshots/FILE.
shot() {
  local renderer=$1 spp=$2 scene=$3 label=$4 file=$5
  local tool=${6:-"terminator-explorer, --renderer $renderer"}
  rm -rf "$out/$renderer"
  python3 tests/parity/run.py target/debug/terminator-explorer --size 192 --spp "$spp" \
    --renderer "$renderer" --only "$scene" --pictures --out "$out/$renderer" | grep -v WARN
  # A caption strip over each panel (ImageMagick from .ci/install-deps.sh, DejaVu Sans).
  local pic third
  pic=$(ls "$out/$renderer"/*-side-by-side.png)
  third=$(( ($(identify -format %w "$pic") + 8) / 3 ))
  convert "$pic" -background 'rgb(40,40,40)' -gravity north -splice 0x28 \
    -font DejaVu-Sans -fill white -pointsize 15 -gravity northwest \
    -annotate +8+6 "$tool" \
    -annotate +$((third + 8))+6 "$label" \
    -annotate +$((2 * third + 8))+6 "difference: red tool, blue renderer (full at 5 %%)" \
    "screenshots/$file"
  echo "wrote screenshots/$file"
}

shot cycles 128 "normal map, grazing, correction on" "Blender 4.5 LTS's Cycles" parity-cycles.png
shot cycles 128 "file scene: base colour texture, normal map" \
  "Cycles, the same GLB through Blender's importer" parity-cycles-scene.png \
  "terminator-explorer render --scene"
shot mitsuba 64 "normal map, grazing, shadowing on" "Mitsuba 3.9 (scalar_rgb)" parity-mitsuba.png
