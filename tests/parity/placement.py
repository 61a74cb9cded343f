"""Where the parity suite puts the camera and the light, as the tool places them
(`core/src/mesh/camera.rs` and `core/src/shading/light.rs`): written out here again, from the
same definitions, so the suite checks the tool's placement too. Coordinates are glTF's: y up,
right-handed.
"""

import math

import numpy as np

FOV_Y_DEG = 30.0
"""The tool's vertical field of view."""


def orbit_camera(orbit, centre, radius):
    """The tool's orbit camera: (eye, right, up, back) in glTF's frame."""
    az, el = (math.radians(a) for a in orbit)
    back = np.array([math.sin(az) * math.cos(el), math.sin(el), math.cos(az) * math.cos(el)])
    right = np.cross([0.0, 1.0, 0.0], back)
    right /= np.linalg.norm(right)
    up = np.cross(back, right)
    half = math.sin(0.9 * math.radians(FOV_Y_DEG) / 2.0)
    eye = np.asarray(centre) + back * (radius / half)
    return eye, right, up, back


def light_direction(light):
    """ωi in camera space, from the light's azimuth and elevation (degrees)."""
    az, el = (math.radians(a) for a in light)
    return np.array([math.sin(az) * math.cos(el), math.sin(el), math.cos(az) * math.cos(el)])


def bounding_sphere(positions):
    """The tool's framing sphere: the bounding box's centre and the farthest vertex from it."""
    p = np.asarray(positions, dtype=np.float64)
    centre = (p.min(axis=0) + p.max(axis=0)) / 2.0
    return centre, float(np.linalg.norm(p - centre, axis=1).max())
