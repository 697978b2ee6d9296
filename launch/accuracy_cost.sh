#!/usr/bin/env bash
# What accuracy costs in time: runs the sedimentation benchmarks (launch/scenes/ten_cate.toml,
# dkt.toml) over lattice resolution, solid-fraction sampling depth, BGK vs TRT, single vs double
# precision, DEM substeps, the solid weight and operator, and the hydrofracturing scene's
# channels (porefrac_channel_accuracy: open-channel flux against the cubic law, an intact
# sample against its Kirchhoff network) with the seed's scene's cost per simulated ms at three
# resolutions; writes accuracy_cost.{csv,md,png} and channels.csv (error against the reference,
# wall time, wall time per simulated second, Pareto front, the cheapest setting per target
# accuracy) into the output folder.
#   usage: launch/accuracy_cost.sh [--out DIR] [--quick]   (about 15 min on 2 cores; --quick 1 min)
# A setting that fails (an unstable combination) is reported with the reason from its logs; the
# sweep goes on.
set -uo pipefail
PF_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PF_BUILD="${PF_BUILD:-$PF_ROOT/build}"
source "$PF_ROOT/launch/lib/deps.sh"
out="$PF_ROOT/out/accuracy_cost" quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="${2:?--out needs a value}"; shift 2 ;;
    --quick) quick=1; shift ;;
    -h|--help) sed -n 2,12p "$0"; exit 0 ;;
    *) echo "accuracy_cost.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
pf_prepare || exit 1
export PF_BUILD
PY=/usr/bin/python3  # Debian's python: h5py, numpy, matplotlib
helper="$PF_ROOT/launch/accuracy_cost.py"
mkdir -p "$out/runs" || exit 1
results="$out/results.tsv"
: >"$results"

# name | benchmark | base scene | variant assignments (section.key=value ...)
# ten_cate.toml is experiment E3 at d = 9 cells (tau = 0.6; dt scales as dx^2).
DKT_D12="run.dt=1.6666666666667e-4 fluid.lattice.dx=1.3888888888889e-4"
settings=(
  "d6|ten_cate|ten_cate.toml|run.dt=1.77341e-3 fluid.lattice.dx=2.5e-3"
  "d9|ten_cate|ten_cate.toml|"
  "d9 bgk|ten_cate|ten_cate.toml|fluid.lattice.collision=\"bgk\""
  "d9 single|ten_cate|ten_cate.toml|fluid.lattice.precision=\"single\""
  "d9 substeps1|ten_cate|ten_cate.toml|solid.substeps=1"
  "d9 depth1|ten_cate|ten_cate.toml|fluid.lattice.solid_sampling_depth=1"
  "d9 depth2|ten_cate|ten_cate.toml|fluid.lattice.solid_sampling_depth=2"
  "d9 trt 0.1875|ten_cate|ten_cate.toml|fluid.lattice.trt_magic=0.1875"
  "d9 uncorrected|ten_cate|ten_cate.toml|fluid.lattice.interior_fluid_correction=false"
  "d9 substeps16|ten_cate|ten_cate.toml|solid.substeps=16"
  "d9 weight fraction|ten_cate|ten_cate.toml|fluid.lattice.solid_weight=\"fraction\""
  "d9 operator nt|ten_cate|ten_cate.toml|fluid.lattice.solid_operator=\"noble_torczynski\""
  "d9 operator superposition|ten_cate|ten_cate.toml|fluid.lattice.solid_operator=\"superposition\""
  "d12|ten_cate|ten_cate.toml|run.dt=4.43351e-4 fluid.lattice.dx=1.25e-3"
  "d15|ten_cate|ten_cate.toml|run.dt=2.83745e-4 fluid.lattice.dx=1.0e-3"
  "d8 trt|dkt|dkt.toml|"
  "d8 bgk|dkt|dkt.toml|fluid.lattice.collision=\"bgk\""
  "d8 single|dkt|dkt.toml|fluid.lattice.precision=\"single\""
  "d8 substeps2|dkt|dkt.toml|solid.substeps=2"
  "d8 substeps40|dkt|dkt.toml|solid.substeps=40"
  "d8 raw force|dkt|dkt.toml|fluid.lattice.average_force=false"
  "reference d12 trt|dkt|dkt.toml|$DKT_D12"
  # The seed's scene at 3, 6 (its own) and 12 cells across a channel (dx must divide the
  # sample's 4.8 mm, 160 and 200 mm), 120 steps each, tau fixed (dt as dx^2).
  "w3|hydrofrac|hydrofrac.toml|fluid.lattice.dx=8.0e-4 run.dt=5.32e-6 run.duration=6.384e-4 solid.substeps=16"
  "w6|hydrofrac|hydrofrac.toml|run.duration=1.596e-4"
  "w12|hydrofrac|hydrofrac.toml|fluid.lattice.dx=2.0e-4 run.dt=3.325e-7 run.duration=3.99e-5"
)
if [ "$quick" -eq 1 ]; then
  settings=("${settings[0]}" "${settings[1]}" "${settings[2]}" "${settings[3]}" "${settings[4]}")
fi

# Reason of a failed run: the first error line of its logs, else the last line run.sh printed.
reason() {  # run_dir run_log
  local line
  line="$(grep -h -m1 -E "error|blow-up|refused|exceeds" "$1"/coupler.log "$1"/fluid.log \
    "$1"/solid.log 2>/dev/null | head -1)"
  [ -n "$line" ] || line="$(grep -v '^step ' "$2" | tail -1)"
  echo "$line" | tr '\t|' '  ' | cut -c1-200
}

for entry in "${settings[@]}"; do
  IFS='|' read -r name bench base assigns <<<"$entry"
  tag="${bench}_${name// /_}"
  scene="$out/runs/$tag.toml" dir="$out/runs/$tag" log="$out/runs/$tag.log"
  # shellcheck disable=SC2086  # assignments are separate words
  "$PY" "$helper" variant "$PF_ROOT/launch/scenes/$base" "$scene" $assigns || exit 1
  rm -rf "$dir"
  echo "accuracy_cost: $bench / $name ..." >&2
  t0=$(date +%s.%N)
  "$PF_ROOT/launch/run.sh" "$scene" --out "$dir" --no-build >"$log" 2>&1
  rc=$?
  wall=$(echo "$(date +%s.%N) - $t0" | bc)
  sim=$(grep -m1 -E '^duration' "$scene" | sed 's/[^=]*= *\([0-9.eE+-]*\).*/\1/')
  value="" why="" status=ok
  kind=umax; [ "$bench" = dkt ] && kind=kiss; [ "$bench" = hydrofrac ] && kind=step
  if [ $rc -eq 0 ]; then
    value="$("$PY" "$helper" measure "$kind" "$dir" 2>>"$log")" || { status=failed; why="measurement failed"; }
  else
    status=failed; [ $rc -eq 2 ] && status=refused
    grep -q -E "blow-up|unstable|not finite|outside" "$dir"/*.log 2>/dev/null && status=unstable
    why="$(reason "$dir" "$log")"
  fi
  printf '%s\t%s\t%s\t%.1f\t%s\t%s\t%s\n' "$bench" "$name" "$status" "$wall" "$sim" "$value" \
    "$why" >>"$results"
  echo "accuracy_cost: $bench / $name: $status ${value:+value $value }(${wall%.*} s)" >&2
done
echo "accuracy_cost: channels (porefrac_channel_accuracy) ..." >&2
channel_args=(); [ "$quick" -eq 1 ] && channel_args=(--quick)
"$PF_BUILD/checks/porefrac_channel_accuracy" "${channel_args[@]}" >"$out/channels.csv" || exit 1
"$PY" "$helper" report "$results" "$out" || exit 1
echo "accuracy_cost: wrote $out/accuracy_cost.csv, accuracy_cost.md, accuracy_cost.png, channels.csv" >&2
