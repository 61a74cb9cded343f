"""Renders a parity scene with Mitsuba 3 (the `mitsuba` package, its `scalar_rgb` variant on
the CPU), as a user of it would set it up: the mesh as a PLY of the same vertices, normals,
uvs and triangles as the GLB (`scenes.write_ply`), a `diffuse` of the same albedo wrapped in
a `normalmap` of the same PNG (`raw`, bilinear, repeating) with `use_shadowing_function` on
or off, a `directional` emitter, a `perspective` camera, a box pixel filter, direct light
only.

Mitsuba reads no glTF, so the scene is built from `scenes.Asset`'s PLY and PNG; glTF's uvs
(t down the image) are what Mitsuba's bitmap reads (v = 0 is the image's first row). The
camera and the light are placed as the tool places them (`placement.py`), in glTF's y-up
frame, which is also Mitsuba's.
"""

import math
import time

import numpy as np

from placement import FOV_Y_DEG, bounding_sphere, light_direction, orbit_camera

VARIANT = "scalar_rgb"
SAMPLER = "ldsampler"
"""Mitsuba's low-discrepancy sampler: of its samplers the one that converges fastest here."""


def _mitsuba():
    import mitsuba as mi

    mi.set_variant(VARIANT)
    return mi


def scene_dict(asset, scene, size, spp, albedo=0.8, exposure=0.0):
    """The Mitsuba scene of `scene` (a `scenes.Scene`) over `asset` (a `scenes.Asset`)."""
    mi = _mitsuba()
    T = mi.ScalarTransform4f
    centre, radius = bounding_sphere(asset.mesh[0])
    eye, right, up, back = orbit_camera(scene.camera, centre, radius)
    d = light_direction(scene.light)
    wi = right * d[0] + up * d[1] + back * d[2]

    bsdf = {"type": "diffuse", "reflectance": {"type": "rgb", "value": [albedo] * 3}}
    if asset.normal_png is not None:
        bsdf = {
            "type": "normalmap",
            "normalmap": {"type": "bitmap", "filename": asset.normal_png, "raw": True,
                          "filter_type": "bilinear", "wrap_mode": "repeat"},
            "use_shadowing_function": bool(scene.bump_map_correction),
            "bsdf": bsdf,
        }
    return {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": 2, "hide_emitters": True},
        "sensor": {
            "type": "perspective",
            "fov": FOV_Y_DEG,
            "fov_axis": "y",
            "near_clip": 1e-3,
            "far_clip": 1e4,
            "to_world": T().look_at(origin=list(eye), target=list(eye - back), up=list(up)),
            "sampler": {"type": SAMPLER, "sample_count": spp},
            "film": {"type": "hdrfilm", "width": size, "height": size, "pixel_format": "rgba",
                     "rfilter": {"type": "box"}, "sample_border": False},
        },
        # The tool's irradiance E = π · 2^exposure, so radiance = albedo · 2^exposure · cos.
        "sun": {"type": "directional", "direction": list(-wi),
                "irradiance": {"type": "rgb", "value": [math.pi * 2.0**exposure] * 3}},
        "surface": {"type": "ply", "filename": asset.ply, "face_normals": False, "bsdf": bsdf},
    }


def render(asset, scene, out_exr, size, spp, seed=0):
    """Renders `scene` over `asset` into `out_exr`; returns the seconds the render took (the
    scene's loading excluded) and the image's R, G, B and A as arrays by name, row 0 on top."""
    if scene.stage is not None:
        raise SystemExit("%s: Mitsuba reads no glTF, so no file's stage" % scene.name)
    mi = _mitsuba()
    loaded = mi.load_dict(scene_dict(asset, scene, size, spp))
    start = time.perf_counter()
    image = mi.render(loaded, spp=spp, seed=seed)
    seconds = time.perf_counter() - start
    mi.util.write_bitmap(out_exr, image)
    pixels = np.asarray(image, dtype=np.float64)
    return seconds, {c: pixels[:, :, k] for k, c in enumerate("RGBA")}
