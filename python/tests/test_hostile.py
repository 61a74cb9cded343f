"""Hostile input to every function raises a Python exception with one line naming what is
wrong — ValueError (or TypeError for a wrong type), OSError for a file, never a panic (which
would raise pyo3's PanicException, a BaseException these tests do not catch) or a crash."""

import math

import numpy as np
import pytest

import shadow_terminator as st

V = np.array([0.0, 0.0, 1.0])


def one_line(excinfo):
    text = str(excinfo.value)
    assert text and "\n" not in text, repr(text)
    return text


def check(exc, says, f, *args, **kwargs):
    with pytest.raises(exc) as e:
        f(*args, **kwargs)
    text = one_line(e)
    assert says in text, text


G_CASES = [
    (ValueError, "unknown technique 'nope'", ("nope", V, V, V), {}),
    (TypeError, "technique must be", (5, V, V, V), {}),
    (TypeError, "technique must be", (None, V, V, V), {}),
    (TypeError, "ng must hold real numbers", ("harsh", object(), V, V), {}),
    (TypeError, "must hold real numbers", ("harsh", np.array(["a", "b", "c"]), V, V), {}),
    (TypeError, "must hold real numbers", ("harsh", np.array([1j, 0, 1]), V, V), {}),
    (TypeError, "must hold real numbers", ("harsh", np.array([True, False, True]), V, V), {}),
    (ValueError, "ns has shape (4,)", ("harsh", V, [1, 2, 3, 4], V), {}),
    (ValueError, "wi has shape (2, 2)", ("harsh", V, V, np.ones((2, 2))), {}),
    (ValueError, "ng has shape ()", ("harsh", 1.0, V, V), {}),
    (ValueError, "give each the same rows", ("harsh", np.ones((5, 3)), np.ones((4, 3)), V), {}),
    (ValueError, "ng[1] has a component that is NaN", ("harsh", [[0, 0, 1], [0, math.nan, 1]], V, V), {}),
    (ValueError, "wi[0] has a component that is NaN or infinite", ("harsh", V, V, [[math.inf, 0, 1]]), {}),
    (ValueError, "ns is the zero vector", ("harsh", V, [0, 0, 0], V), {}),
    (ValueError, "ns is the zero vector", ("harsh", np.ones((4, 3)), [0, 0, 0], V), {}),
    (ValueError, "ns[2, 0] is the zero vector", ("harsh", V, np.concatenate([np.ones((2, 3, 3)), np.zeros((1, 3, 3))]), V), {}),
    (ValueError, "alpha= is not read by harsh", ("harsh", V, V, V), {"alpha": 0.1}),
    (ValueError, "offset= is not read by chiang", ("chiang", V, V, V), {"offset": 0.1}),
    (ValueError, "alpha + delta", ("dreamworks", V, V, V), {"alpha": 1.0, "delta": 0.6}),
    (ValueError, "alpha", ("dreamworks", V, V, V), {"alpha": math.nan}),
    (ValueError, "alpha", ("dreamworks", V, V, V), {"alpha": -0.1}),
    (ValueError, "offset", ("shading-offset", V, V, V), {"offset": 2.0}),
    (ValueError, "invalid renderer 'arnold'", ("harsh", V, V, V), {"renderer": "arnold"}),
    (ValueError, "dreamworks", ("dreamworks", V, V, V), {"renderer": "cycles"}),
    (ValueError, "alpha= is not read", ("estevez", V, V, V), {"renderer": "cycles", "alpha": 0.1}),
    (ValueError, "preset", ("dreamworks", V, V, V), {"preset": "nope"}),
    (TypeError, "unexpected keyword argument 'alhpa'", ("dreamworks", V, V, V), {"alhpa": 0.1}),
    (TypeError, "alpha must be a number", ("dreamworks", V, V, V), {"alpha": "0.1"}),
    (TypeError, "smoothing must be True or False", ("chiang", V, V, V), {"smoothing": "no"}),
    (TypeError, "renderer must be a string", ("harsh", V, V, V), {"renderer": 3}),
]


@pytest.mark.parametrize("exc, says, args, kwargs", G_CASES)
def test_g_refuses(exc, says, args, kwargs):
    check(exc, says, st.g, *args, **kwargs)


def test_planar_refuses():
    check(ValueError, "outside the framework's square", st.planar, "harsh", 2.0, 0.0)
    check(ValueError, "outside the framework's square", st.planar, "harsh", 0.1, -2.0)
    check(ValueError, "x = NaN", st.planar, "harsh", [0.1, math.nan], 0.0)
    check(ValueError, "do not broadcast together", st.planar, "harsh", np.zeros(3), np.zeros(4))
    check(TypeError, "must hold real numbers", st.planar, "harsh", "x", 0.0)
    check(ValueError, "alpha= is not read", st.planar, "none", 0.1, 0.1, alpha=0.1)


def test_field_refuses():
    check(ValueError, "size 0x0 is out of range", st.field, "harsh", 0)
    check(ValueError, "size 100000x100000 is out of range", st.field, "harsh", 100_000)
    check(ValueError, "out of range", st.field, "harsh", (-1, 5))
    check(TypeError, "size must be an int", st.field, "harsh", "big")
    check(ValueError, "window", st.field, "harsh", 8, window=(0.5, 0.1, 0, 1))
    check(ValueError, "window", st.field, "harsh", 8, window=(0, 1, 0, math.nan))
    check(ValueError, "quantity", st.field, "harsh", 8, quantity="light")
    with pytest.raises(ValueError):
        st.field("harsh", 8, window=(0, 1))  # type: ignore[arg-type]


def test_render_refuses(root, tmp_path):
    mesh = root / "assets" / "icosphere-2.obj"
    check(OSError, "missing.obj", st.render, tmp_path / "missing.obj", "harsh", size=16, spp=1)
    folder = tmp_path / "folder.obj"
    folder.mkdir()
    check(OSError, "folder.obj", st.render, folder, "harsh", size=16, spp=1)
    check(ValueError, "expected .obj, .gltf or .glb", st.render, tmp_path, "harsh", size=16, spp=1)
    garbage = tmp_path / "garbage.obj"
    garbage.write_bytes(b"\x00\xff" * 1000)
    with pytest.raises((ValueError, OSError)) as e:
        st.render(garbage, "harsh", size=16, spp=1)
    one_line(e)
    check(ValueError, "size", st.render, mesh, "harsh", size=8, spp=1)
    check(ValueError, "size", st.render, mesh, "harsh", size=100_000, spp=1)
    check(ValueError, "samples", st.render, mesh, "harsh", size=16, spp=0)
    check(ValueError, "size=-5 is out of range", st.render, mesh, "harsh", size=-5, spp=1)
    check(ValueError, "camera", st.render, mesh, "harsh", size=16, spp=1, camera=(0.0, math.nan))
    check(ValueError, "light", st.render, mesh, "harsh", size=16, spp=1, light=(400.0, 0.0))
    check(ValueError, "geometry offset", st.render, mesh, "harsh", size=16, spp=1, geometry_offset=5.0)
    check(TypeError, "geometry_offset must be", st.render, mesh, "harsh", size=16, spp=1, geometry_offset="on")
    check(ValueError, "normal_y= is allowed only with normal_map=", st.render, mesh, "harsh", size=16, spp=1, normal_y="dx")
    check(ValueError, "strength= is allowed only with bump_map=", st.render, mesh, "harsh", size=16, spp=1, strength=10.0)
    check(ValueError, "map_decode= is allowed only with a normal map", st.render, mesh, "harsh", size=16, spp=1, map_decode="gltf")
    check(OSError, "nope.png", st.render, mesh, "harsh", size=16, spp=1, normal_map=tmp_path / "nope.png")
    check(ValueError, "geometry_offset= is not allowed with renderer='mitsuba'", st.render, mesh, "estevez", size=16, spp=1, geometry_offset=True, renderer="mitsuba")
    check(ValueError, "exposure", st.render, mesh, "harsh", size=16, spp=1, exposure=math.inf)
    assert sorted(tmp_path.iterdir()) == [folder, garbage], "nothing written"


def test_snippet_metrics_claims_refuse():
    check(ValueError, "language", st.snippet, "harsh", "ispc")
    check(ValueError, "alpha= is not read by harsh", st.snippet, "harsh", "cpp", alpha=0.1)
    check(ValueError, "guard", st.metrics, "harsh", size=16, guard=math.nan)
    check(ValueError, "size 0 is out of range", st.metrics, "harsh", size=0)
    check(ValueError, "size=-1 is out of range", st.metrics, "harsh", size=-1)
    check(ValueError, "unknown technique", st.metrics, "nope", size=16)
    check(ValueError, "offset= is allowed only where a technique the claims judge reads it",
          st.claims, size=16, offset=0.3)
    check(ValueError, "guard", st.claims, size=16, guard=-1.0)


def test_user_techniques_refuse(root, tmp_path):
    check(ValueError, "", st.expr, "")
    check(ValueError, "ng_wi +", st.expr, "ng_wi +")
    check(ValueError, "", st.expr, "nosuchvar * 2")
    check(ValueError, "", st.expr, "x" * 100_000)
    check(TypeError, "expr() takes a str", st.expr, 5)
    check(OSError, "missing.toml", st.technique_file, tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 3\n")
    check(ValueError, "bad.toml", st.technique_file, bad)
    builtin = tmp_path / "chiang.toml"
    builtin.write_text('name = "chiang"\nexpr = "1"\n')
    check(ValueError, "is the built-in", st.technique_file, builtin)
    power = root / "techniques" / "cosine-power.toml"
    check(ValueError, "k=9", st.technique_file, power, k=9)
    check(ValueError, "k=NaN", st.technique_file, power, k=math.nan)
    check(ValueError, "one of those the technique declares: k", st.technique_file, power, q=1)
    check(TypeError, "the value of k must be a number", st.technique_file, power, k="3")


def test_a_user_technique_that_misbehaves_is_clamped_with_a_warning():
    wild = st.expr("2 * ng_wi - 0.5")
    with pytest.warns(RuntimeWarning, match="were clamped into"):
        values, _, _ = st.field(wild, 32)
    assert values.min() >= 0 and values.max() <= 1
    g = st.g(st.expr("sqrt(-1)"), V, V, V)
    assert 0 <= float(g) <= 1


def test_a_misspelled_keyword_names_the_function_s_own_keywords():
    import inspect

    calls = {
        "render": lambda **k: st.render("m.obj", "harsh", **k),
        "field": lambda **k: st.field("harsh", **k),
        "snippet": lambda **k: st.snippet("harsh", **k),
        "metrics": lambda **k: st.metrics(**k),
        "claims": lambda **k: st.claims(**k),
        "g": lambda **k: st.g("harsh", [0, 0, 1], [0, 0, 1], [0, 0, 1], **k),
        "planar": lambda **k: st.planar("harsh", 0.0, 0.0, **k),
    }
    for name, call in calls.items():
        with pytest.raises(TypeError) as e:
            call(sampels=4)
        text = str(e.value)
        assert f"{name}() got an unexpected keyword argument 'sampels'" in text, text
        # Every keyword the signature takes after the technique is named, then the options.
        own = [p.name for p in inspect.signature(getattr(st, name)).parameters.values()
               if p.kind is not inspect.Parameter.VAR_KEYWORD
               and p.name not in ("technique", "ng", "ns", "wi", "x", "y", "mesh")]
        for keyword in own + ["alpha", "renderer"]:
            assert keyword in text, (name, keyword, text)
        assert "\n" not in text


def test_pairs_and_windows_are_any_sequence_and_counts_are_named(root):
    mesh = root / "assets" / "icosphere-2.obj"
    as_tuple = st.render(mesh, "harsh", size=16, spp=1, camera=(10.0, 5.0), light=(70.0, 10.0))
    as_list = st.render(mesh, "harsh", size=16, spp=1, camera=[10, 5], light=np.array([70.0, 10.0]))
    np.testing.assert_array_equal(as_tuple["R"], as_list["R"])
    v, _, _ = st.field("harsh", 8, window=[0.0, 0.5, -0.5, 0.5])
    w, _, _ = st.field("harsh", 8, window=(0.0, 0.5, -0.5, 0.5))
    np.testing.assert_array_equal(v, w)
    check(ValueError, "camera must be 2 numbers, (azimuth, elevation) in degrees, not 3",
          st.render, mesh, "harsh", size=16, spp=1, camera=(1, 2, 3))
    check(TypeError, "light must be 2 numbers", st.render, mesh, "harsh", size=16, spp=1,
          light="80,15")
    check(ValueError, "window must be 4 numbers, (x0, x1, y0, y1) in radians, not 3",
          st.field, "harsh", 8, window=(0, 1, 0))
    check(ValueError, "window=(0.5, 0.1, 0, 1) is not a window of the square: x0 must be below x1",
          st.field, "harsh", 8, window=(0.5, 0.1, 0.0, 1.0))
    with pytest.raises(ValueError) as e:
        st.field("harsh", 8, window=(0.5, 0.1, 0.0, 1.0))
    assert "X0:X1" not in str(e.value), "no command-line syntax in Python's message"
    for f in (lambda: st.render(mesh, "harsh", size=-1), lambda: st.metrics(size=-1),
              lambda: st.claims(size=-5), lambda: st.render(mesh, "harsh", spp=-2)):
        with pytest.raises(ValueError, match=r"=-\d+ is out of range: it is a count of 0 or more"):
            f()
