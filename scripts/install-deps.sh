#!/usr/bin/env bash
# Installs the Debian packages of the given groups (default: core) from scripts/dependencies.txt.
# Skips apt entirely when every package is already installed, so repeated runs are fast.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
groups=("$@")
[ ${#groups[@]} -eq 0 ] && groups=(core)

packages=()
for group in "${groups[@]}"; do
    line=$(grep -E "^${group}:" "$here/dependencies.txt" || true)
    if [ -z "$line" ]; then
        echo "install-deps: unknown group '$group' (see scripts/dependencies.txt)" >&2
        exit 2
    fi
    read -r -a list <<<"${line#*:}"
    packages+=("${list[@]}")
done

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all packages of '${groups[*]}' are installed"
    exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y --no-install-recommends "${missing[@]}"
