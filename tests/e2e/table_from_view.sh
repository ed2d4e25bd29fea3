#!/usr/bin/env bash
# End-to-end: a real stereo scan in camera coordinates (the PCL milk-carton scan, third-party data):
# the table its plane fit finds is the table downstream. GRASPS.json records it, every link of the
# best five grasps stays above it (forward kinematics of every waypoint), the approval gate
# approves them against it, and a grasp moved 12 cm into it is refused (z = 0 of the camera frame
# would have let it through).
# Usage: bash table_from_view.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2; shared=${GENGRASP_SHARED_DIR:-$3}  # the environment overrides the configured folder
scan="$shared/assets/scans/milk_cartoon_all_small_clorox.pcd"
if [ ! -f "$scan" ]; then echo "skip: needs $scan (third-party data, not here)"; exit 77; fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"
small=(--set initial_grasps=600 --set annealing.steps=30 --set 'annealing.selection_steps=[1,8]' --set query.kernels=1000)
hand="$src/assets/hands/five_finger/five_finger.urdf"

run 0 "wrote" train "$src/assets/demos/pinch" "$src/assets/demos/power-box" -o "$tmp/m.ggm"
run 0 "candidates" plan --model "$tmp/m.ggm" --cloud "$scan" --workspace=-0.6,-0.5,0.4,0.6,0.3,1.2 "${small[@]}" \
  -o "$tmp/grasps.json"

# The fitted table is recorded, its normal towards the object (the scan's camera looks down at it).
python3 - "$tmp/grasps.json" <<'PY' || fail "GRASPS.json table"
import json, sys
j = json.load(open(sys.argv[1]))
t = j["table"]
assert t["found"] and len(t["plane"]) == 4 and t["inliers"] > 1000, t
assert abs(sum(x * x for x in t["up"]) - 1) < 1e-9 and t["up"] == t["plane"][:3], t
assert len(j["candidates"]) >= 5, len(j["candidates"])
PY

# Every link origin of every waypoint of the best five lies above the plane.
python3 - "$exe" "$hand" "$tmp/grasps.json" <<'PY' || fail "links of the best five above the table"
import json, subprocess, sys
exe, hand, path = sys.argv[1:4]
j = json.load(open(path))
a, b, c, d = j["table"]["plane"]
for cand in j["candidates"][:5]:
    for point in cand["trajectory"]:
        w = point["wrist"]
        wrist = ",".join(str(v) for v in w["p"] + w["q"])
        joints = ",".join(f"{k}={v}" for k, v in point["joints"].items())
        out = subprocess.run([exe, "hand", "fk", hand, "--json", "--wrist", wrist, "--joints", joints],
                             check=True, capture_output=True, text=True).stdout
        for name, pose in json.loads(out)["links"].items():
            x, y, z = pose["p"]
            h = a * x + b * y + c * z + d
            assert h > 0.005, f"rank {cand['rank']} {point['label']}: {name} {h:.4f} m from the table"
PY

# The gate approves each of them against the view's table, and keeps the plane in the record.
for r in 1 2 3 4 5; do
  run 0 "approved" approve "$tmp/grasps.json" --rank $r --view "$scan" -o "$tmp/approval$r.json" --operator ci
done
python3 -c "import json,sys; assert len(json.load(open(sys.argv[1]))['table']['plane']) == 4" "$tmp/approval1.json" ||
  fail "approval record without the table"

# Moved 12 cm into the table (along -up), the best grasp is refused naming the table plane.
python3 - "$tmp/grasps.json" "$tmp/moved.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
up = j["table"]["up"]
c = j["candidates"][0]
for point in [c] + c["trajectory"]:
    point["wrist"]["p"] = [p - 0.12 * u for p, u in zip(point["wrist"]["p"], up)]
json.dump(j, open(sys.argv[2], "w"))
PY
run 2 "the table plane" approve "$tmp/moved.json" --rank 1 --view "$scan" -o "$tmp/refused.json" --operator ci
[ -f "$tmp/refused.json" ] && fail "a refused grasp got an approval record"

# The table given by the user (here: the fitted one) is the table recorded; --up orients the fit.
plane=$(python3 -c "import json,sys; print(','.join(str(x) for x in json.load(open(sys.argv[1]))['table']['plane']))" "$tmp/grasps.json")
up=$(python3 -c "import json,sys; print(','.join(str(x) for x in json.load(open(sys.argv[1]))['table']['up']))" "$tmp/grasps.json")
run 0 "candidates" plan --model "$tmp/m.ggm" --cloud "$scan" --workspace=-0.6,-0.5,0.4,0.6,0.3,1.2 --table="$plane" \
  "${small[@]}" -o "$tmp/given.json"
python3 - "$tmp/grasps.json" "$tmp/given.json" <<'PY' || fail "plan --table"
import json, sys
fit, given = (json.load(open(p))["table"] for p in sys.argv[1:3])
assert given["source"] == "given" and fit["source"] == "view", (fit, given)
assert max(abs(a - b) for a, b in zip(fit["plane"], given["plane"])) < 1e-9, (fit, given)
PY
run 0 "candidates" plan --model "$tmp/m.ggm" --cloud "$scan" --workspace=-0.6,-0.5,0.4,0.6,0.3,1.2 --up="$up" \
  "${small[@]}" -o "$tmp/up.json"
python3 -c "import json,sys; t=json.load(open(sys.argv[1]))['table']; assert t['found'] and sum(a*b for a,b in zip(t['up'], [$up])) > 0.99, t" \
  "$tmp/up.json" || fail "plan --up"
run 2 "--table: needs 4 comma-separated numbers" plan --model "$tmp/m.ggm" --cloud "$scan" --table=1,2 -o "$tmp/x.json"
run 2 "--up: must not be the zero vector" plan --model "$tmp/m.ggm" --cloud "$scan" --up=0,0,0 -o "$tmp/x.json"

[ "$fails" -eq 0 ] && echo "table_from_view: all passed" || { echo "table_from_view: $fails failure(s)"; exit 1; }
