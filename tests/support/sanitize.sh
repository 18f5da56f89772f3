#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# sanitize.sh BZG RANDOM_INPUTS FIXTURES COUNT JOBS [CERTIFY]: `bzg info` and `bzg validate` on
# every fixture (malformed and invalid ones included) and on COUNT random inputs from the
# generators; `bzg mesh --threads 2` (the layer loop, Algorithm 5 on worker threads, the
# certifier as a library) on every small valid fixture; and CERTIFY (bzg-certify) on the mesh
# fixtures — all built with AddressSanitizer and UBSan (./run sanitize). Passes iff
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
certify=${6:-}
export ASAN_OPTIONS="exitcode=86:detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:exitcode=87:print_stacktrace=1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/random" "$work/logs"
"$random_inputs" "$work/random" "$count" 13 || { echo "sanitize: cannot write random inputs" >&2; exit 1; }

# check.sh BZG LOGS FILE DEPTH: both commands on one file; one FAIL line per problem.
cat >"$work/check.sh" <<'CHECK'
#!/bin/sh
bzg=$1; certify=$2; logs=$3; file=$4; depth=$5; cmds=$6
name=$(echo "$file" | tr '/' '_')
for cmd in $(echo "$cmds" | tr ',' ' '); do
  case $cmd in
    validate) set -- "$bzg" validate --quiet --threads 1 --max-depth "$depth" "$file" ;;
    info) set -- "$bzg" info "$file" ;;
    mesh) set -- "$bzg" mesh --quiet --threads 2 "$file" -o "$logs/$name.out" ;;
    certify) set -- "$certify" "$file" ;;
  esac
  "$@" >/dev/null 2>"$logs/$name.$cmd.err"
  rc=$?
  case $rc in 0|1|2|3) ;; *) echo "FAIL: exit $rc: $*"; continue ;; esac
  if grep -q -e "Sanitizer" -e "runtime error" "$logs/$name.$cmd.err"; then
    echo "FAIL: sanitizer report: $*"; cat "$logs/$name.$cmd.err"
  fi
done
CHECK

# The teapot body is left out of `bzg mesh` (about 7 CPU minutes unsanitized); the small
# fixtures reach the same code. Meshes need both threads, so they run beside nothing else.
{
  for f in "$fixtures"/*.bpt; do echo "$f 6 info,validate"; done
  for f in "$fixtures"/*.bv "$fixtures"/invalid/* "$fixtures"/malformed/*; do
    echo "$f 6 info,validate"
  done
  for f in "$work"/random/*.bv; do echo "$f 1 info,validate"; done
  if [ -n "$certify" ]; then
    for f in "$fixtures"/meshes/*.* "$fixtures"/meshes/malformed/*; do echo "$f 0 certify"; done
  fi
} >"$work/list"
for f in "$fixtures"/*.bv; do echo "$f 0 mesh"; done >"$work/list_mesh"
total=$(wc -l <"$work/list")
meshes=$(wc -l <"$work/list_mesh")
echo "sanitize: bzg info and validate (and bzg-certify) on $total inputs ($count random), $jobs at a time; then bzg mesh on $meshes fixtures" >&2
{
  xargs -P "$jobs" -L 1 sh "$work/check.sh" "$bzg" "$certify" "$work/logs" <"$work/list"
  xargs -P 1 -L 1 sh "$work/check.sh" "$bzg" "$certify" "$work/logs" <"$work/list_mesh"
} >"$work/failures" 2>&1
if [ -s "$work/failures" ]; then
  cat "$work/failures"
  echo "sanitize: $(grep -c '^FAIL' "$work/failures") failures" >&2
  exit 1
fi
echo "sanitize: clean: $total inputs (bzg info and validate, or bzg-certify) and $meshes meshed" >&2
