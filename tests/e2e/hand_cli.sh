#!/usr/bin/env bash
# gengrasp hand info / fk on the bundled hand and the Allegro hand: JSON forms and values.
# Usage: bash hand_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -euo pipefail
exe=$1; src=$2; shared=${GENGRASP_SHARED_DIR:-$3}  # the environment overrides the configured folder
five="$src/assets/hands/five_finger/five_finger.urdf"
allegro="$shared/assets/hands/allegro_right/allegro_hand_right.urdf"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"  # fail, run, check_json: one copy for every script

# hand info --json: the documented keys and values.
"$exe" hand info "$five" --json > "$tmp/five.json"
python3 - "$tmp/five.json" <<'PY' || fail "five_finger info JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["dof"] == 15, d["dof"]
assert len(d["links"]) == 21 and d["links"][0] == "palm"
for j in d["joints"]:
    assert set(["name", "type", "axis", "lower", "upper", "mimic"]) <= set(j), j
dip = [j for j in d["joints"] if j["name"] == "index_dip"][0]
assert dip["mimic"] == {"joint": "index_pip", "multiplier": 1.0, "offset": 0.0}, dip
pip = [j for j in d["joints"] if j["name"] == "index_pip"][0]
assert pip["mimic"] is None and pip["axis"] == [0.0, 1.0, 0.0] and pip["type"] == "revolute"
assert abs(pip["upper"] - 1.57) < 1e-12
assert abs(d["bounding_box"]["max"][2] - 0.2895) < 1e-9
PY

# Human-readable forms.
# (Output captured first: grep -q closing the pipe early would fail the command under pipefail.)
out=$("$exe" hand info "$five"); grep -q "15 actuated dof" <<< "$out" || fail "info text"

# hand fk --json: all joints at zero, then with --wrist and --joints.
"$exe" hand fk "$five" --json > "$tmp/fk0.json"
"$exe" hand fk "$five" --json --wrist 0,0,1,0,1,0,0 --joints "middle_mcp=0.0, index_pip=0.5" > "$tmp/fk1.json"
python3 - "$tmp/fk0.json" "$tmp/fk1.json" <<'PY' || fail "five_finger fk JSON"
import json, sys
a = json.load(open(sys.argv[1]))["links"]
b = json.load(open(sys.argv[2]))["links"]
assert len(a) == 21 and set(a["palm"]) == {"p", "q"}
assert a["palm"] == {"p": [0.0, 0.0, 0.0], "q": [1.0, 0.0, 0.0, 0.0]}
p = a["middle_distal"]["p"]
assert abs(p[2] - 0.248) < 1e-12 and abs(p[1] - 0.0145) < 1e-12, p
# Wrist turned 180 degrees about x at z = 1: the middle finger points down.
p = b["middle_distal"]["p"]
assert abs(p[2] - (1 - 0.248)) < 1e-12 and abs(p[1] + 0.0145) < 1e-12, p
q = b["index_middle"]["q"]
assert abs(sum(c * c for c in q) - 1) < 1e-12 and q[0] >= 0
PY

# --wrist-link picks a subtree; --package-path is repeatable and finds package:// meshes.
mkdir -p "$tmp/share/mypkg/meshes"
printf 'v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0 0 0.01\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > "$tmp/share/mypkg/meshes/tip.obj"
cat > "$tmp/pkg.urdf" <<'XML'
<robot name="pkg"><link name="a"><collision><geometry>
<mesh filename="package://mypkg/meshes/tip.obj" scale="1 1 1"/></geometry></collision></link></robot>
XML
"$exe" hand info "$tmp/pkg.urdf" --package-path /nonexistent --package-path "$tmp/share" --json |
  python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["meshes"][0]["found"]' || fail "--package-path"
# ROS_PACKAGE_PATH is searched too (after --package-path).
ROS_PACKAGE_PATH="/nonexistent:$tmp/share" "$exe" hand info "$tmp/pkg.urdf" --json |
  python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["meshes"][0]["found"]' || fail "ROS_PACKAGE_PATH"

# Which way the palm faces and which chain is the thumb.
"$exe" hand info "$src/assets/hands/five_finger/five_finger.urdf" --json >"$tmp/structure.json" 2>/dev/null
python3 -c '
import json, sys; j = json.load(open(sys.argv[1]))
assert j["thumb"] == "thumb_base" and j["thumb_found_by"] == "name" and len(j["chains"]) == 5, j["chains"]
assert j["palm_normal"]["frame"] == "palm" and j["palm_normal"]["direction"][0] > 0.9, j["palm_normal"]' \
  "$tmp/structure.json" || fail "hand info: palm normal or thumb"
"$exe" hand info "$src/assets/hands/five_finger/five_finger.urdf" | grep -q "thumb: thumb_base (by its name)" ||
  fail "hand info does not say which chain is the thumb"

# --package-path on the commands that read a hand, wherever it comes from: a five-finger hand
# whose index fingertip is a package:// mesh tries a grasp (sim trial --hand) with it, and
# without it stops naming the mesh; a folder that is not there is refused by name.
python3 - "$src/assets/hands/five_finger/five_finger.urdf" "$tmp/five_pkg.urdf" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
start = text.index('<link name="index_distal">')
end = text.index('</link>', start)
link = text[start:end]
link = re.sub(r'<collision>.*?</collision>', '', link, flags=re.S)
link += ('<collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry>'
         '<mesh filename="package://mypkg/meshes/tip.obj" scale="1 1 1"/></geometry></collision>')
open(sys.argv[2], 'w').write(text[:start] + link + text[end:])
PY
. "$src/tests/e2e/lib/book_trial.sh"
book_trial "$tmp"
"$exe" sim trial "$tmp/book.json" "$tmp/book_grasp.json" --hand "$tmp/five_pkg.urdf" --package-path "$tmp/share" \
  --no-pushes --json >"$tmp/pkg_trial.json" 2>"$tmp/err" || fail "sim trial --package-path: $(cat "$tmp/err")"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["hand"] == "five_finger" and "lift_success" in j, j' \
  "$tmp/pkg_trial.json" || fail "sim trial --package-path printed: $(head -c 300 "$tmp/pkg_trial.json")"
set +e
(unset ROS_PACKAGE_PATH; "$exe" sim trial "$tmp/book.json" "$tmp/book_grasp.json" --hand "$tmp/five_pkg.urdf" --no-pushes) \
  >"$tmp/out" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "mypkg" "$tmp/out" || fail "sim trial without --package-path: exit $rc, $(cat "$tmp/out")"
run 2 "package-path" sim trial "$tmp/book.json" "$tmp/book_grasp.json" --package-path "$tmp/nowhere"
# Every command that reads a hand takes it.
for c in train plan teach evaluate experiment approve execute demo "sim trial"; do
  $exe $c --help 2>/dev/null | grep -q -- "--package-path" || fail "gengrasp $c has no --package-path"
done

# Bad command-line values: exit code 2 and a message naming the option.
set +e
run 2 "unknown joint 'nope'" hand fk "$five" --joints nope=1
run 2 "follows joint 'index_pip'" hand fk "$five" --joints index_dip=1
run 2 "'abc' is not a finite number" hand fk "$five" --joints index_pip=abc
run 2 "--wrist" hand fk "$five" --wrist 1,2
set -e
# The Allegro hand (third-party data in the shared folder), when present.
if [ -f "$allegro" ]; then
  "$exe" hand info "$allegro" --json > "$tmp/allegro.json"
  python3 - "$tmp/allegro.json" <<'PY' || fail "allegro info JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["dof"] == 16, d["dof"]
assert sum(j["type"] == "revolute" for j in d["joints"]) == 16
fixed = [j for j in d["joints"] if j["type"] == "fixed"]
assert fixed and all(j["axis"] is None and j["lower"] is None for j in fixed)
assert all(m["found"] for m in d["meshes"]) and len(d["meshes"]) == 25
PY

  out=$("$exe" hand info "$allegro")
  grep -q "link_3.0_tip collision: meshes/collision/link_tip.obj -> /" <<< "$out" || fail "info meshes"
  "$exe" hand fk "$allegro" --json > "$tmp/fka0.json"
  "$exe" hand fk "$allegro" --json --joints joint_0.0=0.2,joint_1.0=0.5,joint_2.0=0.7,joint_3.0=0.4 > "$tmp/fka.json"
  python3 - "$tmp/fka0.json" "$tmp/fka.json" <<'PY' || fail "allegro fk JSON"
import json, math, sys
a = json.load(open(sys.argv[1]))["links"]
b = json.load(open(sys.argv[2]))["links"]
assert len(a) == 23
# Straight index finger: 0.1475 m from its base, tilted 5 degrees about x.
t = 0.08726646255
tip = a["link_3.0_tip"]["p"]
want = [0.0, 0.0435 + 0.1475 * math.sin(t), -0.001542 + 0.1475 * math.cos(t)]
assert max(abs(x - y) for x, y in zip(tip, want)) < 1e-9, (tip, want)
# Flexed, it curls towards +x (the palm side) and down.
tip = b["link_3.0_tip"]["p"]
assert tip[0] > 0.05 and tip[2] < want[2] - 0.05, tip
PY
  out=$("$exe" hand fk "$allegro"); grep -q "^link_15.0_tip" <<< "$out" || fail "fk text"

  "$exe" hand info "$allegro" --wrist-link link_4.0 --json |
    python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["dof"] == 3 and d["links"][0] == "link_4.0"' ||
    fail "--wrist-link"
  set +e
  run 2 "wrist link 'nope' not found" hand info "$allegro" --wrist-link nope
  set -e
else
  echo "skip: the Allegro hand tests need $allegro (third-party data, not here)"
fi
[ "$fails" -eq 0 ] && echo "hand_cli: ok"
exit $((fails > 0))
