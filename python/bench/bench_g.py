"""How much faster shadow_terminator.g is than the same technique in plain numpy, in one
process: G of DreamWorks' technique over N random (Ng, Ns, wi) triples (10 million by default),
the best of a few runs of each. Checks first that the two agree to 1e-5.

    python3 python/bench/bench_g.py            # 10 000 000 triples, 3 runs each
    python3 python/bench/bench_g.py --rows 1000000 --runs 2
"""

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shadow_terminator as st  # noqa: E402
from transcription import dreamworks  # noqa: E402


def triples(n: int, seed: int = 7):
    """n triples in float32 as a renderer would dump them: Ns within 60 degrees of Ng, wi
    anywhere above Ns's horizon."""
    rng = np.random.default_rng(seed)
    ng = np.tile(np.array([0.0, 0.0, 1.0], np.float32), (n, 1))
    ns = rng.normal(size=(n, 3)).astype(np.float32)
    ns[:, 2] = np.abs(ns[:, 2]) + 1.0
    wi = rng.normal(size=(n, 3)).astype(np.float32)
    return ng, ns, wi


def best(f, runs: int) -> float:
    """The shortest of `runs` timings of f(), in seconds."""
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=10_000_000)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    ng, ns, wi = triples(args.rows)
    ours = st.g("dreamworks", ng, ns, wi)
    theirs = dreamworks(ng, ns, wi)
    err = float(np.max(np.abs(ours - theirs)))
    if err > 1e-5:
        sys.exit(f"the package and the numpy transcription differ by {err:.2e} (> 1e-5)")
    t_ours = best(lambda: st.g("dreamworks", ng, ns, wi), args.runs)
    t_numpy = best(lambda: dreamworks(ng, ns, wi), args.runs)
    print(f"G of dreamworks over {args.rows:,} triples (float32), best of {args.runs}, "
          f"{os.cpu_count()} CPUs:")
    print(f"  numpy transcription  {t_numpy:8.3f} s  ({args.rows / t_numpy / 1e6:6.1f} M/s)")
    print(f"  shadow_terminator.g  {t_ours:8.3f} s  ({args.rows / t_ours / 1e6:6.1f} M/s)")
    print(f"  ratio                {t_numpy / t_ours:8.1f}x  (agree to {err:.1e})")


if __name__ == "__main__":
    main()
