#!/usr/bin/env bash
# The README's second command (and what .ci/run calls): install what is missing,
# build with warnings as errors, and run the whole test suite.
# Pass ctest arguments through, e.g. `scripts/test.sh -L core`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHROMAPLAN_WERROR=ON
cmake --build build/test -j"$(nproc)"
ctest --test-dir build/test --output-on-failure -j"$(nproc)" --timeout 900 "$@"
