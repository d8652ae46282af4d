"""The convergence order of a particle sum in dx / h, asserted as a CI test would (docs/python.md).

A square lattice fills the fluid under a flat surface, its top row dx/2 below it, h fixed; the
probe is the particle at depth h/4 straight under x = 0 (a particle for every dx = h/2, h/6,
h/18: tripling keeps it on the lattice). The lattice is a product midpoint rule whose boundary
costs O(dx^2) (Euler-Maclaurin; docs/crosscheck.md), so the least-squares slope of
log |particle - continuous| against log(dx / h) must be 2: asserted within [1.6, 2.5], which
fails for a first-order or a wrong sum. Exits 1 when an order is outside."""

import sys

import numpy as np

import fsq

H, B, DEPTH, RATIOS = 0.05, 3.0, 0.25 * 0.05, (2, 6, 18)
P = "-y*(1 + x + y)"
QUANTITIES = ["Gamma", "gradp:B"]


def probe_errors(h_over_dx):
    """|particle - continuous| at the probe for Gamma and the y-component of grad p:B."""
    dx = H / h_over_dx
    reach = int(np.ceil(B * H / dx)) + 1  # the probe's support, and a row more
    i, j = np.meshgrid(np.arange(-reach, reach + 1), np.arange(int(DEPTH / dx) + reach + 1))
    x, y = dx * i.ravel(), -dx * (j.ravel() + 0.5)
    probe = np.flatnonzero((i.ravel() == 0) & np.isclose(y, -DEPTH, rtol=0, atol=dx / 4))[0]
    sums = fsq.particle_sums(h=H, b=B, x=x, y=y, volume=np.full(x.size, dx * dx),
                             p=-y * (1 + x + y), quantities=QUANTITIES)
    exact = fsq.evaluate(h=H, b=B, points=[[x[probe], y[probe]]], p=P, quantities=QUANTITIES)
    return [abs(sums["Gamma"][probe] - exact["Gamma"].value[0]),
            abs(sums["gradp:B"][probe, 1] - exact["gradp:B"].value[0, 1])]


def main():
    errors = np.array([probe_errors(r) for r in RATIOS])
    log_dx = np.log(1.0 / np.array(RATIOS))
    failed = False
    for k, name in enumerate(["Gamma", "gradp:B (y)"]):
        order = np.polyfit(log_dx, np.log(errors[:, k]), 1)[0]
        ok = 1.6 <= order <= 2.5
        failed = failed or not ok
        cells = "  ".join(f"h/dx={r}: {e:.2e}" for r, e in zip(RATIOS, errors[:, k]))
        print(f"{name:12s} {cells}  order {order:.2f} {'ok' if ok else 'outside [1.6, 2.5]'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
