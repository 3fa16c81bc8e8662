#!/usr/bin/env bash
# Renders pictures of the staircase walk with view3dscene under xvfb-run: the exported X3D scene (an H-Anim
# humanoid walking up eight stairs, footstep markers and the pelvis path on), screenshots at a few moments from
# the following camera (the first viewpoint), and one each from the three-quarter view and the whole-course
# side view.
#   tools/render-stairs.sh [OUT_DIR]      default out/render-stairs (gitignored)
# Environment: STRIDE_BUILD_DIR (default build) for the stride command, built here if missing;
#   STRIDE_RENDER_TIMES (default "0.5 1.5 2.5 3.5") seconds into the walk for the side-view pictures.
# Needs: view3dscene, xvfb (tools/setup.sh installs both).
set -euo pipefail
cd "$(dirname "$0")/.."
out_dir=${1:-out/render-stairs}
build_dir=${STRIDE_BUILD_DIR:-build}
times=${STRIDE_RENDER_TIMES:-"0.5 1.5 2.5 3.5"}

for program in view3dscene xvfb-run; do
  command -v "$program" >/dev/null 2>&1 || { echo "render-stairs: $program not found (run tools/setup.sh)" >&2; exit 1; }
done
stride="$build_dir/tools/stride"
if [ ! -x "$stride" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build_dir" -j 2 --target stride
fi

mkdir -p "$out_dir"
scene="$out_dir/stairs.x3d"
"$stride" stairs --count 8 --rise 0.17 --tread 0.32 --markers --pelvis-path --title "stride: eight stairs up" \
  -o "$scene"

shots=()
for t in $times; do
  shots+=(--screenshot "$t" "$out_dir/stairs-follow-${t}s.png")
done
xvfb-run -a -s "-screen 0 1280x800x24" view3dscene "$scene" --geometry 1024x640 --viewpoint follow "${shots[@]}"
xvfb-run -a -s "-screen 0 1280x800x24" view3dscene "$scene" --geometry 1024x640 --viewpoint three_quarter \
  --screenshot 2.0 "$out_dir/stairs-three-quarter-2.0s.png"
xvfb-run -a -s "-screen 0 1280x800x24" view3dscene "$scene" --geometry 1024x640 --viewpoint side \
  --screenshot 2.0 "$out_dir/stairs-side-2.0s.png"
echo "render-stairs: wrote $scene and:"
ls -1 "$out_dir"/*.png
