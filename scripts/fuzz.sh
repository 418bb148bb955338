#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) in build/fuzz and runs them (docs/fuzzing.md).
#
#   scripts/fuzz.sh --ci                  configure + build, then `ctest -L fuzz`: every regression
#                                         input once and each target for 20 s
#   scripts/fuzz.sh [options] [TARGET...] long run, one target after the other (default: all)
#
# Options of the long run:
#   --time S     seconds per target (default 600)
#   --runs N     stop a target after N executions instead (e.g. --runs 1000000)
#   --no-build   skip configure + build
#   --ubsan-only build without ASan (UBSan and coverage only) in build/fuzz-ubsan: about
#                twice as fast for the 2 MiB-table targets (docs/fuzzing.md, "Speed")
#   --list       print the target names and exit
# Further libFuzzer flags go after `--`, e.g. `scripts/fuzz.sh fuzz_cpmap -- -max_len=65536`.
# New corpus entries go to build/fuzz/tests/fuzz/work/TARGET/corpus, crashes to
# build/fuzz/tests/fuzz/work/TARGET/crash-*; copy a crash into tests/data/fuzz/TARGET/ once it is fixed.
set -euo pipefail
cd "$(dirname "$0")/.."

targets_all=(fuzz_world_json fuzz_run_log fuzz_cpmap fuzz_col fuzz_cmvision fuzz_stats_json)
build=build/fuzz
sanitizers=address,undefined
ci=0 build_it=1 seconds=600 runs="" targets=() extra=()
while (($#)); do
  case "$1" in
    --ci) ci=1 ;;
    --time) seconds="$2"; shift ;;
    --runs) runs="$2"; shift ;;
    --no-build) build_it=0 ;;
    --ubsan-only) build=build/fuzz-ubsan sanitizers=undefined ;;
    --list) printf '%s\n' "${targets_all[@]}"; exit 0 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    fuzz_*) targets+=("$1") ;;
    *) echo "fuzz.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
((${#targets[@]})) || targets=("${targets_all[@]}")
for t in "${targets[@]}"; do
  [[ " ${targets_all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (see --list)" >&2; exit 2; }
done

if ((build_it)); then
  command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
  # -O2 without -g: the build adds line tables (-gline-tables-only), which are all a sanitizer
  # report or a crash stack needs, and compile faster than full debug information.
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_COMPILER=clang -DCHROMAPLAN_FUZZ=ON -DCHROMAPLAN_FUZZ_SANITIZERS="$sanitizers" -DCHROMAPLAN_BUILD_GUI=OFF -DCHROMAPLAN_BUILD_BENCH=OFF >/dev/null
  cmake --build "$build" -j"${FUZZ_BUILD_JOBS:-2}" --target chromaplan_fuzzers
fi

if ((ci)); then
  exec ctest --test-dir "$build" -L fuzz --output-on-failure -j"$(nproc)"
fi

work="$build/tests/fuzz/work"
summary=()
for t in "${targets[@]}"; do
  opts=(-artifact_prefix="$work/$t/" -print_final_stats=1 -timeout=60)
  [[ -f tests/fuzz/$t.dict ]] && opts+=(-dict="tests/fuzz/$t.dict")
  if [[ -n "$runs" ]]; then opts+=(-runs="$runs"); else opts+=(-max_total_time="$seconds"); fi
  dirs=("$work/$t/corpus")
  [[ -d tests/fuzz/corpus/$t ]] && dirs+=("tests/fuzz/corpus/$t")
  [[ -d "$build/tests/fuzz/seeds/$t" ]] && dirs+=("$build/tests/fuzz/seeds/$t")
  mkdir -p "$work/$t/corpus"
  echo "== $t"
  log="$work/$t/last.log"
  set +e
  "$build/tests/fuzz/$t" "${opts[@]}" "${extra[@]}" "${dirs[@]}" 2>&1 | tee "$log" |
    grep --line-buffered -E '^(#[0-9]+ +(DONE|pulse)|==[0-9]+==|SUMMARY|stat::|fuzz oracle)'
  rc=${PIPESTATUS[0]}
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  summary+=("$t: ${execs:-?} executions, exit $rc")
  ((rc == 0)) || echo "fuzz.sh: $t failed (exit $rc); see $log" >&2
done
printf '%s\n' "== summary" "${summary[@]}"
for s in "${summary[@]}"; do [[ "$s" == *"exit 0" ]] || exit 1; done
