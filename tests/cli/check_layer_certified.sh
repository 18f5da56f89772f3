#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_layer_certified.sh BZG BZG_CERTIFY INPUT PREFIX: issue 11's "done when" for one valid
# input. `bzg curved-layer INPUT -o PREFIX` completes (exit 0), and `bzg-certify PREFIX.bzg
# --patches INPUT` finds every element regular, no inconclusive element, facets conforming, no
# overlapping pair and conformance ok. The overall verdict may withhold the injectivity
# certificate (exit 1): a layer alone is not a solid — its boundary is pinched at vertices
# (the certifier names ordinary subdivision vertices, where the layer's elements meet only in
# a point) or it comes in several pieces; it must not fail for any other reason.
set -u
bzg=$1
certify=$2
input=$3
prefix=$4
rm -f "$prefix.bzg" "$prefix.msh"
out=$("$bzg" curved-layer --quiet "$input" -o "$prefix" 2>&1)
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: curved-layer exit $rc"; echo "$out"; exit 1; }
echo "$out" | grep -qF "layer                  complete" || { echo "FAIL: layer not complete"; echo "$out"; exit 1; }
cert=$("$certify" --quiet "$prefix.bzg" --patches "$input" 2>&1)
rc=$?
fail() { echo "FAIL: $*"; echo "$cert"; exit 1; }
case "$rc" in
  0) echo "$cert" | grep -qF "CERTIFIED: every element is regular" || fail "exit 0 without the certificate" ;;
  1) echo "$cert" | grep -qF "0 irregular, 0 inconclusive, 0 facet errors, 0 overlapping pairs;" ||
       fail "a check other than injectivity failed"
     echo "$cert" | grep -qF "injectivity    not certified: " || fail "exit 1 for a reason other than injectivity" ;;
  *) fail "bzg-certify exit $rc" ;;
esac
echo "$cert" | grep -qF "conformance    ok" || fail "conformance is not ok"
echo "$cert" | grep -qF "irregular      0 " || fail "an element is not regular"
echo "ok: $(echo "$out" | grep -F 'triangles in' ) / $(echo "$out" | grep -F 'triangles out')"
