#!/usr/bin/env bash
# Fresh-install check of the Debian package: makes a minimal Debian 12 (bookworm) system in a
# folder, installs the .deb there with `apt-get install ./file.deb` (so apt has to find every
# dependency on the mirror), then starts both programs inside it and runs a sample.
#
# usage: sudo scripts/check-fresh-install.sh [--rebuild] [--no-recommends] DEB [ROOT]
#
#   DEB        the package, e.g. build/catenary-studio_0.1.0-1_amd64.deb
#   ROOT       working folder (default /tmp/catenary-fresh-root); nothing outside it is changed,
#              except that debootstrap is installed on this machine if neither it nor mmdebstrap is.
#   --rebuild  make the base system again instead of reusing ROOT/base from an earlier run
#   --no-recommends  install with Depends only (as on systems with APT::Install-Recommends "false")
#
# ROOT/base    the minimal system as debootstrap (or mmdebstrap) made it, kept for the next run
# ROOT/sys     a copy of base made afresh on every run: the package is installed here
# ROOT/logs    one log per step; ROOT/results: the outputs copied out; ROOT/summary.txt
#
# The mirror and suites are those of this machine's Debian sources (bookworm, bookworm-updates,
# bookworm-security); MIRROR=http://... overrides the main one. Needs root and the network path
# to the mirror; takes a few minutes (slow: run by hand, not in CI). Runs at nice 19.
# Exit status: 0 when every check passed, 1 when one failed, 2 on wrong usage.
set -euo pipefail

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; }

rebuild=0
recommends=()
while [[ $# -gt 0 && $1 == -* ]]; do
    case $1 in
        --rebuild) rebuild=1 ;;
        --no-recommends) recommends=(--no-install-recommends) ;;
        -h | --help) usage; exit 0 ;;
        *) usage >&2; exit 2 ;;
    esac
    shift
done
[[ $# -ge 1 && $# -le 2 ]] || { usage >&2; exit 2; }
die() { echo "check-fresh-install: $*" >&2; exit 2; }
[[ -f $1 ]] || die "no such package: $1"
[[ $(id -u) -eq 0 ]] || die "run as root (debootstrap, mount and chroot need it)"
deb=$(realpath "$1")
root=$(realpath -m "${2:-/tmp/catenary-fresh-root}")
case $root in
    / | /bin | /boot | /dev | /etc | /home | /lib* | /opt | /proc | /root | /run | /sbin | /srv | /sys | /tmp | /usr* | /var)
        die "refusing to work in $root: give a folder of its own" ;;
esac
renice -n 19 -p $$ > /dev/null 2>&1 || true
export LC_ALL=C

base=$root/base
sys=$root/sys
logs=$root/logs
results=$root/results
suite=bookworm
package=$(dpkg-deb -f "$deb" Package)
version=$(dpkg-deb -f "$deb" Version)
upstream=${version%-*}
deb_name=$(basename "$deb")
run_start=$SECONDS

# ---- Mounts: everything mounted under ROOT is unmounted on exit, deepest first ----
mounts_under_root() { awk -v p="$root/" 'index($5 "/", p) == 1 {print $5}' /proc/self/mountinfo | sort -r; }
unmount_all() {
    local target
    for target in $(mounts_under_root); do
        umount "$target" 2> /dev/null || umount -l "$target" 2> /dev/null || true
    done
}
trap unmount_all EXIT
trap 'exit 130' INT TERM

remove_tree() { # remove_tree DIR: only with nothing mounted under ROOT
    unmount_all
    [[ -z $(mounts_under_root) ]] || die "still mounted under $root: $(mounts_under_root | tr '\n' ' ')"
    rm -rf --one-file-system "$1"
}

mount_system() { # proc, a read-only sys, and a private /dev with the usual device nodes
    mount -t proc proc "$sys/proc" || return 1
    mount -t sysfs -o ro,nosuid,nodev,noexec sysfs "$sys/sys" 2> /dev/null || true
    mount -t tmpfs -o mode=755,nosuid dev "$sys/dev" || return 1
    local spec name major minor
    for spec in null:1:3 zero:1:5 full:1:7 random:1:8 urandom:1:9 tty:5:0; do
        IFS=: read -r name major minor <<< "$spec"
        mknod -m 666 "$sys/dev/$name" c "$major" "$minor" || return 1
    done
    ln -s /proc/self/fd "$sys/dev/fd"
    ln -s /proc/self/fd/0 "$sys/dev/stdin"
    ln -s /proc/self/fd/1 "$sys/dev/stdout"
    ln -s /proc/self/fd/2 "$sys/dev/stderr"
    mkdir "$sys/dev/pts" "$sys/dev/shm" || return 1
    if mount -t devpts -o newinstance,ptmxmode=0666,mode=620 devpts "$sys/dev/pts" 2> /dev/null; then
        ln -s pts/ptmx "$sys/dev/ptmx"
    fi
    mount -t tmpfs -o mode=1777,nosuid,nodev shm "$sys/dev/shm"
}

in_root() { # in_root COMMAND...: runs in the test system with a clean environment
    chroot "$sys" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
        HOME=/root LANG=C.UTF-8 TERM=dumb DEBIAN_FRONTEND=noninteractive "$@"
}

# ---- Results ----
declare -a report=()
failures=0
step=0
last_log=
last_status=
# check [--soft] NAME COMMAND...: runs COMMAND (output to its log), records PASS or FAIL; a soft
# check records WARN instead of FAIL and does not change the exit status. `passed` then tells
# whether it passed. COMMAND runs without errexit (it is tested): functions chain their steps.
check() {
    local soft=0
    if [[ $1 == --soft ]]; then soft=1; shift; fi
    local name=$1; shift
    step=$((step + 1))
    local log
    log=$logs/$(printf '%02d' "$step")-$(tr -c 'a-zA-Z0-9.\n-' '-' <<< "$name" | tr -s '-' | sed 's/-$//').log
    local start=$SECONDS status
    if "$@" > "$log" 2>&1; then
        status=PASS
    elif [[ $soft -eq 1 ]]; then
        status=WARN
    else
        status=FAIL
        failures=$((failures + 1))
    fi
    report+=("$(printf '%-4s %4ds  %s' "$status" $((SECONDS - start)) "$name")")
    printf '%-4s %4ds  %s\n' "$status" $((SECONDS - start)) "$name"
    if [[ $status != PASS ]]; then
        tail -n 15 "$log" | sed 's/^/      | /'
        echo "      (log: $log)"
    fi
    last_log=$log
    last_status=$status
}
passed() { [[ $last_status == PASS ]]; }
skip() { report+=("$(printf 'SKIP %4s   %s' - "$1")"); printf 'SKIP        %s\n' "$1"; }
facts=()
fact() { facts+=("$1"); echo "-- $1"; }

# ---- The mirror: this machine's Debian sources for bookworm* (one-line and deb822 files) ----
host_sources() { # prints "URI SUITE" for every enabled deb source of a bookworm suite
    local f
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
        [[ -f $f ]] || continue
        sed -e 's/#.*//' -e 's/\[[^]]*\]//' "$f" | awk '$1 == "deb" && $3 ~ /^bookworm/ {print $2, $3}'
    done
    for f in /etc/apt/sources.list.d/*.sources; do
        [[ -f $f ]] || continue
        awk 'function flush() { if (types ~ /(^| )deb( |$)/ && enabled !~ /^[Nn]o/) {
                                  n = split(uris, u, " "); m = split(suites, s, " ")
                                  for (i = 1; i <= n; i++) for (j = 1; j <= m; j++)
                                      if (s[j] ~ /^bookworm/) print u[i], s[j] }
                              types = uris = suites = enabled = "" }
             /^[ \t]*#/ { next }
             /^[ \t]*$/ { flush(); next }
             { key = tolower($1); sub(/^[^:]*:[ \t]*/, "") }
             key == "types:" { types = $0 } key == "uris:" { uris = $0 }
             key == "suites:" { suites = $0 } key == "enabled:" { enabled = $0 }
             END { flush() }' "$f"
    done
}
mapfile -t sources < <(host_sources | sed 's|/*  *| |' | awk '!seen[$0]++')
mirror=${MIRROR:-}
if [[ -z $mirror ]]; then
    for entry in "${sources[@]}"; do
        [[ ${entry#* } == "$suite" ]] && { mirror=${entry% *}; break; }
    done
fi
mirror=${mirror:-http://deb.debian.org/debian}
mirror=${mirror%/}
[[ ${#sources[@]} -gt 0 ]] || sources=("$mirror $suite")
if [[ -n ${MIRROR:-} ]]; then # the override replaces the main mirror in every suite it served
    for i in "${!sources[@]}"; do
        [[ ${sources[i]#* } == "$suite" || ${sources[i]#* } == "$suite-updates" ]] && sources[i]="$mirror ${sources[i]#* }"
    done
fi

mkdir -p "$root"
unmount_all # left over from an interrupted run
remove_tree "$logs"
remove_tree "$results"
mkdir -p "$logs" "$results"
echo "== $deb_name ($package $version) in a fresh Debian 12 under $root"
echo "== mirror $mirror; sources: $(printf '%s; ' "${sources[@]}")"

# ---- 1. The base system (kept in ROOT/base between runs) ----
make_base() {
    local tool
    if command -v mmdebstrap > /dev/null; then
        tool=mmdebstrap
    elif command -v debootstrap > /dev/null; then
        tool=debootstrap
    else
        echo "installing debootstrap on this machine"
        apt-get install -y --no-install-recommends debootstrap || return 1
        tool=debootstrap
    fi
    local keyring=()
    [[ -f /usr/share/keyrings/debian-archive-keyring.gpg ]] &&
        keyring=(--keyring=/usr/share/keyrings/debian-archive-keyring.gpg)
    remove_tree "$base.tmp"
    echo "$tool --variant=minbase $suite $base.tmp $mirror"
    if [[ $tool == mmdebstrap ]]; then
        mmdebstrap --variant=minbase --mode=root "${keyring[@]}" "$suite" "$base.tmp" "deb $mirror $suite main" || return 1
    else
        debootstrap --variant=minbase "${keyring[@]}" "$suite" "$base.tmp" "$mirror" || return 1
    fi
    unmount_all
    mv "$base.tmp" "$base" && date -u +%FT%TZ > "$root/base.complete"
}
if [[ $rebuild -eq 1 || ! -f $root/base.complete || ! -d $base ]]; then
    rm -f "$root/base.complete"
    remove_tree "$base"
    check "base system: $suite minbase" make_base
passed || { echo "cannot make the base system" >&2; exit 1; }
else
    echo "-- reusing the base system made $(cat "$root/base.complete") ($base; --rebuild to make it again)"
fi

# ---- 2. A fresh copy of it, with this machine's sources and name resolution ----
prepare_sys() {
    remove_tree "$sys"
    cp -a "$base" "$sys" || return 1
    rm -f "$sys"/etc/apt/sources.list.d/*
    printf 'deb %s main\n' "${sources[@]}" > "$sys/etc/apt/sources.list" || return 1
    rm -f "$sys/etc/resolv.conf"
    cp -L /etc/resolv.conf "$sys/etc/resolv.conf" 2> /dev/null || true
    cp /etc/hosts "$sys/etc/hosts" || return 1
    # No services start inside the folder.
    printf '#!/bin/sh\nexit 101\n' > "$sys/usr/sbin/policy-rc.d" && chmod 755 "$sys/usr/sbin/policy-rc.d" || return 1
    cp "$deb" "$sys/tmp/$deb_name" && chmod 644 "$sys/tmp/$deb_name" || return 1
    mount_system || return 1
    cat "$sys/etc/apt/sources.list"
}
check "fresh copy of the base system" prepare_sys
passed || exit 1
check "apt-get update" in_root apt-get update
passed || exit 1
# A system installed today has the point release and security updates: bring the base up to
# date first, so that the install below counts only what the package pulls in.
check "apt-get upgrade (point release, security)" in_root apt-get -y upgrade
passed || exit 1

# ---- 3. The install ----
# What Depends alone would bring, then the real install (with Recommends, as apt does by
# default, unless --no-recommends).
simulate() { in_root apt-get install --simulate --no-install-recommends "/tmp/$deb_name"; }
if simulate > "$logs/depends-only.log" 2>&1; then
    fact "Depends alone: $(grep -c '^Inst ' "$logs/depends-only.log") packages (catenary-studio included)"
fi
# Installed size on disk, without apt's archive cache.
size_kib() { du -sk --one-file-system --exclude=./var/cache/apt "$sys/." | cut -f1; }
before_kib=$(size_kib)
install_start=$SECONDS
installed=0
check "apt-get install -y ${recommends[*]}${recommends:+ }./$deb_name" in_root apt-get install -y "${recommends[@]}" "/tmp/$deb_name"
passed && installed=1
install_log=$last_log
install_seconds=$((SECONDS - install_start))
newly=$(sed -n 's/.* \([0-9][0-9]*\) newly installed.*/\1/p' "$install_log")
need=$(sed -n 's/^Need to get \(.*\) of archives\.$/\1/p' "$install_log")
after=$(sed -n 's/^After this operation, \(.*\) of additional disk space will be used\.$/\1/p' "$install_log")
after_kib=$(size_kib)
fact "apt installed ${newly:-?} packages (catenary-studio and ${newly:+$((newly - 1))} others), download ${need:-?}, installed size ${after:-?} (du: +$(((after_kib - before_kib) / 1024)) MiB), ${install_seconds} s"

# ---- 4. The programs, on nothing but the package and what it pulled in ----
sample=/usr/share/catenary-studio/samples/simple-catenary.json
cli_version() { in_root catenary-cli --version | tee /dev/stderr | grep -qF "$upstream"; }
cli_help() { in_root catenary-cli --help | grep -q 'Subcommands:'; }
libraries() {
    local bin rc=0
    for bin in /usr/bin/catenary-cli /usr/bin/catenary-studio; do
        [[ -e $sys$bin ]] || continue
        echo "== $bin"
        in_root ldd "$bin" > "$logs/ldd-$(basename "$bin").txt" || rc=1
        if grep 'not found' "$logs/ldd-$(basename "$bin").txt"; then rc=1; fi
    done
    return $rc
}
cli_run() {
    in_root bash -c "cd / && rm -rf /tmp/out && catenary-cli run $sample --out /tmp/out"
}
summary_written() {
    [[ -s $sys/tmp/out/summary.json ]] || { echo "no /tmp/out/summary.json"; return 1; }
    ls -l "$sys/tmp/out"
    cp "$sys/tmp/out/summary.json" "$results/simple-catenary-summary.json"
}
# validate --ranges by name: the CLI must find /usr/share/catenary-studio/ranges by itself. The
# EN 50318 sample is shortened to 1 s of simulated time to keep this quick.
cli_validate() {
    in_root bash -c '
        sed -e "s/\"duration_s\": *[0-9.]*/\"duration_s\": 1.0/" -e "s/\"from_m\": *[0-9.]*/\"from_m\": 10/" \
            -e "s/\"to_m\": *[0-9.]*/\"to_m\": 60/" /usr/share/catenary-studio/samples/en50318-2002-250.json > /tmp/short.json
        set -e
        cd / && rc=0 && catenary-cli validate /tmp/short.json --ranges en50318-2002 --out /tmp/validate --quiet || rc=$?
        echo "exit $rc (0: all in range, 3: some out of range)"
        [ "$rc" -eq 0 ] || [ "$rc" -eq 3 ]
        test -s /tmp/validate/assessment.json'
}
gui_help() {
    in_root env QT_QPA_PLATFORM=offscreen catenary-studio --help | tee /dev/stderr | grep -q -- '--screenshot'
}
gui_version() {
    in_root env QT_QPA_PLATFORM=offscreen catenary-studio --version | tee /dev/stderr | grep -qF "$upstream"
}
is_png() { [[ -s $1 && $(head -c 8 "$1" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]]; }
screenshot() { # screenshot NAME PREFIX...: a static run of the sample, window saved as PNG
    local name=$1; shift
    rm -f "$sys/tmp/$name"
    in_root "$@" catenary-studio "$sample" --run --size 1200x700 --screenshot "/tmp/$name" || return 1
    is_png "$sys/tmp/$name" || { echo "no PNG at /tmp/$name"; return 1; }
    cp "$sys/tmp/$name" "$results/$name"
}
cli_report() {
    rm -f "$sys/tmp/report.pdf"
    in_root catenary-cli report "$sample" --out /tmp/report.pdf --quiet || return 1
    [[ $(head -c 5 "$sys/tmp/report.pdf" 2> /dev/null) == %PDF- ]] || { echo "no PDF at /tmp/report.pdf"; return 1; }
    cp "$sys/tmp/report.pdf" "$results/report.pdf"
}
package_state() { [[ $(in_root dpkg-query -W -f '${db:Status-Status}' "$package") == installed ]]; }
man_files() {
    local page rc=0
    for page in catenary-cli catenary-studio; do
        [[ $page == catenary-studio && ! -e $sys/usr/bin/catenary-studio ]] && continue
        ls -l "$sys/usr/share/man/man1/$page.1.gz" || rc=1
    done
    return $rc
}

gui=0
if [[ $installed -eq 1 ]]; then
    check "package state is 'installed'" package_state
    [[ -e $sys/usr/bin/catenary-studio ]] && gui=1
    check "every linked library resolves (ldd)" libraries
    check "catenary-cli --version says $upstream" cli_version
    check "catenary-cli --help" cli_help
    check "catenary-cli run $sample --out /tmp/out" cli_run
    check "summary.json written" summary_written
    check "catenary-cli validate --ranges en50318-2002 (bundled ranges)" cli_validate
    check "man pages in /usr/share/man/man1" man_files
    if [[ $gui -eq 1 ]]; then
        check "QT_QPA_PLATFORM=offscreen catenary-studio --help" gui_help
        check "QT_QPA_PLATFORM=offscreen catenary-studio --version" gui_version
        check "catenary-cli report (PDF, offscreen)" cli_report
        # The offscreen platform has no OpenGL for the 3D view; the supported headless way is xvfb-run (below).
        check --soft "offscreen screenshot (no OpenGL: informative only)" \
            screenshot offscreen.png env QT_QPA_PLATFORM=offscreen
    fi
else
    skip "the programs (the package did not install)"
fi

# ---- 5. Checks that need tools the package does not depend on (installed after the checks above) ----
if [[ $installed -eq 1 && $gui -eq 1 ]]; then
    tools=(desktop-file-utils appstream xvfb xauth)
    check "test tools: ${tools[*]}" in_root apt-get install -y --no-install-recommends "${tools[@]}"
    if passed; then
        desktop_file=$(cd "$sys" && ls usr/share/applications/*.desktop 2> /dev/null | head -1)
        metainfo=$(cd "$sys" && ls usr/share/metainfo/*.xml 2> /dev/null | head -1)
        if [[ -n $desktop_file ]]; then
            check "desktop-file-validate /$desktop_file" in_root desktop-file-validate "/$desktop_file"
        else
            check "a .desktop file in /usr/share/applications" false
        fi
        if [[ -n $metainfo ]]; then
            check "appstreamcli validate /$metainfo" in_root appstreamcli validate --no-net "/$metainfo"
        else
            check "a metainfo file in /usr/share/metainfo" false
        fi
        check "screenshot under xvfb-run (3D view, software OpenGL)" screenshot xvfb.png xvfb-run -a
    else
        skip "desktop-file-validate, appstreamcli, xvfb screenshot (tools did not install)"
    fi
fi

# ---- Summary ----
unmount_all
{
    echo "$deb_name in a fresh Debian 12 ($suite, minbase) under $sys${recommends:+, Depends only}"
    echo "mirror: $(printf '%s; ' "${sources[@]}")"
    printf '%s\n' "${facts[@]}"
    echo
    printf '%s\n' "${report[@]}"
    echo
    echo "wall time $((SECONDS - run_start)) s; logs in $logs, outputs in $results"
    if [[ $failures -eq 0 ]]; then echo "PASS"; else echo "FAIL: $failures check(s) failed"; fi
} > "$root/summary.txt"
echo
echo "================ summary"
cat "$root/summary.txt"
[[ $failures -eq 0 ]]
