"""How much faster the tool renders a parity scene than the renderer it predicts: both as a
user runs them, each a whole process (Blender's `bpy` import, the GLB's import and the scene's
set-up counted for Cycles; the mesh's loading, the render and the EXR for the tool), at the
same resolution and samples, best of `--runs`.

Usage: python3 tests/parity/speed.py TOOL_BINARY [--size 192] [--spp 256] [--runs 3]
           [--scene NAME]

Prints one line per renderer and the ratio. Use a release build of the tool for the figure the
README gives (`cargo build --release`).
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import scenes  # noqa: E402


def _child(glb, name, out, size, spp):
    """Runs inside the timed Cycles process: imports bpy and renders the scene."""
    import blender_cycles

    scene = next(s for s in scenes.SCENES if s.name == name and s.renderer == "cycles")
    blender_cycles.render(glb, scene, out, size, spp)


def best(command, runs):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True)
        times.append(time.perf_counter() - start)
        if done.returncode != 0:
            raise SystemExit("%s failed: %s" % (command[0], done.stderr.strip()[-400:]))
    return min(times)


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--child":
        _child(*sys.argv[2:5], int(sys.argv[5]), int(sys.argv[6]))
        return
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tool")
    parser.add_argument("--size", type=int, default=192)
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--scene", default="icosphere, geometry offset 0.1")
    args = parser.parse_args()
    scene = next(s for s in scenes.SCENES if s.name == args.scene and s.renderer == "cycles")
    out = tempfile.mkdtemp(prefix="parity-speed-")
    asset = scenes.build(scene.mesh, out)
    tool = [args.tool, "render", "--mesh", asset.glb, "-t", scene.technique,
            "--renderer", "cycles", "--camera", "%g,%g" % scene.camera,
            "--light", "%g,%g" % scene.light, "--size", str(args.size),
            "--spp", str(args.spp), "--out", f"{out}/tool.exr"]
    if scene.geometry_offset > 0:
        tool += ["--geometry-offset", str(scene.geometry_offset)]
    cycles = [sys.executable, os.path.abspath(__file__), "--child", asset.glb, scene.name,
              f"{out}/cycles.exr", str(args.size), str(args.spp)]
    t_tool = best(tool, args.runs)
    t_cycles = best(cycles, args.runs)
    print("%s, %d², %d samples per pixel, best of %d, whole process:" % (
        scene.name, args.size, args.spp, args.runs))
    print("  the tool (render --renderer cycles): %.2f s" % t_tool)
    print("  Blender 4.5 LTS's Cycles (bpy, CPU): %.2f s" % t_cycles)
    print("  the tool is %.1f× as fast" % (t_cycles / t_tool))


if __name__ == "__main__":
    main()
