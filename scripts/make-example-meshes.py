#!/usr/bin/env python3
"""Writes the example meshes in assets/ (Python 3 standard library only; the same bytes on
every run):

- icosphere-2.obj: a unit icosphere, subdivided twice (320 triangles, 162 vertices), with
  smooth radial normals and no texture coordinates: a low-poly mesh whose interpolated normals
  stray far from its facets, so the shadow terminator shows faceted.
- box-on-plane.obj: a unit cube resting on a 6 x 6 ground plane (y up), flat normals (four
  vertices of its own for each face) and texture coordinates (0..1 on each cube face, 0..6 on
  the plane, so a normal map tiles). The cube's bottom face, which would lie on the plane, is
  left out: 5 + 1 quads, 12 triangles.
- rivets-sphere.glb: a unit UV sphere of 32 segments and 16 rings (960 triangles, 559
  vertices: a seam, and one copy of each pole per segment) with
  normals and texture coordinates but no tangents (the loader makes MikkTSpace ones), and a
  material whose normalTexture (scale 1.0) is assets/rivets-normal.png, embedded in the BIN
  chunk.
- rivets-scene.glb: the same sphere staged as an artist's file is: a perspective camera
  (yfov 30°) on a node up and to the left, a KHR_lights_punctual sun from the upper right
  (683 π lux, π W/m² as Blender's importer reads it, slightly warm), and a
  terracotta base colour, so that `render --scene` draws a terminator across the view.

Run from anywhere: python3 scripts/make-example-meshes.py
"""

import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ASSETS = os.path.join(os.path.dirname(HERE), "assets")


def fmt(x):
    """A coordinate with six decimals, without a negative zero."""
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s


def icosphere(subdivisions):
    """Unit icosphere: (vertices, triangles), triangles counter-clockwise seen from outside."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    raw = [
        (-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0),
        (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
        (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1),
    ]
    verts = [normalize(v) for v in raw]
    faces = [
        (0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
        (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
        (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
        (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1),
    ]
    for _ in range(subdivisions):
        cache = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(verts[a][k] + verts[b][k]) / 2.0 for k in range(3)]
                verts.append(normalize(m))
                cache[key] = len(verts) - 1
            return cache[key]

        new = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    # Make every face wind counter-clockwise seen from outside.
    out = []
    for a, b, c in faces:
        n = cross(sub(verts[b], verts[a]), sub(verts[c], verts[a]))
        centre = [verts[a][k] + verts[b][k] + verts[c][k] for k in range(3)]
        out.append((a, b, c) if dot(n, centre) > 0 else (a, c, b))
    return verts, out


def normalize(v):
    length = math.sqrt(sum(x * x for x in v))
    return tuple(x / length for x in v)


def sub(a, b):
    return tuple(a[k] - b[k] for k in range(3))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(a[k] * b[k] for k in range(3))


def write_icosphere(path):
    verts, faces = icosphere(2)
    lines = [
        "# Unit icosphere, subdivision 2: %d vertices, %d triangles, smooth radial normals."
        % (len(verts), len(faces)),
        "# Made by scripts/make-example-meshes.py (CC0 1.0).",
        "o icosphere-2",
    ]
    lines += ["v %s %s %s" % tuple(fmt(x) for x in v) for v in verts]
    lines += ["vn %s %s %s" % tuple(fmt(x) for x in v) for v in verts]
    lines += ["f %d//%d %d//%d %d//%d" % (a + 1, a + 1, b + 1, b + 1, c + 1, c + 1)
              for a, b, c in faces]
    write_text(path, lines)


def box_on_plane_quads():
    """(corners, normal, uvs) per quad, corners counter-clockwise seen from the normal's side;
    uvs are OBJ's (v up)."""
    h = 0.5
    quads = []
    # Cube faces: (normal, origin corner, edge along u, edge along v).
    for n, o, du, dv in [
        ((0, 0, 1), (-h, 0, h), (1, 0, 0), (0, 1, 0)),     # +Z
        ((0, 0, -1), (h, 0, -h), (-1, 0, 0), (0, 1, 0)),   # -Z
        ((1, 0, 0), (h, 0, h), (0, 0, -1), (0, 1, 0)),     # +X
        ((-1, 0, 0), (-h, 0, -h), (0, 0, 1), (0, 1, 0)),   # -X
        ((0, 1, 0), (-h, 1, h), (1, 0, 0), (0, 0, -1)),    # +Y (top)
    ]:
        corners = [
            o,
            tuple(o[k] + du[k] for k in range(3)),
            tuple(o[k] + du[k] + dv[k] for k in range(3)),
            tuple(o[k] + dv[k] for k in range(3)),
        ]
        quads.append((corners, n, [(0, 0), (1, 0), (1, 1), (0, 1)]))
    s = 3.0
    plane = [(-s, 0, s), (s, 0, s), (s, 0, -s), (-s, 0, -s)]
    quads.append((plane, (0, 1, 0), [(0, 0), (6, 0), (6, 6), (0, 6)]))
    for corners, n, _ in quads:
        a, b, c = corners[0], corners[1], corners[2]
        assert dot(cross(sub(b, a), sub(c, a)), n) > 0, "quad winds the wrong way"
    return quads


def write_box_on_plane(path):
    quads = box_on_plane_quads()
    lines = [
        "# A unit cube (its bottom face left out) resting on a 6 x 6 ground plane, y up;",
        "# flat normals, four vertices per face. %d triangles." % (2 * len(quads)),
        "# Made by scripts/make-example-meshes.py (CC0 1.0).",
    ]
    body_v, body_vt, body_vn, body_f = [], [], [], []
    for q, (corners, n, uvs) in enumerate(quads):
        for p, uv in zip(corners, uvs):
            body_v.append("v %s %s %s" % tuple(fmt(x) for x in p))
            body_vt.append("vt %s %s" % tuple(fmt(x) for x in uv))
        body_vn.append("vn %s %s %s" % tuple(fmt(x) for x in n))
        base = 4 * q + 1
        body_f.append("f " + " ".join("%d/%d/%d" % (base + k, base + k, q + 1) for k in range(4)))
    lines += ["o box-on-plane"] + body_v + body_vt + body_vn + body_f
    write_text(path, lines)


def uv_sphere(segments, rings):
    """Positions, normals, uvs (glTF's: t down the image, the north pole at the top) and
    triangles (counter-clockwise seen from outside) of a unit UV sphere with a seam."""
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
            # A pole copy sits under the middle of its triangle's edge in s.
            s = (i + 0.5) / segments if j in (0, rings) else i / segments
            uvs.append((s, j / rings))
    tris = []
    row = segments + 1
    for j in range(rings):
        for i in range(segments):
            a, b = j * row + i, (j + 1) * row + i
            c, d = b + 1, a + 1
            if j != rings - 1:
                tris.append((a, b, c))
            if j != 0:
                tris.append((a, c, d) if j != rings - 1 else (a, b, d))
    # Leave out the last copy of each pole, which no triangle uses.
    used = sorted({i for t in tris for i in t})
    new_index = {old: new for new, old in enumerate(used)}
    pos = [pos[i] for i in used]
    uvs = [uvs[i] for i in used]
    tris = [tuple(new_index[i] for i in t) for t in tris]
    return pos, list(pos), uvs, tris


def pad(data, fill):
    return data + fill * ((4 - len(data) % 4) % 4)


def look_matrix(eye, target):
    """A glTF node matrix (column-major) at `eye` whose local -z points at `target`, +y up."""
    back = normalize(sub(eye, target))
    right = normalize(cross((0.0, 1.0, 0.0), back))
    up = cross(back, right)
    return [*right, 0.0, *up, 0.0, *back, 0.0, *eye, 1.0]


STAGE = {
    "cameras": [{"name": "Camera", "type": "perspective",
                 "perspective": {"yfov": math.radians(30.0), "znear": 0.1, "aspectRatio": 1.0}}],
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [
        {"name": "Sun", "type": "directional", "color": [1.0, 0.95, 0.85],
         "intensity": round(683.0 * math.pi, 3)}]}},
}
"""What rivets-scene.glb adds to the sphere: a camera, a sun and a base colour."""


def write_rivets_sphere(path, png_path, stage=False):
    pos, nrm, uvs, tris = uv_sphere(32, 16)
    with open(png_path, "rb") as f:
        png = f.read()
    blobs = [
        b"".join(struct.pack("<3f", *p) for p in pos),
        b"".join(struct.pack("<3f", *n) for n in nrm),
        b"".join(struct.pack("<2f", *uv) for uv in uvs),
        b"".join(struct.pack("<3H", *t) for t in tris),
        png,
    ]
    bin_chunk, views = b"", []
    for k, blob in enumerate(blobs):
        view = {"buffer": 0, "byteOffset": len(bin_chunk), "byteLength": len(blob)}
        if k < 3:
            view["target"] = 34962
        elif k == 3:
            view["target"] = 34963
        views.append(view)
        bin_chunk = pad(bin_chunk + blob, b"\0")
    lo = [min(p[k] for p in pos) for k in range(3)]
    hi = [max(p[k] for p in pos) for k in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "terminator-explorer make-example-meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "rivets-sphere"}],
        "meshes": [{"primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
            "indices": 3, "material": 0, "mode": 4}]}],
        "materials": [{
            "name": "rivets",
            "normalTexture": {"index": 0, "scale": 1.0},
            "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0],
                                     "metallicFactor": 0.0, "roughnessFactor": 0.5}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
        "images": [{"bufferView": 4, "mimeType": "image/png"}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3",
             "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": len(nrm), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": len(uvs), "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 3 * len(tris), "type": "SCALAR"},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": len(bin_chunk)}],
    }
    if stage:
        doc.update(STAGE)
        doc["nodes"] += [
            {"name": "Camera", "camera": 0, "matrix": look_matrix((-1.6, 1.2, 3.6), (0, 0, 0))},
            {"name": "Sun", "matrix": look_matrix((1.0, 0.4, 0.6), (0, 0, 0)),
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
        ]
        doc["scenes"][0]["nodes"] += [1, 2]
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = [0.75, 0.42, 0.3, 1.0]
    json_chunk = pad(json.dumps(doc, separators=(",", ":")).encode("utf-8"), b" ")
    total = 12 + 8 + len(json_chunk) + 8 + len(bin_chunk)
    out = struct.pack("<4sII", b"glTF", 2, total)
    out += struct.pack("<I4s", len(json_chunk), b"JSON") + json_chunk
    out += struct.pack("<I4s", len(bin_chunk), b"BIN\0") + bin_chunk
    with open(path, "wb") as f:
        f.write(out)


def write_text(path, lines):
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def main():
    write_icosphere(os.path.join(ASSETS, "icosphere-2.obj"))
    write_box_on_plane(os.path.join(ASSETS, "box-on-plane.obj"))
    write_rivets_sphere(os.path.join(ASSETS, "rivets-sphere.glb"),
                        os.path.join(ASSETS, "rivets-normal.png"))
    write_rivets_sphere(os.path.join(ASSETS, "rivets-scene.glb"),
                        os.path.join(ASSETS, "rivets-normal.png"), stage=True)
    for name in ("icosphere-2.obj", "box-on-plane.obj", "rivets-sphere.glb", "rivets-scene.glb"):
        print("%s: %d bytes" % (name, os.path.getsize(os.path.join(ASSETS, name))))


if __name__ == "__main__":
    main()
