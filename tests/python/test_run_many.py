"""felis.run_many: the same results in the same order at any thread count."""

import time

import numpy as np

import felis


def test_run_many_is_deterministic_across_threads(walk):
    scenario = felis.load(walk, overrides={"duration": 1.0, "output.plots": False})
    items = [(scenario, {"controller.cpg.period": 0.8 + 0.1 * k}) for k in range(4)]
    started = time.perf_counter()
    one = felis.run_many(items, threads=1)
    serial = time.perf_counter() - started
    started = time.perf_counter()
    two = felis.run_many(items, threads=2)
    parallel = time.perf_counter() - started
    print(f"run_many: 4 episodes, 1 thread {serial:.2f} s, 2 threads {parallel:.2f} s, "
          f"speed-up {serial / parallel:.2f}x")
    assert len(one) == len(two) == 4
    for a, b in zip(one, two):
        assert a.summary == b.summary
        for name, series in a.timeseries.items():
            assert np.array_equal(series, b.timeseries[name]), name
    # In the items' order: each result is that item's own episode.
    for result, (s, overrides) in zip(two, items):
        assert result.summary == felis.run(s, overrides=overrides).summary
    # Different periods give different walks (the items really differ).
    assert one[0].summary["distance"] != one[3].summary["distance"]


def test_run_many_raises_the_first_bad_item(walk):
    items = [(walk, {"duration": 0.05}), (walk, {"no_such_key": 1})]
    try:
        felis.run_many(items, threads=2)
    except felis.ConfigError as error:
        assert "no_such_key" in str(error)
    else:
        raise AssertionError("no ConfigError")
