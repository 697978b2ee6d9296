#!/usr/bin/env bash
# End-to-end fuzz: runs SCENE twice through launch/run.sh on one private bus, first clean, then
# while pf_hostile_publisher floods every channel with malformed datagrams that carry the run's
# fingerprints and run id, and requires the same exit status, bit-identical *.h5 output and the
# same final checksums, with every process of the second run counting malformed messages.
#   usage: tests/unit/hostile_run.sh ROOT BUILD HOSTILE_EXE SCENE OUT_DIR
# The runs share a network namespace with the publisher: this script enters a new one (user and
# network, with the loopback multicast route run.sh would set up) and passes run.sh the bus URL,
# so run.sh stays in it instead of making its own.
set -uo pipefail
[ $# -eq 5 ] || { echo "usage: $0 ROOT BUILD HOSTILE_EXE SCENE OUT_DIR" >&2; exit 2; }
root="$1" build="$2" hostile="$3" scene="$4" out="$5"
if [ -z "${PF_HOSTILE_NETNS:-}" ]; then
  PF_HOSTILE_NETNS=1 exec unshare --user --net --map-root-user -- "$0" "$@"
fi
ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo ||
  { echo "hostile_run: cannot set up the loopback multicast route" >&2; exit 1; }
url="udpm://239.255.76.67:7667?ttl=0"
rm -rf "$out" && mkdir -p "$out" || exit 1

run() {  # name
  PF_BUILD="$build" "$root/launch/run.sh" "$scene" --out "$out/$1" --no-build --lcm-url "$url" \
    >"$out/$1.log" 2>&1
}
t0=$(date +%s.%N)
run clean
clean_rc=$?
t1=$(date +%s.%N)
"$hostile" --url "$url" --seconds 120 --pause-us 100 2>"$out/hostile.log" &
hostile_pid=$!
run fuzzed
fuzzed_rc=$?
t2=$(date +%s.%N)
kill -TERM "$hostile_pid" 2>/dev/null
wait "$hostile_pid"
hostile_rc=$?
cat "$out/hostile.log"
awk -v a="$t0" -v b="$t1" -v c="$t2" \
  'BEGIN { printf "hostile_run: clean run %.1f s, fuzzed run %.1f s\n", b - a, c - b }'

fail=0
[ "$clean_rc" -eq 0 ] || { echo "hostile_run: the clean run failed ($clean_rc)" >&2; tail -5 "$out/clean.log" >&2; fail=1; }
[ "$fuzzed_rc" -eq "$clean_rc" ] ||
  { echo "hostile_run: the fuzzed run ended with $fuzzed_rc, the clean one with $clean_rc" >&2
    tail -5 "$out/fuzzed.log" >&2; fail=1; }
[ "$hostile_rc" -eq 0 ] || { echo "hostile_run: the hostile publisher sent nothing" >&2; fail=1; }
n=0
for f in "$out/clean"/*.h5; do
  [ -f "$f" ] || continue
  n=$((n + 1))
  cmp -s "$f" "$out/fuzzed/$(basename "$f")" ||
    { echo "hostile_run: $(basename "$f") differs" >&2; fail=1; }
done
[ "$n" -gt 0 ] || { echo "hostile_run: the clean run wrote no *.h5 file" >&2; fail=1; }
checksums() { grep -o '"final_checksum": -\?[0-9]*' "$1/summary.json"; }
[ "$(checksums "$out/clean")" = "$(checksums "$out/fuzzed")" ] ||
  { echo "hostile_run: final checksums differ" >&2; fail=1; }
counted="$(grep -o '"malformed": [1-9][0-9]*' "$out/fuzzed/summary.json" | wc -l)"
processes="$(grep -c '"malformed"' "$out/fuzzed/summary.json")"
echo "hostile_run: $n *.h5 files compared; malformed counts: $(grep -o '"malformed": [0-9]*' \
  "$out/fuzzed/summary.json" | tr '\n' ' ')"
[ "$counted" -eq "$processes" ] && [ "$processes" -ge 2 ] ||
  { echo "hostile_run: not every process counted malformed messages" >&2; fail=1; }
[ $fail -eq 0 ] && echo "hostile_run: identical output under hostile traffic"
exit $fail
