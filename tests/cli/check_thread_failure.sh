#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_thread_failure.sh BZG_CERTIFY SHIM MESH: when threads cannot be started (the shim
# fails pthread_create from its n-th call on, n = 0, 1, 2, ...), `bzg-certify --threads 3`
# still certifies MESH on the threads it has: exit 0 and the certificate, never an abort. Each
# run must have had a thread refused (the shim's log), or the test proves nothing.
set -u
certify=$1
shim=$2
mesh=$3
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for n in 0 1 2 3 4 5 6 8 12 20; do
  : >"$log"
  out=$(LD_PRELOAD="$shim" BZG_FAIL_THREADS_AFTER=$n BZG_FAIL_THREADS_LOG="$log" \
        "$certify" --quiet --threads 3 "$mesh" 2>&1)
  rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL: exit $rc with threads refused from call $n"; echo "$out"; exit 1; }
  echo "$out" | grep -qF "CERTIFIED: every element is regular" ||
    { echo "FAIL: no certificate with threads refused from call $n"; echo "$out"; exit 1; }
  [ -s "$log" ] || { echo "FAIL: the shim refused no thread from call $n"; exit 1; }
done
echo "ok: certified with threads refused from each of 10 points on"
