"""The GIL is released while a batch runs: Python threads evaluate concurrently, each getting the
bits it gets alone, and a pure-Python thread keeps running meanwhile."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import fsq

POINTS = np.column_stack([np.linspace(-1, 1, 400), -np.linspace(0.0, 0.2, 400)])
ARGS = dict(h=0.05, points=POINTS, p="-y*(1 + x + y)", quantities=["Gamma", "gradp:S,C"],
            threads=1)


def test_threads_evaluate_concurrently_to_the_same_bits():
    alone = fsq.evaluate(**ARGS)
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda _: fsq.evaluate(**ARGS), range(4)))
    for r in results:
        assert r["gradp:C"].value.tobytes() == alone["gradp:C"].value.tobytes()


def test_python_runs_while_a_batch_does():
    # a ticker thread appends the time every millisecond; with the GIL held through the batch it
    # could not tick in the batch's middle third, where no Python code of the caller runs
    args = dict(ARGS, points=np.tile(POINTS, (3, 1)))
    ticks, done = [], threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    time.sleep(0.005)
    began = time.perf_counter()
    fsq.evaluate(**args)
    ended = time.perf_counter()
    done.set()
    ticker.join()
    third = (ended - began) / 3
    middle = [t for t in ticks if began + third < t < ended - third]
    assert len(middle) >= 3, f"{len(middle)} ticks in the middle of a {ended - began:.3f} s batch"
