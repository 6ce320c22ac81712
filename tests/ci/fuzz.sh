#!/usr/bin/env bash
# Fuzzes the scenario loader and the plugin configuration parser (fuzz/) for a bounded time each,
# under AddressSanitizer and UndefinedBehaviorSanitizer, and fails on any finding (a crash, a
# sanitizer report, a leak, an unexpected exception or a timeout).
#   bash tests/ci/fuzz.sh [seconds per target, default 60]
# Needs clang and libclang-rt-14-dev (libFuzzer). Builds in build-fuzz/; findings are written to
# build-fuzz/findings/<target>/ (crash-*, leak-*, timeout-*), to replay with
#   build-fuzz/bin/<target> build-fuzz/findings/<target>/crash-...
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=build-fuzz
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DAHCSIM_BUILD_FUZZ=ON -DAHCSIM_BUILD_TESTS=OFF \
  -DAHCSIM_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j2 --target scenario_fuzz plugin_config_fuzz

# libmujoco and the system libraries are not instrumented; MuJoCo keeps some allocations for the
# life of the process (tests/ci/lsan.supp says which).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for target in scenario_fuzz plugin_config_fuzz; do
  name=${target%_fuzz}
  work="$build/corpus/$name"        # new inputs land here; the committed seeds stay untouched
  findings="$build/findings/$name"
  mkdir -p "$work" "$findings"
  echo "== $target: ${seconds} s"
  if ! "$build/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -dict="fuzz/$name.dict" -artifact_prefix="$findings/" -print_final_stats=1 \
      "$work" "fuzz/corpus/$name" 2>"$build/$name.log"; then
    tail -n 60 "$build/$name.log"
    echo "fuzz.sh: $target found a problem; the input is in $findings/" >&2
    status=1
  else
    grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$build/$name.log" | tail -n 2 || true
  fi
done
exit $status
