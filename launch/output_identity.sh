#!/usr/bin/env bash
# Proves that a refactor changed no output bit: runs every shipped scene (launch/scenes/*.toml,
# tests/scenes/*.toml found in both trees), shortened to a few coupled steps, with git revision
# REV and with the current work tree, and compares the HDF5 output with compare_outputs.py.
#   Usage: launch/output_identity.sh REV [--steps N] [--keep DIR] [--all]   (--help for more)
set -uo pipefail
PF_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PF_BUILD="${PF_BUILD:-$PF_ROOT/build}"
source "$PF_ROOT/launch/lib/deps.sh"
PY=/usr/bin/python3  # Debian's: h5py, numpy, tomllib

usage() {
  cat <<'TXT'
usage: launch/output_identity.sh REV [--steps N] [--keep DIR] [--all]
  REV          git revision to compare against (HEAD, main~3, a hash)
  --steps N    run each scene for at most N coupled steps (default 40)
  --keep DIR   keep the shortened scenes, run outputs, logs and the reference build in DIR
               (must be new or empty); reuse the build next time with PF_REF_BUILD=DIR/ref_build
  --all        also run the *_fine scenes (minutes each)
Each scene is taken from each tree's own copy, shortened (run.duration = N * dt when that is
shorter) into a temporary file, and run with that tree's launch/run.sh --no-build --threads 2.
Both runs must end with the same exit status and write bit-identical *.h5 files.
Environment:
  PF_BUILD       build of the current tree (default: its build/; brought up to date)
  PF_REF_BUILD   build of REV to use (reused if it holds one, built there otherwise);
                 default: a fresh build in a temporary folder
  PF_RUN_TIMEOUT seconds one run may take (default 900)
REV is checked out with `git worktree add --detach` under a temporary folder, removed on exit.
Exit status: 0 every compared scene identical, 1 a difference (or a scene that wrote no
output in either tree), 2 bad usage, 3 a tree failed to build.
TXT
}

rev="" steps=40 keep="" all=0
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps="${2:-}"; shift 2 || { usage >&2; exit 2; } ;;
    --keep) keep="${2:-}"; shift 2 || { usage >&2; exit 2; } ;;
    --all) all=1; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "output_identity: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) [ -z "$rev" ] || { echo "output_identity: more than one revision given" >&2; exit 2; }
       rev="$1"; shift ;;
  esac
done
[ -n "$rev" ] || { usage >&2; exit 2; }
[[ "$steps" =~ ^[1-9][0-9]*$ ]] ||
  { echo "output_identity: --steps needs a positive integer, not '$steps'" >&2; exit 2; }
commit="$(git -C "$PF_ROOT" rev-parse --verify --quiet "$rev^{commit}")" ||
  { echo "output_identity: '$rev' is not a revision of $PF_ROOT" >&2; exit 2; }
$PY -c "import h5py, numpy, tomllib" 2>/dev/null ||
  { echo "output_identity: $PY lacks h5py/numpy (apt-get install python3-h5py)" >&2; exit 2; }
if [ -n "$keep" ]; then
  [ ! -e "$keep" ] || { [ -d "$keep" ] && [ -z "$(ls -A "$keep")" ]; } ||
    { echo "output_identity: --keep $keep exists and is not an empty folder" >&2; exit 2; }
  mkdir -p "$keep" && keep="$(cd "$keep" && pwd)" || exit 2
fi
run_timeout="${PF_RUN_TIMEOUT:-900}"
ref_build="${PF_REF_BUILD:-${keep:+$keep/ref_build}}" ref_reuse=0
if [ -n "$ref_build" ]; then
  ref_build="$(realpath -m "$ref_build")" stamp="$ref_build/porefrac_rev"
  if [ -f "$stamp" ]; then
    [ "$(cat "$stamp")" = "$commit" ] || {
      echo "output_identity: $ref_build is a build of $(cat "$stamp"), not of $rev ($commit)" >&2
      exit 2; }
    ref_reuse=1
  elif [ -f "$stamp.part" ]; then
    echo "output_identity: $ref_build holds an unfinished or failed build; remove it" >&2
    exit 2
  elif [ -x "$ref_build/coupler/porefrac_coupler" ]; then
    ref_reuse=1
  elif [ -e "$ref_build" ] && [ -n "$(ls -A "$ref_build")" ]; then
    echo "output_identity: PF_REF_BUILD=$ref_build is neither empty nor a build" >&2
    exit 2
  fi
fi
PF_BUILD="$(realpath -m "$PF_BUILD")"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/pf_identity.XXXXXX")" || exit 2
data="${keep:-$tmp}"
[ -n "$ref_build" ] || ref_build="$tmp/ref_build" stamp="$tmp/ref_build/porefrac_rev"
ref="$tmp/ref"
cleanup() {
  [ -d "$ref" ] && git -C "$PF_ROOT" worktree remove --force "$ref"
  rm -rf "$tmp"
}
trap cleanup EXIT
child=""  # the run in progress: stopped (with its solvers) on Ctrl-C or TERM
trap 'echo "output_identity: interrupted" >&2; [ -z "$child" ] || { kill -TERM "$child"
  wait "$child"; }; exit 130' INT TERM

clock() { date +%s; }
t_start=$(clock)
echo "output_identity: $rev = ${commit:0:12} against the work tree $PF_ROOT"
git -C "$PF_ROOT" worktree add --detach --quiet "$ref" "$commit" ||
  { echo "output_identity: git worktree add failed" >&2; exit 3; }

# The current tree, as run.sh builds it.
t0=$(clock)
pf_ensure_deps && pf_build ||
  { echo "output_identity: the work tree does not build (PF_BUILD=$PF_BUILD)" >&2; exit 3; }
echo "  work tree built in $PF_BUILD ($(( $(clock) - t0 )) s)"

# The reference: reused where PF_REF_BUILD holds a build of this commit, built otherwise.
t0=$(clock)
if [ "$ref_reuse" -eq 1 ]; then
  note=""; [ -f "$stamp" ] || note=" (no porefrac_rev stamp: assuming it is a build of $rev)"
  echo "  reference: reusing $ref_build$note"
else
  mkdir -p "$ref_build" && log="$ref_build/build.log" && echo "$commit" >"$stamp.part"
  { cmake -S "$ref" -B "$ref_build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF &&
    cmake --build "$ref_build" -j2; } >"$log" 2>&1 ||
    { tail -30 "$log" >&2; echo "output_identity: $rev does not build (log: $log)" >&2; exit 3; }
  mv "$stamp.part" "$stamp"
  echo "  reference built in $ref_build ($(( $(clock) - t0 )) s)"
fi

# Writes a copy of scene $1 to $2 with run.duration cut to $3 steps (only when shorter), byte
# for byte otherwise; prints "steps_run/steps_full".
shorten() {
  $PY - "$@" <<'PY'
import re, sys, tomllib
src, dst, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
text = open(src, encoding="utf-8", newline="").read()
try:
    run = tomllib.loads(text)["run"]
    dt, duration = float(run["dt"]), float(run["duration"])
except (KeyError, TypeError, ValueError, tomllib.TOMLDecodeError) as e:
    sys.exit(f"{src}: cannot read run.dt and run.duration ({type(e).__name__}: {e})")
full, short = round(duration / dt), n * dt
if short < duration:
    lines, table, hits = text.splitlines(keepends=True), None, 0
    for i, line in enumerate(lines):
        header = re.match(r"\s*\[\[?\s*([^\]\s]+)\s*\]", line)
        if header:
            table = header.group(1)
        elif table == "run" and re.match(r"\s*duration\s*=", line):
            lines[i] = re.sub(r"^(\s*duration\s*=\s*)[^\s#]+", lambda m: m.group(1) + repr(short),
                              line)
            hits += 1
    text = "".join(lines)
    if hits != 1 or tomllib.loads(text)["run"]["duration"] != short:
        sys.exit(f"{src}: cannot rewrite the duration line of [run]")
open(dst, "w", encoding="utf-8", newline="").write(text)
print(f"{round(min(short, duration) / dt)}/{full}")
PY
}

scenes=$(for dir in launch/scenes tests/scenes; do
  for f in "$PF_ROOT/$dir"/*.toml "$ref/$dir"/*.toml; do
    [ -f "$f" ] && echo "$dir/$(basename "$f")"
  done
done | sort -u)

rows=() details=() failed=0 compared=0
declare -A st n  # per side (ref, new): exit status, steps run/full
row() { rows+=("$(printf '%-34s %-11s %-9s %s' "$@")"); }
t_runs=$(clock)
for rel in $scenes; do
  name="${rel%.toml}"
  if [ ! -f "$ref/$rel" ] || [ ! -f "$PF_ROOT/$rel" ]; then
    row "$name" - - "skipped (only in $([ -f "$ref/$rel" ] && echo "$rev" || echo "work tree"))"
    continue
  fi
  if [[ "$name" == *_fine ]] && [ "$all" -eq 0 ]; then
    row "$name" - - "skipped (_fine; --all runs it)"; continue
  fi
  echo "  running $name ..."
  st=() n=()
  for side in ref new; do
    tree="$ref" build="$ref_build"
    [ "$side" = new ] && tree="$PF_ROOT" build="$PF_BUILD"
    scene="$data/scenes/$side/$rel" out="$data/out/$side/$name"
    mkdir -p "$(dirname "$scene")" "$(dirname "$out")"
    n[$side]="$(shorten "$tree/$rel" "$scene" "$steps" 2>"$scene.err")" ||
      { st[$side]="scene?"; details+=("$name ($side): $(tail -1 "$scene.err")"); continue; }
    PF_BUILD="$build" timeout "$run_timeout" \
      "$tree/launch/run.sh" "$scene" --out "$out" --no-build --threads 2 >"$out.log" 2>&1 &
    child=$!
    wait "$child"
    st[$side]=$? child=""
    mkdir -p "$out"
  done
  status="${st[ref]}/${st[new]}"
  if [[ "$status" == *scene\?* ]]; then
    result="NOT RUN (scene not shortened)"
  elif [ "${st[ref]}" != "${st[new]}" ]; then
    result="DIFFERENT (exit status)"
    details+=("$name: exit status $status; logs: $data/out/{ref,new}/$name.log")
  else
    cmp_out="$($PY "$PF_ROOT/launch/compare_outputs.py" "$data/out/ref/$name" \
      "$data/out/new/$name" 2>&1)"
    case $? in
      0) last="${cmp_out##*$'\n'}"; result="identical (${last% identical})"
         compared=$((compared + 1)) ;;
      1) result="DIFFERENT"
         details+=("$name:"$'\n'"$(head -10 <<<"$cmp_out" | sed 's/^/    /')") ;;
      *) result="NO OUTPUT (neither run wrote *.h5)"
         details+=("$name: no output, exit status $status; logs: $data/out/{ref,new}/$name.log") ;;
    esac
  fi
  [[ "$result" == identical* ]] || failed=$((failed + 1))
  steps_shown="${n[new]:-?}"
  [ "${n[ref]:-?}" = "$steps_shown" ] || steps_shown="${n[ref]:-?}|$steps_shown"
  row "$name" "$steps_shown" "$status" "$result"
done

echo
printf '%-34s %-11s %-9s %s\n' scene steps "ref/new" result
printf '%s\n' "${rows[@]}"
[ ${#details[@]} -eq 0 ] || { echo; printf '%s\n' "${details[@]}"; }
echo
echo "output_identity: $compared identical, $failed not; runs $(( $(clock) - t_runs )) s," \
  "total $(( $(clock) - t_start )) s${keep:+; kept in $keep}"
[ "$failed" -eq 0 ]
