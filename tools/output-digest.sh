#!/usr/bin/env bash
# Writes every output the stride command makes for the shipped worlds and a few generated staircases (scenes
# in every format and X3D version, world files, plans, plots), then prints one "sha256  name" line per file.
# A refactoring that must not change behaviour compares this list before and after:
#   tools/output-digest.sh > /tmp/before.txt      (on the commit before the change)
#   tools/output-digest.sh > /tmp/after.txt && diff /tmp/before.txt /tmp/after.txt
# Planning runs on a node budget only (the worlds' time budget raised to an hour), so the outputs do not
# depend on the machine's speed.
#   STRIDE_BIN=path/to/stride   the binary to run (default build/tools/stride)
#   STRIDE_DIGEST_KEEP=DIR      keep the files in DIR instead of a temporary folder
set -euo pipefail
cd "$(dirname "$0")/.."
stride=${STRIDE_BIN:-build/tools/stride}
[ -x "$stride" ] || { echo "output-digest: no $stride (build first: tools/test.sh or cmake --build build)" >&2; exit 2; }
out=${STRIDE_DIGEST_KEEP:-$(mktemp -d)}
mkdir -p "$out"
[ -n "${STRIDE_DIGEST_KEEP:-}" ] || trap 'rm -rf "$out"' EXIT

worlds=()
for world in worlds/*.xml; do
  name=$(basename "$world" .xml)
  sed 's/timeBudget="[^"]*"//' "$world" > "$out/$name.world.xml"
  worlds+=("$name")
done
"$stride" stairs -o "$out/gen-up.world.xml" --rise 0.17 --tread 0.29 --count 5 >/dev/null
"$stride" stairs -o "$out/gen-down.world.xml" --rise 0.12 --tread 0.33 --count 4 --down >/dev/null
"$stride" stairs -o "$out/gen-updown.world.xml" --rise 0.16 --tread 0.30 --count 3 --up-down --flights 2 >/dev/null
worlds+=(gen-up gen-down gen-updown)

run() {  # run NAME ARGS...: the command's stdout in NAME.txt, exit code recorded
  local name=$1; shift
  local code=0
  "$stride" "$@" > "$out/$name.txt" 2>&1 || code=$?
  echo "exit $code" >> "$out/$name.txt"
}
for name in "${worlds[@]}"; do
  world="$out/$name.world.xml"
  run "$name.plan" plan "$world"
  run "$name.plan-optimal" plan "$world" --search optimal
  run "$name.walk-x3d" walk "$world" -o "$out/$name.x3d"
  run "$name.walk-x3d4" walk "$world" -o "$out/$name.4.x3d" --x3d 4.0 --markers --pelvis-path
  run "$name.walk-wrl" walk "$world" -o "$out/$name.wrl"
  run "$name.walk-html" walk "$world" -o "$out/$name.html"
  run "$name.walk-xite" walk "$world" -o "$out/$name.xite.html" --once --no-reduce
  run "$name.plot" plot "$world" -o "$out/$name.svg"
done
# Timings printed by plan/walk differ between runs: digest the outputs without lines that carry times.
cd "$out"
for file in $(ls | sort); do
  if [[ $file == *.txt ]]; then
    printf '%s  %s\n' "$(grep -v -E '[0-9.]+ (ms|s|us)\b|real time|seconds' "$file" | sha256sum | cut -d' ' -f1)" "$file"
  else
    sha256sum "$file"
  fi
done
