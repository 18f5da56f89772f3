#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# Checks that a speed change left bzg curved-layer's results alone: runs two builds of bzg
# (e.g. one at the commit before the change, one after) on small fixtures and compares the
# .bzg (exact control points) and .msh byte for byte. Prints each stage's `seconds` line.
# Usage: tests/bench/layer_identity.sh BEFORE_BZG AFTER_BZG [WORKDIR]
set -u
if [ $# -lt 2 ]; then
  echo "usage: $0 BEFORE_BZG AFTER_BZG [WORKDIR]" >&2
  exit 2
fi
before=$1
after=$2
work=${3:-$(mktemp -d)}
fixtures=$(dirname "$0")/../../fixtures
status=0
for f in two_quadratic octahedron_quadratic cubic_triangle bicubic; do
  for which in before after; do
    eval bin=\$$which
    mkdir -p "$work/$which"
    if ! "$bin" curved-layer --quiet "$fixtures/$f.bv" -o "$work/$which/$f" > "$work/$which/$f.stdout" 2>&1; then
      echo "$f: $which run failed (see $work/$which/$f.stdout)"
      status=1
    fi
  done
  for ext in bzg msh; do
    if cmp -s "$work/before/$f.$ext" "$work/after/$f.$ext"; then
      echo "$f.$ext identical"
    else
      echo "$f.$ext DIFFERS"
      status=1
    fi
  done
  for which in before after; do echo "$f $which: $(grep '^seconds' "$work/$which/$f.stdout")"; done
done
exit $status
