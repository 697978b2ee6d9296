#!/usr/bin/env bash
# A run whose output folder fills up (a 1.3 MB tmpfs: the first fluid snapshot fits, the
# second does not) stops with status 1 and a line naming the file and the system's reason; it
# keeps what was written whole: no .part file is left, no snapshot is renamed from a failed
# write, every HDF5 file left opens, and summary.json is whole JSON and names the cause.
# Usage: disk_full.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -uo pipefail
src="$1" out="$3"
export PF_BUILD="$2"
rm -rf "$out" && mkdir -p "$out" || exit 1
# A private mount namespace (as an unprivileged user namespace) holds the small disk.
exec unshare --user --map-root-user --mount -- bash -s "$src" "$out" <<'INNER'
src="$1" out="$2"
fail() { echo "disk_full: $*" >&2; [ -f "$out/run.log" ] && tail -5 "$out/run.log" >&2; exit 1; }
mount -t tmpfs -o size=1300k tmpfs "$out" || fail "cannot mount a tmpfs"
"$src/launch/run.sh" "$src/tests/scenes/small_sphere.toml" --out "$out/run" --no-build \
  >"$out/run.log" 2>&1
rc=$?
[ $rc -eq 1 ] || fail "exit status $rc, not 1"
grep -q "cannot write $out/run/fluid_000100.h5: No space left on device" "$out/run.log" ||
  fail "the failed write and its reason are not named"
parts=$(find "$out/run" -name '*.part')
[ -z "$parts" ] || fail "left behind: $parts"
[ -f "$out/run/fluid_000000.h5" ] || fail "the snapshot written before the disk filled is gone"
[ ! -e "$out/run/fluid_000100.h5" ] || fail "a failed snapshot was renamed into place"
/usr/bin/python3 - "$out/run" <<'PY' || fail "an output file is not whole"
import glob, json, sys
import h5py
for f in glob.glob(sys.argv[1] + "/*.h5"):
    with h5py.File(f, "r") as h:
        for name in h:
            h[name][()]
summary = json.load(open(sys.argv[1] + "/summary.json"))
assert summary["status"] == "failed", summary
assert "fluid_000100.h5: No space left on device at step 100" in summary["error"], summary
PY
echo "disk_full: stopped on the full disk with the file named; what was written is whole"
INNER
