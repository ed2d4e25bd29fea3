#!/usr/bin/env bash
# Runs every libFuzzer target for SECONDS each (default 60), seeded from the project's own files,
# and reports executions, coverage and findings. Usage: run_fuzz.sh BUILD_DIR [SECONDS] [TARGET...]
# Findings land in BUILD_DIR/fuzz/findings/TARGET/ (crash-*, timeout-*, oom-*); a target's
# corpus grows in BUILD_DIR/fuzz/corpus/TARGET/ across runs. Exit 1 when any target found one.
set -uo pipefail
build=$(cd "$1" && pwd); seconds=${2:-60}; shift 2 || shift $#
src=$(cd "$(dirname "$0")/../.." && pwd)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_json fuzz_cloud fuzz_depth fuzz_urdf fuzz_demonstration fuzz_model
                                     fuzz_scene fuzz_testset fuzz_trial_record fuzz_grasps fuzz_approval
                                     fuzz_candidates fuzz_teach_spec fuzz_bridge)
seed() {  # seed TARGET FILES...: copies the project's own files into the target's seed folder
  local t=$1; shift
  mkdir -p "$build/fuzz/seeds/$t"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$build/fuzz/seeds/$t/$(echo "$f" | md5sum | cut -c1-12)"; done
}
a=$src/assets
seed fuzz_json $a/scenes/*.json $a/testsets/*.json $a/demos/*/demonstration.json $src/screenshots/*.json
seed fuzz_cloud $(ls $a/demos/*/*.pcd 2>/dev/null | head -20) $(find $a -name '*.ply' | head -5)
seed fuzz_depth $(find $a $src/tests -name '*.png' -size -64k | head -10) $(find $a $src/tests -name '*.npy' -o -name '*.pfm' | head -5)
seed fuzz_urdf $(find $a/hands -name '*.urdf')
seed fuzz_demonstration $a/demos/*/demonstration.json
# fuzz_model takes a payload (it adds the header and checksum): the first 200 kB of a model's.
for m in $(find "$src/out" "$src/build" -maxdepth 4 -name '*.ggm' 2>/dev/null | head -2); do
  mkdir -p "$build/fuzz/seeds/fuzz_model"
  tail -c +21 "$m" | head -c 200000 >"$build/fuzz/seeds/fuzz_model/$(basename "$m").payload"
done
seed fuzz_scene $a/scenes/*.json
seed fuzz_testset $a/testsets/*.json
seed fuzz_trial_record $(find $src/screenshots $src/tests -name 'TRIAL*.json' -size -1M 2>/dev/null | head -5)
seed fuzz_grasps $(find $src/screenshots $src/tests $src/out -name '*rasps*.json' -size -2M 2>/dev/null | head -5)
seed fuzz_approval $(find $src/out -name 'approval*.json' 2>/dev/null | head -3)
seed fuzz_candidates $(find $src/screenshots $src/tests $src/out -name '*rasps*.json' -size -2M 2>/dev/null | head -5)
seed fuzz_teach_spec $a/demos/*.json
# The bridge's lines: a hello and its replies, an ack, a status, a reject (hardware/bridge/README.md).
mkdir -p "$build/fuzz/seeds/fuzz_bridge"
for line in '{"protocol": "gengrasp-bridge", "version": 1, "type": "hello", "controller": "arm-1", "hand": "five_finger"}' \
            '{"protocol": "gengrasp-bridge", "version": 1, "type": "hello", "token": "t0k3n"}' \
            '{"protocol": "gengrasp-bridge", "version": 1, "type": "ack", "id": "0123456789abcdef"}' \
            '{"protocol": "gengrasp-bridge", "version": 1, "type": "status", "id": "0123456789abcdef", "state": "succeeded", "message": "done"}' \
            '{"protocol": "gengrasp-bridge", "version": 1, "type": "reject", "id": "0123456789abcdef", "reason": "busy"}'; do
  printf '%s\n' "$line" >"$build/fuzz/seeds/fuzz_bridge/$(printf '%s' "$line" | md5sum | cut -c1-12)"
done
# Seconds one input may take: a test set builds every object it names (49 procedural objects
# with their convex pieces take about 5 s under the sanitizers on a loaded machine).
timeout_of() { case $1 in fuzz_testset) echo 60 ;; *) echo 10 ;; esac; }
status=0
printf '%-20s %10s %8s %8s %s\n' target executions coverage features findings
for t in "${targets[@]}"; do
  exe=$build/tests/fuzz/$t
  [ -x "$exe" ] || { echo "$t: not built ($exe)"; status=1; continue; }
  mkdir -p "$build/fuzz/corpus/$t" "$build/fuzz/findings/$t" "$build/fuzz/seeds/$t"
  log=$build/fuzz/$t.log
  (cd "$build/fuzz/findings/$t" &&
   "$exe" -max_total_time="$seconds" -timeout="$(timeout_of "$t")" -rss_limit_mb=1024 -malloc_limit_mb=1024 -max_len=262144 \
     -print_final_stats=1 "$build/fuzz/corpus/$t" "$build/fuzz/seeds/$t" >"$log" 2>&1)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*')
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*')
  found=$(ls "$build/fuzz/findings/$t" | grep -c -E '^(crash|timeout|oom|leak|slow-unit)-' || true)
  printf '%-20s %10s %8s %8s %s\n' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$found"
  [ "$found" = 0 ] || { status=1; grep -m3 -E 'ERROR|SUMMARY|uncaught' "$log"; }
done
exit $status
