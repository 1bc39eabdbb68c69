#!/usr/bin/env bash
# Runs a command on N MPI ranks, as the MPI tests need it on any machine:
#   mpi_launch.sh MPIEXEC N COMMAND [ARGS...]
# --oversubscribe: more ranks than cores is fine (tests use 3 on 2 cores); --allow-run-as-root:
# CI runs as root. The processes of one machine talk through shared memory (self, vader); in a
# sandbox without cross-memory attach (ptrace limits), the single-copy mechanism is switched off.
set -euo pipefail
mpiexec=$1 ranks=$2
shift 2
export OMPI_MCA_btl=self,vader
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1
# OpenMPI keeps its allocations to exit: LeakSanitizer would report them (sanitizer builds).
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
exec "$mpiexec" --allow-run-as-root --oversubscribe -n "$ranks" "$@"
