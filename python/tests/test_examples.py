"""Every example in python/examples runs headless and writes what it says: CI runs them all
(the Blender one needs the `bpy` module, which .ci/run installs)."""

import json
import subprocess
import sys

EXAMPLES = __import__("pathlib").Path(__file__).resolve().parents[1] / "examples"


def run(name, *args, cwd):
    return subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                          cwd=cwd, capture_output=True, text=True, check=True).stdout


def test_tune_alpha_finds_the_band(tmp_path):
    out = tmp_path / "alpha.json"
    said = run("tune_alpha.py", "--width", "3", "--size", "256", "--out", out, cwd=tmp_path)
    found = json.loads(out.read_text())
    assert found["band_width_deg"] >= 3 and found["alpha"] > 0
    assert f"{found['alpha']:.5f}" in said
    import shadow_terminator as st
    narrower = st.metrics("dreamworks", size=256, alpha=found["alpha"] - 2e-6)
    assert narrower["dreamworks"]["band_width_deg"] < 3, "the smallest such alpha"


def test_figure1_draws_five_panels(tmp_path):
    from PIL import Image

    out = tmp_path / "figure1.png"
    said = run("figure1.py", "--size", "64", "--out", out, cwd=tmp_path)
    assert "5 panels" in said
    image = Image.open(out)
    assert image.size[0] > 3 * image.size[1]


def test_mesh_vertex_g_writes_a_coloured_ply(tmp_path, root):
    out = tmp_path / "mesh.ply"
    run("mesh_vertex_g.py", root / "assets" / "icosphere-2.obj", "--out", out, cwd=tmp_path)
    lines = out.read_text().splitlines()
    vertices = int(next(line for line in lines if line.startswith("element vertex")).split()[2])
    body = lines[lines.index("end_header") + 1:][:vertices]
    greys = {int(line.split()[3]) for line in body}
    assert vertices == 162 and 0 in greys and max(greys) > 200, "lit, dark and between"
    assert len(greys) > 20


def test_blender_example_colours_the_corners(tmp_path):
    out = tmp_path / "coloured.blend"
    said = run("blender_vertex_colors.py", "--add-sphere", "--out", out, cwd=tmp_path)
    summary = json.loads((tmp_path / "coloured.blend.json").read_text())
    assert "Sphere" in said and summary["corners"] == 480
    assert 0 < summary["dimmed"] < summary["corners"]
    check = (
        "import bpy, numpy as np\n"
        f"bpy.ops.wm.open_mainfile(filepath={str(out)!r})\n"
        "mesh = bpy.data.objects['Sphere'].data\n"
        "a = mesh.color_attributes['shadow_terminator_g']\n"
        "c = np.empty(len(a.data) * 4); a.data.foreach_get('color', c)\n"
        "print(len(a.data), c[0::4].min(), c[0::4].max())\n"
    )
    n, lo, hi = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True,
                               check=True).stdout.split()[-3:]
    assert int(n) == 480 and float(lo) == 0.0 and float(hi) == 1.0
