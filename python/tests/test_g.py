"""g: the same numbers as the command line's eval, the talk's own listing, and the planar form;
every value in [0, 1]; any real dtype, any strides, broadcasting of a single vector."""

import csv
import io
import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as s
from hypothesis.extra import numpy as hnp

import shadow_terminator as st

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1] / "bench"))
from transcription import dreamworks  # noqa: E402

IDS = [t["id"] for t in st.techniques()]


def random_rows(n, seed=1):
    rng = np.random.default_rng(seed)
    ng = rng.normal(size=(n, 3))
    ns = ng + 0.6 * rng.normal(size=(n, 3))
    wi = rng.normal(size=(n, 3))
    return ng.astype(np.float32), ns.astype(np.float32), wi.astype(np.float32)


def test_dreamworks_is_the_talk_s_listing():
    ng, ns, wi = random_rows(20_000)
    # Where Ns leans past Ng's horizon the listing's lerp extrapolates; the framework's domain
    # ends at x = pi/2 and the tool clamps there.
    keep = np.einsum("ij,ij->i", unit(ng), unit(ns)) > 0
    ng, ns, wi = ng[keep], ns[keep], wi[keep]
    ours = st.g("dreamworks", ng, ns, wi)
    np.testing.assert_allclose(ours, dreamworks(ng, ns, wi), atol=1e-5)
    wide = st.g("dreamworks", ng, ns, wi, alpha=0.2, delta=0.3)
    np.testing.assert_allclose(wide, dreamworks(ng, ns, wi, 0.2, 0.3), atol=1e-5)
    assert np.any(np.abs(wide - ours) > 0.1), "alpha and delta change G"


def test_the_numbers_are_eval_s(cli):
    ng, ns, wi = random_rows(500, seed=2)
    text = io.StringIO()
    text.write("ng_x,ng_y,ng_z,ns_x,ns_y,ns_z,wi_x,wi_y,wi_z\n")
    for row in np.hstack([ng, ns, wi]):
        text.write(",".join(repr(float(v)) for v in row) + "\n")
    for renderer, techniques in [("paper", IDS), ("cycles", ["harsh", "estevez", "chiang"]),
                                 ("moonray", ["dreamworks", "chiang", "estevez"]),
                                 ("mitsuba", ["estevez"])]:
        out = subprocess.run(
            [cli, "eval", "-t", ",".join(techniques), "--renderer", renderer],
            input=text.getvalue(), capture_output=True, text=True, check=True,
        ).stdout
        rows = list(csv.DictReader(io.StringIO(out)))
        for t in techniques:
            want = np.array([float(r[t]) for r in rows], np.float32)
            got = st.g(t, ng, ns, wi, renderer=renderer)
            np.testing.assert_array_equal(got, want, err_msg=f"{t} under {renderer}")


def test_vector_form_equals_planar_form():
    rng = np.random.default_rng(3)
    x = rng.uniform(0, math.pi / 2, 4000)
    y = rng.uniform(-math.pi / 2, math.pi / 2, 4000)
    # Away from the horizon, where a rounding of cos(x + y) may flip the harsh cut.
    keep = np.abs(np.cos(x + y)) > 1e-3
    x, y = x[keep], y[keep]
    ng = np.array([0.0, 0.0, 1.0])
    ns = np.stack([np.sin(x), np.zeros_like(x), np.cos(x)], axis=1)
    wi = np.stack([np.sin(x + y), np.zeros_like(x), np.cos(x + y)], axis=1)
    for t in IDS:
        np.testing.assert_allclose(st.g(t, ng, ns, wi), st.planar(t, x, y), atol=3e-5,
                                   err_msg=t)


vectors = hnp.arrays(
    np.float64, (3,),
    elements=s.floats(-1e30, 1e30, allow_nan=False).filter(lambda v: v == 0 or abs(v) > 1e-30),
).filter(lambda v: np.any(v != 0))


@settings(max_examples=300, deadline=None)
@given(vectors, vectors, vectors, s.sampled_from(IDS))
def test_every_value_is_in_0_1(ng, ns, wi, t):
    g = st.g(t, ng, ns, wi)
    assert g.dtype == np.float32 and g.shape == ()
    assert 0.0 <= float(g) <= 1.0


def test_every_renderer_s_techniques_stay_in_0_1():
    ng, ns, wi = random_rows(5000, seed=4)
    for r in st.renderers():
        for t in r["ships"]:
            g = st.g(t, ng, ns, wi, renderer=r["id"])
            assert np.all((g >= 0) & (g <= 1)), (t, r["id"])


def test_dtypes_and_strides_read_the_same_rows():
    ng, ns, wi = random_rows(999, seed=5)
    want = st.g("chiang", ng, ns, wi)
    wide = np.zeros((999, 6), np.float32)
    wide[:, ::2] = ns
    cases = {
        "float64": (ng.astype(np.float64), ns.astype(np.float64), wi.astype(np.float64)),
        "Fortran order": (np.asfortranarray(ng), np.asfortranarray(ns), np.asfortranarray(wi)),
        "strided columns": (ng, wide[:, ::2], wi),
        "reversed rows": (ng[::-1][::-1], ns[::-1].copy()[::-1], wi),
        "lists": (ng.tolist(), ns.tolist(), wi.tolist()),
    }
    for name, (a, b, c) in cases.items():
        np.testing.assert_allclose(st.g("chiang", a, b, c), want, atol=1e-6, err_msg=name)
    # float16 and integers are converted, then read.
    ints = st.g("chiang", np.array([0, 0, 2]), np.array([1, 0, 3]), np.array([5, 0, 1]))
    f16 = st.g("chiang", np.array([0, 0, 2], np.float16), np.array([1, 0, 3], np.float16),
               np.array([5, 0, 1], np.float16))
    assert float(ints) == pytest.approx(float(f16), abs=1e-6)


def test_a_single_vector_is_shared_by_every_row():
    ng, ns, wi = random_rows(100, seed=6)
    one = np.array([0.2, 0.1, 1.0])
    got = st.g("estevez", one, ns, wi)
    want = st.g("estevez", np.tile(one, (100, 1)), ns, wi)
    np.testing.assert_array_equal(got, want)
    image = st.g("estevez", one, ns.reshape(10, 10, 3), wi.reshape(10, 10, 3))
    assert image.shape == (10, 10)
    np.testing.assert_array_equal(image.ravel(), want)


def test_vectors_need_not_be_unit_length():
    a = st.g("dreamworks", [0, 0, 1], [0.1, 0, 1], [1, 0, 0.02])
    b = st.g("dreamworks", [0, 0, 1e-20], [1e20, 0, 1e21], [5e-3, 0, 1e-4])
    assert float(a) == pytest.approx(float(b), abs=1e-6)


def test_a_user_technique_goes_where_a_built_in_goes():
    ng, ns, wi = random_rows(300, seed=8)
    harsh = st.g("harsh", ng, ns, wi)
    same = st.g(st.expr("step(0, ng_wi)"), ng, ns, wi)
    np.testing.assert_array_equal(harsh, same)
    k3 = st.technique_file(st_root() / "techniques" / "cosine-power.toml", k=3)
    assert k3.params == {"k": 3.0}
    got = st.g(k3, ng, ns, wi)
    want = planar_cos(ng, ns, wi) ** 2 * (np.einsum("ij,ij->i", unit(ng), unit(wi)) > 0)
    np.testing.assert_allclose(got, want, atol=2e-5)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def planar_cos(ng, ns, wi):
    return np.clip(np.einsum("ij,ij->i", unit(ns), unit(wi)), 0, 1)


def st_root():
    import pathlib
    return pathlib.Path(__file__).resolve().parents[2]
