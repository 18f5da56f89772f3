#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# msh_mesher.sh BZG INPUT OUTPUT: a "mesher" that writes only a Gmsh .msh at OUTPUT (bzg mesh's
# rounded copy), for `bzg check-mesher --format msh --command '... {input} {output}'`.
set -eu
"$1" mesh --quiet "$2" -o "$3.mesh" >/dev/null
mv "$3.mesh.msh" "$3"
rm -f "$3.mesh.bzg" "$3.mesh.vtu" "$3.mesh.report.json"
