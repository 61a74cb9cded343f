"""Figure 1 of Deshmukh & Green 2020 with matplotlib: G over the framework's square for the
talk's five panels, (a) no handling to (e) DreamWorks' targeted smoothstep.

    python3 figure1.py --out figure1.png
"""

import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import shadow_terminator as st  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=256, help="grid cells a side")
    parser.add_argument("--out", default="figure1.png")
    args = parser.parse_args()
    panels = [t for t in st.techniques() if t["in_figure_1"]]
    fig, axes = plt.subplots(1, len(panels), figsize=(3 * len(panels), 3.4), constrained_layout=True)
    for ax, t in zip(axes, panels):
        values, x, y = st.field(t["id"], args.size)
        image = ax.imshow(values, extent=(0, math.pi / 2, -math.pi / 2, math.pi / 2),
                          vmin=0, vmax=1, cmap="viridis", aspect="auto")
        ax.set_title(f"({t['letter']}) {t['name']}")
        ax.set_xlabel("x = angle(Ns, Ng)")
        ax.set_xticks([0, math.pi / 4, math.pi / 2], ["0", "π/4", "π/2"])
        ax.set_yticks([-math.pi / 2, 0, math.pi / 2], ["−π/2", "0", "π/2"])
    axes[0].set_ylabel("y = signed angle(Ns, ωi)")
    fig.colorbar(image, ax=axes, shrink=0.8, label="G")
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out} ({len(panels)} panels, {args.size}² cells each)")


if __name__ == "__main__":
    main()
