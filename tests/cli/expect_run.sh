#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# expect_run.sh CODE PATTERN COMMAND [ARGS...]
# Passes iff COMMAND exits with CODE and
#   CODE = 0: stdout contains PATTERN (fixed string) and stderr is empty;
#   CODE > 0: stderr is exactly one line, it contains PATTERN, and stdout is empty
#             (no output that could be mistaken for a result).
set -u
code=$1
pattern=$2
shift 2
command="$*"
out=$(mktemp)
err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
rc=$?
fail() {
  echo "FAIL: $*"
  echo "--- command: $command"
  echo "--- stdout:"; cat "$out"
  echo "--- stderr:"; cat "$err"
  exit 1
}
[ "$rc" -eq "$code" ] || fail "exit code $rc, expected $code"
if [ "$code" -eq 0 ]; then
  grep -qF -- "$pattern" "$out" || fail "stdout lacks '$pattern'"
  [ ! -s "$err" ] || fail "stderr is not empty"
else
  [ "$(wc -l <"$err")" -eq 1 ] || fail "stderr is not exactly one line"
  grep -qF -- "$pattern" "$err" || fail "stderr lacks '$pattern'"
  [ ! -s "$out" ] || fail "stdout is not empty"
fi
echo "ok: exit $rc, '$pattern'"
