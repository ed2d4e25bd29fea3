#!/usr/bin/env bash
# End-to-end: `gengrasp approve` then `gengrasp execute` in simulation and over
# the bridge (against a fake controller in Python on loopback), and everything
# the gate must refuse: stale views, hand edits, truncated or other-version
# approvals, unsafe motions, remote addresses, wrong tokens, a silent controller,
# a controller other than the approved one or driving another hand.
# Usage: bash gate_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2
tmp=$(mktemp -d); trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"
unset GENGRASP_BRIDGE_TOKEN

# run CODE NEEDLE ARGS...: exit code CODE and NEEDLE in stdout or stderr.

# check EXPR: a Python expression over j, the JSON printed last.
check() { check_json "$tmp/out" "$1"; }

# events EVENT [REASON]: how many audit-log lines of that event (and reason).
events() {
  python3 - "$tmp/audit.jsonl" "$1" "${2:-}" <<'PY'
import json, sys
n = 0
for line in open(sys.argv[1]):
    j = json.loads(line)
    n += j["event"] == sys.argv[2] and (not sys.argv[3] or j.get("reason") == sys.argv[3])
print(n)
PY
}

urdf="$src/assets/hands/five_finger/five_finger.urdf"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n0 0 0.07\n' >"$tmp/view.pcd"
sed 's/0.07$/0.08/' "$tmp/view.pcd" >"$tmp/later.pcd"
cat >"$tmp/book.json" <<'JSON'
{"object": {"procedural": "box", "params": {"size_x": 0.025, "size_y": 0.05, "size_z": 0.14}, "mass": 0.2}, "seed": 1}
JSON

# GRASPS.json: rank 1 the book grasp (lifts), rank 2 a close too fast for the
# joints' 3 rad/s, rank 3 a reach from inside the table.
python3 - "$tmp/grasps.json" "$urdf" "$tmp/view.pcd" <<'PY'
import json, sys
def fnv(path):
    h = 0xcbf29ce484222325
    for c in open(path, "rb").read():
        h = ((h ^ c) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h
names = ["thumb_abduction", "thumb_mcp", "thumb_pip"] + [f"{f}_{j}" for f in ("index", "middle", "ring", "little")
                                                         for j in ("abduction", "mcp", "pip")]
def joints(mcp, pip):
    q = {n: 0.0 for n in names}
    for f in ("index", "middle", "ring", "little"):
        q[f + "_mcp"], q[f + "_pip"] = mcp, pip
    return q
def pose(x, z=0.07): return {"p": [x, 0.10, z], "q": [0.70710678, 0.70710678, 0, 0]}
def cand(rank, grasp, squeeze, pre_z=0.07):
    traj = [{"label": "pregrasp", "wrist": pose(-0.14, pre_z), "joints": joints(0, 0)},
            {"label": "grasp", "wrist": pose(-0.04), "joints": grasp},
            {"label": "squeeze", "wrist": pose(-0.04), "joints": squeeze}]
    return {"rank": rank, "wrist": pose(-0.04), "joints": grasp, "trajectory": traj}
c = [cand(1, joints(0.5, 0.45), joints(1.5, 1.35)), cand(2, joints(0, 0), joints(1.57, 0)),
     cand(3, joints(0.5, 0.45), joints(1.5, 1.35), pre_z=-0.01)]
out = {"format": "gengrasp-grasps", "version": 1, "candidates": c,
       "model": {"path": "model.ggm", "hash": "0", "variant": "A4"},
       "hand": {"urdf": sys.argv[2], "hash": fnv(sys.argv[2]), "dof_names": names},
       "cloud": {"path": sys.argv[3], "hash": fnv(sys.argv[3])}}
json.dump(out, open(sys.argv[1], "w"), indent=1)
PY

# --- approve, then execute in simulation.
run 0 "approved rank 1" approve "$tmp/grasps.json" --rank 1 --view "$tmp/view.pcd" -o "$tmp/ok.json" --operator alice
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j['operator']=='alice' and j['version']==2 and len(j['record_mac'])==64 else 1)" \
  "$tmp/ok.json" || fail "the approval does not record its operator and version"
[ "$(events approval)" = 1 ] || fail "no approval line in the audit log beside the approval"
run 0 "lift_success" execute --approval "$tmp/ok.json" --sim "$tmp/book.json" --view "$tmp/view.pcd" --no-pushes --json
check "j['lift_success'] and not j['hand_table_contact'] and j['driver'] == 'sim'"
[ "$(events execution_started)" = 1 ] && [ "$(events execution)" = 1 ] || fail "the execution is not in the audit log"
# An approval is not replaced without --force (and a refusal never says "approved").
run 2 "already there (give --force" approve "$tmp/grasps.json" --rank 2 --view "$tmp/view.pcd" -o "$tmp/ok.json" --operator alice
grep -q "^approved" "$tmp/out" && fail "a refused approval printed 'approved'"
grep -q '"rank": 1' "$tmp/ok.json" || fail "the approval was replaced without --force"
USER=bob run 0 "by bob" approve "$tmp/grasps.json" --view "$tmp/view.pcd" -o "$tmp/bob.json" --audit-log "$tmp/bob.jsonl"
[ -s "$tmp/bob.jsonl" ] || fail "--audit-log was not written"

# --- refused: stale view, hand edits, truncated, another version, unsafe.
run 2 "stale_view" execute --approval "$tmp/ok.json" --sim "$tmp/book.json" --view "$tmp/later.pcd"
sed 's/"operator": "alice"/"operator": "mallory"/' "$tmp/ok.json" >"$tmp/edited.json"
run 2 "refused (tampered)" execute --approval "$tmp/edited.json" --sim "$tmp/book.json" --view "$tmp/view.pcd"
head -c 300 "$tmp/ok.json" >"$tmp/truncated.json"
run 2 "truncated.json: refused (bad_record): not a complete, bounded JSON document" \
  execute --approval "$tmp/truncated.json" --sim "$tmp/book.json" --view "$tmp/view.pcd"
sed 's/"version": 2/"version": 7/' "$tmp/ok.json" >"$tmp/v7.json"
run 2 "version 7" execute --approval "$tmp/v7.json" --sim "$tmp/book.json" --view "$tmp/view.pcd"
run 2 "velocity limit: joint" approve "$tmp/grasps.json" --rank 2 --view "$tmp/view.pcd" -o "$tmp/fast.json" --operator alice \
  --timing close_time=0.1 --timing joint_speed_fraction=10
run 2 "unknown timing key 'close'" approve "$tmp/grasps.json" --rank 2 --view "$tmp/view.pcd" -o "$tmp/fast.json" --operator alice \
  --timing close=0.1
# Timed as by default, the same close stretches to stay within the joints' limits.
run 0 "approved rank 2" approve "$tmp/grasps.json" --rank 2 --view "$tmp/view.pcd" -o "$tmp/slowed.json" --operator alice \
  --timing close_time=0.1
run 2 "table" approve "$tmp/grasps.json" --rank 3 --view "$tmp/view.pcd" -o "$tmp/low.json" --operator alice
run 2 "stale_view" approve "$tmp/grasps.json" --view "$tmp/later.pcd" -o "$tmp/x.json" --operator alice
run 2 "approval file not found" execute --approval "$tmp/none.json" --sim "$tmp/book.json" --view "$tmp/view.pcd"
[ -e "$tmp/fast.json" ] || [ -e "$tmp/low.json" ] || [ -e "$tmp/x.json" ] && fail "a refused approval was written"
[ "$(events refusal)" = 9 ] || fail "expected 9 refusal lines, found $(events refusal)"
[ "$(events execution)" = 1 ] || fail "a refused execution was executed"
run 2 "exactly one of --sim" execute --approval "$tmp/ok.json" --view "$tmp/view.pcd"

# --- the bridge: a fake controller on loopback, on an ephemeral port.
# controller MODE [ID [HAND]]: serves one connection (ok, silent) as controller ID (default
# "py-controller") driving HAND (default five_finger); writes its port to $tmp/port and what the
# client sent after the hello to $tmp/port.after.
controller() {
  rm -f "$tmp/port" "$tmp/port.after"
  python3 - "$1" "$tmp/port" "${2:-py-controller}" "${3:-five_finger}" <<'PY' &
import json, socket, sys
mode, port_file, ident, hand = sys.argv[1:5]
s = socket.socket(); s.bind(("127.0.0.1", 0)); s.listen(1)
open(port_file + ".tmp", "w").write(str(s.getsockname()[1]))
import os; os.rename(port_file + ".tmp", port_file)
s.settimeout(20)
c, _ = s.accept(); f = c.makefile("rwb")
def send(m): f.write((json.dumps({"protocol": "gengrasp-bridge", "version": 1, **m}) + "\n").encode()); f.flush()
hello = json.loads(f.readline())
if hello.get("type") != "hello" or hello.get("token") != "s3cret":
    send({"type": "reject", "reason": "wrong token"}); sys.exit(0)
send({"type": "hello", "controller": ident, "hand": hand})
line = f.readline()
open(port_file + ".after", "wb").write(line)
if not line:
    sys.exit(0)  # the client hung up after the hello (a controller it refused)
req = json.loads(line)
if mode == "silent":
    f.readline()  # until the client cancels or hangs up
else:
    n = len(req["joint_trajectory"]["points"])
    ok = n == len(req["wrist_poses"]["poses"]) and len(req["joint_trajectory"]["joint_names"]) == 15
    send({"type": "ack", "id": req["id"]})
    send({"type": "status", "id": req["id"], "state": "succeeded" if ok else "failed", "message": f"{n} points"})
PY
  for _ in $(seq 100); do [ -f "$tmp/port" ] && break; sleep 0.05; done
  port=$(cat "$tmp/port")
}

controller ok
GENGRASP_BRIDGE_TOKEN=s3cret run 0 "succeeded" execute --approval "$tmp/ok.json" --bridge "$port" --view "$tmp/view.pcd"
wait
controller ok
run 2 "refused the hello: wrong token" execute --approval "$tmp/ok.json" --bridge "127.0.0.1:$port" \
  --view "$tmp/view.pcd" --token guess
wait
controller silent
start=$(date +%s.%N)
run 2 "did not acknowledge within 0.3 s" execute --approval "$tmp/ok.json" --bridge "127.0.0.1:$port" \
  --view "$tmp/view.pcd" --token s3cret --ack-timeout 0.3
python3 -c "import sys; sys.exit(0 if float(sys.argv[2]) - float(sys.argv[1]) < 5 else 1)" "$start" "$(date +%s.%N)" ||
  fail "the silent controller was waited on too long"
grep -q "the hand was not moved" "$tmp/err" || fail "the timeout does not say the hand was not moved"
wait
# An approval bound to controller arm-A: refused in simulation and on arm-B (nothing sent past the
# hello), executed on arm-A.
run 0 "only on controller 'arm-A'" approve "$tmp/grasps.json" --view "$tmp/view.pcd" -o "$tmp/arm_a.json" \
  --operator alice --controller arm-A
run 2 "refused (controller_mismatch)" execute --approval "$tmp/arm_a.json" --sim "$tmp/book.json" --view "$tmp/view.pcd"
controller ok arm-B
run 2 "says it is 'arm-B'" execute --approval "$tmp/arm_a.json" --bridge "$port" --view "$tmp/view.pcd" --token s3cret
wait
[ -s "$tmp/port.after" ] && fail "the client sent arm-B more than the hello"
controller ok arm-A three_finger
run 2 "refused (hand_mismatch)" execute --approval "$tmp/arm_a.json" --bridge "$port" --view "$tmp/view.pcd" --token s3cret
wait
controller ok arm-A
run 0 "('arm-A'): succeeded" execute --approval "$tmp/arm_a.json" --bridge "$port" --view "$tmp/view.pcd" --token s3cret
wait
[ "$(events refusal controller_mismatch)" = 2 ] && [ "$(events refusal hand_mismatch)" = 1 ] ||
  fail "the controller refusals are not in the audit log"
python3 -c "import json,sys; j=[json.loads(l) for l in open(sys.argv[1])][-1]; sys.exit(0 if j['event']=='execution' and j['controller_id']=='arm-A' else 1)" \
  "$tmp/audit.jsonl" || fail "the execution line does not name the controller arm-A"
run 2 "--allow-remote" execute --approval "$tmp/ok.json" --bridge 192.0.2.1:7000 --view "$tmp/view.pcd" --token t
run 2 "GENGRASP_BRIDGE_TOKEN" execute --approval "$tmp/ok.json" --bridge 7000 --view "$tmp/view.pcd"
run 2 "port" execute --approval "$tmp/ok.json" --bridge "127.0.0.1:" --view "$tmp/view.pcd" --token t
[ "$(events execution_failed)" = 2 ] || fail "expected 2 execution_failed lines, found $(events execution_failed)"
[ "$(events execution)" = 3 ] || fail "expected 3 executions (sim, bridge twice), found $(events execution)"
grep -q "s3cret" "$tmp/audit.jsonl" && fail "the token was written to the audit log"

[ "$fails" -eq 0 ] && echo "gate_cli: all checks passed"
exit $((fails > 0))
