#!/usr/bin/env bash
# End-to-end: `gengrasp sim capture` on a bundled scene and on the YCB mug of
# ../shared, `gengrasp sim trial` on a scripted grasp, and bad inputs.
# Usage: bash sim_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2; shared=${GENGRASP_SHARED_DIR:-$3}  # the environment overrides the configured folder
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"

# run CODE NEEDLE ARGS...: exit code CODE and NEEDLE in stdout or stderr.

# check EXPR: a Python expression over j, the JSON printed last.
check() { check_json "$tmp/out" "$1"; }

# pcd_header FILE KEY: the value of a PCD header line.
pcd_header() { grep -a -m1 "^$2 " "$1" | cut -d' ' -f2-; }

# --- capture: bundled scene, world coordinates, camera pose in VIEWPOINT.
run 0 "640 x 480 organised" sim capture "$src/assets/scenes/mug_upright.json" -o "$tmp/mug.pcd"
[ -f "$tmp/mug.pcd" ] || fail "no PCD written"
[ "$(pcd_header "$tmp/mug.pcd" WIDTH)" = "640" ] || fail "WIDTH is not 640"
[ "$(pcd_header "$tmp/mug.pcd" HEIGHT)" = "480" ] || fail "HEIGHT is not 480"
read -r vx vy vz _ <<<"$(pcd_header "$tmp/mug.pcd" VIEWPOINT)"
python3 -c "import sys; sys.exit(0 if abs($vx-0.6)+abs($vy+0.2)+abs($vz-0.45) < 1e-6 else 1)" ||
  fail "VIEWPOINT is not the scene's camera position: $vx $vy $vz"
# The same scene and seed give the same bytes.
run 0 "wrote" sim capture "$src/assets/scenes/mug_upright.json" -o "$tmp/mug2.pcd"
cmp -s "$tmp/mug.pcd" "$tmp/mug2.pcd" || fail "two captures of the same scene differ"
# The cloud reads back through the cloud layer, table top at z = 0.
run 0 "points" cloud inspect "$tmp/mug.pcd" --json
check "j['width'] == 640 and j['height'] == 480 and abs(j['min'][2]) < 0.01 and 0.12 < j['max'][2] < 0.15"

# --- capture: the YCB mug with its V-HACD pieces, by absolute path.
mug="$shared/assets/objects/ycb/025_mug/google_16k"
if [ -f "$mug/textured.obj" ]; then
  cat >"$tmp/ycb.json" <<JSON
{"object": {"mesh": "$mug/textured.obj", "collision": "$mug/textured_vhacd.stl", "mass": 0.118},
 "pose": {"p": [0, 0, 0.02]}, "camera": {"look_from": [0.5, 0.3, 0.45], "look_at": [0, 0, 0.04]}, "seed": 7}
JSON
  run 0 "finite_points" sim capture "$tmp/ycb.json" -o "$tmp/ycb.pcd" --json
  check "j['finite_points'] > 100000 and j['at_rest'] and abs(j['X_WO'][2]) < 0.01"
fi

# --- trial: a power grasp clamping a book-sized box against the palm.
cat >"$tmp/book.json" <<'JSON'
{"object": {"procedural": "box", "params": {"size_x": 0.025, "size_y": 0.05, "size_z": 0.14}, "mass": 0.2}, "seed": 1}
JSON
cat >"$tmp/grasp.json" <<'JSON'
{"grasps": [
  {"hand": "five_finger",
   "wrist_path": [{"p": [-0.14, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]},
                  {"p": [-0.04, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]}],
   "grasp": {"index_mcp": 0.5, "index_pip": 0.45, "middle_mcp": 0.5, "middle_pip": 0.45,
             "ring_mcp": 0.5, "ring_pip": 0.45, "little_mcp": 0.5, "little_pip": 0.45}},
  {"hand": "five_finger",
   "wrist_path": [{"p": [-0.24, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]},
                  {"p": [-0.14, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]}],
   "grasp": {"index_mcp": 0.5, "index_pip": 0.45, "middle_mcp": 0.5, "middle_pip": 0.45,
             "ring_mcp": 0.5, "ring_pip": 0.45, "little_mcp": 0.5, "little_pip": 0.45}}]}
JSON
run 0 "lift_success" sim trial "$tmp/book.json" "$tmp/grasp.json" --rank 1 --json
check "j['lift_success'] and j['robust_success'] and 'palm' in j['links_in_contact'] and j['initial_penetration_m'] < 1e-3"
run 0 "lift failure" sim trial "$tmp/book.json" "$tmp/grasp.json" --rank 2

# --- bad input: a clear message, a non-zero exit, nothing written.
cat >"$tmp/missing.json" <<'JSON'
{"object": {"mesh": "nowhere/mug.obj"}}
JSON
run 2 "nowhere/mug.obj" sim capture "$tmp/missing.json" -o "$tmp/bad.pcd"
cat >"$tmp/zero_mass.json" <<'JSON'
{"object": {"procedural": "mug", "mass": 0}}
JSON
run 2 "mass" sim capture "$tmp/zero_mass.json" -o "$tmp/bad.pcd"
cat >"$tmp/sunk.json" <<'JSON'
{"object": {"procedural": "box"}, "pose": {"p": [0, 0, -0.05]}}
JSON
run 2 "inside the table" sim capture "$tmp/sunk.json" -o "$tmp/bad.pcd"
run 2 "inside the table" sim trial "$tmp/sunk.json" "$tmp/grasp.json"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/open.obj"
cat >"$tmp/open.json" <<'JSON'
{"object": {"mesh": "open.obj"}}
JSON
run 2 "watertight" sim capture "$tmp/open.json" -o "$tmp/bad.pcd"
run 2 "has no camera 3" sim capture "$src/assets/scenes/mug_upright.json" -o "$tmp/bad.pcd" --camera 3
sed 's/"five_finger"/"allegro_hand_right"/' "$tmp/grasp.json" >"$tmp/other_hand.json"
run 2 "allegro_hand_right" sim trial "$tmp/book.json" "$tmp/other_hand.json"
run 2 "rank 5" sim trial "$tmp/book.json" "$tmp/grasp.json" --rank 5
[ -e "$tmp/bad.pcd" ] && fail "a failed capture wrote its output"

[ "$fails" -eq 0 ] && echo "sim_cli: all checks passed"
exit $((fails > 0))
