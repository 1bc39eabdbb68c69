#!/usr/bin/env bash
# CTest optimize_gait_threads_and_resume: issue 14's done-when on the committed gait search, for
# both algorithms. `felis optimize configs/optimize/gait_port.yaml --set generations=3 --set
# population=8` (0.6 s episodes) with --threads 1 and --threads 2 writes byte-identical best.yaml
# and records; a run killed with kill -9 after generation 1 and resumed writes the same bytes.
#   optimize_gait_resume_test.sh FELIS WORKDIR      (run from the repository root)
set -euo pipefail
felis=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

compare() {  # the answer and every record of two run folders
  local a=$1 b=$2 what=$3
  for file in best.yaml pareto.csv progress.csv; do
    cmp "$a/$file" "$b/$file" || fail "$what: $file differs"
  done
  for gen in "$a"/generations/gen_*.csv; do
    cmp "$gen" "$b/generations/$(basename "$gen")" || fail "$what: $(basename "$gen") differs"
  done
  [ "$(ls "$a/generations" | wc -l)" = "$(ls "$b/generations" | wc -l)" ] ||
    fail "$what: different generation files"
}

for algorithm in cmaes nsga2; do
  # Short episodes from one start, measured from 0.1 s, so that the test stays quick.
  run=(configs/optimize/gait_port.yaml --set algorithm=$algorithm --set generations=3
    --set population=8 --set duration=0.6 --set 'variants=[{measure_from: 0.1}]')
  "$felis" optimize "${run[@]}" --threads 1 --out "$work/$algorithm-t1" 2> "$work/$algorithm-t1.log"
  "$felis" optimize "${run[@]}" --threads 2 --out "$work/$algorithm-t2" 2> "$work/$algorithm-t2.log"
  compare "$work/$algorithm-t1" "$work/$algorithm-t2" "$algorithm, threads 1 vs 2"

  "$felis" optimize "${run[@]}" --threads 2 --out "$work/$algorithm-killed" \
    2> "$work/$algorithm-killed.log" &
  pid=$!
  for _ in $(seq 1200); do
    [ -e "$work/$algorithm-killed/generations/gen_0001.csv" ] && break
    sleep 0.01
  done
  [ -e "$work/$algorithm-killed/generations/gen_0001.csv" ] || fail "$algorithm: no generation 1"
  kill -9 "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  [ ! -e "$work/$algorithm-killed/best.yaml" ] || fail "$algorithm: the run ended before the kill"
  "$felis" optimize "${run[@]}" --threads 1 --resume --out "$work/$algorithm-killed" \
    2> "$work/$algorithm-resumed.log"
  grep -q "resumed from" "$work/$algorithm-killed/optimize.log" || fail "$algorithm: did not resume"
  compare "$work/$algorithm-t1" "$work/$algorithm-killed" "$algorithm, killed and resumed"
  echo "$algorithm: threads 1 = threads 2 = killed after generation 1 and resumed, byte for byte"
done
