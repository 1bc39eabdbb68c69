#!/usr/bin/env python3
"""Sweeps the walk's CPG period over 10 values with felis.run_many and plots steady speed,
stride length and duty factor against it into results/figures/speed_vs_period.png.

    PYTHONPATH=build/python /usr/bin/python3 examples/speed_vs_period.py [--threads N]

Each episode is configs/walk.yaml with its period changed (5 s, measured from 2 s as in the
scenario); the whole sweep takes a few seconds on 2 cores.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import felis  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--out", default=str(ROOT / "results/figures/speed_vs_period.png"))
    args = parser.parse_args()

    walk = felis.load(ROOT / "configs/walk.yaml", overrides={"output.plots": False})
    periods = np.linspace(0.6, 1.1, 10)  # around the walk's 0.80 s, up to the slow walk's 1.06 s
    results = felis.run_many(
        [(walk, {"controller.cpg.period": float(p)}) for p in periods], threads=args.threads)
    speed = [r.summary["steady_speed"] for r in results]
    stride = [r.summary["stride_length"] for r in results]
    duty = [np.mean(list(r.summary["duty_factor"].values())) for r in results]
    fell = [r.summary["fell"] for r in results]

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(6, 7))
    for ax, values, label in zip(
            axes, (speed, stride, duty),
            ("steady speed (m/s)", "stride length (m)", "duty factor (mean of legs)")):
        ax.plot(periods, values, "o-")
        ax.plot(periods[fell], np.asarray(values)[fell], "rx", label="fell")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].set_title("Walk: CPG period sweep (configs/walk.yaml, 5 s)")
    axes[-1].set_xlabel("CPG period (s)")
    if any(fell):
        axes[0].legend()
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    for p, v, s, d, f in zip(periods, speed, stride, duty, fell):
        print(f"period {p:.3f} s: speed {v:.3f} m/s, stride {s:.3f} m, duty {d:.3f}"
              + (" (fell)" if f else ""))
    print(f"-> {out}")


if __name__ == "__main__":
    main()
