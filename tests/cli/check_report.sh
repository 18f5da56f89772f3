#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_report.sh BZG_CERTIFY MESH REPORT: the JSON report of an invalid mesh has the required
# keys, certified false, and failures naming elements by tag with exact witnesses.
set -u
"$1" --quiet "$2" --report "$3" >/dev/null
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: exit $rc, expected 1"; exit 1; }
for key in '"elements"' '"degree": 3' '"regular"' '"irregular": 31' '"tangled": 31' '"kind": "tangled"' '"inconclusive": 0' \
           '"facet_errors": "ok"' '"overlaps": "not-checked"' '"injectivity"' '"conformance": "not-checked"' \
           '"certified": false' '"seconds"' '"failures"' '"element": 424' '"check": "regularity"' \
           '"det_j": "-'; do
  grep -qF -- "$key" "$3" || { echo "FAIL: report lacks $key"; cat "$3"; exit 1; }
done
echo "ok: report has all keys"
