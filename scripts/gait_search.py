#!/usr/bin/env python3
"""Done-when search: a separable CMA-ES (Ros & Hansen 2008) over one parameter file's free
parameters (and, optionally, each pattern's CPG period), scored on what issue #6 asks of the
three gaits rather than on the paper's F1/F2:

  per pattern  100 x (fraction of the episode not survived)
             + 20 x max(0, footfall-phase error - phase_margin)     (0.5 without a stride)
             + 200 x max(0, min_speed - steady speed)                (m/s)
  across       200 x [max(0, order x v_slow - v_walk) + max(0, order x v_walk - v_trot)]

Every candidate runs `felis run` on the three scenarios (two processes at a time by default).
Writes into OUT: log.csv (one row per generation), best.yaml (the best parameter file found so
far, rewritten atomically after each generation) and best.txt (its score and per-pattern numbers).

  scripts/gait_search.py --scenarios DIR --params START.yaml --out OUT [--duration 15]
                         [--generations 60] [--sigma 0.05] [--seed 1] [--jobs 2] [--periods]
                         [--drops 0.005,0.01]

Needs python3-yaml. Interrupt with Ctrl-C: best.yaml holds the best set of the finished
generations, and the same command resumes from OUT/checkpoint.json. The same seed and the same felis give the same search.
"""
import argparse
import concurrent.futures as futures
import json
import math
import os
import random
import re
import subprocess
import sys
import tempfile

import yaml

PATTERNS = ("walk", "slow", "trot")
# Footfall phases of LF, RF, RH after LH (issue #6).
TARGET_PHASES = {"walk": (0.25, 0.75, 0.5), "slow": (0.25, 0.75, 0.5), "trot": (0.5, 0.0, 0.5)}
PERIOD_RANGES = {"walk": (0.7, 1.1), "slow": (1.0, 1.6), "trot": (0.45, 0.75)}
ENTRY = re.compile(r"^(\s+)(\w+): \{([^}]*)\}(.*)$")


def read_free_parameters(path):
    """(name, value, lo, hi) of every parameter of a felis parameter file that has a range."""
    free = []
    for line in open(path):
        m = ENTRY.match(line)
        if not m:
            continue
        fields = dict(re.findall(r"(\w+): (\[[^\]]*\]|[^,]+)", m.group(3)))
        if "range" in fields:
            lo, hi = (float(v) for v in fields["range"].strip("[] ").split(","))
            free.append((m.group(2), float(fields["value"]), lo, hi))
    return free


def write_parameter_file(base, out, values, header):
    """base with the value of each parameter in values replaced; written atomically."""
    lines = [header]
    for line in open(base):
        m = ENTRY.match(line.rstrip("\n"))
        if m and m.group(2) in values:
            body = re.sub(r"value: [^,}]+", "value: %r" % values[m.group(2)], m.group(3), count=1)
            line = "%s%s: {%s}%s\n" % (m.group(1), m.group(2), body, m.group(4))
        lines.append(line)
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write("".join(lines))
    os.replace(tmp, out)


def circular_error(a, b):
    d = abs(a - b) % 1.0
    return min(d, 1.0 - d)


def run_pattern(felis, scenario, params, duration, period, drop, out_dir):
    cmd = [felis, "run", scenario, "--no-render", "--set", "controller.params=" + params,
           "--set", "duration=%g" % duration, "--set", "start.drop_height=%g" % drop, "--out", out_dir]
    if period is not None:
        cmd += ["--set", "controller.cpg.period=%r" % period]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    try:
        return yaml.safe_load(open(os.path.join(out_dir, "summary.yaml")))
    except OSError:
        return None


def score(summaries, duration, args):
    """(cost, per-pattern report) of the three summaries."""
    cost, report, speed = 0.0, {}, {}
    for g in summaries:
        s = summaries[g]
        if s is None:
            return 1e9, {g: "no summary"}
        survived = float(s["t_stop"]) / duration if s["fell"] else 1.0
        ph = s["phase_offset"]
        if float(s["stride_frequency"]) > 0.0:
            err = max(circular_error(ph[k], t) for k, t in zip(("LF", "RF", "RH"), TARGET_PHASES[g]))
        else:
            err = 0.5
        v = float(s["steady_speed"])
        speed[g] = v
        cost += 100.0 * (1.0 - survived) + 20.0 * max(0.0, err - args.phase_margin)
        cost += 200.0 * max(0.0, args.min_speed - v)
        report[g] = "t=%.1f v=%.3f sf=%.2f ph=%.2f,%.2f,%.2f err=%.2f" % (
            float(s["t_stop"]), v, float(s["stride_frequency"]), ph["LF"], ph["RF"], ph["RH"], err)
    if len(speed) == len(PATTERNS):
        cost += 200.0 * (max(0.0, args.order * speed["slow"] - speed["walk"]) +
                         max(0.0, args.order * speed["walk"] - speed["trot"]))
    return cost, report


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenarios", required=True, help="folder with walk.yaml, slow.yaml, trot.yaml")
    ap.add_argument("--params", required=True, help="start parameter file (its ranges = the search space)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--felis", default=os.path.join(os.path.dirname(__file__), "..", "build", "felis"))
    ap.add_argument("--duration", type=float, default=15.0)
    ap.add_argument("--generations", type=int, default=60)
    ap.add_argument("--population", type=int, default=0, help="0 = 4 + 3 ln n")
    ap.add_argument("--sigma", type=float, default=0.05, help="initial step, fraction of each range")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--drops", default="0.005", help="start drop heights [m]; the cost is their mean")
    ap.add_argument("--patterns", default="walk,slow,trot", help="the speed order needs all three")
    ap.add_argument("--periods", action="store_true", help="search each pattern's CPG period too")
    ap.add_argument("--phase-margin", type=float, default=0.06)
    ap.add_argument("--min-speed", type=float, default=0.03)
    ap.add_argument("--order", type=float, default=1.25, help="wanted ratio of neighbouring speeds")
    args = ap.parse_args()

    felis = os.path.abspath(args.felis)
    params = os.path.abspath(args.params)
    os.makedirs(args.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="gait_search_")
    drops = [float(v) for v in args.drops.split(",")]
    patterns = args.patterns.split(",")
    free = read_free_parameters(params)
    names = [f[0] for f in free]
    lo = [f[2] for f in free]
    hi = [f[3] for f in free]
    start = [(f[1] - f[2]) / (f[3] - f[2]) if f[3] > f[2] else 0.5 for f in free]
    if args.periods:
        for g in patterns:
            scen = yaml.safe_load(open(os.path.join(args.scenarios, g + ".yaml")))
            names.append("period_" + g)
            lo.append(PERIOD_RANGES[g][0])
            hi.append(PERIOD_RANGES[g][1])
            p = float(scen["controller"]["cpg"]["period"])
            start.append((p - lo[-1]) / (hi[-1] - lo[-1]))
    n = len(names)

    # sep-CMA-ES constants (Hansen's tutorial, with the separable learning rates x (n + 2) / 3).
    lam = args.population or 4 + int(3 * math.log(n))
    mu = lam // 2
    w = [math.log(mu + 0.5) - math.log(i + 1) for i in range(mu)]
    w = [x / sum(w) for x in w]
    mueff = 1.0 / sum(x * x for x in w)
    cs = (mueff + 2) / (n + mueff + 5)
    ds = 1 + 2 * max(0.0, math.sqrt((mueff - 1) / (n + 1)) - 1) + cs
    cc = (4 + mueff / n) / (n + 4 + 2 * mueff / n)
    c1 = 2 / ((n + 1.3) ** 2 + mueff) * (n + 2) / 3
    cmu = min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((n + 2) ** 2 + mueff) * (n + 2) / 3)
    chi = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))

    rng = random.Random(args.seed)
    mean, sigma = list(start), args.sigma
    C, ps, pc = [1.0] * n, [0.0] * n, [0.0] * n
    best = (float("inf"), None, None)
    log = open(os.path.join(args.out, "log.csv"), "a")
    if log.tell() == 0:
        log.write("generation,evaluations,sigma,best_of_generation,best_so_far,median\n")

    def decode(y):
        return {k: lo[i] + min(1.0, max(0.0, y[i])) * (hi[i] - lo[i]) for i, k in enumerate(names)}

    def evaluate(tag, y):
        x = decode(y)
        pfile = os.path.join(work, tag + ".yaml")
        write_parameter_file(params, pfile, {k: v for k, v in x.items() if not k.startswith("period_")}, "")
        total, reports = 0.0, {}
        for d, drop in enumerate(drops):
            runs = {}
            for g in patterns:
                runs[g] = run_pattern(felis, os.path.abspath(os.path.join(args.scenarios, g + ".yaml")),
                                      pfile, args.duration, x.get("period_" + g), drop,
                                      os.path.join(work, "%s_%s_%d" % (tag, g, d)))
            cost, report = score(runs, args.duration, args)
            total += cost / len(drops)
            for g, r in report.items():
                reports[g if d == 0 else "%s@%g" % (g, drop)] = r
        return total, reports

    pool = futures.ThreadPoolExecutor(max_workers=max(1, args.jobs))
    evaluations, first = 0, 0
    checkpoint = os.path.join(args.out, "checkpoint.json")
    if os.path.exists(checkpoint):  # resume exactly where the last finished generation left off
        state = json.load(open(checkpoint))
        if state["names"] != names:
            sys.exit("gait_search.py: %s was written for other parameters" % checkpoint)
        mean, sigma, C, ps, pc = state["mean"], state["sigma"], state["C"], state["ps"], state["pc"]
        evaluations, first = state["evaluations"], state["generation"] + 1
        best = (state["best_cost"], state["best_x"], state["best_report"])
        rng.setstate((state["rng"][0], tuple(state["rng"][1]), state["rng"][2]))
        print("resuming after generation %d (best %.3f)" % (first - 1, best[0]), flush=True)
    for gen in range(first, args.generations + 1):
        if gen == 0:
            zs = [[0.0] * n]  # the start itself
        else:
            zs = [[rng.gauss(0.0, 1.0) for _ in range(n)] for _ in range(lam)]
        ys = [[mean[i] + sigma * math.sqrt(C[i]) * z[i] for i in range(n)] for z in zs]
        results = list(pool.map(lambda a: evaluate("g%d_%d" % (gen, a[0]), a[1]), enumerate(ys)))
        evaluations += len(ys)
        order = sorted(range(len(ys)), key=lambda k: results[k][0])
        if results[order[0]][0] < best[0]:
            k = order[0]
            best = (results[k][0], decode(ys[k]), results[k][1])
            header = ("# gait_search.py generation %d, candidate %d: done-when cost %.3f\n# %s\n"
                      % (gen, k, best[0], "\n# ".join("%s %s" % kv for kv in sorted(best[2].items()))))
            header += "".join("# CPG %s: %r\n" % (k2, v) for k2, v in best[1].items() if k2.startswith("period_"))
            write_parameter_file(params, os.path.join(args.out, "best.yaml"),
                                 {k2: v for k2, v in best[1].items() if not k2.startswith("period_")}, header)
            with open(os.path.join(args.out, "best.txt"), "w") as f:
                f.write(header)
        costs = sorted(r[0] for r in results)
        log.write("%d,%d,%.5f,%.4f,%.4f,%.4f\n" % (gen, evaluations, sigma, costs[0], best[0], costs[len(costs) // 2]))
        log.flush()
        print("gen %3d  evals %5d  sigma %.4f  best %.3f  so far %.3f  | %s" % (
            gen, evaluations, sigma, costs[0], best[0], " | ".join("%s %s" % kv for kv in sorted(best[2].items()))),
            flush=True)
        if gen == 0:
            continue
        # Update (z space): weighted mean of the mu best steps.
        zw = [sum(w[j] * zs[order[j]][i] for j in range(mu)) for i in range(n)]
        mean = [mean[i] + sigma * math.sqrt(C[i]) * zw[i] for i in range(n)]
        ps = [(1 - cs) * ps[i] + math.sqrt(cs * (2 - cs) * mueff) * zw[i] for i in range(n)]
        norm_ps = math.sqrt(sum(x * x for x in ps))
        hs = norm_ps / math.sqrt(1 - (1 - cs) ** (2 * (gen + 1))) < (1.4 + 2 / (n + 1)) * chi
        pc = [(1 - cc) * pc[i] + (math.sqrt(cc * (2 - cc) * mueff) * math.sqrt(C[i]) * zw[i] if hs else 0.0)
              for i in range(n)]
        C = [(1 - c1 - cmu) * C[i] + c1 * pc[i] ** 2 +
             cmu * sum(w[j] * C[i] * zs[order[j]][i] ** 2 for j in range(mu)) for i in range(n)]
        sigma *= math.exp((cs / ds) * (norm_ps / chi - 1))
        mean = [min(1.0, max(0.0, m)) for m in mean]
        state = {"names": names, "generation": gen, "evaluations": evaluations, "mean": mean,
                 "sigma": sigma, "C": C, "ps": ps, "pc": pc, "rng": rng.getstate(),
                 "best_cost": best[0], "best_x": best[1], "best_report": best[2]}
        with open(checkpoint + ".tmp", "w") as f:
            json.dump(state, f)
        os.replace(checkpoint + ".tmp", checkpoint)
    return 0


if __name__ == "__main__":
    sys.exit(main())
