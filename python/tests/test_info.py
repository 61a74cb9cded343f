"""field, render, snippet, metrics, claims, techniques and renderers: what the command line
prints for the same request, and the invariants of each."""

import json
import subprocess

import numpy as np
import pytest

import shadow_terminator as st


def test_techniques_and_renderers_are_the_registry(cli):
    listing = subprocess.run([cli, "techniques"], capture_output=True, text=True, check=True).stdout
    ts = st.techniques()
    assert [t["id"] for t in ts] == [line.split()[0] for line in listing.splitlines()
                                     if line and not line.startswith(" ")]
    for t in ts:
        assert t["formula"] in listing and t["name"]
        assert set(t["reads"]) <= {"alpha", "delta", "preset", "smoothing", "clamp", "offset"}
    dw = next(t for t in ts if t["id"] == "dreamworks")
    assert dw["letter"] == "e" and dw["in_figure_1"] and "alpha" in dw["reads"]
    rs = {r["id"]: r for r in st.renderers()}
    assert list(rs) == ["paper", "moonray", "moonray-scalar", "cycles", "mitsuba"]
    assert "dreamworks" not in rs["cycles"]["ships"] and rs["cycles"]["reads"]["shading-offset"] == ["offset"]
    assert rs["cycles"]["checked"] and rs["paper"]["checked"] is None


def test_field_is_planar_at_the_cells_centres():
    values, x, y = st.field("estevez", (40, 30))
    assert values.shape == (30, 40) and values.dtype == np.float32
    assert x.shape == (40,) and y.shape == (30,)
    assert np.all(np.diff(x) > 0) and np.all(np.diff(y) < 0), "row 0 is the top"
    xx, yy = np.meshgrid(x, y)
    np.testing.assert_allclose(values, st.planar("estevez", xx, yy), atol=2e-6)
    shaded, _, _ = st.field("estevez", (40, 30), quantity="shaded")
    np.testing.assert_allclose(shaded, values * np.cos(yy), atol=2e-6)


def test_a_window_zooms_in():
    values, x, y = st.field("dreamworks", 64, window=(0.1, 0.2, 1.3, 1.4))
    assert x[0] > 0.1 and x[-1] < 0.2 and y[0] < 1.4 and y[-1] > 1.3
    assert values.min() < 0.05 and values.max() > 0.95, "the terminator crosses this window"


def test_snippet_is_the_command_line_s(cli):
    dreamworks = subprocess.run([cli, "snippet", "-t", "dreamworks", "--lang", "glsl", "--alpha", "0.1"],
                                capture_output=True, text=True, check=True).stdout
    assert st.snippet("dreamworks", "glsl", alpha=0.1) == dreamworks
    cycles = subprocess.run([cli, "snippet", "-t", "estevez", "--lang", "osl", "--renderer", "cycles"],
                            capture_output=True, text=True, check=True).stdout
    assert st.snippet("estevez", "osl", renderer="cycles") == cycles


def test_metrics_are_the_command_line_s(cli):
    out = subprocess.run([cli, "metrics", "--size", "64", "--json", "--alpha", "0.1"],
                         capture_output=True, text=True, check=True).stdout
    want = {row["technique"]: row for row in json.loads(out)}
    got = st.metrics(size=64, alpha=0.1)
    assert list(got) == list(want)
    for t, m in got.items():
        for name, v in m.items():
            assert v == pytest.approx(want[t][name], rel=1e-6, abs=1e-9), (t, name)


def test_claims_are_the_command_line_s(cli):
    out = subprocess.run([cli, "metrics", "--claims", "--size", "64", "--json"],
                         capture_output=True, text=True, check=True).stdout
    want = json.loads(out)["claims"]
    got = st.claims(size=64)
    assert [c["id"] for c in got] == [c["id"] for c in want]
    for a, b in zip(got, want):
        assert a["holds"] == b["holds"] and a["value"] == pytest.approx(b["value"], rel=1e-6)
        assert a["check"].startswith(a["metric"])


def test_a_render_holds_the_exr_s_channels(root):
    mesh = root / "assets" / "icosphere-2.obj"
    r = st.render(mesh, "dreamworks", size=48, spp=2, geometry_offset=True)
    assert list(r) == ["R", "G", "B", "A", "framework.x", "framework.y", "framework.ng_wi",
                       "framework.ns_wi", "framework.g", "visibility"]
    for name, a in r.items():
        assert a.shape == (48, 48) and a.dtype == np.float32 and np.all(np.isfinite(a)), name
    for name in ["A", "framework.g", "visibility"]:
        assert r[name].min() >= 0 and r[name].max() <= 1, name
    assert r["A"][0, 0] == 0 and r["A"][24, 24] == 1, "background corner, mesh in the middle"
    harsh = st.render(mesh, "harsh", size=48, spp=2, geometry_offset=True)
    assert np.any(np.abs(harsh["R"] - r["R"]) > 0.01), "the technique changes the picture"
    again = st.render(mesh, "dreamworks", size=48, spp=2, geometry_offset=True)
    np.testing.assert_array_equal(again["R"], r["R"])


def test_a_render_is_the_command_line_s(cli, root, tmp_path):
    from PIL import Image

    mesh = root / "assets" / "icosphere-2.obj"
    png = tmp_path / "mesh.png"
    args = ["--mesh", str(mesh), "-t", "chiang", "--size", "40", "--spp", "2", "--geometry-offset"]
    subprocess.run([cli, "render", *args, "--out", str(png)], check=True, capture_output=True)
    r = st.render(mesh, "chiang", size=40, spp=2, geometry_offset=True)
    shown = np.asarray(Image.open(png).convert("RGB"), np.float64)[..., 0]
    # Where the mesh covers the pixel, the PNG is R encoded as sRGB.
    lin = np.clip(r["R"].astype(np.float64), 0, 1)
    srgb = np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * lin ** (1 / 2.4) - 0.055) * 255
    covered = r["A"] == 1
    assert covered.sum() > 400
    assert np.max(np.abs(shown[covered] - srgb[covered])) <= 1.0


def test_a_scene_render_is_the_command_line_s_in_colour(cli, root, tmp_path):
    from PIL import Image

    scene = root / "assets" / "rivets-scene.glb"
    png = tmp_path / "scene.png"
    args = ["--scene", str(scene), "-t", "dreamworks", "--size", "40", "--spp", "2"]
    subprocess.run([cli, "render", *args, "--out", str(png)], check=True, capture_output=True)
    with pytest.warns(UserWarning, match="MikkTSpace tangents generated"):
        r = st.render(scene, "dreamworks", size=40, spp=2, scene=True)
    shown = np.asarray(Image.open(png).convert("RGB"), np.float64)
    covered = r["A"] == 1
    assert covered.sum() > 400
    for k, channel in enumerate("RGB"):
        lin = np.clip(r[channel].astype(np.float64), 0, 1)
        srgb = np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * lin ** (1 / 2.4) - 0.055) * 255
        assert np.max(np.abs(shown[..., k][covered] - srgb[covered])) <= 1.0, channel
    # The file's terracotta under its warm sun: R over G over B where lit.
    lit = r["R"] > 0.3
    assert lit.sum() > 100
    assert (r["R"][lit] > r["G"][lit]).all() and (r["G"][lit] > r["B"][lit]).all()
    # The orbit camera given replaces the file's: another picture.
    with pytest.warns(UserWarning):
        orbit = st.render(scene, "dreamworks", size=40, spp=2, scene=True, camera=(20.0, 20.0))
    assert np.abs(orbit["A"] - r["A"]).max() > 0.5


def test_a_scene_render_refuses_what_it_cannot_draw(root):
    with pytest.raises(ValueError, match="scene=True reads a .gltf or .glb"):
        st.render(root / "assets" / "icosphere-2.obj", "harsh", size=16, spp=1, scene=True)
    with pytest.raises(ValueError, match="specular= is not allowed with scene=True"):
        st.render(root / "assets" / "rivets-scene.glb", "harsh", size=16, spp=1, scene=True,
                  specular=0.3)
