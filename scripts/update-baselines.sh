#!/bin/sh
# Regenerates screenshot baselines in tests/baselines/ from the current build.
#   scripts/update-baselines.sh [NAME...]        (default: every snapshot test)
# BUILD_DIR selects the build tree (default: build-gui, then build).
# Review the new PNGs (git diff --stat tests/baselines) before committing them.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-}
if [ -z "$build" ]; then
  for d in "$root/build-gui" "$root/build/test" "$root/build"; do
    if [ -f "$d/CTestTestfile.cmake" ]; then build=$d; break; fi
  done
fi
[ -n "$build" ] || { echo "update-baselines: no build tree (set BUILD_DIR)" >&2; exit 2; }
cmake --build "$build" --target chromaplan chromaplan-snapshot chromaplan-image-compare
if [ $# -eq 0 ]; then
  regex='^snapshot\.'
else
  regex=$(printf '%s|' "$@")
  regex="^snapshot\\.(make_log|${regex%|})\$"
fi
CHROMAPLAN_UPDATE_BASELINES=1 ctest --test-dir "$build" -L snapshot -R "$regex" -E 'negative_' --output-on-failure
