#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# broken_mesher.sh HOW BZG INPUT PREFIX: deliberately broken "meshers" for the tests of
# `bzg check-mesher` (run as its --command with {input} and {output_prefix}). Each runs
# `bzg mesh INPUT -o PREFIX`, keeps only PREFIX.bzg and breaks it:
#   move-node     the first control point (the corner p_000) of the first face element is
#                 moved onto the element's second one (p_100): an edge of length zero, so
#                 det J = 0 at that corner (irregular), and the neighbours' facets no longer
#                 match it;
#   drop-element  the element of the first patch facet is removed with its facet lines: a
#                 piece of that patch is no longer tiled (conformance to the input fails).
#   always-write  for invalid inputs: writes a valid cube mesh (fixtures/meshes/cube_kuhn.bzg,
#                 given as BZG) to PREFIX.bzg and exits 0 whatever the input.
set -eu
how=$1 bzg=$2 input=$3 prefix=$4
if [ "$how" = always-write ]; then
  cp "$bzg" "$prefix.bzg"
  exit 0
fi
"$bzg" mesh --quiet "$input" -o "$prefix" >/dev/null
rm -f "$prefix.msh"
tmp="$prefix.broken"
case "$how" in
  move-node)
    awk 'state == 1 { first = $0; print; state = 2; next }
         state == 2 { print first; state = 3; next }
         state == 0 && /^element [0-9]+ face/ { state = 1 }
         { print }' "$prefix.bzg" >"$tmp"
    ;;
  drop-element)
    tag=$(awk '$1 == "facet" && NF > 3 { print $2; exit }' "$prefix.bzg")
    [ -n "$tag" ]
    awk -v tag="$tag" '
      $1 == "elements" { print "elements", $2 - 1; next }
      $1 == "element" { skip = ($2 == tag) }
      $1 == "facets" { skip = 0; facets = 1; n = 0; next }
      facets && $1 == "facet" { if ($2 != tag) { lines[n++] = $0 }; next }
      skip { next }
      { print }
      END { print "facets", n; for (i = 0; i < n; ++i) print lines[i] }' "$prefix.bzg" >"$tmp"
    ;;
  *)
    echo "broken_mesher.sh: unknown HOW '$how'" >&2
    exit 2
    ;;
esac
mv "$tmp" "$prefix.bzg"
