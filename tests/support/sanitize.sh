#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# sanitize.sh BZG RANDOM_INPUTS FIXTURES COUNT JOBS: `bzg info` and `bzg validate` on every
# fixture (malformed and invalid ones included) and on COUNT random inputs from the
# generators, with BZG built with AddressSanitizer and UBSan (./run sanitize). Passes iff
# every run exits 0, 1, 2 or 3 (the documented codes) and no sanitizer reports anything.
# The sanitizers exit 86 (ASan, LeakSanitizer) and 87 (UBSan), so their exits cannot pass for
# "a check failed" (1). Random inputs are small and run at --max-depth 1 (the same code
# paths, quickly); fixtures at the default 6 (for the teapot shallower is slower: more pairs
# stay unresolved and their witness searches cost more, over 14 minutes at depth 3). The
# teapots go first, so that the rest runs beside them.
set -u
bzg=$1
random_inputs=$2
fixtures=$3
count=$4
jobs=$5
export ASAN_OPTIONS="exitcode=86:detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:exitcode=87:print_stacktrace=1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/random" "$work/logs"
"$random_inputs" "$work/random" "$count" 13 || { echo "sanitize: cannot write random inputs" >&2; exit 1; }

# check.sh BZG LOGS FILE DEPTH: both commands on one file; one FAIL line per problem.
cat >"$work/check.sh" <<'CHECK'
#!/bin/sh
bzg=$1; logs=$2; file=$3; depth=$4
name=$(echo "$file" | tr '/' '_')
for cmd in info validate; do
  if [ "$cmd" = validate ]; then set -- validate --quiet --threads 1 --max-depth "$depth" "$file"
  else set -- info "$file"; fi
  "$bzg" "$@" >/dev/null 2>"$logs/$name.$cmd.err"
  rc=$?
  case $rc in 0|1|2|3) ;; *) echo "FAIL: exit $rc: bzg $*"; continue ;; esac
  if grep -q -e "Sanitizer" -e "runtime error" "$logs/$name.$cmd.err"; then
    echo "FAIL: sanitizer report: bzg $*"; cat "$logs/$name.$cmd.err"
  fi
done
CHECK

{
  for f in "$fixtures"/*.bpt; do echo "$f 6"; done
  for f in "$fixtures"/*.bv "$fixtures"/invalid/* "$fixtures"/malformed/*; do echo "$f 6"; done
  for f in "$work"/random/*.bv; do echo "$f 1"; done
} >"$work/list"
total=$(wc -l <"$work/list")
echo "sanitize: bzg info and bzg validate on $total inputs ($count random), $jobs at a time" >&2
xargs -P "$jobs" -L 1 sh "$work/check.sh" "$bzg" "$work/logs" <"$work/list" >"$work/failures" 2>&1
if [ -s "$work/failures" ]; then
  cat "$work/failures"
  echo "sanitize: $(grep -c '^FAIL' "$work/failures") failures" >&2
  exit 1
fi
echo "sanitize: clean: $total inputs, bzg info and bzg validate each" >&2
