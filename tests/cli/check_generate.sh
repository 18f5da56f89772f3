#!/bin/sh
# SPDX-License-Identifier: AGPL-3.0-or-later
# check_generate.sh BZG WORKDIR SEED KIND [NAME] --count K: runs `bzg generate` twice with
# the seed SEED and checks that the two directories are byte-identical, that a third run with
# another seed differs, that manifest.json lists every file with its intended verdict, and that
# `bzg validate` on each file agrees with the manifest: exit 0 for "valid", exit 1 and a
# problem of the stated check for "invalid", exit 2 and the stated message for "unreadable".
set -u
bzg=$1
work=$2
seed=$3
shift 3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
"$bzg" generate "$@" --seed "$seed" -o "$work/one" --quiet >/dev/null || fail "generate exit $?"
"$bzg" generate "$@" --seed "$seed" -o "$work/two" --quiet --threads 1 >/dev/null || fail "second generate"
diff -r "$work/one" "$work/two" >/dev/null || fail "the same seed gave different files"
"$bzg" generate "$@" --seed 987654321 -o "$work/other" --quiet >/dev/null || fail "other seed"
# A model's instance 0 is the model as modelled, the same for every seed.
skip=
[ "$1" = model ] && skip="-x *_0000.bv"
if [ "$(ls "$work/one" | wc -l)" -gt 2 ] || [ -z "$skip" ]; then
  if diff -r -x manifest.json $skip "$work/one" "$work/other" >/dev/null; then
    fail "another seed gave the same files"
  fi
fi
manifest="$work/one/manifest.json"
files=$(grep -c '"file":' "$manifest")
bv=$(ls "$work/one"/*.bv | wc -l)
[ "$files" -eq "$bv" ] || fail "manifest lists $files files, directory has $bv"
# One "file" line, then intended, reason, validator: check each file against bzg validate.
grep -E '"(file|intended|reason|expected_message)":' "$manifest" | sed 's/^ *"\([a-z_]*\)": "\(.*\)",*$/\1=\2/' |
while IFS= read -r line; do
  case "$line" in
    file=*) file=${line#file=} ;;
    intended=*) intended=${line#intended=} ;;
    reason=*)
      reason=${line#reason=}
      [ "$intended" = unreadable ] && continue
      out=$("$bzg" validate --quiet "$work/one/$file" 2>&1)
      rc=$?
      case "$intended" in
        valid) [ "$rc" -eq 0 ] || fail "$file: intended valid, bzg validate exit $rc: $out" ;;
        invalid)
          [ "$rc" -eq 1 ] || fail "$file: intended invalid, exit $rc"
          check=${reason##*expect }
          echo "$out" | grep -q ": $check (invalid)" || fail "$file: no '$check (invalid)' problem in: $out"
          ;;
      esac
      ;;
    expected_message=*)
      expected=${line#expected_message=}
      out=$("$bzg" validate --quiet "$work/one/$file" 2>&1)
      rc=$?
      [ "$rc" -eq 2 ] || fail "$file: intended unreadable, exit $rc"
      echo "$out" | grep -qF -- "$expected" || fail "$file: '$out' lacks '$expected'"
      ;;
  esac
done || exit 1
echo "ok: $* --seed $seed: $files files, byte-identical for one seed, each as the manifest says"
