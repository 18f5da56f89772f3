#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_install_generators.sh BUILD_DIR SOURCE_DIR: install into a fresh prefix, build
# examples/patch_generators against it (find_package(bzg), bzg::generators) and run its
# RapidCheck property.
set -eu
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/bzg/generators/patch_generators.h" || { echo "FAIL: header not installed"; exit 1; }
cmake -S "$src/examples/patch_generators" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/example" >/dev/null
out=$("$work/example/patch_generators" 2>&1)
echo "$out"
echo "$out" | grep -qx "fan round trip: ok" || { echo "FAIL: the fan property"; exit 1; }
echo "$out" | grep -qx "seed 15 twice: the same patch" || { echo "FAIL: SplitMix64 replay"; exit 1; }
echo "ok: the installed generators build and run in another project"
