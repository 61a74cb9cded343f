"""Tune DreamWorks' alpha for a terminator band of a target width, by bisection (no scipy).

The band is where the light fades, 0.05 < G < 0.95; its median width over x is the metric
band_width_deg, which grows with alpha, measured on a grid of the framework's square. An artist who wants the terminator softened over
about 3 degrees asks for alpha:

    python3 tune_alpha.py --width 3 --out alpha.json
"""

import argparse
import json
import math

import shadow_terminator as st


def width(alpha: float, delta: float, size: int) -> float:
    """The band's median width in degrees at alpha."""
    return st.metrics("dreamworks", size=size, alpha=alpha, delta=delta)["dreamworks"]["band_width_deg"]


def tune(target: float, delta: float, size: int) -> tuple[float, float, int]:
    """The smallest alpha whose band is at least `target` degrees wide, its width, and the
    number of bisection steps. The width is measured on the grid, so it moves in steps of a
    cell (180 / size degrees): the bisection stops when alpha is known to 1e-6 rad."""
    lo, hi = 1e-6, math.pi / 2 - delta - 1e-6
    if not width(lo, delta, size) < target <= width(hi, delta, size):
        raise SystemExit(f"no alpha gives a {target} degree band with delta = {delta}")
    steps = 0
    while hi - lo > 1e-6:
        steps += 1
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if width(mid, delta, size) < target else (lo, mid)
    return hi, width(hi, delta, size), steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--width", type=float, default=3.0, help="the band's width, degrees")
    parser.add_argument("--delta", type=float, default=0.1, help="delta, radians")
    parser.add_argument("--size", type=int, default=512, help="grid cells a side")
    parser.add_argument("--out", default="alpha.json")
    args = parser.parse_args()
    alpha, w, steps = tune(args.width, args.delta, args.size)
    print(f"alpha = {alpha:.5f} rad ({math.degrees(alpha):.3f} deg) gives a "
          f"{w:.3f} degree band with delta = {args.delta} ({steps} steps)")
    with open(args.out, "w") as f:
        json.dump({"alpha": alpha, "delta": args.delta, "band_width_deg": w, "steps": steps}, f)


if __name__ == "__main__":
    main()
