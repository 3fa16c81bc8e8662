#!/usr/bin/env bash
# Renders one gait cycle of level walking as a contact sheet, for each gait: the walk of worlds/flat.xml exported
# as X3D, eight view3dscene screenshots from the follow camera (the first viewpoint, beside the walker) spread
# evenly over one stride in the steady part of the walk (from the third footstep's landing to the fifth's, both
# the same foot), put side by side with their times; and the walk's sagittal plot (stride plot) as SVG.
#   tools/render-gait-cycle.sh [OUT_DIR]      default out/render-gait-cycle (gitignored)
# Writes OUT_DIR/{human,paper}-cycle.png (the contact sheets) and OUT_DIR/{human,paper}-plot.svg.
# Environment: STRIDE_BUILD_DIR (default build) for the stride command, built here if missing;
#   STRIDE_WORLD (default worlds/flat.xml); STRIDE_CYCLE_FRAMES (default 8) pictures per stride.
# Needs: view3dscene, xvfb, imagemagick's montage (tools/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
out_dir=${1:-out/render-gait-cycle}
build_dir=${STRIDE_BUILD_DIR:-build}
world=${STRIDE_WORLD:-worlds/flat.xml}
frames=${STRIDE_CYCLE_FRAMES:-8}

for program in view3dscene xvfb-run montage; do
  command -v "$program" >/dev/null 2>&1 || { echo "render-gait-cycle: $program not found (run tools/setup.sh)" >&2; exit 1; }
done
stride="$build_dir/tools/stride"
if [ ! -x "$stride" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build_dir" -j 2 --target stride
fi
mkdir -p "$out_dir"

# The screenshot times: `frames` evenly spaced over [landing of footstep 3, landing of footstep 5), one stride.
# A footstep's time in the plan is when that foot lands (0 for the two standing feet at the start).
cycle_times() {  # cycle_times PLAN_TABLE: the table `stride plan` prints (#, foot, x, height, step, time, case)
  awk -v n="$frames" '$1 == 3 { start = $6 } $1 == 5 { end = $6 }
    END {
      if (end <= start) { print "render-gait-cycle: the walk has fewer than four steps: no steady stride" > "/dev/stderr"; exit 1 }
      for (i = 0; i < n; ++i) printf "%.3f ", start + (end - start) * i / n
    }' "$1"
}

for gait in human paper; do
  scene="$out_dir/$gait.x3d"
  "$stride" walk "$world" --gait "$gait" -o "$scene" >/dev/null
  "$stride" plan "$world" --gait "$gait" > "$out_dir/$gait-plan.txt"
  "$stride" plot "$world" --gait "$gait" -o "$out_dir/$gait-plot.svg" >/dev/null
  shots=() pictures=()
  for t in $(cycle_times "$out_dir/$gait-plan.txt"); do
    shots+=(--screenshot "$t" "$out_dir/$gait-$t.png")
    pictures+=(-label "${t} s" "$out_dir/$gait-$t.png")
  done
  xvfb-run -a -s "-screen 0 1280x800x24" view3dscene "$scene" --geometry 480x640 --viewpoint follow "${shots[@]}"
  # Each picture cropped to the figure's middle third across, so the sheet shows the legs large.
  montage "${pictures[@]}" -crop 240x520+120+60 -geometry +2+2 -tile "${frames}x1" -font DejaVu-Sans -pointsize 18 \
    "$out_dir/$gait-cycle.png"
done
echo "render-gait-cycle: wrote"
ls -1 "$out_dir"/*-cycle.png "$out_dir"/*-plot.svg
