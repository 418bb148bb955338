#!/usr/bin/env bash
# The README's second command (and what .ci/run calls): install what is missing,
# then run every check CI has, each stage timed:
#   format    scripts/check-format.sh (clang-format, lists unformatted files)
#   build     Release build with -Werror (build/test)
#   suite     the whole ctest suite on that build
#   tidy      scripts/tidy.sh: clang-tidy over core/ with build/test's compile commands
#   asan      clang ASan+UBSan build, halting on the first report (preset asan, build/asan, no GUI)
#   asan-core the `core` label under it (LSan suppressions: scripts/lsan.supp)
#   fuzz      run_fuzz_stage below
# Every stage runs even when an earlier one fails; the exit code is 1 if any failed.
# With arguments, only the Release build and ctest with those arguments run,
# e.g. `scripts/test.sh -L core`.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh || exit 1

jobs=$(nproc)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

names=()
times=()
results=()
failed=0
# stage NAME COMMAND...: runs COMMAND, records its wall time and result.
stage() {
  local name=$1 t0 rc
  shift
  echo "=== test.sh: $name"
  t0=$(date +%s)
  "$@"
  rc=$?
  names+=("$name")
  times+=($(($(date +%s) - t0)))
  if [ "$rc" -eq 0 ]; then results+=(ok); else results+=("FAILED ($rc)"); failed=1; fi
  echo "=== test.sh: $name: ${results[-1]} in ${times[-1]} s"
}
summary() {
  local total=0 i
  echo "=== test.sh: stage times"
  for i in "${!names[@]}"; do
    printf '  %-10s %5d s  %s\n' "${names[$i]}" "${times[$i]}" "${results[$i]}"
    total=$((total + times[i]))
  done
  printf '  %-10s %5d s\n' total "$total"
}

build_release() {
  cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHROMAPLAN_WERROR=ON "${launcher[@]}" &&
    cmake --build build/test -j"$jobs"
}
suite() {
  ctest --test-dir build/test --output-on-failure -j"$jobs" --timeout 900 "$@"
}
build_asan() {
  cmake --preset asan "${launcher[@]}" && cmake --build --preset asan -j"$jobs"
}
asan_core() {
  ctest --preset asan -L core -j"$jobs" --timeout 900
}

# ---- fuzz stage -------------------------------------------------------------
# The fuzz targets (tests/fuzz/, label `fuzz`) are built and run by
# scripts/fuzz.sh; `--ci` runs each for a short bounded time.
run_fuzz_stage() {
  if [ -f scripts/fuzz.sh ]; then
    bash scripts/fuzz.sh --ci
  else
    echo "fuzz: scripts/fuzz.sh not present, nothing to run"
  fi
}
# -----------------------------------------------------------------------------

if [ $# -gt 0 ]; then
  stage build build_release
  stage suite suite "$@"
else
  stage format bash scripts/check-format.sh
  stage build build_release
  stage suite suite
  stage tidy bash scripts/tidy.sh build/test
  stage asan build_asan
  stage asan-core asan_core
  stage fuzz run_fuzz_stage
fi
summary
exit "$failed"
