#!/usr/bin/env bash
# Seed fig. 7: the hole's pressure with and without fracture-dependent conductivity. Runs SCENE
# twice, as given (broken bonds open their channels) and with
# fluid.lattice.open_broken_channels = false (channels keep gamma after breaking, the "previous
# LBM-DEM scheme"), into OUT/open and OUT/closed, then overlays their probe pressures in
# OUT/open/plots/probe_pressure.png.
#   Usage: launch/hydrofrac_fig7.sh SCENE.toml OUT [run.sh options...]
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
scene=$1 out=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
[ -f "$scene" ] || { echo "error: scene $scene not found" >&2; exit 2; }
grep -q '^\[fluid.lattice\]' "$scene" || { echo "error: $scene has no [fluid.lattice]" >&2; exit 2; }
if grep -q '^open_broken_channels' "$scene"; then
  echo "error: $scene sets open_broken_channels itself; remove it to compare both" >&2
  exit 2
fi
mkdir -p "$out"
closed_scene="$out/closed_scene.toml"
sed 's/^\[fluid.lattice\]/[fluid.lattice]\nopen_broken_channels = false/' "$scene" >"$closed_scene"
# OUT/open and OUT/closed are this script's own: a rerun replaces their runs.
"$here/run.sh" "$scene" --out "$out/open" --force "$@"
"$here/run.sh" "$closed_scene" --out "$out/closed" --force "$@"
/usr/bin/python3 "$here/plot_hydrofrac.py" "$out/open" --compare "$out/closed"
echo "hydrofrac_fig7: $out/open/plots/probe_pressure.png"
