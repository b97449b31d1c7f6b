#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz/ with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (build-fuzz/), and runs each for RUNS executions (default 1000000)
# from seeds: the shipped scenarios, URDFs, generator configuration and a short run's
# sensors.csv, plus the regression corpus tests/fuzz/corpus/<name>/. A crash, a hang (10 s), a
# leak or a sanitizer report stops that harness and its input is saved to
# tests/fuzz/corpus/<name>/, where the default build's ctest replays it from then on.
# Usage: scripts/fuzz.sh [harness ...]   (scenario sensor_log sensor_description urdf mjcf_options;
# default: all)
# Environment: RUNS (executions per harness), MAX_TIME (seconds per harness, 0: no limit; the
# harness stops at whichever comes first), JOBS (harnesses at once, default: the cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${RUNS:-1000000}"
max_time="${MAX_TIME:-0}"
jobs="${JOBS:-$(nproc)}"
build="$root/build-fuzz"
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(scenario sensor_log sensor_description urdf mjcf_options)

"$root/scripts/sanitized_build.sh" $(printf 'fuzz_%s ' "${harnesses[@]}")

# Seeds (not committed: some hold this machine's absolute paths).
seeds="$build/seeds"
rm -rf "$seeds" && mkdir -p "$seeds"/{scenario,sensor_log,sensor_description,urdf,mjcf_options}
cp "$root"/scenarios/*.yaml "$root"/scenarios/sweeps/*.yaml "$seeds/scenario/"
cp "$root"/models/icub_urdf/*.urdf "$root"/tests/data/*.urdf "$seeds/urdf/" 2>/dev/null || true
sed -e "s|^\(urdf: *\)\(.*\)|\1$root/models/icub_mjcf/\2|" -e "s|^\(robot: *\)\(.*\)|\1$root/models/icub_mjcf/\2|" \
  "$root/models/icub_mjcf/generate.yaml" > "$seeds/mjcf_options/generate.yaml"
if [ -x "$root/build/scenarios/icub_forcesim_run" ]; then
  "$root/build/scenarios/icub_forcesim_run" run --duration 0.02 --no-video -q -o "$seeds/run" >/dev/null
  cp "$seeds/run/left_arm_push/sensors.csv" "$seeds/sensor_log/"
  cp "$seeds/run/left_arm_push/sensors.yaml" "$seeds/sensor_description/"
  "$root/build/scenarios/icub_forcesim_run" run "$root/scenarios/yoga_realistic.yaml" --duration 0.02 --no-video -q -o "$seeds/run" >/dev/null
  cp "$seeds/run/yoga_realistic/sensors.yaml" "$seeds/sensor_description/yoga.yaml"
fi

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fuzz_one() {
  local h="$1" corpus="$root/tests/fuzz/corpus/$1" work="$build/work/$1" start status=0
  mkdir -p "$work"
  start=$(date +%s)
  "$build/tests/fuzz/fuzz_$h" -runs="$runs" -max_total_time="$max_time" -timeout=10 -rss_limit_mb=4096 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$corpus/" "$work" "$seeds/$h" "$corpus" \
    > "$build/work/$h.log" 2>&1 || status=$?
  {
    echo "== fuzz_$h: exit status $status, $(( $(date +%s) - start )) s (log: $build/work/$h.log)"
    grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb|ERROR|SUMMARY|Test unit written" \
      "$build/work/$h.log" || true
  } > "$build/work/$h.summary"
  return "$status"
}

echo "fuzzing ${harnesses[*]}: $runs executions each$([ "$max_time" -gt 0 ] && echo " or $max_time s"), $jobs at once"
pids=()
names=()
failed=0
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
  fuzz_one "$h" &
  pids+=($!)
  names+=("$h")
done
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || failed=1
  cat "$build/work/${names[$i]}.summary"
done
[ "$failed" -eq 0 ] || { echo "fuzz.sh: a harness failed; its input is in tests/fuzz/corpus/<name>/" >&2; exit 1; }
