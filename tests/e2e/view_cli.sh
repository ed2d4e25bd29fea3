#!/usr/bin/env bash
# e2e: `gengrasp view` in real windows on an Xvfb server of its own: the window
# shows what `render` draws for the same scene and camera (both its own
# --screenshot and the X server's framebuffer, read from Xvfb's -fbdir file);
# keys and a shift+click sent with xdotool reach the viewer; `view candidates`
# steps (n), approves (a) and writes the approval through the gate; and without
# a display it says so. Exits 77 (skipped) when Xvfb is not installed.
# Usage: bash view_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2
command -v Xvfb >/dev/null || { echo "SKIP: Xvfb is not installed (cmake/install_deps.sh installs it)"; exit 77; }
tmp=$(mktemp -d)
xvfb_pid=
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
. "$src/tests/e2e/lib/common.sh"  # fail, run, check_json: one copy for every script

# Without a display: a clear message, exit 1, no window.
(unset DISPLAY; "$exe" view scene-test --exit-after 0 >"$tmp/out" 2>&1); rc=$?
[ $rc -eq 1 ] && grep -q "DISPLAY is not set" "$tmp/out" || fail "view without DISPLAY: exit $rc, $(cat "$tmp/out")"

# A server on a free display (-displayfd), its screen also a file (-fbdir).
mkdir -p "$tmp/fb"
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp -noreset -fbdir "$tmp/fb" 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 100); do [ -s "$tmp/display" ] && break; sleep 0.1; done
[ -s "$tmp/display" ] || { echo "FAIL: Xvfb did not start: $(cat "$tmp/xvfb.log")"; exit 1; }
export DISPLAY=":$(head -n1 "$tmp/display")"

pic() { python3 "$src/tests/e2e/lib/png.py" "$@"; }  # PNG and Xvfb screens, one copy for every script
at_least() { python3 -c "import sys; sys.exit(0 if float('$1') >= $2 else 1)"; }

# --- The test scene: the window's screenshot against the headless picture.
"$exe" render scene-test --size 320x240 -o "$tmp/headless.png" >/dev/null 2>&1 || fail "render scene-test"
"$exe" view scene-test --size 320x240 --exit-after 0 --screenshot "$tmp/window.png" >"$tmp/out" 2>&1 ||
  fail "view scene-test: $(cat "$tmp/out")"
grep -q "first frame after" "$tmp/out" || fail "view did not report its first frame: $(cat "$tmp/out")"
if [ -f "$tmp/window.png" ]; then
  [ "$(pic size "$tmp/window.png")" = "320 240" ] || fail "window screenshot is $(pic size "$tmp/window.png")"
  f=$(pic fg "$tmp/window.png"); at_least "$f" 0.1 || fail "the window is blank ($f of it drawn)"
  o=$(pic iou "$tmp/window.png" "$tmp/headless.png")
  at_least "$o" 0.6 || fail "window and headless pictures do not overlap (IoU $o)"
  echo "window vs headless: foreground $f, IoU $o"
else
  fail "no window screenshot"
fi

# --- The X server's own copy of the screen while the window is open (no window manager: at 0, 0).
"$exe" view scene-test --size 320x240 --exit-after 3 >"$tmp/out" 2>&1 &
view_pid=$!
for _ in $(seq 100); do grep -q "first frame" "$tmp/out" && break; sleep 0.1; done
sleep 0.5
cp "$tmp/fb/Xvfb_screen0" "$tmp/screen.xwd"
wait $view_pid || fail "view scene-test --exit-after 3: $(cat "$tmp/out")"
o=$(pic iou-xwd "$tmp/screen.xwd" "$tmp/headless.png")
at_least "$o" 0.6 || fail "the X screen does not show the scene (IoU $o with the headless picture)"
echo "X framebuffer vs headless: IoU $o"

# --- The review of candidates: five-finger hand, a book-sized box, three grasps.
urdf="$src/assets/hands/five_finger/five_finger.urdf"
python3 - "$tmp" "$urdf" <<'PY'
import json, sys
root, urdf = sys.argv[1], sys.argv[2]
pts = []  # the box's faces seen from +x/-y/+z, 5 mm apart, and the table around it
sx, sy, sz, s = 0.0125, 0.025, 0.14, 0.005
for i in range(int(2 * sy / s) + 1):
    for k in range(int(sz / s) + 1): pts.append((sx, -sy + i * s, k * s))
for i in range(int(2 * sx / s) + 1):
    for k in range(int(sz / s) + 1): pts.append((-sx + i * s, -sy, k * s))
for x in range(-20, 21):
    for y in range(-20, 21):
        p = (x * 0.01, y * 0.01, 0.0)
        if abs(p[0]) > sx or abs(p[1]) > sy: pts.append(p)
with open(root + '/view.pcd', 'w') as f:
    f.write('VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n')
    f.write('WIDTH %d\nHEIGHT 1\nVIEWPOINT 0.5 -0.4 0.4 1 0 0 0\nPOINTS %d\nDATA ascii\n' % (len(pts), len(pts)))
    for p in pts: f.write('%.4f %.4f %.4f\n' % p)
def fnv(path):
    h = 0xcbf29ce484222325
    for c in open(path, 'rb').read(): h = ((h ^ c) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return '%016x' % h
names = ['thumb_abduction', 'thumb_mcp', 'thumb_pip'] + ['%s_%s' % (f, j) for f in ('index', 'middle', 'ring', 'little')
                                                         for j in ('abduction', 'mcp', 'pip')]
def joints(mcp, pip):
    q = {n: 0.0 for n in names}
    for f in ('index', 'middle', 'ring', 'little'): q[f + '_mcp'], q[f + '_pip'] = mcp, pip
    return q
def pose(x, y=0.10, z=0.07): return {'p': [x, y, z], 'q': [0.70710678, 0.70710678, 0, 0]}
cands = []
for r in range(3):
    y = 0.10 + 0.01 * r
    traj = [{'label': 'pregrasp', 'wrist': pose(-0.14, y), 'joints': joints(0, 0)},
            {'label': 'grasp', 'wrist': pose(-0.04, y), 'joints': joints(0.5, 0.45)},
            {'label': 'squeeze', 'wrist': pose(-0.04, y), 'joints': joints(1.5, 1.35)}]
    cands.append({'rank': r + 1, 'log_likelihood': -3.5 - r, 'wrist': pose(-0.04, y), 'joints': joints(0.5, 0.45),
                  'trajectory': traj})
json.dump({'format': 'gengrasp-grasps', 'version': 1, 'candidates': cands,
           'model': {'path': 'model.ggm', 'hash': '0', 'variant': 'A4'},
           'hand': {'urdf': urdf, 'hash': fnv(urdf), 'dof_names': names},
           'cloud': {'path': root + '/view.pcd', 'hash': fnv(root + '/view.pcd')}},
          open(root + '/GRASPS.json', 'w'), indent=1)
PY

# Keys in a file (no window needed to press them): n, n, a asks, y confirms rank 3.
"$exe" view candidates "$tmp/GRASPS.json" --exit-after 10 --keys n,n,a,y >"$tmp/out" 2>&1 ||
  fail "view candidates --keys: $(cat "$tmp/out")"
grep -q "rank 3 of .* chosen (not yet approved)" "$tmp/out" || fail "--keys n,n,a,y did not choose rank 3: $(cat "$tmp/out")"
! grep -q "^approved" "$tmp/out" || fail "said approved with no record written: $(cat "$tmp/out")"
grep -q "gengrasp approve $tmp/GRASPS.json --rank 3 --view $tmp/view.pcd -o APPROVAL.json" "$tmp/out" ||
  fail "no approve command printed: $(cat "$tmp/out")"
# a then another key cancels: nothing chosen.
"$exe" view candidates "$tmp/GRASPS.json" --exit-after 2 --keys a,n >"$tmp/out" 2>&1 ||
  fail "view candidates --keys a,n: $(cat "$tmp/out")"
grep -q "no candidate approved (approval cancelled)" "$tmp/out" || fail "--keys a,n did not cancel: $(cat "$tmp/out")"

# --json: stdout is one JSON document (the rank chosen, no approval written); --quiet: no lines but the result.
"$exe" view candidates "$tmp/GRASPS.json" --exit-after 10 --keys n,a,y --json >"$tmp/out" 2>"$tmp/err" ||
  fail "view candidates --json: $(cat "$tmp/err")"
python3 -c 'import json, sys; j = json.load(sys.stdin); assert j["kind"] == "candidates" and j["approved_rank"] == 2 and j["approval"] is None, j' \
  <"$tmp/out" || fail "view candidates --json printed: $(head -c 400 "$tmp/out")"
"$exe" view scene-test --size 320x240 --exit-after 0 --quiet >"$tmp/out" 2>"$tmp/err" || fail "view --quiet: $(cat "$tmp/err")"
[ -s "$tmp/out" ] && fail "view scene-test --quiet printed: $(cat "$tmp/out")"

# Through the gate (--view, -o): "approved" only once the record is written; an existing record
# is kept unless --force; a refused approval (another view than the one planned on) says no
# "approved", writes nothing, and is in the audit log.
gate() { "$exe" view candidates "$tmp/GRASPS.json" --exit-after 3 --operator e2e "$@" >"$tmp/out" 2>&1; }
gate --keys a,y --view "$tmp/view.pcd" -o "$tmp/keys_approval.json" || fail "view candidates a,y through the gate: $(cat "$tmp/out")"
grep -q "^approved rank 1 of" "$tmp/out" && grep -q '"rank": *1' "$tmp/keys_approval.json" 2>/dev/null ||
  fail "a,y did not approve rank 1 through the gate: $(cat "$tmp/out")"
gate --keys n,a,y --view "$tmp/view.pcd" -o "$tmp/keys_approval.json"
! grep -q "^approved" "$tmp/out" && grep -q "no candidate approved" "$tmp/out" && grep -q '"rank": *1' "$tmp/keys_approval.json" ||
  fail "an existing approval was replaced without --force: $(cat "$tmp/out")"
gate --keys n,a,y --view "$tmp/view.pcd" -o "$tmp/keys_approval.json" --force
grep -q "^approved rank 2 of" "$tmp/out" && grep -q '"rank": *2' "$tmp/keys_approval.json" ||
  fail "--force did not replace the approval: $(cat "$tmp/out")"
cp "$tmp/view.pcd" "$tmp/other_view.pcd"; echo "0.3 0.3 0.3" >>"$tmp/other_view.pcd"
gate --keys a,y --view "$tmp/other_view.pcd" -o "$tmp/refused.json"; rc=$?
[ $rc -eq 2 ] || fail "a refused approval exited $rc (expected 2)"
! grep -q "^approved" "$tmp/out" && [ ! -e "$tmp/refused.json" ] && grep -q "refused" "$tmp/out" ||
  fail "a refused approval said approved or wrote a record: $(cat "$tmp/out")"
grep -q '"refusal"' "$tmp/audit.jsonl" 2>/dev/null || fail "the refusal is not in the audit log ($tmp/audit.jsonl)"
# b and m are the review's keys: the breakdown off and the motion on, still one approval.
"$exe" view candidates "$tmp/GRASPS.json" --exit-after 3 --keys b,m,a,y --json >"$tmp/out" 2>"$tmp/err"
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["approved_rank"] == 1, j' "$tmp/out" ||
  fail "b, m, a, y: $(head -c 400 "$tmp/out")"

# The trial player: a trial recorded with frames plays (space) in the window's own clock.
. "$src/tests/e2e/lib/book_trial.sh"
book_trial "$tmp"
"$exe" sim trial "$tmp/book.json" "$tmp/book_grasp.json" --no-pushes --record "$tmp/TRIAL.json" >/dev/null 2>&1 ||
  fail "sim trial --record for the player"
"$exe" view trial "$tmp/TRIAL.json" --size 480x360 --keys space --exit-after 2 --json >"$tmp/out" 2>"$tmp/err"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1]))
assert j["frames"] > 60 and 0.8 <= j["time_s"] <= 2.5 and j["frame"] > 10, j' "$tmp/out" ||
  fail "view trial did not play: $(head -c 400 "$tmp/out") $(cat "$tmp/err")"
"$exe" view trial "$tmp/TRIAL.json" --size 480x360 --keys End,Left,Left --exit-after 0 --json >"$tmp/out" 2>"$tmp/err"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1])); assert j["frame"] == j["frames"] - 3, j' "$tmp/out" ||
  fail "view trial End, Left, Left: $(head -c 400 "$tmp/out")"
# The time slider drags with the mouse: from its start (6% across, 14% up) to the middle seeks half
# way and pauses; a drag elsewhere turns the camera and leaves the time.
"$exe" view trial "$tmp/TRIAL.json" --size 480x360 --drag 29,310,240,310 --exit-after 0 --json >"$tmp/out" 2>"$tmp/err"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1]))
d = j["frames"] * 0.05
assert 0.4 * d < j["time_s"] < 0.6 * d, (j["time_s"], d)' "$tmp/out" ||
  fail "view trial --drag along the slider did not seek half way: $(head -c 400 "$tmp/out") $(cat "$tmp/err")"
"$exe" view trial "$tmp/TRIAL.json" --size 480x360 --drag 100,100,300,150 --exit-after 0 --json >"$tmp/out" 2>"$tmp/err"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1])); assert j["frame"] == 0, j["frame"]' "$tmp/out" ||
  fail "view trial --drag off the slider moved the time: $(head -c 400 "$tmp/out")"

# x executes the approved grasp from the window (--sim SCENE), through the gate; the window stays
# open after the approval for it. Rank 1 is the book grasp that lifts.
"$exe" view candidates "$tmp/GRASPS.json" --exit-after 30 --keys x,a,y,x,q --view "$tmp/view.pcd" \
  -o "$tmp/x_approval.json" --operator e2e --sim "$tmp/book.json" --no-pushes --json >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 0 ] || fail "view candidates x exited $rc: $(cat "$tmp/err")"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1]))
assert j["approved_rank"] == 1 and len(j["executions"]) == 1, j
assert j["executions"][0]["lift_success"] and j["executions"][0]["driver"] == "sim", j["executions"]' "$tmp/out" ||
  fail "x did not execute the approved grasp once: $(head -c 600 "$tmp/out") $(cat "$tmp/err")"
python3 -c '
import json, sys; ev = [json.loads(l)["event"] for l in open(sys.argv[1])]
assert ev.count("execution") == 1, ev' "$tmp/audit.jsonl" || fail "no execution line in the audit log"

# demo with a display: the operator reviews and approves in the window (--review, keys a, y), and
# the grasp approved is the one tried; --headless approves the best grasp without a window.
"$exe" demo --out "$tmp/demo" --review --review-keys a,y --review-exit-after 30 --json >"$tmp/out" 2>"$tmp/err" ||
  fail "demo --review: $(cat "$tmp/err")"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1]))
assert j["review"] == {"window": True, "approved_rank": 1} and "lift_success" in j["trial"], j.get("review")
a = json.load(open(sys.argv[2])); assert a["rank"] == 1 and a["operator"] != "gengrasp-demo", a["operator"]' \
  "$tmp/out" "$tmp/demo/approval.json" || fail "demo --review did not approve in the window: $(head -c 400 "$tmp/out")"
"$exe" demo --out "$tmp/demo_headless" --headless --json >"$tmp/out" 2>"$tmp/err" || fail "demo --headless: $(cat "$tmp/err")"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1])); assert "review" not in j and "lift_success" in j["trial"], j.keys()' \
  "$tmp/out" || fail "demo --headless opened a review"

# Teaching on screen in a window: the keys (scripted) move the wrist, close in physics, try the lift
# and save; the window's picture is the one --snapshot writes.
"$exe" teach --interactive "$src/assets/scenes/cylinder_standing.json" --keys y,c,l,Return,q --exit-after 20 \
  -o "$tmp/screen_demo" --json >"$tmp/out" 2>"$tmp/err" || fail "teach --interactive in a window: $(head -c 600 "$tmp/err")"
python3 -c '
import json, sys; j = json.load(open(sys.argv[1]))
assert j["saved"] and j["edits"] == 1 and j["trial"]["lift_success"], j' "$tmp/out" ||
  fail "teach --interactive in a window did not save a lifting grasp: $(head -c 600 "$tmp/out")"
[ -f "$tmp/screen_demo/demonstration.json" ] || fail "teach --interactive in a window wrote no demonstration"
(unset DISPLAY; "$exe" teach --interactive "$src/assets/scenes/cylinder_standing.json" >"$tmp/out" 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q -- "--headless --keys" "$tmp/out" || fail "teach --interactive without a display: exit $rc, $(cat "$tmp/out")"

# Real key presses and a shift+click through the X server (xdotool).
if command -v xdotool >/dev/null; then
  "$exe" view candidates "$tmp/GRASPS.json" --size 480x360 --exit-after 30 --view "$tmp/view.pcd" \
    -o "$tmp/approval.json" --operator e2e >"$tmp/out" 2>&1 &
  view_pid=$!
  wid=$(timeout 20 xdotool search --sync --name "gengrasp view candidates" | head -n1)
  if [ -z "$wid" ]; then
    fail "no viewer window appeared: $(cat "$tmp/out")"
  else
    for _ in $(seq 100); do grep -q "first frame" "$tmp/out" && break; sleep 0.1; done
    xdotool mousemove --window "$wid" 240 180 && sleep 0.3
    xdotool keydown shift click 1 keyup shift && sleep 1
    xdotool key --window "$wid" n && sleep 0.5
    xdotool key --window "$wid" m && sleep 1.2   # the motion plays, in the window's own loop
    xdotool key --window "$wid" a && sleep 0.3
    xdotool key --window "$wid" y
  fi
  wait $view_pid; rc=$?
  [ $rc -eq 0 ] || fail "view candidates with xdotool keys exited $rc: $(cat "$tmp/out")"
  grep -q "^picked (" "$tmp/out" || fail "shift+click reported no pick: $(cat "$tmp/out")"
  grep -q "approved rank 2 of" "$tmp/out" || fail "keys n, a did not approve rank 2: $(cat "$tmp/out")"
  grep -q '"gengrasp-approval"' "$tmp/approval.json" 2>/dev/null || fail "no approval record written: $(cat "$tmp/out")"
  grep -q '"rank": *2' "$tmp/approval.json" 2>/dev/null || fail "the approval is not for rank 2"
else
  echo "note: xdotool is not installed, real key presses not tested"
fi

[ $fails -eq 0 ] && echo "view: all checks passed"
exit $((fails > 0))  # not $fails: 77 would read as skipped, 256 as passed
