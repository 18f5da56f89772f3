#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_mesh_certified.sh BZG INPUT PREFIX: issue 12's end-to-end test for a large input (the
# teapot body). `bzg mesh INPUT -o PREFIX --threads 2` exits 0 with the full exact certificate,
# every element of the rounded .msh (as the certifier reads it back) is regular, the element
# count it prints is the sum of its four kinds, and the four files exist. The files (over a
# gigabyte for the teapot body, exact rationals) are removed afterwards.
set -u
bzg=$1
input=$2
prefix=$3
clean() { rm -f "$prefix.bzg" "$prefix.msh" "$prefix.vtu" "$prefix.report.json"; }
clean
trap clean EXIT
out=$("$bzg" mesh --quiet --threads 2 "$input" -o "$prefix" 2>&1)
rc=$?
fail() { echo "FAIL: $*"; echo "$out"; exit 1; }
[ "$rc" -eq 0 ] || fail "bzg mesh exit $rc"
echo "$out" | grep -qF "certificate            CERTIFIED: every element regular, facets conform, no overlaps, injective, conforming to the input (exact)" ||
  fail "no full certificate"
# "elements               F face, I inner edge, B boundary edge, S straight"
kinds=$(echo "$out" | sed -n 's/^elements  *\([0-9]*\) face, \([0-9]*\) inner edge, \([0-9]*\) boundary edge, \([0-9]*\) straight$/\1 \2 \3 \4/p')
[ -n "$kinds" ] || fail "no elements line"
total=0
for k in $kinds; do total=$((total + k)); done
echo "$out" | grep -qF "rounded .msh           $total of $total elements regular" ||
  fail "the rounded .msh does not have all $total elements regular"
for f in "$prefix.bzg" "$prefix.msh" "$prefix.vtu" "$prefix.report.json"; do
  [ -s "$f" ] || fail "$f missing or empty"
done
grep -qF '"certified": true' "$prefix.report.json" || fail "the report does not say certified"
echo "ok: $input meshed and certified, $total elements, rounded .msh all regular"
