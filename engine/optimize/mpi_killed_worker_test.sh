#!/usr/bin/env bash
# CTest optimize_mpi_killed_worker: kill -9 a worker rank of `mpirun -n 3 felis optimize --mpi`
# mid-run. The run must end with a clear message pointing at --resume, leave an intact
# checkpoint and no temporary file, and `--resume` (with threads, and with MPI) must finish with
# the pareto.csv of an uninterrupted run.
#   mpi_killed_worker_test.sh MPIEXEC FELIS WORKDIR      (run from the repository root)
set -euo pipefail
mpiexec=$1 felis=$2 work=$3
here=$(dirname "$0")
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

run=(configs/optimize.yaml --set population=8 --set generations=8 --set seed=7
  --set duration=0.3)
"$felis" optimize "${run[@]}" --threads 2 --out "$work/reference" 2> "$work/reference.log"

bash "$here/mpi_launch.sh" "$mpiexec" 3 "$felis" optimize "${run[@]}" --mpi \
  --out "$work/killed" > "$work/killed.out" 2> "$work/killed.err" &
launcher=$!  # mpi_launch.sh execs mpirun: this is mpirun, the ranks are its children

# Once generation 1 is written, kill -9 rank 1 (found by the rank OpenMPI puts in its environment).
for _ in $(seq 600); do
  [ -e "$work/killed/generations/gen_0001.csv" ] && break
  sleep 0.05
done
[ -e "$work/killed/generations/gen_0001.csv" ] || fail "generation 1 never appeared"
victim=""
for pid in $(pgrep -P "$launcher"); do
  if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then
    victim=$pid
  fi
done
[ -n "$victim" ] || fail "rank 1 not found among mpirun's children"
kill -9 "$victim"
status=0
wait "$launcher" || status=$?
[ "$status" -ne 0 ] || fail "mpirun exited 0 after a rank was killed"
[ ! -e "$work/killed/pareto.csv" ] || fail "the run finished before the kill (make it longer)"

grep -q "torn down" "$work/killed.err" || { cat "$work/killed.err"; fail "no clear message"; }
grep -q -- "--resume" "$work/killed.err" || { cat "$work/killed.err"; fail "no --resume hint"; }
grep -q "^stopped: .*--resume" "$work/killed/optimize.log" || fail "optimize.log does not say why"
[ -s "$work/killed/checkpoint.bin" ] || fail "no checkpoint"
leftovers=$(find "$work/killed" -name '*.tmp')
[ -z "$leftovers" ] || fail "partially written files left: $leftovers"
echo "killed rank 1 (pid $victim): mpirun exit $status, message:"
grep "felis: error" "$work/killed.err" || true

cp -r "$work/killed" "$work/resumed_threads"
cp -r "$work/killed" "$work/resumed_mpi"
"$felis" optimize "${run[@]}" --threads 2 --resume --out "$work/resumed_threads" \
  2> "$work/resumed_threads.log"
cmp "$work/reference/pareto.csv" "$work/resumed_threads/pareto.csv" ||
  fail "resumed with threads: pareto.csv differs from the uninterrupted run's"
bash "$here/mpi_launch.sh" "$mpiexec" 3 "$felis" optimize "${run[@]}" --mpi --resume \
  --out "$work/resumed_mpi" 2> "$work/resumed_mpi.log"
cmp "$work/reference/pareto.csv" "$work/resumed_mpi/pareto.csv" ||
  fail "resumed with MPI: pareto.csv differs from the uninterrupted run's"
grep "resumed from" "$work/resumed_mpi/optimize.log"
echo "resumed with threads and with MPI: pareto.csv = the uninterrupted run's"
