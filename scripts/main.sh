#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, run the gait scenarios
# and regenerate their figures. Outputs: results/runs/<scenario>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
for scenario in configs/stand.yaml; do
  build/felis run "$scenario"
done
