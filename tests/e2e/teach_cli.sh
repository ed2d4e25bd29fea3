#!/usr/bin/env bash
# End-to-end: `gengrasp teach` on a bundled spec, a spec whose grasp does not lift (exit 1 unless
# --keep) and a closing target outside the joint limits (exit 2 naming the joint); teaching on
# screen with scripted keys (--interactive --headless): move, close, try, save, and the saved spec
# taught again; a bundled spec edited.
# Usage: bash teach_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"
# A copy of a bundled spec with its relative paths made absolute, edited by a Python expression on s.
spec() {
  python3 - "$src/assets/demos/power-box.json" "$1" "$2" <<'PY'
import json, os, sys
path, out, edit = sys.argv[1:4]
s = json.load(open(path))
base = os.path.dirname(path)
for k in ("scene", "hand"):
    s[k] = os.path.normpath(os.path.join(base, s[k]))
exec(edit)
json.dump(s, open(out, "w"))
PY
}

spec "$tmp/ok.json" "pass"
run 0 "trial: lifted" teach "$tmp/ok.json" --try
# The wrist 30 cm away from the object: the fingers close on nothing.
spec "$tmp/miss.json" "s['wrist_in_object']['p'][2] += 0.3"
run 1 "did not lift" teach "$tmp/miss.json" -o "$tmp/miss_demo"
[ -f "$tmp/miss_demo/demonstration.json" ] || fail "the demonstration that did not lift was not written"
run 0 "not lifted" teach "$tmp/miss.json" -o "$tmp/miss_kept" --keep
# A closing target past the joint's upper limit.
spec "$tmp/limit.json" "s['closed']['index_pip'] = 3.5"
run 2 "'index_pip' = 3.500000 is outside its joint limits" teach "$tmp/limit.json" --try

# Teaching on screen, keys scripted without a window: the hand moved a step along the palm's y and
# back, closed in physics, the lift tried, saved (Return); the spec saved is taught again.
scene="$src/assets/scenes/cylinder_standing.json"
"$exe" teach --interactive "$scene" --headless --keys y,Y,y,c,l,e,Return -o "$tmp/screen" --json \
  --snapshot "$tmp/screen.png" >"$tmp/out" 2>"$tmp/err" || fail "teach --interactive exited $?: $(head -c 600 "$tmp/err")"
check_json "$tmp/out" "j['saved'] and j['edits'] == 3 and j['trial']['lift_success'] and len(j['physics_close']['touching']) >= 3"
check_json "$tmp/out" "j['spec'].endswith('screen.json') and 'lifted' in j['message']"
[ -f "$tmp/screen/demonstration.json" ] && [ -f "$tmp/screen/view6.pcd" ] || fail "teach --interactive wrote no demonstration with 7 views"
[ -s "$tmp/screen.png" ] || fail "teach --interactive --snapshot wrote no picture"
check_json "$tmp/screen.json" "j['name'] == 'screen' and j['scene'].endswith('cylinder_standing.json') and j['close'] == 'physics'"
run 0 "trial: lifted" teach "$tmp/screen.json" --try
# A bundled spec edited: it starts where it was taught (its trial lifts as `teach` says).
run 0 "trial: lifted" teach --interactive "$src/assets/demos/power-tube.json" --headless --keys l
run 0 "wrist in the object's frame: (0.06896, -0.13197, 0.08900) m after 2 edits" teach --interactive "$src/assets/demos/power-tube.json" --headless --keys t,z,Z
# Mistakes: a key that is not a teaching key, keys without a window, flags of one mode in the other.
run 2 "'F1' is not a teaching key" teach --interactive "$scene" --headless --keys x,F1
run 2 "--headless needs --keys" teach --interactive "$scene" --headless
run 2 "are for --interactive" teach "$tmp/ok.json" --try --keys x
# -o DIR/ names DIR: the spec is DIR.json beside it; an edit after the save is not saved.
run 0 "saved $tmp/slash.json" teach --interactive "$scene" --headless --keys Return -o "$tmp/slash/"
run 0 "nothing saved (discarded)" teach --interactive "$scene" --headless --keys Return,x -o "$tmp/slash2"
# A spec whose approach runs backwards is refused by name.
spec "$tmp/backwards.json" "s['approach_distance'] = -0.1"
run 2 "approach_distance: expected 0 to 1" teach --interactive "$tmp/backwards.json" --headless --keys l
# Saving without -o is refused in the window (said, not fatal): nothing is written.
run 0 "nothing can be saved" teach --interactive "$scene" --headless --keys Return --json
check_json "$tmp/out" "not j['saved']"

[ "$fails" -eq 0 ] && echo "teach_cli: all passed" || { echo "teach_cli: $fails failure(s)"; exit 1; }
