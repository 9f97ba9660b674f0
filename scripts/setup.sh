#!/usr/bin/env bash
# Installs the Debian packages aidrl needs (only the missing ones; with sudo
# when not root) and builds the project into build/. Safe to run again.
#
#   scripts/setup.sh            # packages + Release build
#   BUILD_DIR=b scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}

mapfile -t wanted < <(grep -v '^\s*#' scripts/packages.txt | grep -v '^\s*$')
missing=()
for pkg in "${wanted[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null || true)
  [[ $status == installed ]] || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "aidrl setup: installing ${missing[*]}"
  if [[ $(id -u) == 0 ]]; then
    sudo=()
  elif command -v sudo >/dev/null; then
    sudo=(sudo)
  else
    echo "aidrl setup: these Debian packages are missing and you are not root and have no sudo:" >&2
    echo "  ${missing[*]}" >&2
    echo "ask an administrator to run: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j"$jobs"
echo "aidrl setup: built into $build_dir/ (CLI: $build_dir/bin/aidrl)"
