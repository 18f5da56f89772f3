#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_lying_count.sh BZG_CERTIFY DIR: a .msh whose $Nodes (or $Elements) header claims 2^24
# items but holds 4 nodes and one tetrahedron, padded with a 17 MB comment, is refused with
# the header's one-line error (exit 2) within 192 MiB of address space, on 1 and 2 threads: a
# count from the file only reserves what the bytes after it could hold (review of issue 14's
# parallel reading: the reader's arrays are populated mappings, so a reservation is memory).
set -u
certify=$1
dir=$2
mkdir -p "$dir"
pad() { yes cccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccccc | head -n 170000; }
header='$MeshFormat
4.1 0 8
$EndMeshFormat'
nodes='3 1 0 4
1
2
3
4
0 0 0
1 0 0
0 1 0
0 0 1
$EndNodes'
{ echo "$header"; echo '$Nodes'; echo "1 16777216 1 4"; echo "$nodes"
  printf '$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n$Comments\n'; pad; echo '$EndComments'; } >"$dir/nodes.msh"
{ echo "$header"; echo '$Nodes'; echo "1 4 1 4"; echo "$nodes"
  printf '$Elements\n1 16777216 1 16777216\n3 1 4 16777216\n1 1 2 3 4\n$EndElements\n$Comments\n'; pad; echo '$EndComments'; } >"$dir/elements.msh"
for case in "nodes.msh:14: the header says 16777216 nodes, the blocks hold 4" \
            "elements.msh:20: expected a tag, found '\$EndElements'"; do
  file=${case%%:*}
  for threads in 1 2; do
    err=$( (ulimit -v 196608; "$certify" --quiet --threads "$threads" "$dir/$file") 2>&1 >/dev/null)
    rc=$?
    [ "$rc" -eq 2 ] || { echo "FAIL: $file, $threads threads: exit $rc: $err"; exit 1; }
    echo "$err" | grep -qF "$case" || { echo "FAIL: $file, $threads threads: '$err' lacks '$case'"; exit 1; }
  done
done
echo "ok: both refused with their one-line errors within 192 MiB"
