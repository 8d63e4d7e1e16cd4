#!/usr/bin/env bash
# Runs every libFuzzer target (tests/fuzz/, ASan + UBSan) for N seconds each and prints, per
# target, the executions, their rate, the coverage and corpus reached and what was found.
#   bench/fuzz.sh N [TARGET ...]      (default: all targets; FUZZ_JOBS at a time, default 2)
# Each runs for N seconds or 10 M executions, whichever comes first (the issue's bar).
# The corpora grow in build/fuzz-bench-corpus/TARGET across runs; findings (crash-*, leak-*,
# timeout-*, oom-*) are written beside them and listed: each becomes a file in
# tests/fuzz/regressions/TARGET/ that ctest replays once it is fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: bench/fuzz.sh SECONDS [TARGET ...]}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(carmen_line_fuzzer log_pipeline_fuzzer calibration_fuzzer world_fuzzer
                                     config_fuzzer client_command_fuzzer http_router_fuzzer camera_frame_fuzzer scip2_fuzzer mjpeg_fuzzer state_file_fuzzer)
build=${BUILD_DIR:-build}
fuzz_dir="$build/fuzz"
if [ ! -f "$fuzz_dir/build.ninja" ]; then
  cmake -S . -B "$fuzz_dir" -G Ninja -DRICHMAP_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$fuzz_dir" >/dev/null
work="$build/fuzz-bench-corpus"
mkdir -p "$work"

run_one() {
  local target=$1 seconds=$2 work=$3 fuzz_dir=$4
  mkdir -p "$work/$target"
  "$fuzz_dir/tests/fuzz/$target" -max_total_time="$seconds" -runs=10000000 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$work/$target-" "$work/$target" "tests/fuzz/corpus/$target" >"$work/$target.log" 2>&1 || true
}
export LSAN_OPTIONS="suppressions=$(cd "$(dirname "$0")/.." && pwd)/tests/fuzz/lsan.supp"
export -f run_one
touch "$work/.start"
printf '%s\n' "${targets[@]}" | xargs -P "${FUZZ_JOBS:-2}" -I{} bash -c 'run_one "$@"' _ {} "$seconds" "$work" "$fuzz_dir"

failed=0
printf '| target | seconds | executions | exec/s | coverage (edges) | corpus | findings |\n|---|---|---|---|---|---|---|\n'
for target in "${targets[@]}"; do
  log="$work/$target.log"
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)
  rate=$(grep -oE 'stat::average_exec_per_sec: +[0-9]+' "$log" | awk '{print $2}' | tail -1)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | awk '{print $2}')
  corpus=$(find "$work/$target" -type f | wc -l)
  findings=$(find "$work" -maxdepth 1 -type f -name "$target-*" -newer "$work/.start" | wc -l)
  if grep -qE 'ERROR: (AddressSanitizer|libFuzzer|LeakSanitizer)|runtime error:|SUMMARY: ' "$log"; then
    findings=$((findings > 0 ? findings : 1))
  fi
  [ "$findings" -eq 0 ] || failed=$((failed + 1))
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$target" "$seconds" "${runs:-?}" "${rate:-?}" "${cov:-?}" "$corpus" "$findings"
done
find "$work" -maxdepth 1 -type f -name '*-*-*' -newer "$work/.start" | sed 's/^/finding: /'

echo "fuzz: $((${#targets[@]} - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
