#!/usr/bin/env bash
# Installs the dependencies, builds everything (core, CLI, GUI) with warnings as errors and runs
# the whole test suite with ctest (GUI tests offscreen and under xvfb-run); then builds the core
# tests with the address and undefined-behaviour sanitizers and runs them too. Exits non-zero on
# the first failure.
# Usage: bash scripts/test.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}" # CMAKE_BUILD_PARALLEL_LEVEL=1 for one core

bash scripts/install-deps.sh core tools gui

echo "== Release build with the GUI, warnings as errors =="
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=Release -DCATENARY_WARNINGS_AS_ERRORS=ON \
      -DCATENARY_BUILD_GUI=ON -DCATENARY_BUILD_BENCH=ON >/dev/null
cmake --build build/test -j "$jobs"
(cd build/test && ctest --output-on-failure -j "$jobs")

echo "== Address and undefined-behaviour sanitizers (core tests) =="
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCATENARY_SANITIZE=ON \
      -DCATENARY_BUILD_GUI=OFF >/dev/null
cmake --build build/asan -j "$jobs"
(cd build/asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$jobs" -L 'unit|verification|fuzz')
