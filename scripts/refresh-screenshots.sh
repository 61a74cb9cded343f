#!/usr/bin/env bash
# Regenerates every picture in screenshots/: the app views (egui_kittest snapshots, rendered
# headless through wgpu), the CLI's figures and sphere rows. Open them afterwards and look.
# (The example maps in assets/ come from scripts/make-example-maps.py, the meshes from
# scripts/make-example-meshes.py.)
set -euo pipefail
cd "$(dirname "$0")/.."
UPDATE_SNAPSHOTS=force cargo test --test ui snapshots
cargo run --release -- figure --out screenshots/figure-1.png
cargo run --release -- figure --out screenshots/figure-1-shaded.png --quantity shaded --colormap magma
cargo run --release -- figure --out screenshots/compare-dreamworks-chiang.png --compare dreamworks,chiang
cargo run --release -- figure --out screenshots/figure-window-band.png --compare dreamworks,chiang --preset moonray --window 0.18:0.22,1.32:1.40 --panel-size 320
# The same figure as PDF, rendered by poppler (cairo) at twice its size: its text stays sharp.
band_pdf=$(mktemp -d)
cargo run --release -- figure --out "$band_pdf/band.pdf" --compare dreamworks,chiang --preset moonray --window 0.18:0.22,1.32:1.40 --panel-size 320
pdftocairo -png -r 192 -singlefile "$band_pdf/band.pdf" screenshots/figure-window-band-pdf
rm -rf "$band_pdf"
cargo run --release -- sphere --row --out screenshots/spheres-bumps.png
cargo run --release -- sphere --row --out screenshots/spheres-rivets.png --normal-map assets/rivets-normal.png --map-tiles 2 --no-close-up
cargo run --release -- sphere --row --out screenshots/spheres-plane.png --surface plane --normal-map assets/rivets-normal.png --no-close-up
cargo run --release -- sphere --row --out screenshots/spheres-lowpoly.png --surface lowpoly --segments 10 --light=-70,20
cargo run --release -- sphere --row --out screenshots/spheres-tilt.png --surface tilt --strength 40 --specular 0.3
cargo run --release -- render --mesh assets/icosphere-2.obj --row --out screenshots/mesh-icosphere-plain.png --camera 0,0 --light 80,10 --size 320
cargo run --release -- render --mesh assets/icosphere-2.obj --row --out screenshots/mesh-icosphere-offset.png --camera 0,0 --light 80,10 --size 320 --geometry-offset
cargo run --release -- render --mesh assets/rivets-sphere.glb --row --out screenshots/mesh-rivets.png --size 320
cargo run --release -- render --scene assets/rivets-scene.glb --row --out screenshots/mesh-scene.png --size 320
cargo run --release -- render --mesh assets/box-on-plane.obj -t dreamworks --out screenshots/mesh-box.png --light=-40,35 --size 320 --spp 16
cargo run --release -- figure --out screenshots/figure-user.png --technique-file techniques/cosine-power.toml --param k=3 --compare user,chiang
# The handout, opened and screenshotted in headless Chromium: its first topics, and the claims.
handout=$(mktemp -d)
cargo run --release -- handout --out "$handout/lesson"
npm ci --prefix .ci/browser --no-audit --no-fund >/dev/null
node .ci/browser/check-page.mjs "$handout/lesson/index.html" "$handout/page.png" "$handout/page.pdf" 9
convert "$handout/page.png" -crop 1200x1900+0+0 +repage screenshots/handout.png
pdftocairo -png -r 60 -f 7 -l 7 -singlefile "$handout/page.pdf" screenshots/handout-claims-printed
rm -rf "$handout"
# The web build in headless Chromium: a Figure 1 link, and the page after files were dropped.
bash scripts/build-web.sh
node .ci/browser/check-web.mjs dist/web screenshots/web.png
