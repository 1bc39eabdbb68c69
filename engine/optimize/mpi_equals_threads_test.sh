#!/usr/bin/env bash
# CTest optimize_mpi_equals_threads: `mpirun -n 3 felis optimize --mpi` writes the same files,
# byte for byte, as the thread run with the same seed: ZDT1 (the machinery) and a tiny episode
# run (the simulator on the worker ranks).
#   mpi_equals_threads_test.sh MPIEXEC FELIS WORKDIR      (run from the repository root)
set -euo pipefail
mpiexec=$1 felis=$2 work=$3
here=$(dirname "$0")
rm -rf "$work"
mkdir -p "$work"

compare() {  # compare DIR_A DIR_B FILE...
  local a=$1 b=$2
  shift 2
  for file in "$@"; do
    if ! cmp -s "$a/$file" "$b/$file"; then
      echo "FAIL: $a/$file and $b/$file differ"
      diff "$a/$file" "$b/$file" | head -20 || true
      exit 1
    fi
  done
}

zdt1=(configs/optimize.yaml --set problem=zdt1 --set population=8 --set generations=6 --set seed=7)
"$felis" optimize "${zdt1[@]}" --threads 1 --out "$work/zdt1_threads" 2> "$work/zdt1_threads.log"
bash "$here/mpi_launch.sh" "$mpiexec" 3 "$felis" optimize "${zdt1[@]}" --mpi \
  --out "$work/zdt1_mpi" 2> "$work/zdt1_mpi.log"
compare "$work/zdt1_threads" "$work/zdt1_mpi" pareto.csv best.yaml generations/gen_0000.csv \
  generations/gen_0003.csv generations/gen_0006.csv
grep -q "MPI: 2 worker ranks x 1 thread" "$work/zdt1_mpi/optimize.log" ||
  { echo "FAIL: the MPI run's log does not name its workers"; exit 1; }
echo "zdt1: MPI (3 ranks) = threads, byte for byte"

episodes=(configs/optimize.yaml --set population=8 --set generations=2 --set seed=7
  --set duration=0.2)
"$felis" optimize "${episodes[@]}" --threads 2 --out "$work/episodes_threads" \
  2> "$work/episodes_threads.log"
bash "$here/mpi_launch.sh" "$mpiexec" 3 "$felis" optimize "${episodes[@]}" --mpi \
  --out "$work/episodes_mpi" 2> "$work/episodes_mpi.log"
compare "$work/episodes_threads" "$work/episodes_mpi" pareto.csv best.yaml \
  generations/gen_0000.csv generations/gen_0002.csv
echo "episodes: MPI (3 ranks) = threads, byte for byte"
