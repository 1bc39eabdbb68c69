#!/usr/bin/env bash
# The 2-thread speed-up of `felis optimize` (a benchmark, not a test: docs/optimize.md records
# its figures). Runs the same short search with --threads 1 and --threads 2, checks that both
# wrote the same best.yaml and prints each run's evaluations per second (run.yaml) and the ratio.
#   bench/optimize_threads.sh [OPTIMISE_FILE] [--set k=v ...]
# Default: configs/optimize/gait_port.yaml (CMA-ES on the gait objective), 3 generations of 16
# candidates, 8 s episodes. Run it on an otherwise idle machine. It also extrapolates the 2-thread
# rate to the paper's search (128 x 201 individuals x 3 patterns x 5 s episodes, issue 16) from
# the simulated seconds per wall second, which run.yaml's numbers and the run's episode count give.
set -euo pipefail
cd "$(dirname "$0")/.."
file=${1:-configs/optimize/gait_port.yaml}
shift || true
sets=(--set generations=3 --set duration=8 "$@")
felis=${FELIS:-build/felis}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rate() {  # evaluations per second of one run folder
  awk '/^evaluations_this_process:/ {e = $2} /^wall_seconds_this_process:/ {s = $2}
       END {printf "%.3f", e / s}' "$1/run.yaml"
}
for threads in 1 2; do
  "$felis" optimize "$file" "${sets[@]}" --threads "$threads" --out "$work/t$threads" \
    2> "$work/t$threads.log"
done
cmp -s "$work/t1/best.yaml" "$work/t2/best.yaml" || { echo "best.yaml differs between 1 and 2 threads"; exit 1; }
one=$(rate "$work/t1") two=$(rate "$work/t2")
echo "file: $file ${sets[*]}"
echo "threads_1_evaluations_per_s: $one"
echo "threads_2_evaluations_per_s: $two"
awk -v a="$one" -v b="$two" 'BEGIN {printf "speed_up_2_threads: %.3f\n", b / a}'
echo "best.yaml identical: yes"
# Simulated seconds per evaluation: scenarios x variants x episode length (after --set).
duration=$("$felis" validate "$file" "${sets[@]}" --get duration)
episodes=$(python3 -c 'import sys, yaml; d = yaml.safe_load(open(sys.argv[1]))
print(len(d["scenarios"]) * max(1, len(d.get("variants") or [])))' "$file")
awk -v r="$two" -v n="$episodes" -v d="$duration" 'BEGIN {
  sim = r * n * d; paper = 128 * 201 * 3 * 5.0
  printf "simulated_s_per_wall_s_2_threads: %.1f\npaper_scale_minutes_2_threads: %.1f\n", sim, paper / sim / 60 }'
