#!/usr/bin/env bash
# Builds the release packages (cpack -G DEB, -G TGZ) from a configured and built tree and checks
# what a user gets: the .deb's metadata, dependencies and files, and the installed CLI run from
# the unpacked package, finding its bundled data relative to itself.
#
# usage: package-test.sh BUILD_DIR SOURCE_DIR GUI(0|1) [CPACK]
set -euo pipefail

build=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
gui=$3
cpack=${4:-cpack}

work=$(mktemp -d "${TMPDIR:-/tmp}/catenary-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
note() { echo "-- $*"; }
need() { command -v "$1" > /dev/null || { echo "FAIL: $1 not found" >&2; exit 1; }; }
need dpkg-deb
need tar
# The bundled data must come from the package, never from the environment.
unset CATENARY_DATA_DIR

version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
[[ -n $version ]] || { echo "FAIL: no CPACK_PACKAGE_VERSION in $build/CPackConfig.cmake" >&2; exit 1; }
note "version $version, GUI $gui"

# ---- Build the packages into the scratch directory (leaves the build tree's own packages alone) ----
for generator in DEB TGZ; do
    if ! "$cpack" --config "$build/CPackConfig.cmake" -G "$generator" -B "$work/pkg" > "$work/cpack-$generator.log" 2>&1; then
        cat "$work/cpack-$generator.log" >&2
        echo "FAIL: cpack -G $generator" >&2
        exit 1
    fi
done
debs=("$work"/pkg/catenary-studio_"$version"-*.deb)
tgzs=("$work"/pkg/catenary-studio-"$version"-*.tar.gz)
[[ ${#debs[@]} -eq 1 && -f ${debs[0]} ]] || { echo "FAIL: expected one .deb, got: ${debs[*]}" >&2; exit 1; }
[[ ${#tgzs[@]} -eq 1 && -f ${tgzs[0]} ]] || { echo "FAIL: expected one .tar.gz, got: ${tgzs[*]}" >&2; exit 1; }
deb=${debs[0]}
tgz=${tgzs[0]}
note "$(basename "$deb") $(stat -c %s "$deb") bytes, $(basename "$tgz") $(stat -c %s "$tgz") bytes"

# ---- Control fields ----
field() { dpkg-deb -f "$deb" "$1"; }
[[ $(field Package) == catenary-studio ]] || fail "Package is '$(field Package)'"
[[ $(field Version) == "$version"-* ]] || fail "Version '$(field Version)' is not $version-<release>"
[[ $(field Section) == science ]] || fail "Section is '$(field Section)'"
[[ $(field Maintainer) == "Catenary Studio maintainers"* ]] || fail "Maintainer is '$(field Maintainer)'"
[[ -n $(field Description) ]] || fail "no Description"
depends=$(field Depends)
note "Depends: $depends"
[[ -n $depends ]] || fail "no Depends"

# Each dependency (one alternative suffices) must be a package this build machine has installed:
# the libraries it linked against came from there.
IFS=',' read -r -a clauses <<< "$depends"
if command -v dpkg-query > /dev/null; then
    for clause in "${clauses[@]}"; do
        found=0
        IFS='|' read -r -a alternatives <<< "$clause"
        for alternative in "${alternatives[@]}"; do
            name=$(echo "$alternative" | sed 's/(.*)//; s/[[:space:]]//g')
            if [[ $(dpkg-query -W -f '${db:Status-Status}' "$name" 2> /dev/null) == installed ]]; then
                found=1
            fi
        done
        [[ $found -eq 1 ]] || fail "dependency '$clause' names no installed package"
    done
fi

# Package names in Depends, one a line, without versions.
depends_names=$(tr ',|' '\n\n' <<< "$depends" | sed 's/(.*)//; s/[[:space:]]//g' | grep -v '^$')
depends_on() { # depends_on NAME...: one of the names is a dependency
    local name
    for name in "$@"; do
        if grep -qxF "$name" <<< "$depends_names"; then return 0; fi
    done
    return 1
}
depends_on libc6 || fail "Depends lacks libc6"
depends_on libstdc++6 || fail "Depends lacks libstdc++6"
depends_on libgomp1 || fail "Depends lacks libgomp1 (OpenMP)"
if [[ $gui == 1 ]]; then
    for lib in libqt6core6 libqt6gui6 libqt6widgets6 libqt6charts6 libqt6openglwidgets6 libqt6svg6 libvtk9.1; do
        depends_on "$lib" || fail "Depends lacks $lib"
    done
    recommends=$(field Recommends)
    note "Recommends: $recommends"
    for pkg in qt6-qpa-plugins libgl1-mesa-dri; do
        grep -q "$pkg" <<< "$recommends" || fail "Recommends lacks $pkg"
    done
fi

# ---- Contents ----
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' > "$work/deb-files"
expect=(
    /usr/bin/catenary-cli
    /usr/share/catenary-studio/ranges/en50318-2002.json
    /usr/share/catenary-studio/schema/model.schema.json
    /usr/share/doc/catenary-studio/LICENSE
    /usr/share/doc/catenary-studio/README.md
    /usr/share/doc/catenary-studio/copyright
    /usr/share/doc/catenary-studio/changelog.gz
    /usr/share/doc/catenary-studio/changelog.Debian.gz
    /usr/share/man/man1/catenary-cli.1.gz
    /usr/share/lintian/overrides/catenary-studio
)
for sample in "$source_dir"/samples/*.json; do
    expect+=("/usr/share/catenary-studio/samples/$(basename "$sample")")
done
for range in "$source_dir"/resources/ranges/*.json; do
    expect+=("/usr/share/catenary-studio/ranges/$(basename "$range")")
done
for criteria in "$source_dir"/resources/criteria/*.json; do
    expect+=("/usr/share/catenary-studio/criteria/$(basename "$criteria")")
done
desktop_files=(
    /usr/bin/catenary-studio
    /usr/share/applications/catenary-studio.desktop
    /usr/share/icons/hicolor/scalable/apps/catenary-studio.svg
    /usr/share/icons/hicolor/256x256/apps/catenary-studio.png
    /usr/share/metainfo/org.catenarystudio.CatenaryStudio.metainfo.xml
    /usr/share/man/man1/catenary-studio.1.gz
)
if [[ $gui == 1 ]]; then
    expect+=("${desktop_files[@]}")
else
    for path in "${desktop_files[@]}"; do
        grep -qxF "$path" "$work/deb-files" && fail "core-only package holds $path"
    done
fi
for path in "${expect[@]}"; do
    grep -qxF "$path" "$work/deb-files" || fail "the .deb lacks $path"
done
# Nothing outside /usr, and no development files (static libraries, headers, CMake packages).
outside=$(grep -v -e '^/usr/' -e '^/$' "$work/deb-files" || true)
[[ -z $outside ]] || fail "the .deb holds files outside /usr: $outside"
if grep -Eq '^/usr/(include|lib)/' "$work/deb-files"; then
    fail "the .deb holds development files: $(grep -E '^/usr/(include|lib)/' "$work/deb-files" | head -3 | tr '\n' ' ')"
fi
bad_modes=$(dpkg-deb -c "$deb" | awk '$6 ~ /usr\/bin\/./ && ($1 != "-rwxr-xr-x" || $2 != "root/root") {print $6}')
[[ -z $bad_modes ]] || fail "not executables owned by root: $bad_modes"

# ---- The installed tree ----
root="$work/root"
dpkg-deb -x "$deb" "$root"
cli="$root/usr/bin/catenary-cli"
data="$root/usr/share/catenary-studio"

check_cli() { # check_cli CLI DATA_DIR LABEL
    local cli=$1 data=$2 label=$3 out
    out=$("$cli" --version) || { fail "$label: catenary-cli --version failed"; return; }
    [[ $out == *"$version"* ]] || fail "$label: catenary-cli --version says '$out', not $version"
    if ! "$cli" run "$data/samples/model-problem-1.json" --out "$work/$label-mp1" --quiet > "$work/$label-mp1.log" 2>&1; then
        cat "$work/$label-mp1.log" >&2
        fail "$label: catenary-cli run model-problem-1.json"
    elif [[ ! -s $work/$label-mp1/summary.json ]]; then
        fail "$label: the run wrote no summary.json"
    fi
    # A ranges file only the unpacked tree holds: found only next to the executable, not in
    # the source tree the CLI also falls back to.
    cp "$data/ranges/en50318-2002.json" "$data/ranges/package-probe.json"
    # The EN 50318 sample, shortened to 1 s (the pantograph covers the first spans).
    sed -e 's/"duration_s": *[0-9.]*/"duration_s": 1.0/' -e 's/"from_m": *[0-9.]*/"from_m": 10/' \
        -e 's/"to_m": *[0-9.]*/"to_m": 60/' "$data/samples/en50318-2002-250.json" > "$work/$label-short.json"
    grep -q '"duration_s": 1.0' "$work/$label-short.json" || fail "$label: cannot shorten en50318-2002-250.json"
    local rc=0
    "$cli" validate "$work/$label-short.json" --ranges package-probe --out "$work/$label-validate" --quiet \
        > "$work/$label-validate.log" 2>&1 || rc=$?
    # 0 = every value in range, 3 = assessed with some out of range (expected for 1 s)
    if [[ $rc -ne 0 && $rc -ne 3 ]] || [[ ! -s $work/$label-validate/assessment.json ]]; then
        cat "$work/$label-validate.log" >&2
        fail "$label: validate --ranges did not find the bundled ranges (exit $rc)"
    fi
    rm "$data/ranges/package-probe.json"
}
check_cli "$cli" "$data" deb

# ---- Man pages and changelogs: gzip'ed without name or time stamp, one page per program ----
for gz in "$root"/usr/share/man/man1/*.gz "$root"/usr/share/doc/catenary-studio/*.gz; do
    gzip -t "$gz" || fail "$gz is not a valid gzip file"
    # byte 3: flags (FNAME = 8), bytes 4-7: modification time
    header=$(head -c 8 "$gz" | od -An -tx1 | tr -d ' \n')
    [[ ${header:6:2} != 08 && ${header:8:8} == 00000000 ]] || fail "$(basename "$gz") has a name or time stamp in its gzip header"
done
grep -q "catenary-studio (${version}-" <(zcat "$root/usr/share/doc/catenary-studio/changelog.Debian.gz") ||
    fail "changelog.Debian.gz has no entry for $version"
programs=(catenary-cli)
[[ $gui == 1 ]] && programs+=(catenary-studio)
for program in "${programs[@]}"; do
    page="$root/usr/share/man/man1/$program.1.gz"
    [[ -f $page ]] || continue
    zcat "$page" > "$work/$program.1"
    grep -q "^\.TH ${program^^} 1 " "$work/$program.1" || fail "$program.1 has no .TH ${program^^} 1 line"
    grep -qF -- "$program \\- " "$work/$program.1" || fail "$program.1: the NAME section does not name $program"
    grep -qF "$version" "$work/$program.1" || fail "$program.1 does not name version $version"
    if command -v man > /dev/null; then
        warnings=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$work/$program.1" 2>&1 > /dev/null || true)
        [[ -z $warnings ]] || fail "man $program.1: $warnings"
    fi
done
# Every subcommand of catenary-cli --help has its section in the page.
if [[ -f $work/catenary-cli.1 ]]; then
    subcommands=$("$cli" --help | sed -n '/^Subcommands:/,$p' | awk '/^  [a-z]/ {print $1}')
    [[ -n $subcommands ]] || fail "no subcommands in catenary-cli --help"
    for sub in $subcommands; do
        grep -q "^\.SS $sub\b" "$work/catenary-cli.1" || fail "catenary-cli.1 lacks the '$sub' command"
    done
fi

if [[ $gui == 1 ]]; then
    # Loads every linked library and the offscreen platform plugin (part of libqt6gui6), then exits.
    if command -v dpkg-query > /dev/null &&
        [[ $(dpkg-query -W -f '${db:Status-Status}' libqt6gui6 2> /dev/null) == installed ]]; then
        out=$(QT_QPA_PLATFORM=offscreen "$root/usr/bin/catenary-studio" --version 2>&1) ||
            fail "catenary-studio --version failed: $out"
        [[ $out == *"$version"* ]] || fail "catenary-studio --version says '$out'"
    fi

    desktop="$root/usr/share/applications/catenary-studio.desktop"
    metainfo="$root/usr/share/metainfo/org.catenarystudio.CatenaryStudio.metainfo.xml"
    grep -qx 'Exec=catenary-studio %f' "$desktop" || fail "the desktop entry does not run catenary-studio"
    grep -qx 'Icon=catenary-studio' "$desktop" || fail "the desktop entry's icon is not catenary-studio"
    grep -q '<launchable type="desktop-id">catenary-studio.desktop</launchable>' "$metainfo" ||
        fail "the metainfo does not name the desktop entry"
    grep -q "<release version=\"$version\"" "$metainfo" || fail "the metainfo has no release $version"
    if command -v desktop-file-validate > /dev/null; then
        desktop-file-validate "$desktop" || fail "desktop-file-validate"
    else
        note "desktop-file-validate not installed (desktop-file-utils): skipped"
    fi
    if command -v appstreamcli > /dev/null; then
        appstreamcli validate --no-net "$metainfo" > "$work/appstream.log" 2>&1 ||
            { cat "$work/appstream.log" >&2; fail "appstreamcli validate"; }
    else
        note "appstreamcli not installed (appstream): skipped"
    fi
fi

# ---- The .tar.gz: the same files under one top-level folder, runnable where it is unpacked ----
top=$(basename "$tgz" .tar.gz)
tar -tzf "$tgz" | sed "s|^$top/||" | grep -v '/$' | sort > "$work/tgz-files"
sed -n 's|^/usr/||p' "$work/deb-files" | grep -v '/$' | sort > "$work/deb-relative"
missing=$(comm -23 "$work/deb-relative" "$work/tgz-files" | head -5)
[[ -z $missing ]] || fail "the .tar.gz lacks: $missing"
mkdir "$work/tgz"
tar -xzf "$tgz" -C "$work/tgz"
check_cli "$work/tgz/$top/bin/catenary-cli" "$work/tgz/$top/share/catenary-studio" tgz

if [[ $failures -gt 0 ]]; then
    echo "$failures check(s) failed" >&2
    exit 1
fi
note "packages OK"
