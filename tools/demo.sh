#!/usr/bin/env bash
# The README's quick start: builds stride (release, in build/) and walks the default world into out/default.x3d.
#   tools/demo.sh                 default world -> out/default.x3d
#   tools/demo.sh WORLD OUT       any world and output (.x3d, .wrl, .html, .xite.html)
# Then open the scene: view3dscene out/default.x3d (or tovrmlx3d to convert it).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${STRIDE_BUILD_DIR:-build}
jobs=${STRIDE_JOBS:-2}
world=${1:-worlds/default.xml}
output=${2:-out/default.x3d}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build_dir" -j "$jobs" --target stride
mkdir -p "$(dirname "$output")"
"$build_dir/tools/stride" walk "$world" -o "$output"
echo "demo: wrote $output (view it with: view3dscene $output)"
