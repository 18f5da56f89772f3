#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_install.sh BUILD_DIR SOURCE_DIR: install the package into a fresh prefix, build the
# README's example against it with find_package(bzg), and check what it prints.
set -eu
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src/examples/certify_element" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/example" >/dev/null
out=$("$work/example/certify_element")
echo "$out"
echo "$out" | grep -qx "t = 1/4: regular" || { echo "FAIL: t = 1/4 should be regular"; exit 1; }
echo "$out" | grep -qx "t = 1/2: irregular, det J = 0 at u = 1" || { echo "FAIL: t = 1/2"; exit 1; }
echo "ok: the installed package builds and certifies"
