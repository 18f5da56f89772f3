#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# expect_stderr_line.sh CODE PATTERN COMMAND [ARGS...]
# Passes iff COMMAND exits with CODE and its stderr is exactly one line containing PATTERN (a
# fixed string), whatever its report on stdout: the verdict line of a command that reports.
set -u
code=$1
pattern=$2
shift 2
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$@" >/dev/null 2>"$err"
rc=$?
[ "$rc" -eq "$code" ] || { echo "FAIL: exit code $rc, expected $code"; cat "$err"; exit 1; }
[ "$(wc -l <"$err")" -eq 1 ] || { echo "FAIL: stderr is not exactly one line"; cat "$err"; exit 1; }
grep -qF -- "$pattern" "$err" || { echo "FAIL: stderr lacks '$pattern'"; cat "$err"; exit 1; }
echo "ok: exit $rc, '$pattern' on stderr"
