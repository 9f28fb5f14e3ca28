#!/bin/sh
# Runs three small scenes (1D Sod, the 2D plate, the 3D Sod slab) and opens each run's XDMF
# index in ParaView (apps/paraview_check.py under pvpython): every snapshot, every particle as a
# vertex, every field equal to the HDF5 file. usage: paraview_check.sh PECM PVPYTHON SOURCE_DIR
set -eu
pecm=$1 pvpython=$2 src=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {
  stem=$1
  shift
  "$pecm" run "$@" --quiet --out "$out/$stem" > /dev/null
  "$pvpython" --force-offscreen-rendering "$src/apps/paraview_check.py" "$out/$stem/$stem.xdmf"
}
run sod "$src/scenes/sod.toml" --set discretization.dx=0.01
run detonation-plate "$src/scenes/2d/detonation-plate.toml" --set discretization.dx=0.02
run sod-planar "$src/scenes/3d/sod-planar.toml" --set discretization.dx=0.02 --set run.t_end=0.02
