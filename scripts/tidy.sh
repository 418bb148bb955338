#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy at the root, every finding an error) over core/,
# using the compile_commands.json of a configured build tree:
#   scripts/tidy.sh [BUILD_DIR] [FILE...]      (default build/test, every core/*/*.cpp)
# Exit 1 on any finding. JOBS sets the parallelism (default: the core count).
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build/test}
shift || true
command -v run-clang-tidy >/dev/null || { echo "tidy: run-clang-tidy (package clang-tidy) is missing" >&2; exit 2; }
[ -f "$build/compile_commands.json" ] || { echo "tidy: $build/compile_commands.json missing (configure first)" >&2; exit 2; }

if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(find core -name '*.cpp' | sort)
fi
# run-clang-tidy takes regexes; anchor each absolute path.
regex=()
for f in "${files[@]}"; do regex+=("^$(realpath "$f")\$"); done

log=$(mktemp)
trap 'rm -f "$log"' EXIT
rc=0
run-clang-tidy -quiet -j "${JOBS:-$(nproc)}" -p "$build" "${regex[@]}" >"$log" 2>&1 || rc=$?
# Only the findings: file:line:col, the message and the source lines under it.
grep -v -E '^(clang-tidy|[0-9]+ warnings? (and [0-9]+ errors? )?generated|Suppressed [0-9]+ warnings|Use -header-filter|Error while processing)' \
  "$log" | sed 's/\x1b\[[0-9;]*m//g' || true
findings=$(sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -c -E '^/.*:[0-9]+:[0-9]+: (warning|error):' || true)
if [ "$rc" -ne 0 ] || [ "$findings" -ne 0 ]; then
  echo "tidy: $findings finding(s) in ${#files[@]} files (exit $rc)" >&2
  exit 1
fi
echo "tidy: ${#files[@]} files clean"
