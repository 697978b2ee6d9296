#!/usr/bin/env bash
# A rerun into an earlier run's folder is refused without --force (exit 2, nothing touched);
# with --force it removes what a run writes (a stale snapshot, a stale plot) and nothing else
# (a user's notes, a user's copy of a result, a user's plot).
# Usage: rerun_keeps_user_files.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -uo pipefail
src="$1" out="$3"
export PF_BUILD="$2"
fail() { echo "rerun_keeps_user_files: $*" >&2; exit 1; }
run() { "$src/launch/run.sh" "$src/tests/scenes/small_sphere.toml" --out "$out" --no-build "$@" \
  >"$out.log" 2>&1 || fail "run failed (logs in $out, $out.log)"; }
rm -rf "$out" && mkdir -p "$(dirname "$out")"
run
[ -f "$out/summary.json" ] || fail "no summary.json after the first run"
echo mine >"$out/notes.txt"
cp "$out/particles.h5" "$out/my_copy.h5"
cp "$out/particles.h5" "$out/fluid_999999.h5"  # as if an earlier, longer run had written it
mkdir -p "$out/plots" && echo mine >"$out/plots/mine.png" && echo old >"$out/plots/fracture_9.png"
before="$(cd "$out" && find . -type f -exec md5sum {} + | sort)"
"$src/launch/run.sh" "$src/tests/scenes/small_sphere.toml" --out "$out" --no-build >"$out.log" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "a rerun without --force exited $rc, not 2"
grep -q "error: --out $out is not empty; add --force" "$out.log" || fail "no message naming --force"
[ "$(cd "$out" && find . -type f -exec md5sum {} + | sort)" = "$before" ] ||
  fail "a refused rerun changed the folder"
run --force
for f in notes.txt my_copy.h5 plots/mine.png; do [ -f "$out/$f" ] || fail "$f was deleted"; done
for f in fluid_999999.h5 plots/fracture_9.png; do [ ! -e "$out/$f" ] || fail "stale $f kept"; done
[ -f "$out/summary.json" ] || fail "no summary.json after the rerun"
echo "rerun_keeps_user_files: user files kept, stale outputs removed"
