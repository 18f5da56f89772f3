#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_memory_limits.sh BZG_CERTIFY FIXTURES: under address-space limits bzg-certify keeps to
# its exit codes (review of issue 14's memory setup): a tiny mesh is certified within 40 MiB
# (the 64 MB heap pad is not taken under a limit: it needed 82 MiB with it), a 60 KB bogus
# argument is a usage error (2) within 60 MiB, not an abort (134). Exact numbers that cannot
# fit: tests/certify/test_out_of_memory.cpp.
set -u
certify=$1
fixtures=$2
expect() {  # expect LIMIT_KIB CODE TEXT COMMAND...
  limit=$1; code=$2; text=$3; shift 3
  err=$( (ulimit -v "$limit"; "$@") 2>&1 >/dev/null)
  rc=$?
  [ "$rc" -eq "$code" ] || { echo "FAIL: exit $rc (expected $code) under ulimit -v $limit: $* : $err"; exit 1; }
  [ -z "$text" ] || echo "$err" | grep -qF "$text" || { echo "FAIL: '$err' lacks '$text': $*"; exit 1; }
}
expect 40960 0 "" "$certify" --quiet --threads 1 "$fixtures/meshes/cube_kuhn.bzg"
expect 40960 0 "" "$certify" --quiet --threads 2 "$fixtures/meshes/cube_kuhn.bzg"
long=$(head -c 60000 /dev/zero | tr '\0' x)
expect 61440 2 "not expected" "$certify" --bogus "$long"
echo "ok: exit codes kept under address-space limits"
