#!/usr/bin/env bash
# The quick parameter study end to end: 10 reduced runs through GNU parallel, the report and
# its figures; then the same command again resumes: every run is kept, nothing is redone and
# the table is unchanged.   Usage: study_quick.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -uo pipefail
src="$1" out="$3"
export PF_BUILD="$2"
fail() { echo "study_quick: $*" >&2; exit 1; }
rm -rf "$out" && mkdir -p "$(dirname "$out")"
"$src/launch/study.sh" --quick --cores 2 --out "$out" >"$out.log" 2>&1 ||
  { tail -20 "$out.log"; fail "the quick study failed"; }
rows=$(tail -n +2 "$out/study.csv" | grep -c ',ok,')
[ "$rows" -eq 10 ] || fail "study.csv has $rows finished runs, not 10"
for p in fig14_qm_vs_pressure fig15_shear_fraction_vs_pressure appendix_b; do
  [ -s "$out/plots/$p.png" ] || fail "plots/$p.png missing"
done
grep -q '"pressure_pa"' "$out/study.json" || fail "study.json lacks the runs"
cp "$out/study.csv" "$out.first.csv"
"$src/launch/study.sh" --quick --cores 2 --out "$out" >"$out.resume.log" 2>&1 ||
  fail "the resumed study failed"
kept=$(grep -c "finished before, kept" "$out.resume.log")
ran=$(grep -c ": ok, " "$out.resume.log")
# GNU parallel's joblog skips the finished jobs before they start; any job it does start must
# find its run finished and keep it.
[ "$ran" -eq 0 ] || fail "the resumed study redid $ran runs"
cmp -s "$out/study.csv" "$out.first.csv" || fail "study.csv changed on resume"
echo "study_quick: 10 runs, report and figures; resume kept them all ($kept re-checked)"
