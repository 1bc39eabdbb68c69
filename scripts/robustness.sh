#!/usr/bin/env bash
# Robustness of the three gaits (issue "The cat walks", point 5): each of configs/walk.yaml,
# slow.yaml and trot.yaml for 60 s as configured, on ground friction 0.6 and 1.2, with the torso
# mass -10 % and +10 %, and from a perturbed start (dropped from 1 cm with a 0.1 m/s sideways push).
#   scripts/robustness.sh [OUT [DIR [PARAMS]]]
# OUT: default results/robustness. DIR: the folder with walk.yaml, slow.yaml and trot.yaml
# (default configs). PARAMS: a parameter file to run instead of the one the scenarios name.
# Needs build/felis (or FELIS=path).
# Writes OUT/<gait>_<case>/summary.yaml and OUT/robustness.md, a table of survival time, distance,
# steady speed and stride frequency. Falls are reported, not hidden.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/robustness}
dir=${2:-configs}
params=${3:-}
felis=${FELIS:-build/felis}
common=()
[ -n "$params" ] && common=(--set "controller.params=$params")
mkdir -p "$out"

# The torso mass of the model a gait's scenario names (through its base: chain), times a factor,
# to four decimals: given back with --set model.torso.mass, so no model file is copied or edited.
scaled_mass() {
  local mass
  mass=$("$felis" validate "$dir/$1.yaml" "${common[@]}" --get model.torso.mass)
  python3 -c "import sys; print('%.4f' % (float(sys.argv[1]) * float(sys.argv[2])))" "$mass" "$2"
}

# A top-level scalar of summary.yaml ("key: value" lines).
value() {
  local key rest
  while IFS=': ' read -r key rest; do
    if [ "$key" = "$1" ]; then
      echo "$rest"
      return
    fi
  done < "$2"
}
{
  echo "| gait | case | survived (s of 60) | fell | distance (m) | steady speed (m/s) | stride frequency (Hz) |"
  echo "|---|---|---|---|---|---|---|"
} > "$out/robustness.md"
for gait in walk slow trot; do
  cases=(
    "nominal|"
    "friction_0.6|--set terrain.friction=0.6"
    "friction_1.2|--set terrain.friction=1.2"
    "torso_mass_-10%|--set model.torso.mass=$(scaled_mass "$gait" 0.9)"
    "torso_mass_+10%|--set model.torso.mass=$(scaled_mass "$gait" 1.1)"
    "perturbed_start|--set start.drop_height=0.01 --set start.velocity=[0,0.1,0]"
  )
  for entry in "${cases[@]}"; do
    name=${entry%%|*}
    args=${entry#*|}
    run_dir="$out/${gait}_$name"
    # shellcheck disable=SC2086
    "$felis" run "$dir/$gait.yaml" --no-render --set duration=60 --set output.timeseries=false \
      --set output.plots=false \
      "${common[@]}" $args --out "$run_dir" > /dev/null
    s="$run_dir/summary.yaml"
    printf '| %s | %s | %.2f | %s | %.3f | %.3f | %.2f |\n' "$gait" "$name" "$(value t_stop "$s")" \
      "$(value fell "$s")" "$(value distance "$s")" "$(value steady_speed "$s")" \
      "$(value stride_frequency "$s")" >> "$out/robustness.md"
    echo "robustness: $gait $name: t_stop $(value t_stop "$s") s, fell $(value fell "$s")" >&2
  done
done
echo "robustness: table in $out/robustness.md" >&2
