#!/usr/bin/env bash
# Fails (exit 1) when any C++ source is not formatted as .clang-format says, and
# lists those files. `scripts/check-format.sh --fix` reformats them in place.
# Files: every *.cpp/*.hpp/*.h tracked or newly added in git (all of them
# outside build trees when this is not a git checkout).
set -euo pipefail
cd "$(dirname "$0")/.."

fix=0
if [ "${1:-}" = "--fix" ]; then fix=1; fi
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed" >&2; exit 2; }

files=()
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  while IFS= read -r f; do [ -f "$f" ] && files+=("$f"); done < <(
    git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' '*.h')
else
  while IFS= read -r f; do files+=("$f"); done < <(
    find app core tests views \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -not -path '*/build*' | sort)
fi

if [ "$fix" = 1 ]; then
  clang-format -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi

# One clang-format process for every file (one per file takes minutes on a busy
# machine); its diagnostics start with "FILE:LINE:COL:".
rc=0
log=$(clang-format --dry-run --Werror "${files[@]}" 2>&1) || rc=$?
mapfile -t bad < <(printf '%s\n' "$log" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: .*/\1/p' | sort -u)
if [ "$rc" -ne 0 ] && [ ${#bad[@]} -eq 0 ]; then
  printf '%s\n' "$log" >&2
  echo "check-format: clang-format failed (exit $rc)" >&2
  exit 1
fi
if [ ${#bad[@]} -ne 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files are not clang-formatted:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "check-format: run scripts/check-format.sh --fix (or clang-format -i FILE...)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files clean"
