#!/usr/bin/env bash
# The seed's parameter study (§3.2.3, figs. 14-15, App. B) in one command: generates one scene
# per run (launch/study_scenes.py), runs them with GNU parallel, analyses each run
# (launch/fracture_analysis.py) and aggregates (launch/study_report.py).   --help for usage.
set -uo pipefail
PF_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PF_BUILD="${PF_BUILD:-$PF_ROOT/build}"
default_analysis="$PF_ROOT/launch/fracture_analysis.py"
export PF_FRACTURE_ANALYSIS="${PF_FRACTURE_ANALYSIS:-$default_analysis}"
PY=/usr/bin/python3

usage() {
  cat <<'TXT'
usage: launch/study.sh [--quick] [--cores N] [--profile SSHLOGINFILE] [--out DIR]
                       [--scene SCENE] [--dry-run]
  --quick           reduced study on tests/scenes/hydrofrac_small.toml (10 short runs)
  --cores N         runs at once (per host with --profile; default: nproc); each run uses
                    one fluid thread
  --profile FILE    GNU parallel --sshloginfile: run on these hosts (":" is this machine).
                    The tree, its build and DIR must be at the same path on every host
                    (a shared filesystem)
  --out DIR         study folder (default out/study, out/study_quick with --quick)
  --scene SCENE     base scene (default launch/scenes/hydrofrac.toml, or the quick one)
  --dry-run         list the runs, run nothing, write nothing
Grid: launch/study_scenes.py. Re-running the same command resumes: finished runs (summary.json
and fracture_analysis.json in DIR/runs/NAME) are never redone, and a run stopped part-way
continues from its last checkpoint (run.checkpoint_interval of the base scene). PF_FRACTURE_ANALYSIS names
another analysis script (default launch/fracture_analysis.py).
Exit status: 0 all runs finished, 1 some run failed (listed), 2 bad arguments.
TXT
}
die2() { echo "study.sh: $*" >&2; exit 2; }

# One run (called by GNU parallel as "study.sh --job DIR NAME"): skipped when finished.
job() {
  local dir="$1" name="$2" rc=0 t0=$SECONDS
  local run="$dir/runs/$name" log="$dir/logs/$name.log"
  if [ -f "$run/summary.json" ] && [ -f "$run/fracture_analysis.json" ]; then
    [ -f "$run/study_params.json" ] || cp "$dir/scenes/$name.json" "$run/study_params.json"
    echo "$name: finished before, kept"; return 0
  fi
  mkdir -p "$dir/logs"
  # A run whose simulation ended well but whose analysis did not is only re-analysed.
  if ! grep -q '"status": *"ok"' "$run/summary.json" 2>/dev/null; then
    rm -f "$run"/study_params.json "$run"/fracture_analysis.*
    # A run stopped part-way (killed, a reboot, a full disk) continues from its checkpoint,
    # when its scene takes them; one refused (exit 2: another scene or build) starts afresh.
    local resumed=2
    : >"$log"
    if [ -f "$run/checkpoint/latest" ]; then
      "$PF_ROOT/launch/run.sh" --resume "$run" --threads 1 --no-build >>"$log" 2>&1
      resumed=$?
      [ $resumed -eq 2 ] || rc=$resumed
    fi
    # Otherwise a failed earlier try is replaced: the folder is the study's own.
    if [ $resumed -eq 2 ]; then
      "$PF_ROOT/launch/run.sh" "$dir/scenes/$name.toml" --out "$run" --threads 1 --no-build \
        --force >>"$log" 2>&1 || rc=$?
    fi
  fi
  mkdir -p "$run" && cp "$dir/scenes/$name.json" "$run/study_params.json" || rc=1
  # run.sh runs launch/fracture_analysis.py itself; another analysis script replaces its output.
  if [ $rc -eq 0 ] && { [ ! -f "$run/fracture_analysis.json" ] ||
                        [ "$PF_FRACTURE_ANALYSIS" != "$default_analysis" ]; }; then
    echo "== $PF_FRACTURE_ANALYSIS" >>"$log"
    rm -f "$run/fracture_analysis.json"
    $PY "$PF_FRACTURE_ANALYSIS" "$run" >>"$log" 2>&1 && [ -f "$run/fracture_analysis.json" ] ||
      { echo "study.sh: fracture analysis failed" >>"$log"; rc=1; }
  fi
  local done_n
  done_n=$(ls "$dir"/runs/*/fracture_analysis.json 2>/dev/null | wc -l)
  if [ $rc -eq 0 ]; then
    echo "[$done_n/$(wc -l <"$dir/plan.txt")] $name: ok, $((SECONDS - t0)) s"
  else
    echo "[$done_n/$(wc -l <"$dir/plan.txt")] $name: FAILED (status $rc; log $log)"
  fi
  return $rc
}
if [ "${1:-}" = "--job" ]; then
  [ $# -eq 3 ] || die2 "--job needs DIR NAME"
  job "$2" "$3"; exit $?
fi

quick=0 cores="" profile="" out="" scene="" dry=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; shift ;;
    --dry-run) dry=1; shift ;;
    --cores|--profile|--out|--scene)
      [ $# -ge 2 ] && [ -n "$2" ] || die2 "$1 needs a value"
      v="${1#--}"; printf -v "$v" '%s' "$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die2 "unknown argument '$1' (see --help)" ;;
  esac
done
cores="${cores:-$(nproc)}"
[[ "$cores" =~ ^[1-9][0-9]*$ ]] || die2 "--cores must be a positive integer, not '$cores'"
[ -z "$profile" ] || [ -f "$profile" ] || die2 "--profile file '$profile' not found"
if [ $quick -eq 1 ]; then
  scene="${scene:-$PF_ROOT/tests/scenes/hydrofrac_small.toml}"
  out="${out:-$PF_ROOT/out/study_quick}"
else
  scene="${scene:-$PF_ROOT/launch/scenes/hydrofrac.toml}"
  out="${out:-$PF_ROOT/out/study}"
fi
[ -f "$scene" ] || die2 "--scene file '$scene' not found"
out="$(realpath -m "$out")"  # absolute: the jobs may run elsewhere

plan_args=(--base "$scene" --out "$out")
[ $quick -eq 1 ] && plan_args+=(--quick)
if [ $dry -eq 1 ]; then
  $PY "$PF_ROOT/launch/study_scenes.py" "${plan_args[@]}" --dry-run || exit 2
  echo "study.sh: dry run, $cores runs at once; nothing run"
  exit 0
fi
mkdir -p "$out" 2>/dev/null || die2 "--out '$out' cannot be created"
[ -f "$PF_FRACTURE_ANALYSIS" ] ||
  die2 "PF_FRACTURE_ANALYSIS: analysis script '$PF_FRACTURE_ANALYSIS' not found"
$PY "$PF_ROOT/launch/study_scenes.py" "${plan_args[@]}" >"$out/plan_table.txt" || exit 2
n=$(wc -l <"$out/plan.txt")
echo "study.sh: $n runs into $out/runs, $cores at once"

# Build once here; the jobs do not build.
source "$PF_ROOT/launch/lib/deps.sh"
pf_prepare || { echo "study.sh: build failed" >&2; exit 1; }

finished() { [ -f "$out/runs/$1/summary.json" ] && [ -f "$out/runs/$1/fracture_analysis.json" ]; }
# --resume-failed skips every job the joblog records as a success; a run that is not finished
# now (its output removed since) loses that record, so it runs again.
if [ -f "$out/joblog.tsv" ]; then
  redo="" seq=0
  while read -r name; do
    seq=$((seq + 1)); finished "$name" || redo="$redo $seq"
  done <"$out/plan.txt"
  awk -F'\t' -v redo="$redo" 'BEGIN { n = split(redo, r, " "); for (i = 1; i <= n; i++) s[r[i]] }
    NR == 1 || !($1 in s) || $7 != 0' "$out/joblog.tsv" >"$out/joblog.tsv.part" &&
    mv "$out/joblog.tsv.part" "$out/joblog.tsv"
fi
par=(--will-cite --jobs "$cores" --joblog "$out/joblog.tsv" --resume-failed)
[ -t 2 ] && par+=(--bar)
[ -n "$profile" ] && par+=(--sshloginfile "$profile" --env PF_BUILD --env PF_FRACTURE_ANALYSIS)
t0=$SECONDS
parallel "${par[@]}" "$PF_ROOT/launch/study.sh" --job "$out" {} :::: "$out/plan.txt"
prc=$?  # the number of failed jobs up to 101; above, GNU parallel itself stopped (Ctrl-C: 255)
echo "study.sh: runs ended after $((SECONDS - t0)) s"
[ $prc -le 101 ] || echo "study.sh: GNU parallel stopped early (status $prc); the same" \
  "command resumes the study" >&2

failed=()
while read -r name; do finished "$name" || failed+=("$name"); done <"$out/plan.txt"
$PY "$PF_ROOT/launch/study_report.py" "$out" || echo "study.sh: study_report.py failed" >&2
if [ ${#failed[@]} -gt 0 ]; then
  echo "study.sh: ${#failed[@]} of $n runs failed or did not run: ${failed[*]}" \
    "(logs in $out/logs)" >&2
  exit 1
fi
echo "study.sh: all $n runs finished; report in $out/study.csv, study.json, plots/"
