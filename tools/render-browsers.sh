#!/usr/bin/env bash
# Pictures of the same moment of the staircase walk (worlds/staircase.xml: up, landing, down) from three X3D
# players, from the same viewpoint: view3dscene (under xvfb-run) playing the X3D file, and headless Chromium
# (Debian's, driven by playwright-core from tools/setup-web.sh, every network request refused) playing the
# X_ITE and the X3DOM page written with --web-runtime embed, each paused by its controls at the same time.
# Each figure as its player shows it by default: the skin in view3dscene and X_ITE, the rigid segments in
# X3DOM (its core build has no HAnim nodes).
#   tools/render-browsers.sh [PICTURE_DIR]     default tools/pictures (the README's)
# Writes PICTURE_DIR/NAME-{view3dscene,x_ite,x3dom}.png (the middle 420x540 of each 960x540 frame, where
# the follow camera keeps the walker) and keeps the scenes and full frames in out/render-browsers (gitignored).
# Environment: STRIDE_BUILD_DIR (default build) for the stride command, built here if missing;
#   STRIDE_RENDER_AT (default 3.0) seconds into the walk (moved to the nearest step of the pages' time slider,
#   1/1000 of the walk, so the three pictures show the same moment); STRIDE_RENDER_VIEW (default follow) the
#   viewpoint (follow, three_quarter, side); STRIDE_RENDER_WORLD (default worlds/staircase.xml) the world, whose
#   pictures are named after it (NAME-{view3dscene,x_ite,x3dom}.png; "stairs" for the default world, as in the
#   README); STRIDE_WEB_DIR as for tools/setup-web.sh.
# Needs: view3dscene, xvfb, imagemagick, node, chromium, and tools/setup-web.sh's packages.
set -euo pipefail
cd "$(dirname "$0")/.."
picture_dir=${1:-tools/pictures}
build_dir=${STRIDE_BUILD_DIR:-build}
web_dir=${STRIDE_WEB_DIR:-$PWD/build/web}
at=${STRIDE_RENDER_AT:-3.0}
view=${STRIDE_RENDER_VIEW:-follow}
world=${STRIDE_RENDER_WORLD:-worlds/staircase.xml}
[ -f "$world" ] || { echo "render-browsers: no world file $world" >&2; exit 1; }
name=$(basename "$world" .xml)
[ "$name" = staircase ] && name=stairs
work=out/render-browsers

for program in view3dscene xvfb-run convert node; do
  command -v "$program" >/dev/null 2>&1 || { echo "render-browsers: $program not found (run tools/setup.sh)" >&2; exit 1; }
done
chromium=
for candidate in /usr/lib/chromium/chromium /usr/bin/chromium; do
  [ -x "$candidate" ] && { chromium=$candidate; break; }
done
[ -n "$chromium" ] || { echo "render-browsers: chromium not found (Debian package chromium)" >&2; exit 1; }
[ -d "$web_dir/node_modules/playwright-core" ] || { echo "render-browsers: no $web_dir/node_modules (run tools/setup-web.sh)" >&2; exit 1; }
stride="$build_dir/tools/stride"
if [ ! -x "$stride" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build_dir" -j 2 --target stride
fi

mkdir -p "$work" "$picture_dir"
"$stride" walk "$world" -q -o "$work/$name.x3d"
"$stride" walk "$world" -q -o "$work/$name.xite.html" --web-runtime embed --web-dir "$web_dir"
"$stride" walk "$world" -q -o "$work/$name.html" --web-runtime embed --web-dir "$web_dir"

# The moment: the slider step nearest to `at`, and that step's time for view3dscene.
duration=$(grep -o 'cycleInterval="[0-9.]*"' "$work/$name.x3d" | head -1 | tr -dc '0-9.')
slider=$(awk -v t="$at" -v d="$duration" 'BEGIN { k = int(t / d * 1000 + 0.5); if (k > 1000) k = 1000; print k }')
time=$(awk -v k="$slider" -v d="$duration" 'BEGIN { printf "%.6f", k * d / 1000 }')
echo "render-browsers: ${time} s of the ${duration} s walk (slider ${slider}/1000), viewpoint ${view}"

xvfb-run -a -s "-screen 0 1280x800x24" view3dscene "$work/$name.x3d" --geometry 960x540 --viewpoint "$view" \
  --screenshot "$time" "$work/view3dscene.png"
node tools/render-browsers.mjs --web "$web_dir/node_modules" --chromium "$chromium" --slider "$slider" \
  --view "$view" "xite:$work/$name.xite.html:$work/x_ite.png" "x3dom:$work/$name.html:$work/x3dom.png"

# The frame's middle (the follow camera keeps the walker there): small pictures for the README.
for player in view3dscene x_ite x3dom; do
  convert "$work/$player.png" -gravity center -crop 420x540+0+0 +repage -strip \
    "$picture_dir/$name-$player.png"
done
echo "render-browsers: wrote"
ls -l "$picture_dir"/"$name"-{view3dscene,x_ite,x3dom}.png
