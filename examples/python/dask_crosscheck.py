"""A cross-check of a large snapshot on a Dask cluster (docs/python.md#beyond-one-machine).

The continuous oracle at every particle is the expensive part and every particle's value depends
on its own position only: the particles go to the workers in chunks, each chunk through
fsq.evaluate, and the chunks come back in order; the particle sums (cheap, O(N)) run once here.
Each value is computed by the same code from the same inputs wherever it runs, so the result is
bit-identical to one process's; --check computes that too and exits 1 on any difference.

    python3 examples/python/dask_crosscheck.py                      # 10^6 particles, local cluster
    python3 examples/python/dask_crosscheck.py --particles 10000 --check
    python3 examples/python/dask_crosscheck.py --scheduler tcp://host:8786   # a running cluster
"""

import argparse
import sys
import time

import numpy as np
from dask.distributed import Client, LocalCluster, progress

import fsq

H, KERNEL = 0.01, "wendland_c2"
P, U = "-y*(1 + x + y)", ("x^2 + x*y", "-y")
QUANTITIES = ["Gamma", "gradp:B", "divu:B"]


def lattice(n):
    """About n particles on a square lattice of spacing h / 1.33 under the surface y = 0."""
    dx = H / 1.33
    side = int(np.sqrt(n))
    i, j = np.meshgrid(np.arange(side), np.arange(side), indexing="ij")
    x, y = dx * (i.ravel() + 0.5), -dx * (j.ravel() + 0.5)
    return x, y, np.full(x.size, dx * dx)


def oracle(points):
    """The continuous values at a chunk of points (run on a worker)."""
    r = fsq.evaluate(kernel=KERNEL, h=H, points=points, p=P, u=U, quantities=QUANTITIES,
                     threads=1)
    return {name: (r[name].value, r[name].error) for name in r.columns}


def distributed(client, points, chunks):
    futures = client.map(oracle, np.array_split(points, chunks), pure=False)
    progress(futures)  # a progress bar on stderr while the chunks run
    parts = client.gather(futures)
    return {name: (np.concatenate([p[name][0] for p in parts]),
                   np.concatenate([p[name][1] for p in parts])) for name in parts[0]}


def main():
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--particles", type=int, default=10**6)
    args.add_argument("--chunks", type=int, default=64)
    args.add_argument("--workers", type=int, default=2)
    args.add_argument("--scheduler", help="a running scheduler's address (default: local)")
    args.add_argument("--check", action="store_true", help="compare with one process")
    a = args.parse_args()
    x, y, volume = lattice(a.particles)
    points = np.column_stack([x, y])
    cluster = None if a.scheduler else LocalCluster(n_workers=a.workers, threads_per_worker=1,
                                                    processes=True, dashboard_address=None)
    with Client(a.scheduler or cluster) as client:
        t0 = time.perf_counter()
        continuous = distributed(client, points, a.chunks)
        seconds = time.perf_counter() - t0
    if cluster is not None:
        cluster.close()
    u = x * x + x * y
    sums = fsq.particle_sums(kernel=KERNEL, h=H, x=x, y=y, volume=volume,
                             p=-y * (1 + x + y), u=u, v=-y, quantities=QUANTITIES)
    print(f"\n{x.size} particles, {a.chunks} chunks: {seconds:.1f} s on the cluster")
    delta = 2 * H  # the support: the lattice's sides and bottom are no surface of the scene
    seen = (x > delta) & (x < x.max() - delta) & (y > y.min() + delta)
    print(f"  over the {seen.sum()} particles whose support sees only the free surface:")
    for name in QUANTITIES:
        d = np.abs(np.asarray(sums[name]) - continuous[name][0])[seen]
        print(f"  {name:8s} max |particle - continuous| {d.max():.3e}, "
              f"largest bound on the continuous value {continuous[name][1][seen].max():.1e}")
    if a.check:
        t0 = time.perf_counter()
        one = oracle(points)
        print(f"one process, one thread: {time.perf_counter() - t0:.1f} s")
        same = all(np.array_equal(one[n][k], continuous[n][k]) for n in one for k in (0, 1))
        print("bit-identical to one process" if same else "DIFFERS from one process")
        return 0 if same else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
