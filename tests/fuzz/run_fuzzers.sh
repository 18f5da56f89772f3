#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# run_fuzzers.sh FUZZ_BUILD_DIR FIXTURES SECONDS: runs each reader's libFuzzer harness for
# SECONDS on a corpus seeded from the fixtures (kept between runs in FUZZ_BUILD_DIR/corpus),
# crashes to FUZZ_BUILD_DIR/artifacts/NAME/. Exit 1 if any harness found a crash.
set -u
dir=$1
fixtures=$2
seconds=$3
# GMP is not instrumented: container annotations would be half-seen (false positives).
export ASAN_OPTIONS="detect_container_overflow=0:${ASAN_OPTIONS:-}"
status=0
for name in patch_file exact_mesh msh; do
  corpus="$dir/corpus/$name"
  artifacts="$dir/artifacts/$name"
  mkdir -p "$corpus" "$artifacts"
  case "$name" in
    patch_file) seeds=$(find "$fixtures" -name '*.bv' -o -name '*.bpt') ;;
    exact_mesh) seeds=$(find "$fixtures" -name '*.bzg') ;;
    msh) seeds=$(find "$fixtures" -name '*.msh') ;;
  esac
  for f in $seeds; do cp "$f" "$corpus/" 2>/dev/null; done
  [ -d "$fixtures/fuzz/$name" ] && cp "$fixtures/fuzz/$name"/* "$corpus/" 2>/dev/null
  # Every harness reads with bzg's own code (the .msh reader no longer goes through Gmsh,
  # whose MSH2 reader leaked on malformed files): leaks are looked for everywhere.
  leaks=1
  echo "== fuzz_$name: $seconds s" >&2
  log="$dir/fuzz_$name.log"
  # -detect_leaks=0 stops libFuzzer's per-input check; LeakSanitizer's own check at exit needs
  # ASAN_OPTIONS as well.
  ASAN_OPTIONS="detect_leaks=$leaks:$ASAN_OPTIONS" \
  "$dir/bin/fuzz_$name" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=16384 -detect_leaks=$leaks \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1
  rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  echo "fuzz_$name: exit $rc, ${runs:-?} executions, log $log" >&2
  if [ "$rc" -ne 0 ]; then
    status=1
    grep -m 5 -E 'ERROR|SUMMARY|Test unit written' "$log" >&2
  fi
done
exit $status
