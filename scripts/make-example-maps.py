#!/usr/bin/env python3
"""Makes the example maps in assets/: a riveted-plate normal map and a scales height map.

Pure Python (zlib and struct only), seeded, so the files are the same on every run:

    python3 scripts/make-example-maps.py

- assets/rivets-normal.png: 512x512, 8-bit RGB tangent-space normal map, OpenGL convention
  (green toward the top of the image). Steel plates 128 px square with grooved seams, dome
  rivets every 32 px along each seam (none at the plates' corners), and a fine hammered
  grain. Normals from central differences of the height h:
  n = normalize(-dh/ds, -dh/dt_up, 1), s to the right and t_up toward the top.
- assets/scales-height.png: 512x512, 16-bit grayscale height map of overlapping fish scales
  (rows of half-discs, each sloping down toward its rim), 16 across. Read it with
  `--bump-map`.

Both tile seamlessly. They are CC0 (public domain): see assets/README.md.
"""

import math
import random
import struct
import zlib
from pathlib import Path

N = 512


def png(path, width, height, rows, channels, bits):
    """Writes a PNG of `rows` (lists of ints per row, channels interleaved)."""
    colour = {1: 0, 3: 2}[channels]
    raw = bytearray()
    for row in rows:
        raw.append(0)
        if bits == 8:
            raw.extend(bytes(row))
        else:
            raw.extend(struct.pack(">%dH" % len(row), *row))

    def chunk(kind, data):
        c = struct.pack(">I", len(data)) + kind + data
        return c + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, bits, colour, 0, 0, 0)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
    data += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    Path(path).write_bytes(data)


def value_noise(seed, cells):
    """A smooth tileable value noise on [0, N)^2 with `cells` lattice cells across."""
    rng = random.Random(seed)
    lattice = [[rng.random() for _ in range(cells)] for _ in range(cells)]

    def at(x, y):
        fx, fy = x / N * cells, y / N * cells
        x0, y0 = int(math.floor(fx)), int(math.floor(fy))
        tx, ty = fx - x0, fy - y0
        sx, sy = tx * tx * (3 - 2 * tx), ty * ty * (3 - 2 * ty)
        v = lambda i, j: lattice[j % cells][i % cells]
        top = v(x0, y0) * (1 - sx) + v(x0 + 1, y0) * sx
        bottom = v(x0, y0 + 1) * (1 - sx) + v(x0 + 1, y0 + 1) * sx
        return top * (1 - sy) + bottom * sy

    return at


def rivets_height():
    grain = value_noise(7, 64)
    plate, pitch, radius = 128, 32, 7.0
    h = [[0.0] * N for _ in range(N)]
    for y in range(N):
        for x in range(N):
            # Seams: a groove 3 px wide at each plate edge.
            dx = min(x % plate, plate - x % plate)
            dy = min(y % plate, plate - y % plate)
            seam = min(dx, dy)
            v = -1.5 * max(0.0, 1.0 - seam / 3.0) ** 2
            # Rivets: domes beside the seams, every `pitch` px but not at the plates'
            # corners, 10 px in from the edge.
            for (d, along) in ((dx, y), (dy, x)):
                c = round(along / pitch) * pitch
                if abs(d - 10) < radius + 1 and c % plate != 0:
                    r2 = (d - 10) ** 2 + (along - c) ** 2
                    if r2 < radius * radius:
                        v = max(v, 3.0 * math.sqrt(1.0 - r2 / (radius * radius)))
            h[y][x] = v + 0.35 * grain(x, y)
    return h


def normals(h, strength):
    rows = []
    for y in range(N):
        row = []
        for x in range(N):
            ds = (h[y][(x + 1) % N] - h[y][(x - 1) % N]) * 0.5
            # Toward the top of the image is toward smaller y.
            dt = (h[(y - 1) % N][x] - h[(y + 1) % N][x]) * 0.5
            nx, ny, nz = -strength * ds, -strength * dt, 1.0
            n = math.sqrt(nx * nx + ny * ny + nz * nz)
            row.extend(round((c / n * 0.5 + 0.5) * 255) for c in (nx, ny, nz))
        rows.append(row)
    return rows


def scales_height():
    across = 16
    w = N / across
    rows = []
    for y in range(N):
        row = []
        for x in range(N):
            best = 0.0
            # Each scale is a disc of radius w centred on a staggered lattice; later rows
            # overlap earlier ones, and a scale is highest at its centre.
            j = int(y // (w / 2))
            for jj in (j - 2, j - 1, j, j + 1):
                cy = jj * w / 2
                off = (jj % 2) * w / 2
                for ii in range(-1, across + 2):
                    cx = ii * w + off
                    ddx = (x - cx + N / 2) % N - N / 2
                    ddy = (y - cy + N / 2) % N - N / 2
                    r = math.hypot(ddx, ddy) / w
                    if r < 1.0 and ddy > -0.2 * w:
                        best = max(best, 0.35 + 0.65 * (1.0 - r * r))
            row.append(round(best * 65535))
        rows.append(row)
    return rows


def main():
    out = Path(__file__).resolve().parent.parent / "assets"
    out.mkdir(exist_ok=True)
    png(out / "rivets-normal.png", N, N, normals(rivets_height(), 1.0), 3, 8)
    png(out / "scales-height.png", N, N, scales_height(), 1, 16)
    print("wrote", out / "rivets-normal.png", "and", out / "scales-height.png")


if __name__ == "__main__":
    main()
