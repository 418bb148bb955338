#!/usr/bin/env bash
# The README's first command: install what is missing, build in Release, and run
# the main job on the bundled default world. Output goes to out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHROMAPLAN_BUILD_TESTS=OFF
cmake --build build/release -j"$(nproc)"
OUT=${OUT:-out/default}
build/release/app/chromaplan learn worlds/default.json --seed 1 --out "$OUT" --force
echo "run: results in $OUT"
