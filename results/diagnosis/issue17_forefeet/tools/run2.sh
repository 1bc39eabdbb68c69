#!/bin/bash
# run2.sh SCEN PARAMS LABEL [extra --set ...]  (FELIS env var selects the binary)
scen=$1; par=$2; lab=$3; shift 3
felis=${FELIS:-/work/main/build/felis}
dur=${DUR:-20}
out=${OUT:-/tmp/dg/runs}/$lab
rm -rf $out
nice -n 5 $felis run $scen --set duration=$dur --no-render --set output.plots=false --set controller.params=$par "$@" --out $out >$out.log 2>&1 || { echo "$lab FAILED: $(tail -2 $out.log)"; exit 1; }
/usr/bin/python3 "$(dirname "$0")"/measure.py $out $lab
