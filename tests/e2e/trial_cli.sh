#!/usr/bin/env bash
# e2e: `gengrasp sim trial ... --record TRIAL.json` then `gengrasp render trial`:
# the record holds the five moments with every link, the picture is drawn
# (same bytes twice), --moment picks panels, bad input exits 2, and the trial's
# outputs without --record are as before.
# Usage: bash trial_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
unset DISPLAY
. "$src/tests/e2e/lib/common.sh"
. "$src/tests/e2e/lib/book_trial.sh"
book_trial "$tmp"


"$exe" sim trial "$tmp/book.json" "$tmp/book_grasp.json" --json --record "$tmp/out/TRIAL.json" >"$tmp/trial.json" 2>"$tmp/err" ||
  fail "sim trial --record: $(cat "$tmp/err")"
python3 - "$tmp/out/TRIAL.json" "$tmp/trial.json" <<'PY' || fail "TRIAL.json is not as expected"
import json, os, sys
t, out = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert t['format'] == 'gengrasp-trial' and t['version'] == 1, t.get('format')
assert [s['moment'] for s in t['snapshots']] == ['pregrasp', 'grasp', 'closed', 'lifted', 'pushed']
assert all(len(s['links']) == 21 and 'palm' in s['links'] for s in t['snapshots'])  # the five-finger hand's links
assert t['snapshots'][3]['object']['p'][2] - t['snapshots'][0]['object']['p'][2] > 0.15  # lifted
assert t['outcome']['lift_success'] and len(t['object']['faces']) >= 12
urdf = os.path.join(os.path.dirname(sys.argv[1]), t['hand']['urdf'])
assert os.path.exists(urdf), urdf
assert out['record'] == sys.argv[1] and out['lift_success']
# Frames for the player: every 0.05 s by default, the phases named, the hand's forces on the object.
f = t['frames']
assert abs(len(f) * 0.05 - out['simulated_time_s']) < 0.2, len(f)
assert [x['t'] for x in f] == sorted(x['t'] for x in f)
assert {'reach', 'close', 'lift', 'hold'} <= {x['moment'] for x in f}, {x['moment'] for x in f}
hold = [x for x in f if x['moment'] == 'hold']
up = sum(sum(c[5] for c in x.get('forces', [])) for x in hold) / len(hold)
assert abs(up - 0.2 * 9.81) < 0.3 * 0.2 * 9.81, up  # the grip holds the 0.2 kg box up
PY
"$exe" sim trial "$tmp/book.json" "$tmp/book_grasp.json" --json --no-pushes --record "$tmp/moments.json" --frame-period 0 >/dev/null 2>&1 ||
  fail "sim trial --frame-period 0"
python3 -c "import json, sys; sys.exit('frames' in json.load(open('$tmp/moments.json')))" || fail "--frame-period 0 recorded frames"
expect_exit() { local want=$1; shift; "$exe" "$@" >/dev/null 2>&1; [ $? -eq "$want" ] || fail "gengrasp $*: not exit $want"; }
expect_exit 2 sim trial "$tmp/book.json" "$tmp/book_grasp.json" --record "$tmp/x.json" --frame-period -1

# Without --record: the same outcome keys as before, no record.
"$exe" sim trial "$tmp/book.json" "$tmp/book_grasp.json" --json --no-pushes >"$tmp/plain.json" 2>/dev/null
python3 -c "
import json, sys; j = json.load(open('$tmp/plain.json'))
sys.exit(0 if 'record' not in j and 'snapshots' not in j and 'lift_success' in j else 1)" ||
  fail "sim trial without --record changed its output"

"$exe" render trial "$tmp/out/TRIAL.json" -o "$tmp/trial.png" >"$tmp/out.txt" 2>&1 || fail "render trial: $(cat "$tmp/out.txt")"
grep -q "1280x480" "$tmp/out.txt" || fail "render trial: not 1280x480: $(cat "$tmp/out.txt")"
"$exe" render trial "$tmp/out/TRIAL.json" -o "$tmp/again.png" >/dev/null 2>&1
cmp -s "$tmp/trial.png" "$tmp/again.png" || fail "two renders of the same trial differ"
"$exe" render trial "$tmp/out/TRIAL.json" --moment closed --moment lifted --size 480x320 -o "$tmp/two.png" \
  >"$tmp/out.txt" 2>&1 || fail "render trial --moment: $(cat "$tmp/out.txt")"
cmp -s "$tmp/trial.png" "$tmp/two.png" && fail "--moment made no difference"

# Bad input: exit 2 and a message naming what is wrong.
expect2() {
  local needle=$1; shift
  "$exe" "$@" >"$tmp/err" 2>&1; local rc=$?
  [ $rc -eq 2 ] && grep -q -F -- "$needle" "$tmp/err" || fail "gengrasp $*: exit $rc, $(cat "$tmp/err")"
}
expect2 "'dropped' was not recorded" render trial "$tmp/out/TRIAL.json" --moment dropped -o "$tmp/x.png"
expect2 "missing.json" render trial "$tmp/missing.json" -o "$tmp/x.png"
expect2 "is not a trial record" render trial "$tmp/book_grasp.json" -o "$tmp/x.png"
[ -f "$tmp/x.png" ] && fail "a picture was written for bad input"

[ $fails -eq 0 ] && echo "trial: all checks passed"
exit $fails
