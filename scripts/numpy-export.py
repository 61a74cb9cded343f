#!/usr/bin/env python3
"""The reference a researcher would write for `export -t chiang --size 2048 --out FILE.png`.

Chiang et al. 2019's G over the cell centres of Deshmukh & Green 2020's square (x across in
(0, pi/2), y down from pi/2 at the top to -pi/2), coloured with matplotlib's viridis and saved
as a PNG. The README's export figure compares the explorer's whole process against this one's:

    hyperfine -w 2 'python3 scripts/numpy-export.py 2048 /tmp/np.png' \
        'target/release/terminator-explorer export -t chiang --size 2048 --out /tmp/te.png'

Needs numpy and matplotlib (`pip install numpy matplotlib`); nothing in the tests runs it.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def chiang(x, y):
    """G = clamp(cos(x + y) / (cos x cos y), 0, 1): Chiang et al. 2019's Eq. 1, unsmoothed."""
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.cos(x + y) / (np.cos(x) * np.cos(y))
    return np.clip(np.nan_to_num(g, nan=0.0), 0.0, 1.0)


def main():
    side = int(sys.argv[1]) if len(sys.argv) > 1 else 2048
    out = sys.argv[2] if len(sys.argv) > 2 else "numpy-chiang.png"
    step = np.pi / 2 / side
    x = (np.arange(side) + 0.5) * step
    y = np.pi / 2 - (np.arange(side) + 0.5) * (np.pi / side)
    g = chiang(x[None, :], y[:, None])
    plt.imsave(out, g, cmap="viridis", vmin=0.0, vmax=1.0)


if __name__ == "__main__":
    main()
