#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (clang-14, ASan + UBSan, in
# build/fuzz) and runs each for a time budget (docs/fuzzing.md).
#
#   tools/fuzz.sh --minutes M [HARNESS...]   M minutes per harness (default: all three)
#   tools/fuzz.sh --ci                       about 30 s per harness, for CI
#
# New corpus entries go to build/fuzz/corpus/HARNESS (outside git), the seeds
# are fuzz/corpus/HARNESS; --ci starts from the seeds alone (an emptied
# build/fuzz/ci-corpus/HARNESS), since libFuzzer first runs every corpus input
# whatever the budget, and a long run's corpus takes minutes to replay; crash, leak, timeout and oom inputs go to
# build/fuzz/artifacts/HARNESS/. Exit status 1 when this run produced any
# such input, 2 on a usage error.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: tools/fuzz.sh --minutes M [harness...] | --ci [harness...]" >&2; exit 2; }
seconds=""
ci=0
harnesses=()
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) [ $# -ge 2 ] || usage; seconds=$(awk -v m="$2" 'BEGIN { printf "%d", m * 60 }'); shift 2 ;;
    --ci) seconds=30; ci=1; shift ;;
    -h|--help) usage ;;
    fuzz_*) harnesses+=("$1"); shift ;;
    *) usage ;;
  esac
done
[ -n "$seconds" ] && [ "$seconds" -gt 0 ] || usage
[ ${#harnesses[@]} -gt 0 ] || harnesses=(fuzz_task_reader fuzz_cli_numbers fuzz_geometry)

# The largest input per harness: big enough for every seed, small enough that
# the known slow cases (the O(n^2) simplicity check of huge polygons, huge
# exponents) do not show up as hangs.
max_len() {
  case "$1" in
    fuzz_task_reader) echo 4096 ;;
    fuzz_cli_numbers) echo 256 ;;
    fuzz_geometry) echo 128 ;;
  esac
}

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

t0=$(now)
tools/deps.sh
missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fuzz: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "fuzz: dependencies $(elapsed "$t0") s"

t0=$(now)
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true  # objects shared across checkouts
cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DFINEPLAN_FUZZ=ON \
  -DFINEPLAN_BUILD_TESTS=OFF -DFINEPLAN_BUILD_BENCH=OFF -DFINEPLAN_BUILD_PYTHON=OFF \
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" >/dev/null
cmake --build build/fuzz -j"$(nproc)" --target "${harnesses[@]}"
echo "fuzz: build $(elapsed "$t0") s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
summary=()
for h in "${harnesses[@]}"; do
  work=build/fuzz/corpus/$h
  if [ "$ci" = 1 ]; then
    work=build/fuzz/ci-corpus/$h
    rm -rf "$work"
  fi
  artifacts=build/fuzz/artifacts/$h
  log=build/fuzz/$h.log
  mkdir -p "$work" "$artifacts"
  echo "fuzz: $h for $seconds s (log $log)"
  # Only this run's artifacts count: older ones stay for reading.
  touch "$artifacts/.start"
  t0=$(now)
  # libFuzzer exits non-zero on a finding; the artifacts below decide.
  # The dictionary is task-file text: no use to fuzz_geometry's decoded bytes.
  dict=(-dict=fuzz/task.dict)
  # fuzz_geometry: a topology of 24 contacts takes up to about 6 s of CPU in
  # this build (findings 4 and 7 of docs/fuzzing.md), over 30 s of wall time
  # on a loaded machine; its hang limit is 60 s.
  hang=10
  if [ "$h" = fuzz_geometry ]; then dict=(); hang=60; fi
  build/fuzz/fuzz/"$h" -max_total_time="$seconds" -timeout="$hang" -rss_limit_mb=4096 \
    -max_len="$(max_len "$h")" "${dict[@]}" -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$work" "fuzz/corpus/$h" >"$log" 2>&1 || true
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  found=$(find "$artifacts" -type f -newer "$artifacts/.start" \( -name 'crash-*' -o -name 'leak-*' \
    -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  line="$h: $(elapsed "$t0") s, runs ${runs:-?}, cov ${cov:-?}, ft ${ft:-?}, corpus $(ls "$work" | wc -l) new, artifacts $found"
  echo "fuzz: $line"
  summary+=("$line")
  if [ "$found" -gt 0 ]; then
    status=1
    grep -E '^(==[0-9]+==ERROR|SUMMARY|property failed|uncaught|.*runtime error)' "$log" | head -n 5 || true
    find "$artifacts" -type f -newer "$artifacts/.start" | sed 's/^/  artifact: /'
  fi
done
echo "fuzz: summary"
printf '  %s\n' "${summary[@]}"
exit "$status"
