#!/usr/bin/env bash
# Every test: the release build's suites, then the same suites under
# AddressSanitizer and UndefinedBehaviorSanitizer (on the smaller fixtures),
# then the format, tidy and layering checks, and each libFuzzer harness for
# 30 s (tools/fuzz.sh --ci); after the release tests, the installed CMake
# package is used by a project outside the tree (tests/consumer) and the
# Python bindings are checked with pytest (tests/python). Prints each stage's
# time.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache keyed on paths relative to the checkout, so another clone (CI's)
# reuses the objects of this one.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
summary=()
stage() {
  local name=$1 t0 t1
  shift
  t0=$(date +%s)
  echo "== fineplan test stage: $name"
  "$@"
  t1=$(date +%s)
  summary+=("$(printf '%-28s %5d s' "$name" $((t1 - t0)))")
  echo "== fineplan test stage: $name done in $((t1 - t0)) s"
}
configure_build() {
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j"$(nproc)"
}
# The random differential test's counts (tests/random_diff_test.cpp): ctest
# keeps a passing test's output only in its log.
random_counts() {
  grep -h '^\[ random   \]' "build/$1/Testing/Temporary/LastTest.log" 2>/dev/null ||
    echo "(no random differential counts in build/$1)"
}
stage "dependencies" tools/deps.sh --dev
stage "layering" tools/check-layers.sh
stage "release build" configure_build release
stage "release tests" ctest --preset release -j"$(nproc)"
random_counts release
# The CMake package: install the release build, then build and run a project
# outside the tree against it with find_package(fineplan) (tests/consumer).
cmake_package() {
  rm -rf build/install build/consumer
  cmake --install build/release --prefix build/install >/dev/null
  cmake -S tests/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$PWD/build/install" \
    -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build/consumer -j"$(nproc)"
  build/consumer/consumer
  # The installed Python package, imported from the prefix alone.
  local init
  init=$(find build/install -path '*/fineplan/__init__.py' | head -n 1)
  [ -n "$init" ] || { echo "cmake --install put no Python package"; return 1; }
  (cd /tmp && PYTHONPATH="$OLDPWD/$(dirname "$(dirname "$init")")" /usr/bin/python3 -c \
    'import fineplan; t = fineplan.default_task(); assert t.classify(50, 25, 0)["order"] == 3; print("python package:", fineplan.__file__)')
}
stage "cmake package" cmake_package
# The Python bindings against the command line (tests/python), with Debian's
# interpreter (the one python3-dev's headers and python3-pytest belong to).
# With them, the viewer's pages in headless Chromium (tests/python/test_view.py);
# its screenshots stay in build/release/screenshots.
stage "python bindings and viewer" env PYTHONPATH=build/release/python \
  FINEPLAN_BIN=build/release/apps/fineplan FINEPLAN_SCREENSHOTS=build/release/screenshots \
  /usr/bin/python3 -m pytest -q tests/python
echo "the viewer's screenshots: $(ls build/release/screenshots/*.png 2>/dev/null | wc -l) in build/release/screenshots/"
stage "sanitizer build" configure_build debug
stage "sanitizer tests" ctest --preset debug -j"$(nproc)"
random_counts debug
stage "format and tidy" tools/check-format.sh
stage "fuzzing (30 s a harness)" tools/fuzz.sh --ci
echo "== fineplan test stages:"
printf '   %s\n' "${summary[@]}"
