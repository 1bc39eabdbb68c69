#!/usr/bin/env bash
# CTest validate_configs: `felis validate` over every YAML file under configs/ (experiments
# included) and over the optimiser's answers that name models and parameter files by path
# (results/optimization/*/best.yaml and best_scenarios/*.yaml). The files are globbed when the
# test runs, so a new config is covered without re-running CMake. `felis validate` reads each with
# the loader of its kind (model, parameters, optimization, muscle bench, scenario); this script
# also checks that the files of configs/models/ and configs/params/ are read as what they are.
#   validate_configs_test.sh FELIS SOURCE_DIR
set -euo pipefail
felis=$1
cd "$2"
files=()
while IFS= read -r -d '' file; do files+=("$file"); done < <(
  find configs -name '*.yaml' -print0 | sort -z
  find results/optimization -path '*/best_scenarios/*.yaml' -print0 | sort -z
  find results/optimization -name best.yaml -print0 | sort -z
)
[ "${#files[@]}" -gt 0 ] || { echo "validate_configs: no YAML files found" >&2; exit 1; }
report=$("$felis" validate "${files[@]}")
echo "$report"
expect_kind() {  # every file under folder $1 reads as kind $2
  local line
  while IFS= read -r line; do
    case "$line" in
      "$1"/*": ok ($2)") ;;
      "$1"/*) echo "validate_configs: expected ($2): $line" >&2; exit 1 ;;
    esac
  done <<< "$report"
}
expect_kind configs/models model
expect_kind configs/params parameters
echo "validate_configs: ${#files[@]} files ok"
