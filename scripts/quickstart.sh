#!/usr/bin/env bash
# Quick start: installs the Debian packages, builds the desktop application in build/quickstart and
# opens it on samples/en50318-2002-250.json with the dynamic run started. Without a display
# ($DISPLAY and $WAYLAND_DISPLAY unset) it says so and runs the model unattended under xvfb-run
# instead, writing the PDF report and a screenshot of the contact force into out/quickstart/ and
# printing where they are (without xvfb-run: the report alone, by catenary-cli report offscreen).
# Usage: bash scripts/quickstart.sh [--prebuilt APP_DIR] [MODEL.json]
#   --prebuilt APP_DIR  use APP_DIR/catenary-studio (e.g. build/test/app): no install, no build
# Builds with all cores; CMAKE_BUILD_PARALLEL_LEVEL=1 builds with one.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

usage() { sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
fail() { echo "quickstart: $*" >&2; exit 2; }

prebuilt=""
model=""
while [ $# -gt 0 ]; do
    case "$1" in
        --prebuilt)
            [ $# -ge 2 ] || fail "--prebuilt needs the folder of catenary-studio, e.g. build/test/app"
            prebuilt="$(cd "$2" 2>/dev/null && pwd)" || fail "--prebuilt: no folder '$2'"
            shift 2 ;;
        -h | --help) usage; exit 0 ;;
        -*) fail "unknown option '$1' (see --help)" ;;
        *)
            [ -z "$model" ] || fail "one model file only (got '$model' and '$1')"
            model="$1"
            shift ;;
    esac
done
# the model's path is taken from where the script was called; the default from the repository
if [ -z "$model" ]; then
    model="$root/samples/en50318-2002-250.json"
fi
[ -f "$model" ] || fail "no model file '$model'"
model="$(cd "$(dirname "$model")" && pwd)/$(basename "$model")"
cd "$root"

if [ -n "$prebuilt" ]; then
    studio="$prebuilt/catenary-studio"
    [ -x "$studio" ] || fail "no catenary-studio in '$prebuilt'"
else
    started=$(date +%s)
    bash scripts/install-deps.sh core gui
    # a build folder of its own: never touches build/test of scripts/test.sh
    cmake -S . -B build/quickstart -G Ninja -DCMAKE_BUILD_TYPE=Release -DCATENARY_BUILD_GUI=ON \
          -DCATENARY_BUILD_TESTS=OFF >/dev/null
    cmake --build build/quickstart --target catenary-studio catenary-cli \
          -j "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
    studio="$root/build/quickstart/app/catenary-studio"
    echo "quickstart: installed and built in $(($(date +%s) - started)) s: $studio"
fi

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    echo "quickstart: opening $(basename "$model") in Catenary Studio with the dynamic run started"
    exec "$studio" "$model" --run
fi

out="$root/out/quickstart"
name="$(basename "${model%.json}")"
pdf="$out/$name.pdf"
png="$out/$name.png"
mkdir -p "$out"
rm -f "$pdf" "$png"
echo "quickstart: no display (\$DISPLAY and \$WAYLAND_DISPLAY are unset), so the application"
echo "  cannot open a window; it runs $(basename "$model") unattended instead"
if command -v xvfb-run >/dev/null 2>&1; then
    echo "quickstart: on a virtual display (xvfb-run): the PDF report and a screenshot"
    xvfb-run -a -s "-screen 0 1920x1200x24" "$studio" "$model" --run --tab contact --size 1280x720 \
             --screenshot "$png" --report "$pdf"
    written=("$pdf" "$png")
else
    # the window needs OpenGL, which Qt's offscreen platform lacks: the report alone, from the CLI
    echo "quickstart: xvfb-run not found (bash scripts/install-deps.sh gui installs it): the report"
    echo "  only, with catenary-cli report on Qt's offscreen platform; no screenshot"
    QT_QPA_PLATFORM=offscreen "$(dirname "$studio")/catenary-cli" report "$model" --out "$pdf"
    written=("$pdf")
fi
for file in "${written[@]}"; do
    [ -s "$file" ] || { echo "quickstart: $file was not written" >&2; exit 1; }
done
echo
echo "Report:     $pdf"
[ ${#written[@]} -eq 1 ] || echo "Screenshot: $png"
echo "On a machine with a display the same command opens the application on the model."
