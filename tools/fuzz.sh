#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang++ in build-fuzz/ and runs each for a while.
#   tools/fuzz.sh                 both targets, 60 s each
#   tools/fuzz.sh 3600            both targets, an hour each
#   tools/fuzz.sh 600 plan        one target (world_reader or plan) for 10 minutes
# Environment: STRIDE_FUZZ_DIR (default build-fuzz). For more cores, run one target per terminal.
# The working corpus lives in build-fuzz/corpus/<target>/ and grows from run to run; it starts from the seeds:
# worlds/*.xml, tests/cli/hostile_inputs/ and tests/cli/bad_worlds/ for the world reader, tests/fuzz/seeds/plan/
# for the planner, and every committed regression input (tests/fuzz/regressions/<target>/).
# A crash, leak, sanitizer report or timeout (30 s per input) stops the run and leaves the input in
# build-fuzz/artifacts/<target>/; the script then fails and prints how to turn it into a regression test:
# copy it to tests/fuzz/regressions/<target>/, which ctest replays in every build.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
only=${2:-}
build_dir=${STRIDE_FUZZ_DIR:-build-fuzz}

cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTRIDE_FUZZ=ON \
  -DSTRIDE_WERROR=ON -DSTRIDE_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" -j 2 --target fuzz_world_reader fuzz_plan

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

status=0
for target in world_reader plan; do
  [ -z "$only" ] || [ "$only" = "$target" ] || continue
  corpus="$build_dir/corpus/$target"
  artifacts="$build_dir/artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  if [ "$target" = world_reader ]; then
    cp worlds/*.xml tests/cli/hostile_inputs/* tests/cli/bad_worlds/* "$corpus"/
    options=(-max_len=65536 -dict=tests/fuzz/world.dict)
  else
    cp tests/fuzz/seeds/plan/* "$corpus"/
    options=(-max_len=256)
  fi
  find "tests/fuzz/regressions/$target" -type f ! -name '.*' -exec cp {} "$corpus"/ \;
  echo "fuzz: $target for $seconds s (corpus $corpus, $(ls "$corpus" | wc -l) inputs)"
  log="$build_dir/fuzz-$target.log"
  if ! "$build_dir/tests/fuzz/fuzz_$target" "${options[@]}" -max_total_time="$seconds" -timeout=30 \
      -rss_limit_mb=2560 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1; then
    status=1
    echo "fuzz: $target FAILED; the input is in $artifacts/ (log: $log):"
    grep -E "ERROR|SUMMARY|fuzz_$target:|Test unit written" "$log" | head -20 || true
    echo "fuzz: reproduce with $build_dir/tests/fuzz/fuzz_$target <input>; keep it as a regression test with"
    echo "      cp <input> tests/fuzz/regressions/$target/<what-it-found>"
    continue
  fi
  runs=$(grep -E "^stat::number_of_executed_units" "$log" | awk '{s += $2} END {print s + 0}')
  echo "fuzz: $target: $runs inputs run in $seconds s, nothing found ($(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1))"
done
exit $status
