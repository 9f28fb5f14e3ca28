#!/bin/sh
# Installs pecm from BUILD_DIR into a temporary prefix (cmake --install), builds the two example
# plugins (a material: plugins/stiffened_gas, a module: plugins/body_force) outside the source
# tree with plugins/out-of-tree/CMakeLists.txt and find_package(pecm) from that prefix, and runs
# a scene that loads both by path with the installed pecm: a column of stiffened-gas water
# falling under the body force (docs/plugins.md). The build tree's own package (-Dpecm_DIR=
# BUILD_DIR) is configured against as well.
# usage: plugins_out_of_tree.sh SOURCE_DIR BUILD_DIR [CMAKE]
set -eu
src=$1 build=$2 cmake=${3:-cmake}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log"
pecm="$prefix/bin/pecm"
# The installed program runs on the installed libraries, not on the build tree's.
if ldd "$pecm" | grep -q "$build/lib"; then
  echo "the installed pecm loads libraries of the build tree:"; ldd "$pecm"; exit 1
fi
ldd "$pecm" | grep -q "$prefix/bin/../lib/libpecm_run.so\|$prefix/lib/libpecm_run.so"
cp "$src/plugins/out-of-tree/CMakeLists.txt" "$work/"
cp "$src/plugins/stiffened_gas/StiffenedGasPlugin.cpp" "$work/MyStiffenedGas.cpp"
cp "$src/plugins/body_force/BodyForcePlugin.cpp" "$work/MyBodyForce.cpp"
"$cmake" -S "$work" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DPLUGIN_SOURCES="MyStiffenedGas.cpp;MyBodyForce.cpp" \
  > "$work/configure.log"
grep -q "pecm .* from $prefix/" "$work/configure.log"
"$cmake" --build "$work/build" > "$work/build.log"
# The build tree as a package: find_package(pecm) with pecm_DIR = the build directory.
"$cmake" -S "$work" -B "$work/build-tree" -G Ninja -Dpecm_DIR="$build" \
  -DPLUGIN_SOURCES="MyStiffenedGas.cpp" > "$work/configure-build-tree.log"
grep -q "pecm .* from $build" "$work/configure-build-tree.log"
cat > "$work/fall.toml" <<TOML
plugins = ["$work/build/libMyStiffenedGas.so", "$work/build/libMyBodyForce.so"]
[run]
t_end = 1.0e-3
[discretization]
dx = 0.01
[boundary]
x = "periodic"
[[matter]]
name = "water"
class = "fluid"
region = { x = [0.0, 1.0] }
rho = 1000.0
p = 1.0e5
eos = { type = "stiffened-gas", gamma = 4.4, p_inf = 6.0e8 }
[[module]]
type = "body-force"
acceleration = [-9.81]
TOML
"$pecm" list "$work/fall.toml" | grep -q "libMyBodyForce.so"
"$pecm" check-eos "$work/fall.toml" > "$work/check-eos.log"
"$pecm" run "$work/fall.toml" --quiet --out "$work/out" > "$work/run.log"
grep "^result:" "$work/run.log"
grep -q "modules: .*body-force" "$work/run.log"
# The column falls as a whole: E - E_external is kept to round-off.
/usr/bin/awk '/^result:/ { for (i = 1; i <= NF; ++i) if ($i ~ /^dE_rel=/) { split($i, kv, "=");
  v = kv[2] + 0; if (v < 0) v = -v; if (v > 1e-12) { print "dE_rel " kv[2]; exit 1 } } }' \
  "$work/run.log"
echo "pecm installed, plugins built out of the tree with find_package(pecm) and loaded:" \
  "stiffened-gas EOS and body-force module"
