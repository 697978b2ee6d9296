#!/usr/bin/env bash
# Runs a porefrac scene: builds if needed, validates the scene, starts only the processes it
# needs (each with its log in DIR) inside a private network namespace, and stops them all if
# one fails.   Usage: launch/run.sh [SCENE.toml] [--out DIR] [options]   (--help for the list)
set -uo pipefail
PF_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PF_BUILD="${PF_BUILD:-$PF_ROOT/build}"
source "$PF_ROOT/launch/lib/deps.sh"

usage() {
  cat <<'TXT'
usage: launch/run.sh [SCENE.toml] [--out DIR] [options]
  SCENE.toml            scene to run (default: launch/scenes/settling_sphere.toml)
  --out DIR             output folder (default: out/<scene name>); must be new or empty, unless
                        --force is given (the default folder's previous run is replaced)
  --force               replace the previous run in DIR: only the files a run writes are
                        removed; files of your own stay
  --resume DIR          continue the run in DIR from its last checkpoint (run.checkpoint_interval);
                        the scene is the one that run used, the output is as if never stopped
  --fault-drop P        every process discards fraction P of the messages it receives
  --threads N           threads of each solver (default 2)
  --stall-timeout S     seconds a solver may take for one step before it counts as hung
                        (default: the scene's run.stall_timeout, no limit; heartbeats find
                        stopped processes within run.heartbeat_timeout)
  --lcm-url URL         use this LCM URL and the host network (runs across machines)
  --solid EXE           solid solver executable (default: the scene's run.solid_solver,
                        porefrac_dem; porefrac_prescribed moves particles on a set path)
  --fluid EXE           fluid solver executable (default: the scene's run.fluid_solver,
                        porefrac_lbm; porefrac_stokes is analytic Stokes drag)
  --record              record every message of the run in DIR/messages.lcmlog (lcm-logger),
                        for launch/replay.sh
  --no-build            do not (re)build
Exit status: 0 success, 2 bad input (nothing written), 1 runtime failure.
TXT
}

scene="" out="" drop=0 threads=2 stall="" url="" build=1 record=0 force=0 resume=""
solid_exe="" fluid_exe=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="${2:?--out needs a value}"; shift 2 ;;
    --fault-drop) drop="${2:?--fault-drop needs a value}"; shift 2 ;;
    --threads) threads="${2:?--threads needs a value}"; shift 2 ;;
    --stall-timeout) stall="${2:?--stall-timeout needs a value}"; shift 2 ;;
    --lcm-url) url="${2:?--lcm-url needs a value}"; shift 2 ;;
    --solid) solid_exe="${2:?--solid needs a value}"; shift 2 ;;
    --fluid) fluid_exe="${2:?--fluid needs a value}"; shift 2 ;;
    --no-build) build=0; shift ;;
    --record) record=1; shift ;;
    --force) force=1; shift ;;
    --resume) resume="${2:?--resume needs a value}"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "run.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) [ -z "$scene" ] || { echo "run.sh: more than one scene given" >&2; exit 2; }
       scene="$1"; shift ;;
  esac
done
checkpoint=""
if [ -n "$resume" ]; then
  # The checkpoint named by DIR/checkpoint/latest: its step and the scene of the run.
  latest="$resume/checkpoint/latest"
  [ -f "$latest" ] || { echo "error: --resume $resume: no checkpoint there ($latest not found)" >&2; exit 2; }
  step=$(sed -n 's/^step \([0-9][0-9]*\)$/\1/p' "$latest")
  saved_scene=$(sed -n 's/^scene //p' "$latest")
  [ -n "$step" ] && [ -n "$saved_scene" ] ||
    { echo "error: --resume $resume: $latest is damaged" >&2; exit 2; }
  checkpoint="$(cd "$resume" && pwd)/checkpoint/step_$step"
  [ -d "$checkpoint" ] || { echo "error: --resume $resume: $checkpoint not found" >&2; exit 2; }
  [ -z "$out" ] || [ "$(cd "$out" 2>/dev/null && pwd)" = "$(cd "$resume" && pwd)" ] ||
    { echo "error: --resume continues in its own folder; --out must be left out" >&2; exit 2; }
  out="$resume" scene="${scene:-$saved_scene}"
  [ "$record" -eq 0 ] ||
    { echo "error: --record cannot continue the recording of a resumed run; leave it out" >&2; exit 2; }
fi
scene="${scene:-$PF_ROOT/launch/scenes/settling_sphere.toml}"
[ -f "$scene" ] || { echo "error: scene file '$scene' not found" >&2; exit 2; }
scene="$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")"
given_out="$out"
out="${out:-$PF_ROOT/out/$(basename "$scene" .toml)}"

# Nothing in an existing folder is mixed with, overwritten or removed without --force.
[ ! -e "$out" ] || [ -d "$out" ] || { echo "error: --out $out is not a folder" >&2; exit 2; }
if [ -z "${PF_INSIDE_NETNS:-}" ] && [ -z "$resume" ] && [ -d "$out" ] && [ -n "$(ls -A "$out")" ] &&
  [ $force -eq 0 ]; then
  if [ -z "$given_out" ] && { [ -f "$out/summary.json" ] || [ -f "$out/coupler.log" ]; }; then
    echo "run.sh: replacing the previous run in $out (files of your own there stay)" >&2
    force=1
  else
    echo "error: --out $out is not empty; add --force to replace what a run wrote there" \
      "(files of your own stay), or choose another folder" >&2
    exit 2
  fi
fi

if [ -z "${PF_INSIDE_NETNS:-}" ]; then
  pf_ensure_deps || exit 1
  if [ "$build" -eq 1 ]; then pf_build || exit 1; fi
fi
coupler_exe="$PF_BUILD/coupler/porefrac_coupler"
# A solver is named by the scene (run.solid_solver, run.fluid_solver) or by --solid/--fluid:
# a path, a program built here, or a program on PATH.
resolve() {
  local name="$1" dir
  case "$name" in */*) echo "$name"; return ;; esac
  for dir in dem_solver lbm_solver; do
    [ -x "$PF_BUILD/$dir/$name" ] && { echo "$PF_BUILD/$dir/$name"; return; }
  done
  command -v "$name" || { echo "error: solver executable '$name' not found" >&2; return 1; }
}

export OMP_WAIT_POLICY=PASSIVE  # idle OpenMP threads sleep: three processes share two cores
common=(--scene "$scene")
[ -n "$stall" ] && common+=(--stall-timeout "$stall")
# Validate before anything is written: each process checks the scene it will read, and the
# options it will be given.
checked=(--threads "$threads" --fault-drop "$drop")
[ -n "$checkpoint" ] && checked+=(--resume "$checkpoint")
needs="$("$coupler_exe" "${common[@]}" "${checked[@]}" --check)" || exit 2
roles=""
while read -r role exe; do
  roles="$roles $role"
  exe_var="${role}_exe"
  [ -n "${!exe_var}" ] || printf -v "$exe_var" '%s' "$exe"
  path="$(resolve "${!exe_var}")" || exit 2
  printf -v "$exe_var" '%s' "$path"
done <<<"$needs"
for role in $roles; do
  exe_var="${role}_exe"
  "${!exe_var}" "${common[@]}" "${checked[@]}" --check || exit 2
done

# Re-enter in a private network namespace so concurrent runs never hear each other.
if [ -z "$url" ] && [ -z "${PF_INSIDE_NETNS:-}" ]; then
  PF_INSIDE_NETNS=1 exec unshare --user --net --map-root-user -- "$0" "$scene" --out "$out" \
    --fault-drop "$drop" --threads "$threads" ${stall:+--stall-timeout "$stall"} \
    ${solid_exe:+--solid "$solid_exe"} ${fluid_exe:+--fluid "$fluid_exe"} --no-build \
    $([ "$record" -eq 1 ] && echo --record) $([ "$force" -eq 1 ] && echo --force) \
    ${resume:+--resume "$resume"}
fi
if [ -n "${PF_INSIDE_NETNS:-}" ]; then
  ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo ||
    { echo "error: cannot set up the loopback multicast route in the private namespace" >&2; exit 1; }
fi

if [ -n "$resume" ]; then
  rm -f "$out"/summary.json "$out"/*.pid "$out"/*.part
elif [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
  # --force (checked above): only what a run writes goes; files a user put there stay.
  rm -f "$out"/fluid_[0-9]*.h5 "$out"/{particles,probes,failures,sample}.h5 \
    "$out"/{fluid,particles}.xdmf "$out"/{coupler,solid,fluid,plot,logger}.log "$out"/*.pid \
    "$out"/*.part "$out"/summary.json "$out"/particles.png "$out"/messages.lcmlog \
    "$out"/fracture.json "$out"/fracture_analysis.{json,csv}
  rm -rf "$out"/checkpoint
  rm -f "$out"/plots/{probe_pressure,failures_vs_time,thresholds,fracture_tree}.png \
    "$out"/plots/fracture_[0-9]*.png
  rmdir "$out/plots" 2>/dev/null
fi
mkdir -p "$out" || exit 1

run_id=$(( $(od -An -N6 -tu8 /dev/urandom | tr -d ' ') + 1 ))
common+=(--out "$out" --run-id "$run_id" --fault-drop "$drop")
[ -n "$checkpoint" ] && common+=(--resume "$checkpoint")
[ -n "$url" ] && common+=(--lcm-url "$url")

declare -A pids
start() {  # role exe [args]
  local role="$1" exe="$2"; shift 2
  if [ -n "$checkpoint" ]; then  # a resumed run adds to the logs of the run it continues
    echo "run.sh: resuming from $checkpoint" >>"$out/$role.log"
    "$exe" "${common[@]}" "$@" >>"$out/$role.log" 2>&1 &
  else
    "$exe" "${common[@]}" "$@" >"$out/$role.log" 2>&1 &
  fi
  pids[$role]=$!
  echo "${pids[$role]}" >"$out/$role.pid"
}
stop_all() {
  local p
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  sleep 0.2
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  if [ -n "${logger_pid:-}" ]; then
    kill -TERM "$logger_pid" 2>/dev/null
    wait "$logger_pid" 2>/dev/null
    logger_pid=""
  fi
}
trap 'echo "run.sh: interrupted, stopping all processes" >&2; stop_all; exit 130' INT TERM

# A failed summary.json, when the coupler could not write one (it was killed or stopped).
write_failed_summary() {  # why steps_completed
  [ -s "$out/summary.json" ] && return
  local file=${scene//\\/\\\\} why=${1//\\/\\\\}
  file=${file//\"/\\\"}
  why=${why//\"/\\\"}
  { printf '{\n  "status": "failed",\n  "error": "%s",\n  "scene": "%s",\n  "steps_completed": %s\n}\n' \
    "$why" "$file" "$2" >"$out/summary.json.part" &&
    mv "$out/summary.json.part" "$out/summary.json"; } 2>/dev/null || rm -f "$out/summary.json.part"
}
last_reported_step() {
  grep -o '^step [0-9]*' "$out/coupler.log" 2>/dev/null | tail -1 | cut -d' ' -f2
}
# A log from this run's start: after the last resume, the lines that resumed run wrote.
this_run() {
  for f in "$@"; do
    [ -f "$f" ] && awk '/^run.sh: resuming from /{n = 0; next} {line[n++] = $0}
      END {for (i = 0; i < n; i++) print line[i]}' "$f"
  done
}

# The coupler was killed (exit status 128 + signal): it could not name itself or write its
# summary, so this does, with the last step its log reported.
coupler_died() {
  local sig=$(($1 - 128)) name last
  name=$(kill -l "$sig" 2>/dev/null || echo "$sig")
  last=$(last_reported_step)
  local why="coupler process died (signal $name); last step reported: ${last:-none}"
  echo "run.sh: $why (log: $out/coupler.log)" >&2
  write_failed_summary "$why" "${last:-0}"
}

if [ "$record" -eq 1 ]; then
  # Dies with run.sh, even when run.sh is killed outright.
  setpriv --pdeathsig TERM lcm-logger -f ${url:+-l "$url"} "$out/messages.lcmlog" \
    >"$out/logger.log" 2>&1 &
  logger_pid=$!
  # Subscribed before the first message: a recording without the solid's SHAPES cannot be
  # replayed. The logger's receive socket (the LCM port) is bound when it subscribes; on a
  # loaded machine that took longer than a fixed wait.
  port=7667
  [ -n "$url" ] && port="$(echo "$url" | sed -n 's/^[a-z]*:\/\/[^:]*:\([0-9][0-9]*\).*/\1/p')"
  for _ in $(seq 200); do
    ss -uanp 2>/dev/null | grep -qE ":${port:-7667}[[:space:]].*pid=${logger_pid}," && break
    kill -0 "$logger_pid" 2>/dev/null ||
      { echo "error: lcm-logger stopped (log: $out/logger.log)" >&2; exit 1; }
    sleep 0.05
  done
  sleep 0.1
fi
for role in $roles; do
  case "$role" in
    solid) start solid "$solid_exe" --threads "$threads" ;;
    fluid) start fluid "$fluid_exe" --threads "$threads" ;;
  esac
done
log_from=1  # a resumed run shows only its own part of coupler.log
[ -n "$checkpoint" ] && log_from=$(($(stat -c %s "$out/coupler.log" 2>/dev/null || echo 0) + 1))
start coupler "$coupler_exe"
tail -c +"$log_from" -f "$out/coupler.log" --pid "${pids[coupler]}" 2>/dev/null &
tail_pid=$!

status=0
while true; do
  wait -n -p done_pid "${pids[@]}"
  rc=$?
  [ -z "${done_pid:-}" ] && break
  for role in "${!pids[@]}"; do [ "${pids[$role]}" = "$done_pid" ] && break; done
  unset "pids[$role]"
  if [ "$role" = coupler ]; then
    status=$rc
    if [ $rc -gt 128 ]; then
      coupler_died "$rc"
      status=1
    fi
    [ $rc -eq 0 ] || break
  elif [ $rc -ne 0 ]; then
    echo "run.sh: $role process exited with status $rc (log: $out/$role.log)" >&2
    status=1
    # Give the coupler a moment to report which step was the last one completed.
    for _ in $(seq 20); do kill -0 "${pids[coupler]}" 2>/dev/null || break; sleep 0.1; done
    break
  fi
  [ ${#pids[@]} -eq 0 ] && break
  # Solvers leave on their own after the coupler releases them.
  if [ -z "${pids[coupler]:-}" ]; then
    for _ in $(seq 50); do
      alive=0; for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
      [ $alive -eq 0 ] && break; sleep 0.1
    done
    break
  fi
done
stop_all
wait "$tail_pid" 2>/dev/null
rm -f "$out"/*.pid
if [ $status -ne 0 ] && [ ! -s "$out/summary.json" ]; then
  # The coupler went without a summary (it failed to write one, or was stopped and killed
  # here): its own last words first, else the solvers' reason.
  why=$(this_run "$out/coupler.log" | grep -m1 -E "^coupler: (error|runtime failure): ")
  [ -n "$why" ] ||
    why=$(this_run "$out"/{solid,fluid}.log | grep -E ": stopped: |: runtime failure: " | head -1)
  # A solver waiting for STEP n had completed n steps (0 .. n-1); the fewest is the run's.
  last=$(for role in solid fluid; do
    this_run "$out/$role.log" | grep -o -m1 'waiting for PF_STEP of step [0-9]*'
  done | grep -o '[0-9]*$' | sort -n | head -1)
  [ -n "$last" ] || last=$(last_reported_step)
  write_failed_summary "${why:-the coupler ended without a summary}" "${last:-0}"
fi
if [ $status -ne 0 ]; then
  for role in solid fluid; do
    [ -f "$out/$role.log" ] && this_run "$out/$role.log" | grep -E "error|stopped|failure" | head -3 >&2
  done
  echo "run.sh: run failed (status $status); logs in $out" >&2
  exit 1
fi
# A picture of the particle history, when Debian's h5py and matplotlib are there.
if [ -f "$out/particles.h5" ] && [ -x /usr/bin/python3 ] &&
  /usr/bin/python3 -c "import h5py, matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$PF_ROOT/launch/plot_particles.py" "$out" 2>"$out/plot.log" ||
    echo "run.sh: plotting failed (see $out/plot.log)" >&2
  # A meshed sample: the fracture summary (into summary.json), the fracture tree and q_m
  # (fracture_analysis.json) and the hydrofracturing figures.
  if [ -f "$out/sample.h5" ]; then
    /usr/bin/python3 "$PF_ROOT/launch/fracture_summary.py" "$out" --update-summary \
      >"$out/fracture.json" 2>>"$out/plot.log" &&
      /usr/bin/python3 "$PF_ROOT/launch/fracture_analysis.py" "$out" >/dev/null \
        2>>"$out/plot.log" &&
      /usr/bin/python3 "$PF_ROOT/launch/plot_hydrofrac.py" "$out" >>"$out/plot.log" 2>&1 ||
      echo "run.sh: fracture summary, analysis or plots failed (see $out/plot.log)" >&2
  fi
fi
echo "run.sh: done; output in $out"
