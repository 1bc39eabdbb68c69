#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, run the three gait
# scenarios (walk, slow walk, trot: results/runs/<name>/ with plots, snapshots and video) and
# regenerate the paper's figures (results/figures/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
for scenario in configs/walk.yaml configs/slow.yaml configs/trot.yaml; do
  build/felis run "$scenario"
done
build/felis figures --skip-missing
