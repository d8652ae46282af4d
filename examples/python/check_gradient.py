"""A particle pressure gradient against the continuous one (docs/python.md): a lattice of
particles under a flat free surface, the particle sums of grad p in form S, and fsq's continuous
grad p:S at the same particles; their difference is the discretisation error of the lattice."""

import numpy as np

import fsq

h, dx = 0.05, 0.05 / 1.33  # the solver's default h / dx
i, j = np.meshgrid(np.arange(-8, 9), np.arange(12))
x, y = dx * i.ravel(), -dx * (j.ravel() + 0.5)  # the top row dx/2 below the surface y = 0
p = -y * (1 + x + y)
sums = fsq.particle_sums(h=h, x=x, y=y, volume=np.full(x.size, dx * dx), p=p,
                         quantities=["gradp:S"])
continuous = fsq.evaluate(h=h, points=np.column_stack([x, y]), p="-y*(1 + x + y)",
                          quantities=["gradp:S"])
error = np.abs(sums["gradp:S"] - continuous["gradp:S"].value).max(axis=1)
seen = (np.abs(x) < 3 * dx) & (-y < 4 * h)  # particles whose support sees no side or bottom
for depth in np.unique(-y[seen]):
    row = seen & (-y == depth)
    print(f"depth {depth / h:4.2f} h: |particle - continuous| = {error[row].max():.2e}"
          f"  (the continuous value's bound {continuous['gradp:S'].error[row].max():.0e})")
