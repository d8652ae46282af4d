"""The two errors of a particle gradient against depth, as a picture (docs/python.md): a lattice
under a flat surface, fsq.crosscheck at every particle, and matplotlib's plot of the smoothing
error |continuous - exact| and the discretisation error |particle - continuous| of grad p:B (y)
against the depth in h.

    python3 examples/python/error_split.py error_split.png
"""

import sys

import matplotlib

matplotlib.use("Agg")  # a file, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fsq  # noqa: E402

H = 0.05
SCENE = {"kernel": {"type": "wendland_c2", "h": H}, "surface": {"type": "flat"},
         "p": "-y*(1 + x + y)", "u": ["x", "-y"], "quantities": ["gradp:B"]}


def main(out):
    dx = H / 2
    i, j = np.meshgrid(np.arange(-12, 13), np.arange(12))
    x, y = dx * i.ravel(), -dx * (j.ravel() + 0.5)
    c = fsq.crosscheck(scene=SCENE, x=x, y=y, volume=np.full(x.size, dx * dx),
                       p=-y * (1 + x + y), u=x, v=-y)
    col = c["columns"]["gradp_B_y"]
    seen = (np.abs(x) < 4 * dx) & (-y < 2 * H)  # supports that see only the free surface
    depth = c["depth"][seen] / H
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogy(depth, np.abs(col["continuous"] - col["exact"])[seen], "o", label="smoothing")
    ax.semilogy(depth, np.abs(col["particle"] - col["continuous"])[seen], "s",
                label="discretisation (h/dx = 2)")
    ax.semilogy(depth, col["continuous_error"][seen], "_", label="fsq's bound on the continuous")
    ax.set_xlabel("depth / h")
    ax.set_ylabel("|error| of grad p B, y")
    ax.set_title("Wendland C2 under a flat surface")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"error_split: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "error_split.png"))
