#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_needed.sh BINARY ALLOWED...
# Fails unless every shared library BINARY names (readelf -d, NEEDED) matches one of the
# ALLOWED prefixes, and libc is among them (so that it cannot pass on an empty list).
set -u
binary=$1
shift
needed=$(readelf -d "$binary" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
status=0
case " $(echo $needed) " in
  *" libc.so."*) ;;
  *) echo "FAIL: $binary names no libc (readelf gave: $needed)"; status=1 ;;
esac
for lib in $needed; do
  ok=0
  for allowed in "$@"; do
    case "$lib" in "$allowed"*) ok=1 ;; esac
  done
  if [ $ok -eq 0 ]; then
    echo "FAIL: $binary loads $lib (allowed: $*)"
    status=1
  fi
done
[ $status -eq 0 ] && echo "ok: $binary loads only $(echo $needed)"
exit $status
