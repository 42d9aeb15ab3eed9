#!/usr/bin/env bash
# Runs each libFuzzer target (the `fuzz` preset) for N seconds and prints, per target, the
# executions, the coverage reached and the outcome.
#   tests/fuzz/run_fuzz.sh [SECONDS] [TARGET ...]     (default 60 s, every target)
# New inputs go to build/fuzz/corpus/<target> (the repository's seeds are read, never written);
# a crash, leak or UB report leaves its input in build/fuzz/findings/<target>/. Fix its cause,
# then add the input to tests/fuzz/corpus/<target>/ so fuzz/corpus_replay keeps checking it.
# Exit status 1 when any target found something.
set -uo pipefail
cd "$(dirname "$0")/../.."

seconds=${1:-60}
shift || true
build=build/fuzz
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(station_file zones_file pcd_cloud ply_cloud depth_png evidence_file relay_replies cli_options diligent_folder
           photometric_set display_text)
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0
printf '%-16s %8s %10s %8s %8s  %s\n' target seconds executions cov features outcome
for t in "${targets[@]}"; do
  exe=$build/tests/fuzz/fuzz_$t
  if [ ! -x "$exe" ]; then
    echo "run_fuzz: $exe is not built (cmake --preset fuzz && cmake --build --preset fuzz)" >&2
    exit 2
  fi
  work=$build/corpus/$t findings=$build/findings/$t log=$build/findings/$t.log
  mkdir -p "$work" "$findings"
  started=$SECONDS
  "$exe" "$work" "tests/fuzz/corpus/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1
  status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  if [ $status -eq 0 ]; then
    outcome=clean
  else
    outcome="FOUND: $(grep -m1 -E 'ERROR: |runtime error|terminate called|PropertyViolation|deadly signal' "$log") ($log)"
    failed=1
  fi
  printf '%-16s %8s %10s %8s %8s  %s\n' "$t" "$((SECONDS - started))" "${runs:-?}" "${cov:-?}" "${ft:-?}" "$outcome"
done
exit $failed
