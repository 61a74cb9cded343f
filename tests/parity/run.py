"""The parity suite: every scene of `scenes.py` rendered by the tool (`render --renderer R`) and
by the renderer R itself — Blender's Cycles (`blender_cycles.py`) or Mitsuba 3
(`mitsuba3.py`) — compared pixel by pixel.

Usage: python3 tests/parity/run.py TOOL_BINARY [--size N] [--spp N] [--out DIR] [--only NAME]
       [--renderer cycles|mitsuba] [--pictures]

For each scene it prints one row: the share of surface pixels, and of terminator-band pixels,
whose radiance differs by more than 2 % of a fully lit pixel, the least-squares scale that
takes the tool's image to the renderer's, and both renders' times. Beside them, the same for
the renderer against itself with another seed: its noise floor. It exits 1 if any scene
breaks a bound:

- at most 0.5 % of surface pixels and 2 % of band pixels differ by more than 2 %;
- the fitted scale lies within 1 ± 0.005.

A surface pixel is one whose every sample lies on the mesh in both renders; a band pixel is a
surface pixel within 15° of the reference normal's horizon (|Ng·ωi| < sin 15°, Ng as the
profile reads it, from the tool's `framework.ng_wi` channel).
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import OpenEXR

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import scenes  # noqa: E402

TOLERANCE = 0.02
MAX_SURFACE = 0.005
MAX_BAND = 0.02
MAX_SCALE_ERROR = 0.005
BAND = math.sin(math.radians(15.0))
ALBEDO = 0.8
SAMPLES = {"cycles": (1, 1), "mitsuba": (4, 4)}
"""Each renderer's samples per pixel, the tool's and its own, as multiples of `--spp`. Cycles'
stratified samples at 64 leave under 1.3 % of band pixels 2 % apart between two seeds, and both
render at the suite's count. At 64, two seeds of Mitsuba leave 1.8 to 3.4 % of the box's pixels
apart with its stratified samplers (14.5 % with `independent`), above the bound, and the tool's
own sampling error on the box's grazing far edge is 0.85 % of pixels against a converged render:
both render at 4 times the count, where neither is left."""


def read_exr(path):
    """Every channel of every part of an EXR, by name (a part's name not prefixed), as float
    arrays with row 0 on top."""
    channels = {}
    with OpenEXR.File(path, separate_channels=True) as f:
        for part in f.parts:
            for name, channel in part.channels.items():
                channels[name.split(".", 1)[-1] if name.startswith("terminator.") else name] = (
                    np.asarray(channel.pixels, dtype=np.float64))
    return channels


def tool_render(tool, glb, scene, out, size, spp):
    if scene.stage is None:
        place = ["--mesh", glb, "--camera", "%g,%g" % scene.camera,
                 "--light", "%g,%g" % scene.light]
    else:
        place = ["--scene", glb]
    args = [tool, "render", *place, "-t", scene.technique, "--renderer", scene.renderer,
            "--size", str(size), "--spp", str(spp), "--out", out]
    if scene.geometry_offset > 0:
        args += ["--geometry-offset", str(scene.geometry_offset)]
    if scene.technique == "shading-offset":
        args += ["--offset", str(scene.shading_offset)]
    start = time.perf_counter()
    done = subprocess.run(args, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit("the tool failed on %s: %s" % (scene.name, done.stderr.strip()))
    return seconds


def compare(ours, theirs, band_source, lit=ALBEDO):
    """The suite's numbers for image `ours` against `theirs` (linear radiance, alpha), where
    `lit` is a fully lit pixel's radiance (albedo · 2^0 · cos 0 under the tool's light)."""
    a, alpha_a = ours
    b, alpha_b = theirs
    surface = (alpha_a > 0.999) & (alpha_b > 0.999)
    band = surface & (np.abs(band_source) < BAND)
    differs = np.abs(a - b) > TOLERANCE * lit
    share = lambda mask: float(differs[mask].mean()) if mask.any() else 0.0  # noqa: E731
    denom = float((a[surface] ** 2).sum())
    scale = float((a[surface] * b[surface]).sum() / denom) if denom > 0 else 1.0
    return {
        "surface": share(surface),
        "band": share(band),
        "scale": scale,
        "surface_pixels": int(surface.sum()),
        "band_pixels": int(band.sum()),
        "max_difference": float(np.abs(a - b)[surface].max()) if surface.any() else 0.0,
    }


def passes(row):
    return (row["surface"] <= MAX_SURFACE and row["band"] <= MAX_BAND
            and abs(row["scale"] - 1.0) <= MAX_SCALE_ERROR)


def _cycles(blender_cycles):
    """Cycles' render as the suite calls a renderer: (asset, scene, EXR path, size, spp, seed)
    to (seconds, (radiance R, alpha)), refusing a scene whose map the importer did not wire."""

    def render(asset, scene, out_exr, size, spp, seed=0):
        seconds, mapped = blender_cycles.render(asset.glb, scene, out_exr, size, spp, seed=seed)
        if asset.normal_png is not None and not mapped:
            raise SystemExit("Blender's importer wired no Normal Map node for %s" % scene.name)
        return seconds, read_exr(out_exr)

    return render


def compare_channels(ours, theirs, scene):
    """`compare` on R alone, or on a scene with a stage on each of R, G and B (each against its
    own fully lit radiance, the stage's tint), keeping the worst share and the scale farthest
    from 1 of the three."""
    if scene.stage is None:
        return compare((ours["R"], ours["A"]), (theirs["R"], theirs["A"]),
                       ours["framework.ng_wi"])
    lit = scene.stage.lit()
    if lit is None:
        # A point or spot light: a fully lit pixel is as bright as the renderer's brightest.
        surface = (ours["A"] > 0.999) & (theirs["A"] > 0.999)
        lit = [float(np.percentile(theirs[c][surface], 99.5)) for c in "RGB"]
    rows = [compare((ours[c], ours["A"]), (theirs[c], theirs["A"]), ours["framework.ng_wi"],
                    lit=t)
            for c, t in zip("RGB", lit)]
    worst = dict(rows[0])
    for key in ("surface", "band", "max_difference"):
        worst[key] = max(r[key] for r in rows)
    worst["scale"] = max((r["scale"] for r in rows), key=lambda v: abs(v - 1.0))
    return worst


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tool")
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--spp", type=int, default=64)
    parser.add_argument("--out", default=None, help="keep the renders and a JSON report here")
    parser.add_argument("--only", default=None, help="run only scenes whose name has this")
    parser.add_argument("--renderer", choices=["cycles", "mitsuba"], default=None,
                        help="run only this renderer's scenes")
    parser.add_argument("--pictures", action="store_true",
                        help="write tool | renderer | difference as NN-side-by-side.png")
    args = parser.parse_args()

    out = args.out or tempfile.mkdtemp(prefix="parity-")
    os.makedirs(out, exist_ok=True)
    chosen = [(k, scene) for k, scene in enumerate(scenes.SCENES)
              if (not args.only or args.only in scene.name)
              and (not args.renderer or scene.renderer == args.renderer)]
    # Each renderer is imported only where a scene needs it, after the tool has started.
    renderers = {}
    for name in sorted({scene.renderer for _, scene in chosen}):
        if name == "cycles":
            import blender_cycles

            renderers[name] = ("Cycles", _cycles(blender_cycles))
        else:
            import mitsuba3

            renderers[name] = ("Mitsuba", mitsuba3.render)
    assets = {}
    rows, failed = [], []
    header = ("| renderer | scene | samples (tool / renderer) | surface > 2 % | band > 2 % | scale "
              "| renderer's noise (surface / band) | tool s | renderer s |")
    print(header)
    print("|" + "---|" * 9)
    for k, scene in chosen:
        if scene.stage is not None:
            asset = scenes.build(scene.mesh, out, stage=scene.stage, tag=f"-{k:02}")
        else:
            if scene.mesh not in assets:
                assets[scene.mesh] = scenes.build(scene.mesh, out)
            asset = assets[scene.mesh]
        label, render = renderers[scene.renderer]
        tool_exr = f"{out}/{k:02}-tool.exr"
        theirs_exr = [f"{out}/{k:02}-{scene.renderer}-{seed}.exr" for seed in (0, 1)]
        tool_spp, their_spp = (args.spp * k for k in SAMPLES[scene.renderer])
        tool_s = tool_render(args.tool, asset.glb, scene, tool_exr, args.size, tool_spp)
        their_s, theirs = render(asset, scene, theirs_exr[0], args.size, their_spp, seed=0)
        _, again = render(asset, scene, theirs_exr[1], args.size, their_spp, seed=1)
        t = read_exr(tool_exr)
        if args.pictures:
            import picture

            scale = max(1, 384 // args.size)
            if scene.stage is None:
                picture.side_by_side(f"{out}/{k:02}-side-by-side.png", t["R"], theirs["R"],
                                     scale=scale)
            else:
                # In colour, full at 5 % of the mean channel's fully lit radiance (a sun's).
                rgb = [np.stack([c[ch] for ch in "RGB"], axis=-1) for c in (t, theirs)]
                lit = scene.stage.lit() or tuple(np.percentile(theirs["R"], 99.5) for _ in "RGB")
                picture.side_by_side(f"{out}/{k:02}-side-by-side.png", *rgb, scale=scale,
                                     full=0.05 * float(np.mean(lit)))
        row = compare_channels(t, theirs, scene)
        noise = compare_channels(dict(again, **{"framework.ng_wi": t["framework.ng_wi"]}),
                                 theirs, scene)
        row.update(name=scene.name, renderer=scene.renderer, tool_spp=tool_spp,
                   renderer_spp=their_spp, noise_surface=noise["surface"],
                   noise_band=noise["band"], tool_seconds=tool_s, renderer_seconds=their_s)
        rows.append(row)
        ok = passes(row)
        if not ok:
            failed.append("%s: %s" % (label, scene.name))
        print("| %s | %s | %d / %d | %.2f %% | %.2f %% | %.4f | %.2f %% / %.2f %% | %.2f | %.2f |%s" % (
            label, scene.name, tool_spp, their_spp, 100 * row["surface"], 100 * row["band"], row["scale"],
            100 * row["noise_surface"], 100 * row["noise_band"], tool_s, their_s,
            "" if ok else "  FAILS"))
        sys.stdout.flush()
    with open(f"{out}/report.json", "w") as f:
        json.dump({"size": args.size, "spp": args.spp, "rows": rows}, f, indent=1)
    print("%d scenes, %d passed, %d failed (size %d, %d spp; renders in %s)" % (
        len(rows), len(rows) - len(failed), len(failed), args.size, args.spp, out))
    if failed:
        print("failing: " + "; ".join(failed))
        sys.exit(1)


if __name__ == "__main__":
    main()
