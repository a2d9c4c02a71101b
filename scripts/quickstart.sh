#!/usr/bin/env bash
# Quick start: installs the dependencies, builds Catenary Studio and runs the bundled sample
# samples/simple-catenary.json with the command-line tool, printing its summary.
# Usage: bash scripts/quickstart.sh [MODEL.json]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
model="${1:-samples/simple-catenary.json}"

bash scripts/install-deps.sh core
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCATENARY_BUILD_TESTS=OFF >/dev/null
cmake --build build --target catenary-cli -j "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"

out="out/$(basename "${model%.json}")"
./build/app/catenary-cli run "$model" --out "$out"
echo
echo "== $out/summary.json =="
cat "$out/summary.json"
