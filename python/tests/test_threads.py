"""The GIL is released while towline works: Python threads run beside it, and runs in
several threads go in parallel and give the results they give one at a time."""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import towline

LONG = {"simulation.duration": 20.0, "simulation.integrator": "rk4", "cable.segments": 40}


def test_python_runs_while_a_run_is_in_progress():
    towline.run(set={"simulation.duration": 0.1})  # the flow field, built once for the process
    done = threading.Event()
    result = {}

    def work():
        result["r"] = towline.run(set=LONG)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    # With the GIL held by the run, this loop would not advance until the run ended.
    ticks = 0
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    t.join()
    assert result["r"].summary["steps"] > 1000
    assert ticks > 50, f"the main thread ran only {ticks} times during a run of {result['r'].summary['wall_time_s']:.2f} s"


def test_runs_in_threads_match_runs_one_at_a_time():
    sets = [{"simulation.duration": 3.0, "vehicle.tow_point": p} for p in ("paper-2", "paper-6", "paper-9")]
    alone = [towline.run(set=s) for s in sets]
    with ThreadPoolExecutor(max_workers=3) as pool:
        together = list(pool.map(lambda s: towline.run(set=s), sets))
    for a, b in zip(alone, together):
        np.testing.assert_array_equal(a.final_shape, b.final_shape)
        assert a.summary["tow_tension"] == b.summary["tow_tension"]
