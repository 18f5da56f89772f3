#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_independence.sh SOURCE_DIR [TARGET:SOURCE ...]
# Fails if a file under SOURCE_DIR/certify includes a reference/ header, or if one of the
# TARGET:SOURCE pairs (everything bzg-certify links, transitively) is a reference/ source.
# Also fails if the list does not contain certify's own sources (so it cannot pass empty).
set -u
top=$1
shift
status=0
hits=$(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([./]*)reference/' "$top/certify" || true)
if [ -n "$hits" ]; then
  echo "FAIL: certify/ includes reference/ headers:"
  echo "$hits"
  status=1
fi
found_certify=0
for pair in "$@"; do
  target=${pair%%:*}
  source=${pair#*:}
  case "$source" in
    *certify/checks/regularity.cpp) found_certify=1 ;;
  esac
  case "$source" in
    reference/*|*/reference/*)
      echo "FAIL: bzg-certify links $target, built from $source"
      status=1 ;;
  esac
done
if [ "$found_certify" -ne 1 ]; then
  echo "FAIL: the link graph handed to this test lacks certify/checks/regularity.cpp"
  status=1
fi
[ "$status" -eq 0 ] && echo "certify/ includes and links nothing of reference/ ($# sources checked)"
exit "$status"
