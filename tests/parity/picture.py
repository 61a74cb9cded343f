"""A side-by-side picture of one parity scene: the tool's render, Cycles' render and their
difference (red where the tool is brighter, blue where Cycles is, full at ±5 % of a fully lit
pixel), sRGB-encoded, scaled up by whole pixels so single pixels stay visible. Written as an
8-bit PNG with the standard library alone."""

import struct
import zlib

import numpy as np


def srgb(linear):
    """IEC 61966-2-1 encoding of linear values in [0, 1] to bytes."""
    c = np.clip(linear, 0.0, 1.0)
    s = np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1.0 / 2.4) - 0.055)
    return np.round(s * 255.0).astype(np.uint8)


def difference(ours, theirs, full=0.05 * 0.8):
    """RGB bytes: red where `ours` is brighter, blue where `theirs` is, black where equal."""
    d = np.clip((ours - theirs) / full, -1.0, 1.0)
    rgb = np.zeros(ours.shape + (3,), dtype=np.uint8)
    rgb[..., 0] = np.round(np.maximum(d, 0.0) * 255.0)
    rgb[..., 2] = np.round(np.maximum(-d, 0.0) * 255.0)
    return rgb


def grey(linear):
    """RGB bytes of a grey (h, w) image, or of an (h, w, 3) colour one as it is."""
    if linear.ndim == 3:
        return srgb(linear)
    return np.repeat(srgb(linear)[..., None], 3, axis=2)


def write_png(path, rgb):
    """Writes an (h, w, 3) uint8 array as a PNG."""
    h, w, _ = rgb.shape

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    raw = b"".join(b"\0" + rgb[y].tobytes() for y in range(h))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def side_by_side(path, ours, theirs, scale=3, gap=8, full=0.05 * 0.8):
    """Writes tool | Cycles | difference, each scaled `scale` times, `gap` pixels apart: grey
    (h, w) images, or (h, w, 3) colour ones whose difference is that of their channels' mean;
    the difference is full at `full`."""
    if ours.ndim == 3:
        d = difference(ours.mean(axis=2), theirs.mean(axis=2), full)
    else:
        d = difference(ours, theirs, full)
    panels = [grey(ours), grey(theirs), d]
    panels = [np.kron(p, np.ones((scale, scale, 1), dtype=np.uint8)) for p in panels]
    h, w, _ = panels[0].shape
    out = np.full((h, 3 * w + 2 * gap, 3), 40, dtype=np.uint8)
    for k, p in enumerate(panels):
        out[:, k * (w + gap):k * (w + gap) + w] = p
    write_png(path, out)
