#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# expect_run.sh CODE PATTERN COMMAND [ARGS...]
# Passes iff COMMAND exits with CODE and PATTERN (a fixed string) is found:
#   CODE 0: in stdout, with stderr empty;
#   CODE 2 (unreadable input, usage): in stderr, which is exactly one line, with stdout empty,
#           so nothing could be mistaken for a result;
#   CODE 1 or 3 (a check failed, a limit reached): either as a one-line error on stderr with
#           stdout empty, or in the report on stdout.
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
one_line_error() {
  [ "$(wc -l <"$err")" -eq 1 ] || fail "stderr is not exactly one line"
  grep -qF -- "$pattern" "$err" || fail "stderr lacks '$pattern'"
  [ ! -s "$out" ] || fail "stdout is not empty"
}
[ "$rc" -eq "$code" ] || fail "exit code $rc, expected $code"
case "$code" in
  0)
    grep -qF -- "$pattern" "$out" || fail "stdout lacks '$pattern'"
    [ ! -s "$err" ] || fail "stderr is not empty"
    ;;
  2) one_line_error ;;
  *)
    if grep -qF -- "$pattern" "$err"; then one_line_error
    else grep -qF -- "$pattern" "$out" || fail "neither stdout nor stderr has '$pattern'"
    fi
    ;;
esac
echo "ok: exit $rc, '$pattern'"
