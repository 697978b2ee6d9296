#!/usr/bin/env bash
# Checkpoint and resume: the reduced hydrofracturing scene (fluid, bonded prisms, flow channels,
# probes, bond failures) with a checkpoint every 100 steps is killed (SIGKILL of run.sh and
# every process) after the checkpoint of step 200, then resumed with `run.sh --resume`; every
# output file (HDF5 and XDMF) must be byte-identical to an uninterrupted run of the scene
# without checkpoints. Before that, checkpoints of another scene or another build are refused
# (exit 2, the reason named; the scene is changed while the run goes on) and the killed run's
# folder is left as it was.
# Usage: resume.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -uo pipefail
src="$1" out="$3"
export PF_BUILD="$2"
fail() { echo "resume: $*" >&2; exit 1; }
rm -rf "$out" && mkdir -p "$out" || exit 1
scene="$src/tests/scenes/hydrofrac_small.toml"
sed 's/^\[run\]$/[run]\ncheckpoint_interval = 5.32e-4   # every 100 steps/' "$scene" >"$out/cut.toml"
grep -q '^checkpoint_interval' "$out/cut.toml" || fail "cannot make the scene with checkpoints"

"$src/launch/run.sh" "$scene" --out "$out/whole" --no-build >"$out/whole.log" 2>&1 ||
  fail "the uninterrupted run failed (see $out/whole.log)"

cp "$out/cut.toml" "$out/cut.toml.orig"
setsid "$src/launch/run.sh" "$out/cut.toml" --out "$out/cut" --no-build >"$out/cut.log" 2>&1 &
pid=$!
# The scene file is edited while the run goes on: its checkpoints still name the scene it read.
for _ in $(seq 600); do
  grep -q "checkpoint of step 100" "$out/cut/coupler.log" 2>/dev/null && break
  sleep 0.05
done
echo "# changed while the run went on" >>"$out/cut.toml"
for _ in $(seq 600); do
  grep -q "checkpoint of step 200" "$out/cut/coupler.log" 2>/dev/null && break
  sleep 0.05
done
grep -q "checkpoint of step 200" "$out/cut/coupler.log" || fail "no checkpoint of step 200"
sleep 0.2
kill -KILL -- "-$pid"
wait "$pid" 2>/dev/null
for _ in $(seq 50); do pgrep -f "$out/cut.toml" >/dev/null || break; sleep 0.1; done
pgrep -f "$out/cut.toml" >/dev/null && fail "processes of the killed run are still alive"
[ -f "$out/cut/summary.json" ] && fail "the killed run left a summary"
grep -qx "step 200" "$out/cut/checkpoint/latest" || fail "latest does not name step 200"

snapshot() { (cd "$out/cut" && find . -type f -exec md5sum {} + | sort); }
before=$(snapshot)
refused() {  # expected-message what-was-changed
  "$src/launch/run.sh" --resume "$out/cut" --no-build >"$out/refused.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || fail "$2: exit status $rc, not 2"
  grep -q "$1" "$out/refused.log" || fail "$2: the reason is not named: $(cat "$out/refused.log")"
  [ "$(snapshot)" = "$before" ] || fail "$2: the refused resume changed the run's folder"
}
refused "was written for another scene" "a changed scene"
cp "$out/cut.toml.orig" "$out/cut.toml"
state="$out/cut/checkpoint/step_200/fluid.state"
cp "$state" "$out/fluid.state.orig"
# The header: magic (8 bytes), role ("fluid": length 8 + 5), step (8), then the build hash.
printf '\x5a' | dd of="$state" bs=1 seek=29 conv=notrunc status=none
before=$(snapshot)
refused "was written by another build of the fluid solver" "another build"
cp "$out/fluid.state.orig" "$state"
"$src/launch/run.sh" --resume "$out/nowhere" --no-build >"$out/refused.log" 2>&1
[ $? -eq 2 ] && grep -q "no checkpoint there" "$out/refused.log" || fail "a folder without a checkpoint"

"$src/launch/run.sh" --resume "$out/cut" --no-build >"$out/resume.log" 2>&1 ||
  fail "the resumed run failed (see $out/resume.log)"
grep -q "resuming at step 200" "$out/cut/coupler.log" || fail "the run did not resume at step 200"
[ ! -e "$out/cut/checkpoint" ] || fail "the finished run kept its checkpoint"
n=0
for f in "$out"/whole/*.h5 "$out"/whole/*.xdmf; do
  cmp -s "$f" "$out/cut/$(basename "$f")" || fail "$(basename "$f") differs from the uninterrupted run"
  n=$((n + 1))
done
[ "$(ls "$out"/cut/*.h5 "$out"/cut/*.xdmf | wc -l)" -eq $n ] || fail "the resumed run has other files"
failures=$(grep -o '"bond_failures": [0-9]*' "$out/cut/summary.json")
echo "resume: killed after the checkpoint of step 200, resumed: $n output files byte-identical" \
  "to the uninterrupted run ($failures); another scene, another build refused"
