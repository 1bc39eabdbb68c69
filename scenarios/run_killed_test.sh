#!/usr/bin/env bash
# CTest run_killed_leaves_no_temporary (issue 15): `felis run` killed with SIGTERM (or SIGINT)
# while it writes its video dies of that signal and leaves no temporary file: no
# .video.tmp-<pid>-0.mp4 in the output folder and no ffmpeg log in TMPDIR.
#   run_killed_test.sh FELIS WORKDIR      (run from the repository root)
set -euo pipefail
felis=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

for signal in TERM INT; do
  out="$work/$signal" tmp="$work/$signal-tmp"
  mkdir -p "$tmp"
  # setsid: a shell's background job ignores SIGINT; in its own session felis has the default.
  TMPDIR="$tmp" setsid "$felis" run configs/walk.yaml --set duration=20 --out "$out" \
    > "$work/$signal.log" 2>&1 &
  pid=$!
  for _ in $(seq 3000); do
    compgen -G "$out/.video.tmp-*.mp4" > /dev/null && break
    sleep 0.01
  done
  compgen -G "$out/.video.tmp-*.mp4" > /dev/null || fail "SIG$signal: no video being written"
  sleep 0.5  # ffmpeg has the file open and frames are flowing
  kill -s "$signal" "$pid"
  status=0
  wait "$pid" || status=$?
  expected=$((128 + $(kill -l "$signal")))
  [ "$status" = "$expected" ] || fail "SIG$signal: exit status $status, expected $expected"
  left=$(find "$out" "$tmp" -name '*.tmp*' -o -name 'felis-process-*' | sort)
  [ -z "$left" ] || fail "SIG$signal left temporary files: $left"
  echo "SIG$signal: exit $status, no temporary file left"
done
echo PASS
