#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# render_and_check.sh CHECK_PNG PATTERN PNG WIDTH HEIGHT MIN_COLOURS [CHECK_ARGS...] -- COMMAND...
# Passes iff COMMAND (a bzg render) exits 0 with PATTERN (a fixed string) on stdout and an
# empty stderr, and then CHECK_PNG PNG WIDTH HEIGHT MIN_COLOURS CHECK_ARGS passes.
set -u
check=$1 pattern=$2 png=$3 width=$4 height=$5 colours=$6
shift 6
check_args=""
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
  check_args="$check_args $1"
  shift
done
[ "$#" -gt 0 ] || { echo "FAIL: no -- COMMAND"; exit 1; }
shift
rm -f "$png"
out=$(mktemp)
err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
rc=$?
show() { echo "--- command: $*"; echo "--- stdout:"; cat "$out"; echo "--- stderr:"; cat "$err"; }
[ "$rc" -eq 0 ] || { echo "FAIL: exit code $rc"; show "$@"; exit 1; }
grep -qF -- "$pattern" "$out" || { echo "FAIL: stdout lacks '$pattern'"; show "$@"; exit 1; }
[ ! -s "$err" ] || { echo "FAIL: stderr is not empty"; show "$@"; exit 1; }
# shellcheck disable=SC2086
"$check" "$png" "$width" "$height" "$colours" $check_args
