#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# expect_nothing_written.sh CODE COMMAND [ARGS...] -o PREFIX
# Passes iff COMMAND exits with CODE and leaves no file whose name starts with PREFIX: on a
# failed check nothing may be written that could be mistaken for a result.
set -u
code=$1
shift
prefix=""
previous=""
for a in "$@"; do
  [ "$previous" = "-o" ] && prefix=$a
  previous=$a
done
[ -n "$prefix" ] || { echo "FAIL: no -o PREFIX in the command"; exit 1; }
rm -f "$prefix"*
"$@" >/dev/null 2>&1
rc=$?
[ "$rc" -eq "$code" ] || { echo "FAIL: exit code $rc, expected $code"; exit 1; }
for f in "$prefix"*; do
  [ -e "$f" ] && { echo "FAIL: $f was written"; exit 1; }
done
echo "ok: exit $rc, nothing written at $prefix"
