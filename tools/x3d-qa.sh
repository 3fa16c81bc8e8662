#!/usr/bin/env bash
# The Web3D Consortium's X3D quality rules (../shared/x3d-qa/x3d-qa, X3D Schematron) over stride's scenes: the
# X3D 3.3 and 4.0 output of every shipped world (worlds/*.xml), plain and with --markers --pelvis-path --url
# (the skin), the default world with the rigid figures (--figure segments, skeleton),
# and two generated staircases; plus planted files that must be caught. One run of the rules over all files
# (it takes 1.5 minutes or more and up to 4 GiB, whatever the number of files).
#
#   tools/x3d-qa.sh [DIR]                  make the files in DIR (default out/x3d-qa), run, check; exit 0 when
#                                          clean and the planted errors are caught, 1 when not, 77 when the
#                                          rules cannot run here (no ../shared/x3d-qa, Java or Saxon-HE)
#   tools/x3d-qa.sh run DIR [STRIDE]       make the files and run the rules; the report goes to DIR/report.json
#                                          (DIR/skipped with the reason when they cannot run); exit 0 unless
#                                          the run itself failed
#   tools/x3d-qa.sh check-clean DIR        the shipped worlds' files: no error and no warning but the allowed
#                                          ones below; exit 0, 1, or 77 when the run was skipped
#   tools/x3d-qa.sh check-planted DIR      every planted file has the error it was given; exit 0, 1 or 77
# ctest runs `run` once (test x3d_qa.run) and the two checks as their own tests.
#
# Allowed findings (each is printed with its count):
#   - the identifier meta warning in files made without --url (no address is known for them);
#   - X3D 4.0: "<HAnimSite name='l_tarsal_distal_phalanx_2_tip'/> contains an HAnimSegment alias for
#     'l_tarsal_distal_phalanx_2'" (and r_): the rules flag every site whose name contains
#     'l_tarsal_distal_phalanx', which includes HAnim 2.0's own name for the toe-tip feature point in the
#     segment l_tarsal_distal_phalanx_2 that the same rules require it to be in; no name satisfies both.
# Environment: STRIDE_X3D_QA (default ../shared/x3d-qa/x3d-qa next to the repository), STRIDE_BUILD_DIR
# (default build) for the stride command when STRIDE is not given.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
qa=${STRIDE_X3D_QA:-$repo/../shared/x3d-qa/x3d-qa}
url=https://example.org/stride/

make_files() {  # make_files DIR STRIDE
  local dir=$1 stride=$2
  rm -rf "$dir/scenes" "$dir/planted"
  mkdir -p "$dir/scenes" "$dir/planted"
  for world in worlds/*.xml; do
    local name
    name=$(basename "$world" .xml)
    "$stride" walk "$world" -q -o "$dir/scenes/$name.x3d"
    "$stride" walk "$world" -q -o "$dir/scenes/$name.4.x3d" --x3d 4.0
    "$stride" walk "$world" -q -o "$dir/scenes/$name.url.x3d" --markers --pelvis-path --url "$url"
    "$stride" walk "$world" -q -o "$dir/scenes/$name.4.url.x3d" --x3d 4.0 --markers --pelvis-path --url "$url"
  done
  "$stride" stairs -o "$dir/scenes/stairs-up-down.url.x3d" --up-down --flights 2 --url "$url" >/dev/null
  "$stride" stairs -o "$dir/scenes/stairs-up-down.4.url.x3d" --up-down --flights 2 --x3d 4.0 --url "$url" >/dev/null
  # The rigid figures too (the files above carry the skin).
  for figure in segments skeleton; do
    "$stride" walk worlds/default.xml -q -o "$dir/scenes/default.$figure.url.x3d" --figure "$figure" --url "$url"
    "$stride" walk worlds/default.xml -q -o "$dir/scenes/default.4.$figure.url.x3d" --figure "$figure" --x3d 4.0 \
      --url "$url"
  done
  # Planted errors, each with the text its finding must contain (in planted/expect.txt).
  local base="$dir/scenes/default.url.x3d" base4="$dir/scenes/default.4.segments.url.x3d"
  sed 's/<HAnimHumanoid \(.*\)version="1.0"/<HAnimHumanoid \1version="2.0"/' "$base" > "$dir/planted/hanim2-in-x3d33.x3d"
  sed 's/name="l_forefoot_tip"/name="l_hand_tip"/' "$base" > "$dir/planted/tip-in-wrong-segment.x3d"
  sed '/<HAnimSegment DEF="hanim_pelvis"/{n;s/translation="[^"]*"/translation="9 9 9"/}' "$base4" \
    > "$dir/planted/geometry-off-joint.x3d"
  {
    echo "hanim2-in-x3d33.x3d|error|requires X3D version 4"
    echo "tip-in-wrong-segment.x3d|error|needs to match name of parent"
  } > "$dir/planted/expect.txt"
  for f in "$dir"/planted/*.x3d; do
    if cmp -s "$f" "$base" || cmp -s "$f" "$base4"; then echo "x3d-qa.sh: planting failed: $f" >&2; exit 1; fi
  done
  return 0
}

run() {  # run DIR [STRIDE]
  local dir=$1 stride=${2:-${STRIDE_BUILD_DIR:-build}/tools/stride}
  mkdir -p "$dir"
  rm -f "$dir/skipped" "$dir/report.json"
  local why=""
  [ -x "$qa" ] || why="no x3d-qa at $qa"
  [ -z "$why" ] && ! command -v java >/dev/null 2>&1 && why="no java (apt-get install default-jre-headless)"
  [ -z "$why" ] && [ ! -f /usr/share/java/Saxon-HE.jar ] && why="no Saxon-HE (apt-get install libsaxonhe-java)"
  if [ -n "$why" ]; then
    echo "$why" > "$dir/skipped"
    echo "x3d-qa.sh: skipped: $why"
    return 0
  fi
  [ -x "$stride" ] || { echo "x3d-qa.sh: no stride command at $stride (build first)" >&2; return 2; }
  make_files "$dir" "$stride"
  local code=0
  "$qa" --json "$dir/scenes" "$dir/planted" > "$dir/report.json" 2> "$dir/summary.txt" || code=$?
  cat "$dir/summary.txt"
  # x3d-qa exits 1 when any file has an error (the planted ones do); 2 means it could not run.
  [ "$code" -le 1 ] || { echo "x3d-qa.sh: x3d-qa could not run (exit $code)" >&2; return 2; }
  return 0
}

check() {  # check clean|planted DIR
  local what=$1 dir=$2
  if [ -f "$dir/skipped" ]; then
    echo "x3d-qa.sh: skipped: $(cat "$dir/skipped")"
    return 77
  fi
  [ -f "$dir/report.json" ] || { echo "x3d-qa.sh: no report in $dir (run first)" >&2; return 1; }
  python3 - "$what" "$dir" <<'PY'
import json, os, re, sys
what, folder = sys.argv[1], sys.argv[2]
reports = [json.loads(line) for line in open(os.path.join(folder, "report.json")) if line.strip()]
allowed = [
    ("identifier meta, no --url", lambda f, t: ".url." not in os.path.basename(f) and
        "Correct url for X3D file should appear in <meta name='identifier'" in t),
    ("HAnim 2.0 toe-tip site name flagged by the rules", lambda f, t: ".4." in os.path.basename(f) and
        re.search(r"name='[lr]_tarsal_distal_phalanx_2_tip'/> contains an HAnimSegment alias for "
                  r"'[lr]_tarsal_distal_phalanx_2'", t)),
]
if what == "clean":
    files = [r for r in reports if "/scenes/" in r["file"]]
    bad, counts, errors, warnings = [], {}, 0, 0
    for r in files:
        errors += len(r["errors"])
        warnings += len(r["warnings"])
        for x in r["errors"]:
            bad.append((r["file"], "error", x["text"]))
        for x in r["warnings"]:
            why = next((name for name, ok in allowed if ok(r["file"], x["text"])), None)
            if why:
                counts[why] = counts.get(why, 0) + 1
            else:
                bad.append((r["file"], "warning", x["text"]))
    print(f"x3d-qa: {len(files)} scene files, {errors} errors, {warnings} warnings")
    for name, n in counts.items():
        print(f"  allowed: {n} x {name}")
    for f, role, text in bad[:40]:
        print(f"  {os.path.basename(f)}: [{role}] {text[:300]}")
    print("clean" if not bad else f"{len(bad)} findings not allowed")
    sys.exit(1 if bad or not files else 0)
expect = [line.strip().split("|") for line in open(os.path.join(folder, "planted", "expect.txt")) if line.strip()]
missing = 0
for name, role, text in expect:
    r = next((r for r in reports if os.path.basename(r["file"]) == name), None)
    found = r and any(text in x["text"] for x in r["errors" if role == "error" else "warnings"])
    print(f"  {name}: {'caught' if found else 'NOT caught'} ({role} containing {text!r})")
    missing += 0 if found else 1
# The geometry moved off its joint centre must give a warning too.
r = next((r for r in reports if os.path.basename(r["file"]) == "geometry-off-joint.x3d"), None)
moved = r and any("resulting in mismatched local coordinate system" in x["text"] for x in r["warnings"])
print(f"  geometry-off-joint.x3d: {'caught' if moved else 'NOT caught'} (warning: geometry not at its joint centre)")
sys.exit(1 if missing or not moved else 0)
PY
}

case "${1:-}" in
  run) run "$2" "${3:-}" ;;
  check-clean) check clean "$2" ;;
  check-planted) check planted "$2" ;;
  *)
    dir=${1:-out/x3d-qa}
    run "$dir"
    [ -f "$dir/skipped" ] && exit 77
    status=0
    check clean "$dir" || status=1
    check planted "$dir" || status=1
    exit $status
    ;;
esac
