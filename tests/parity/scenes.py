"""The parity suite's scenes: meshes and normal maps of its own making, written as glTF 2.0
binaries that both the tool and Blender's bundled glTF importer read, and the settings each
scene renders with.

Everything here is made by code, seeded where it is random, so a scene is the same bytes on
every run. Coordinates are glTF's (and the tool's): y up, right-handed, unit sphere about the
origin; the importer turns them to Blender's z up, which `blender_cycles.py` undoes for the camera and
the sun.
"""

import json
import math
import struct
import zlib
from dataclasses import dataclass, field


def _normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def icosphere(subdivisions):
    """Unit icosphere: positions, radial normals, no uvs, counter-clockwise triangles."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    verts = [_normalize(v) for v in [
        (-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
        (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        cache, out = {}, []

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = _normalize(tuple((verts[a][k] + verts[b][k]) / 2 for k in range(3)))
                cache[key] = len(verts)
                verts.append(m)
            return cache[key]

        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = out
    return verts, list(verts), None, faces


def uv_sphere(segments, rings):
    """Unit UV sphere with a seam: positions, radial normals, glTF uvs (t down the image) and
    counter-clockwise triangles."""
    pos, uvs = [], []
    for j in range(rings + 1):
        theta = math.pi * j / rings
        for i in range(segments + 1):
            phi = 2.0 * math.pi * i / segments
            if j in (0, rings):
                p = (0.0, math.cos(theta), 0.0)
            else:
                p = (math.sin(theta) * math.sin(phi), math.cos(theta),
                     math.sin(theta) * math.cos(phi))
            pos.append(p)
            s = (i + 0.5) / segments if j in (0, rings) else i / segments
            uvs.append((s, j / rings))
    tris, row = [], segments + 1
    for j in range(rings):
        for i in range(segments):
            a, b = j * row + i, (j + 1) * row + i
            c, d = b + 1, a + 1
            if j != rings - 1:
                tris.append((a, b, c))
            if j != 0:
                tris.append((a, c, d) if j != rings - 1 else (a, b, d))
    used = sorted({i for t in tris for i in t})
    index = {old: new for new, old in enumerate(used)}
    pos = [pos[i] for i in used]
    uvs = [uvs[i] for i in used]
    return pos, list(pos), uvs, [tuple(index[i] for i in t) for t in tris]


def box_on_plane():
    """A unit cube standing on a 4 × 4 ground plane (y = −1), flat normals, uvs 0–1 on each
    cube face and 0–4 on the plane: the cube shadows the plane and itself."""
    pos, nrm, uvs, tris = [], [], [], []

    def quad(corners, normal, tiles):
        base = len(pos)
        for k, c in enumerate(corners):
            pos.append(c)
            nrm.append(normal)
            uvs.append(((k in (1, 2)) * tiles, (k in (2, 3)) * tiles))
        tris.extend([(base, base + 1, base + 2), (base, base + 2, base + 3)])

    s, y0 = 0.5, -1.0
    quad([(-2, y0, 2), (2, y0, 2), (2, y0, -2), (-2, y0, -2)], (0, 1, 0), 4.0)
    lo, hi = y0, y0 + 2 * s
    quad([(-s, lo, s), (s, lo, s), (s, hi, s), (-s, hi, s)], (0, 0, 1), 1.0)
    quad([(s, lo, -s), (-s, lo, -s), (-s, hi, -s), (s, hi, -s)], (0, 0, -1), 1.0)
    quad([(s, lo, s), (s, lo, -s), (s, hi, -s), (s, hi, s)], (1, 0, 0), 1.0)
    quad([(-s, lo, -s), (-s, lo, s), (-s, hi, s), (-s, hi, -s)], (-1, 0, 0), 1.0)
    quad([(-s, hi, s), (s, hi, s), (s, hi, -s), (-s, hi, -s)], (0, 1, 0), 1.0)
    return pos, nrm, uvs, tris


def bumps_normal_map(size, cells, lean_deg, seed):
    """An 8-bit RGB tangent-space normal map (OpenGL convention, green up) of round bumps,
    `cells` across, each leaning up to `lean_deg`, with a little seeded grain: PNG bytes."""
    rng = _Rng(seed)
    tan = math.tan(math.radians(lean_deg))
    rows = []
    for py in range(size):
        row = bytearray()
        for px in range(size):
            u = (px + 0.5) / size * cells
            v = (py + 0.5) / size * cells
            # A bump per cell: height cos²(π r) inside r < 1/2, r from the cell's centre.
            du, dv = u - math.floor(u) - 0.5, v - math.floor(v) - 0.5
            r = math.hypot(du, dv)
            gx = gy = 0.0
            if 1e-9 < r < 0.5:
                slope = math.pi * math.sin(2 * math.pi * r) * tan
                gx, gy = slope * du / r, -slope * dv / r
            gx += (rng.next() - 0.5) * 0.1 * tan
            gy += (rng.next() - 0.5) * 0.1 * tan
            n = _normalize((gx, gy, 1.0))
            row += bytes(max(0, min(255, round((c * 0.5 + 0.5) * 255))) for c in n)
        rows.append(bytes(row))
    return _png_rgb(size, size, rows)


def colour_texture(size, cells, bits=8):
    """An RGB base colour texture (sRGB, 8 or 16 bits a channel): a hue that turns along s, a
    brightness that falls along t, and a checker of `cells` across whose dark squares are half
    as bright, so that filtering between texels and across the checker's edges both show: PNG
    bytes."""
    top = (1 << bits) - 1
    rows = []
    for py in range(size):
        row = bytearray()
        for px in range(size):
            s, t = (px + 0.5) / size, (py + 0.5) / size
            checker = 0.55 if (int(s * cells) + int(t * cells)) % 2 else 1.0
            shade = (1.0 - 0.6 * t) * checker
            rgb = (0.5 + 0.5 * math.cos(2 * math.pi * (s + k / 3.0)) for k in range(3))
            codes = (max(0, min(top, round(top * (0.15 + 0.85 * c) * shade))) for c in rgb)
            row += b"".join(struct.pack(">H", v) if bits == 16 else bytes([v]) for v in codes)
        rows.append(bytes(row))
    return _png_rgb(size, size, rows, bits)


class _Rng:
    """A small linear congruential generator: the same numbers on every machine."""

    def __init__(self, seed):
        self.state = seed & 0xFFFFFFFF

    def next(self):
        self.state = (1664525 * self.state + 1013904223) & 0xFFFFFFFF
        return self.state / 2**32


def _png_rgb(width, height, rows, bits=8):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    raw = b"".join(b"\0" + r for r in rows)
    header = struct.pack(">IIBBBBB", width, height, bits, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def _pad(data, fill):
    return data + fill * ((4 - len(data) % 4) % 4)


@dataclass
class Stage:
    """A camera and a light written into the GLB itself (a glTF camera and a
    KHR_lights_punctual directional light, each on its own node) and the material's base
    colour, as an artist's file carries them: `render --scene` and Blender's importer both read
    them from the file."""

    eye: tuple
    target: tuple = (0.0, 0.0, 0.0)
    yfov_deg: float = 40.0
    orthographic: float = None
    """xmag = ymag of an orthographic camera; a perspective camera of `yfov_deg` without."""
    wi: tuple = (1.0, 0.3, 0.2)
    """Toward the light, in the world."""
    colour: tuple = (1.0, 0.9, 0.75)
    lux: float = 683.0 * math.pi
    """A directional light's lux, or a point or spot light's candela."""
    base_colour: tuple = (0.8, 0.55, 0.3)
    light: str = "directional"
    """"directional", "point" or "spot"."""
    position: tuple = None
    """A point or spot light's position (a spot shines toward `target`)."""
    cone: tuple = None
    """A spot's (outer, inner) cone angles, degrees."""
    texture: str = None
    """A base colour texture ([`colour_texture`]) read with this sampler: "linear" (repeat)
    or "nearest" (mirrored repeat), 8 bits a channel, or "linear-16" at 16 bits, multiplied
    by `base_colour`; none without."""

    def tint(self):
        """What the tool multiplies each channel's grey radiance by: base colour · colour ·
        (lux / 683) / π."""
        return tuple(b * c * self.lux / 683.0 / math.pi
                     for b, c in zip(self.base_colour, self.colour))

    def lit(self):
        """A fully lit pixel's radiance per channel, for a sun; None for a point or spot light,
        whose falls off with distance (the suite then takes the renderer's brightest)."""
        return self.tint() if self.light == "directional" else None


def _look_matrix(eye, forward_to):
    """A glTF node matrix (column-major, 16 numbers) at `eye` whose local −z points from `eye`
    toward `forward_to`, +y as near the world's up as it can be."""
    back = _normalize(tuple(e - t for e, t in zip(eye, forward_to)))
    up_hint = (0.0, 1.0, 0.0) if abs(back[1]) < 0.99 else (1.0, 0.0, 0.0)
    right = _normalize((up_hint[1] * back[2] - up_hint[2] * back[1],
                        up_hint[2] * back[0] - up_hint[0] * back[2],
                        up_hint[0] * back[1] - up_hint[1] * back[0]))
    up = (back[1] * right[2] - back[2] * right[1], back[2] * right[0] - back[0] * right[2],
          back[0] * right[1] - back[1] * right[0])
    return list(right) + [0.0] + list(up) + [0.0] + list(back) + [0.0] + list(eye) + [1.0]


def _add_stage(doc, stage):
    """Adds `stage`'s camera and light nodes to the scene of `doc`, and its base colour."""
    if stage.orthographic is None:
        camera = {"type": "perspective", "name": "Camera",
                  "perspective": {"yfov": math.radians(stage.yfov_deg), "znear": 0.01,
                                  "aspectRatio": 1.0}}
    else:
        camera = {"type": "orthographic", "name": "Camera",
                  "orthographic": {"xmag": stage.orthographic, "ymag": stage.orthographic,
                                   "znear": 0.01, "zfar": 100.0}}
    doc["cameras"] = [camera]
    doc["nodes"].append({"name": "Camera", "camera": 0,
                         "matrix": _look_matrix(stage.eye, stage.target)})
    if stage.light == "directional":
        light_matrix = _look_matrix(stage.wi, (0.0, 0.0, 0.0))
    else:
        light_matrix = _look_matrix(stage.position, stage.target)
    doc["nodes"].append({"name": "Sun", "matrix": light_matrix,
                         "extensions": {"KHR_lights_punctual": {"light": 0}}})
    doc["scenes"][0]["nodes"] += [len(doc["nodes"]) - 2, len(doc["nodes"]) - 1]
    doc["extensionsUsed"] = ["KHR_lights_punctual"]
    light = {"type": stage.light, "name": "Sun", "color": list(stage.colour),
             "intensity": stage.lux}
    if stage.light == "spot":
        light["spot"] = {"outerConeAngle": math.radians(stage.cone[0]),
                         "innerConeAngle": math.radians(stage.cone[1])}
    doc["extensions"] = {"KHR_lights_punctual": {"lights": [light]}}
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = (
        list(stage.base_colour) + [1.0])
    if stage.texture is not None:
        _add_colour_texture(doc, stage.texture)


def _add_colour_texture(doc, sampler):
    """The base colour texture (in the buffer view `write_glb` left last), with its sampler."""
    filters, wrap = {"linear": ((9729, 9729), 10497), "linear-16": ((9729, 9729), 10497),
                     "nearest": ((9728, 9728), 33648)}[sampler]
    for key in ("textures", "samplers", "images"):
        doc.setdefault(key, [])
    doc["samplers"].append({"magFilter": filters[0], "minFilter": filters[1], "wrapS": wrap,
                            "wrapT": wrap})
    doc["images"].append({"bufferView": len(doc["bufferViews"]) - 1, "mimeType": "image/png"})
    doc["textures"].append({"source": len(doc["images"]) - 1,
                            "sampler": len(doc["samplers"]) - 1})
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {
        "index": len(doc["textures"]) - 1}


def write_glb(path, mesh, normal_png=None, normal_scale=1.0, albedo=0.8, stage=None):
    """Writes `mesh` (positions, normals, uvs or None, triangles) as a GLB whose one material
    has `albedo` as its base colour and, if given, `normal_png` as its normal texture; with a
    `stage`, its camera, light and base colour too."""
    pos, nrm, uvs, tris = mesh
    blobs = [b"".join(struct.pack("<3f", *p) for p in pos),
             b"".join(struct.pack("<3f", *n) for n in nrm)]
    attributes = {"POSITION": 0, "NORMAL": 1}
    if uvs is not None:
        blobs.append(b"".join(struct.pack("<2f", *uv) for uv in uvs))
        attributes["TEXCOORD_0"] = 2
    index_view = len(blobs)
    blobs.append(b"".join(struct.pack("<3I", *t) for t in tris))
    if normal_png is not None:
        blobs.append(normal_png)
    if stage is not None and stage.texture is not None:
        blobs.append(colour_texture(64, 8, 16 if stage.texture.endswith("-16") else 8))
    bin_chunk, views = b"", []
    for blob in blobs:
        views.append({"buffer": 0, "byteOffset": len(bin_chunk), "byteLength": len(blob)})
        bin_chunk = _pad(bin_chunk + blob, b"\0")
    lo = [min(p[k] for p in pos) for k in range(3)]
    hi = [max(p[k] for p in pos) for k in range(3)]
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3",
         "min": lo, "max": hi},
        {"bufferView": 1, "componentType": 5126, "count": len(nrm), "type": "VEC3"},
    ]
    if uvs is not None:
        accessors.append({"bufferView": 2, "componentType": 5126, "count": len(uvs),
                          "type": "VEC2"})
    accessors.append({"bufferView": index_view, "componentType": 5125,
                      "count": 3 * len(tris), "type": "SCALAR"})
    material = {"name": "surface", "pbrMetallicRoughness": {
        "baseColorFactor": [albedo, albedo, albedo, 1.0],
        "metallicFactor": 0.0, "roughnessFactor": 1.0}}
    doc = {
        "asset": {"version": "2.0", "generator": "terminator-explorer tests/parity"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "surface"}],
        "meshes": [{"primitives": [{"attributes": attributes,
                                    "indices": len(accessors) - 1, "material": 0}]}],
        "materials": [material],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(bin_chunk)}],
    }
    if normal_png is not None:
        material["normalTexture"] = {"index": 0, "scale": normal_scale}
        doc["textures"] = [{"source": 0, "sampler": 0}]
        doc["samplers"] = [{"magFilter": 9729, "minFilter": 9729, "wrapS": 10497,
                            "wrapT": 10497}]
        doc["images"] = [{"bufferView": index_view + 1, "mimeType": "image/png"}]
    if stage is not None:
        _add_stage(doc, stage)
    text = _pad(json.dumps(doc, separators=(",", ":")).encode("utf-8"), b" ")
    total = 12 + 8 + len(text) + 8 + len(bin_chunk)
    out = struct.pack("<4sII", b"glTF", 2, total)
    out += struct.pack("<I4s", len(text), b"JSON") + text
    out += struct.pack("<I4s", len(bin_chunk), b"BIN\0") + bin_chunk
    with open(path, "wb") as f:
        f.write(out)
    return pos


@dataclass
class Scene:
    """One comparison: a mesh, a technique under a renderer profile (`renderer`: "cycles" or
    "mitsuba"), and the settings that are the same render there (`bump_map_correction` is
    Cycles' Bump Map Correction, or Mitsuba's `use_shadowing_function`)."""

    name: str
    mesh: str
    technique: str
    bump_map_correction: bool
    light: tuple = (80.0, 15.0)
    camera: tuple = (20.0, 20.0)
    geometry_offset: float = 0.0
    shading_offset: float = 0.0
    extra: list = field(default_factory=list)
    renderer: str = "cycles"
    stage: Stage = None
    """The file's own camera, light and base colour (`render --scene`), else the orbit camera
    and the tool's light from `camera` and `light`."""


def write_ply(path, mesh):
    """The mesh (positions, normals, uvs or None, triangles) as a binary PLY that Mitsuba's
    `ply` plugin reads as it is (no flip of the uvs, the normals kept)."""
    pos, nrm, uvs, tris = mesh
    props = ["x", "y", "z", "nx", "ny", "nz"] + (["u", "v"] if uvs is not None else [])
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(pos)}"]
    header += [f"property float {p}" for p in props]
    header += [f"element face {len(tris)}", "property list uchar int vertex_indices",
               "end_header"]
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode("ascii"))
        for k in range(len(pos)):
            values = list(pos[k]) + list(nrm[k]) + (list(uvs[k]) if uvs is not None else [])
            f.write(struct.pack("<%df" % len(values), *values))
        for t in tris:
            f.write(struct.pack("<B3i", 3, *t))


@dataclass
class Asset:
    """A scene's mesh as every renderer takes it: the GLB the tool and Blender read, and for
    Mitsuba, which reads no glTF, the same arrays as a PLY and the normal map as a PNG."""

    glb: str
    ply: str
    mesh: tuple
    normal_png: str = None
    normal_scale: float = 1.0


MESHES = {
    "icosphere": lambda: (icosphere(2), None, 1.0),
    "bumpy-sphere": lambda: (uv_sphere(24, 12), bumps_normal_map(256, 8, 35.0, seed=7), 1.0),
    "bumpy-sphere-half": lambda: (
        uv_sphere(24, 12), bumps_normal_map(256, 8, 35.0, seed=7), 0.5),
    "box": lambda: (box_on_plane(), bumps_normal_map(128, 1, 25.0, seed=3), 1.0),
}
"""Each mesh of the suite, made when asked: (mesh, normal map PNG bytes or None, its scale)."""


def build(name, folder, stage=None, tag=""):
    """Writes mesh `name` into `folder` as a GLB (with `stage` in it, if given, named with
    `tag`), and for Mitsuba as a PLY with its normal map as a PNG beside it, and returns its
    `Asset`."""
    mesh, normal, scale = MESHES[name]()
    png = None
    if normal is not None:
        png = f"{folder}/{name}-normal.png"
        with open(png, "wb") as f:
            f.write(normal)
    glb = f"{folder}/{name}{tag}.glb"
    write_glb(glb, mesh, normal, normal_scale=scale, stage=stage)
    ply = f"{folder}/{name}.ply"
    write_ply(ply, mesh)
    return Asset(glb, ply, mesh, png, scale)


SCENES = [
    Scene("icosphere, geometry offset 0.1", "icosphere", "harsh", False, geometry_offset=0.1),
    Scene("icosphere, plain shadow rays", "icosphere", "harsh", False),
    Scene("icosphere, grazing light", "icosphere", "harsh", False, light=(88.0, 5.0)),
    Scene("normal map, Bump Map Correction on", "bumpy-sphere", "estevez", True),
    Scene("normal map, Bump Map Correction off", "bumpy-sphere", "harsh", False),
    Scene("normal map, grazing, correction on", "bumpy-sphere", "estevez", True,
          light=(86.0, -10.0)),
    Scene("normal map, offset 0.1, correction on", "bumpy-sphere", "estevez", True,
          geometry_offset=0.1),
    Scene("normal map scale 0.5, correction on", "bumpy-sphere-half", "estevez", True),
    Scene("normal map, shading offset 0.3", "bumpy-sphere", "shading-offset", False,
          shading_offset=0.3),
    Scene("box on plane, self-shadowing, correction on", "box", "estevez", True,
          light=(60.0, 35.0), camera=(30.0, 25.0)),
    # The file's own camera, sun and base colour (`render --scene`; Blender's importer sets
    # the same up), the sun placed so that the terminator crosses the view.
    Scene("file scene: camera, sun, base colour", "icosphere", "harsh", False,
          stage=Stage(eye=(2.2, 1.4, 3.6), wi=(1.0, 0.35, -0.25))),
    Scene("file scene: orthographic camera", "icosphere", "harsh", False,
          stage=Stage(eye=(-3.0, 0.8, 2.5), orthographic=1.25, wi=(0.6, 0.5, -0.9))),
    Scene("file scene: normal map, correction on", "bumpy-sphere", "estevez", True,
          stage=Stage(eye=(0.5, 2.0, 4.0), yfov_deg=32.0, wi=(1.0, -0.1, -0.3),
                      colour=(0.9, 1.0, 1.0), lux=683.0 * 2.5)),
    Scene("file scene: box on plane, offset 0.1", "box", "estevez", True, geometry_offset=0.1,
          stage=Stage(eye=(3.5, 3.0, 4.5), target=(0.0, 0.3, 0.0), yfov_deg=45.0,
                      wi=(0.9, 0.6, 0.4))),
    Scene("file scene: point light", "icosphere", "harsh", False,
          stage=Stage(eye=(2.5, 1.5, 3.5), light="point", position=(2.2, 1.0, -1.0),
                      lux=683.0 * math.pi * 6.0)),
    Scene("file scene: spot light, normal map", "bumpy-sphere", "estevez", True,
          stage=Stage(eye=(0.5, 2.0, 4.0), yfov_deg=32.0, light="spot",
                      position=(1.5, 2.5, 0.5), cone=(14.0, 6.0), lux=683.0 * math.pi * 5.0)),
    Scene("file scene: point light, box on plane", "box", "estevez", True,
          stage=Stage(eye=(3.5, 3.0, 4.5), target=(0.0, 0.3, 0.0), yfov_deg=45.0,
                      light="point", position=(1.5, 2.2, 1.2), lux=683.0 * math.pi * 4.0)),
    Scene("file scene: base colour texture, normal map", "bumpy-sphere", "estevez", True,
          stage=Stage(eye=(0.5, 2.0, 4.0), yfov_deg=32.0, wi=(1.0, 0.5, 0.9),
                      base_colour=(1.0, 0.9, 0.8), texture="linear")),
    Scene("file scene: 16-bit base colour texture", "bumpy-sphere", "estevez", True,
          stage=Stage(eye=(0.5, 2.0, 4.0), yfov_deg=32.0, wi=(1.0, 0.5, 0.9),
                      base_colour=(1.0, 0.9, 0.8), texture="linear-16")),
    Scene("file scene: nearest, mirrored texture, box", "box", "estevez", True,
          geometry_offset=0.1,
          stage=Stage(eye=(3.5, 3.0, 4.5), target=(0.0, 0.3, 0.0), yfov_deg=45.0,
                      wi=(0.9, 0.6, 0.4), base_colour=(1.0, 1.0, 1.0), texture="nearest")),
    # Mitsuba 3: `normalmap` around a `diffuse`, `use_shadowing_function` on for estevez and
    # off for harsh. Mitsuba has no geometry or shading offset and no map strength.
    Scene("icosphere", "icosphere", "harsh", False, renderer="mitsuba"),
    Scene("icosphere, grazing light", "icosphere", "harsh", False, light=(88.0, 5.0),
          renderer="mitsuba"),
    Scene("normal map, shadowing function on", "bumpy-sphere", "estevez", True,
          renderer="mitsuba"),
    Scene("normal map, shadowing function off", "bumpy-sphere", "harsh", False,
          renderer="mitsuba"),
    Scene("normal map, grazing, shadowing on", "bumpy-sphere", "estevez", True,
          light=(86.0, -10.0), renderer="mitsuba"),
    Scene("box on plane, self-shadowing, shadowing on", "box", "estevez", True,
          light=(60.0, 35.0), camera=(30.0, 25.0), renderer="mitsuba"),
]
