"""The GIL is released while a batch runs: Python threads evaluate concurrently, each getting the
bits it gets alone, and another thread runs Python while a batch does."""

import sys
import threading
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
    # With a switch interval of an hour, a thread holding the GIL keeps it until it lets go. The
    # worker sets `started` and calls evaluate(): the main thread, woken by `started`, gets the
    # GIL back only when the worker lets go of it. Released by the batch: the main thread runs
    # while the batch does and finds it unfinished. Held through it: the main thread runs only
    # once the worker is done. No timing is involved, so a loaded machine cannot fail it.
    started, finished, seen = threading.Event(), threading.Event(), []

    def worker():
        started.set()
        fsq.evaluate(**ARGS)
        finished.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(3600)
    try:
        thread = threading.Thread(target=worker)
        thread.start()
        started.wait()
        seen.append(finished.is_set())
    finally:
        sys.setswitchinterval(interval)
    thread.join()
    assert seen == [False], "the main thread ran only after the batch: the GIL was held"
