#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# expect_all.sh CODE N PATTERN_1 ... PATTERN_N COMMAND [ARGS...]: runs COMMAND once (for slow
# commands with several things to check) and passes iff it exits with CODE and every PATTERN
# (a fixed string) is in its stdout.
set -u
code=$1
count=$2
shift 2
patterns=$(mktemp)
out=$(mktemp)
trap 'rm -f "$patterns" "$out"' EXIT
i=0
while [ "$i" -lt "$count" ]; do
  printf '%s\n' "$1" >>"$patterns"
  shift
  i=$((i + 1))
done
"$@" >"$out" 2>/dev/null
rc=$?
[ "$rc" -eq "$code" ] || { echo "FAIL: exit code $rc, expected $code"; cat "$out"; exit 1; }
while IFS= read -r p; do
  grep -qF -- "$p" "$out" || { echo "FAIL: stdout lacks '$p'"; cat "$out"; exit 1; }
done <"$patterns"
echo "ok: exit $code and all $count patterns"
