#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_report_file.sh BZG_CERTIFY FIXTURES DIR: the --report path holds this run's report or
# nothing (review of issue 14): a report left by an earlier run is gone after a run that
# refuses its input; --report naming the input mesh is refused and the mesh kept; a mesh path
# that is not UTF-8 gives a valid JSON report (the byte written as U+FFFD), not an abort; the
# report's boundary_embedded is a verdict string (it was sometimes a boolean).
set -u
certify=$1
fixtures=$2
dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
mesh="$dir/inverted_tet.msh"
cp "$fixtures/meshes/inverted_tet.msh" "$mesh" || exit 1
"$certify" --quiet "$mesh" --report "$dir/r.json" > /dev/null
[ $? -eq 1 ] || fail "the inverted tetrahedron should exit 1"
[ -s "$dir/r.json" ] || fail "no report written"
# One tetrahedron: its boundary is embedded, and the verdict is a string as the others are.
python3 -c 'import json, sys; r = json.load(open(sys.argv[1])); e = r["injectivity"]["boundary_embedded"]; assert e == "ok", e; assert r["inverted"] == 1 and r["degenerate"] == 0 and r["negative"] == 0, r' "$dir/r.json" ||
  fail "boundary_embedded or the kinds of the inverted tetrahedron's report"
"$certify" --quiet "$fixtures/meshes/malformed/truncated.msh" --report "$dir/r.json" 2> "$dir/err.txt"
[ $? -eq 2 ] || fail "a truncated file should exit 2"
[ ! -e "$dir/r.json" ] || fail "the earlier run's report survived a refused input"
"$certify" --quiet "$mesh" --report "$mesh" 2> "$dir/err.txt"
[ $? -eq 2 ] || fail "--report naming the mesh should exit 2"
grep -q -- "--report names an input file" "$dir/err.txt" || fail "message: $(cat "$dir/err.txt")"
cmp -s "$mesh" "$fixtures/meshes/inverted_tet.msh" || fail "the input mesh was overwritten"
odd="$dir/$(printf 'u\377.msh')"
cp "$mesh" "$odd" || exit 1
"$certify" --quiet "$odd" --report "$dir/odd.json" > /dev/null 2>&1
code=$?
[ $code -eq 1 ] || fail "a non-UTF-8 path: exit $code, expected 1"
python3 -c 'import json, sys; r = json.load(open(sys.argv[1], encoding="utf-8")); assert "\ufffd" in r["input"], r["input"]' "$dir/odd.json" ||
  fail "the report of a non-UTF-8 path is not valid JSON with U+FFFD"
echo "ok"
