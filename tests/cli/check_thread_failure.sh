#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_thread_failure.sh BZG_CERTIFY SHIM MESH: when threads cannot be started (the shim
# fails pthread_create from its n-th call on, n = 0, 1, 2, ...), `bzg-certify --threads 3`
# still certifies MESH on the threads it has: exit 0 and the certificate, never an abort. Every
# point where the process starts a thread is covered: n goes up until a run has no thread
# refused (the shim's log), and at least two such points must exist (the team's two threads
# beside the caller's: msh_certificate.h), or the test proves nothing.
set -u
certify=$1
shim=$2
mesh=$3
log=$(mktemp)
trap 'rm -f "$log"' EXIT
n=0
while [ "$n" -le 64 ]; do
  : >"$log"
  out=$(LD_PRELOAD="$shim" BZG_FAIL_THREADS_AFTER=$n BZG_FAIL_THREADS_LOG="$log" \
        "$certify" --quiet --threads 3 "$mesh" 2>&1)
  rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL: exit $rc with threads refused from call $n"; echo "$out"; exit 1; }
  echo "$out" | grep -qF "CERTIFIED: every element is regular" ||
    { echo "FAIL: no certificate with threads refused from call $n"; echo "$out"; exit 1; }
  [ -s "$log" ] || break
  n=$((n + 1))
done
[ "$n" -ge 2 ] || { echo "FAIL: only $n points where a thread is started (the shim refused none)"; exit 1; }
[ "$n" -le 64 ] || { echo "FAIL: threads still refused from call 64 on"; exit 1; }
echo "ok: certified with threads refused from each of the $n points where one is started"
