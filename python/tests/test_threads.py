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
    started = time.perf_counter()
    fsq.evaluate(**ARGS)
    batch_seconds = time.perf_counter() - started
    ticks, done = [], threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    ticker = threading.Thread(target=count)
    ticker.start()
    time.sleep(0.005)  # the ticker running before the batch starts
    first = len(ticks)
    began = time.perf_counter()
    fsq.evaluate(**ARGS)
    ended = time.perf_counter()
    done.set()
    ticker.join()
    during = [t for t in ticks[first:] if began < t < ended]
    # with the GIL held the ticker would not tick at all during the batch
    assert len(during) >= max(2, int(0.2 * (ended - began) / 0.001)), (batch_seconds, len(during))
