"""felis.optimize on the analytic ZDT1 problem (no simulator): the returned front is ZDT1's."""

import numpy as np

import felis

SMALL = {"problem": "zdt1", "population": 8, "generations": 3, "zdt1_dimension": 5}


def zdt1(x):
    """ZDT1 (Zitzler, Deb, Thiele 2000): f1 = x1, f2 = g (1 - sqrt(f1 / g)),
    g = 1 + 9 sum(x2..xn) / (n - 1)."""
    g = 1.0 + 9.0 * np.sum(x[1:]) / (len(x) - 1)
    return np.array([x[0], g * (1.0 - np.sqrt(x[0] / g))])


def test_optimize_returns_the_front_and_best(tmp_path, root):
    out = felis.optimize(root / "configs/optimize.yaml", threads=2, overrides=SMALL, out=tmp_path)
    assert out["out_dir"] == str(tmp_path)
    assert out["generations"] == 3
    front_x, front_f = out["front_x"], out["front_objectives"]
    assert front_x.shape[1] == 5 and front_f.shape == (front_x.shape[0], 2)
    for x, f in zip(front_x, front_f):
        assert np.allclose(f, zdt1(x), rtol=1e-12, atol=1e-15)
    # Non-dominated among themselves.
    for i, a in enumerate(front_f):
        for j, b in enumerate(front_f):
            assert i == j or not (np.all(b <= a) and np.any(b < a))
    # best: best.yaml's parameters by name, the same numbers as best_x.
    best = out["best"]["parameters"]
    assert [best[f"x{k + 1}"]["value"] for k in range(5)] == list(out["best_x"])
    assert (tmp_path / "pareto.csv").exists()
    # The same front at one thread.
    again = felis.optimize(root / "configs/optimize.yaml", threads=1, overrides=SMALL,
                           out=tmp_path / "one")
    assert np.array_equal(again["front_objectives"], front_f)
