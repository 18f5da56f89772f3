#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_vtu.sh PYTHON SCRIPT ARGS...: runs SCRIPT with PYTHON (Debian's, whose path holds
# python3-vtk9); fails naming the packages where PYTHON is missing, rather than skipping.
python=$1
shift
if [ ! -x "$python" ]; then
  echo "FAIL: $python not found; install the Debian packages python3 and python3-vtk9 (./run test installs them)"
  exit 1
fi
exec "$python" "$@"
