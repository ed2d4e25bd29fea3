#!/usr/bin/env bash
# End-to-end: the flags every command takes (README, "Common flags"). Every command has --json and
# --quiet; with --json stdout is one JSON object and nothing else; with --quiet a command that
# writes files prints nothing at all; progress goes to stderr, silent when piped unless --progress
# (and never with --quiet), present on a terminal; a misspelt flag or command exits 2 naming it;
# `plan` without -o or --json is refused before any work.
# Usage: bash common_flags.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export GENGRASP_APPROVAL_KEY="$tmp/key"
unset DISPLAY WAYLAND_DISPLAY
. "$src/tests/e2e/lib/common.sh"  # fail, run, check_json: one copy for every script

# json NAME ARGS...: exits 0 (or 1 where NAME starts with "ok1-": a trial that did not lift) and
# stdout, kept as $tmp/NAME.json, is exactly one JSON object; stderr is kept as $tmp/NAME.err.
json() {
  local name=$1; shift
  "$exe" "$@" --json >"$tmp/$name.json" 2>"$tmp/$name.err"; local rc=$?
  if [ "$rc" -ne 0 ] && ! { [ "$rc" -eq 1 ] && [[ $name == ok1-* ]]; }; then
    fail "gengrasp $* --json exited $rc: $(head -c 400 "$tmp/$name.err")"
  fi
  python3 -c 'import json, sys; j = json.load(sys.stdin); assert isinstance(j, dict), type(j)' <"$tmp/$name.json" \
    || fail "gengrasp $* --json: stdout is not one JSON object: $(head -c 300 "$tmp/$name.json")"
}

# check NAME EXPR: a Python expression over j, the JSON of json NAME.
check() {
  python3 - "$tmp/$1.json" "$2" <<'PY' || fail "check failed on $1: $2"
import json, sys
j = json.load(open(sys.argv[1]))
if not eval(sys.argv[2]):
    print(json.dumps(j, indent=1)[:1500]); sys.exit(1)
PY
}

# quiet ARGS...: exits 0 with nothing on stdout and nothing on stderr.
quiet() {
  "$exe" "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  [ "$rc" -eq 0 ] || fail "gengrasp $* exited $rc: $(head -c 400 "$tmp/err")"
  [ -s "$tmp/out" ] && fail "gengrasp $*: printed on stdout: $(head -c 300 "$tmp/out")"
  [ -s "$tmp/err" ] && fail "gengrasp $*: printed on stderr: $(head -c 300 "$tmp/err")"
}

# has FILE NEEDLE / lacks FILE NEEDLE: what a run's stderr (or stdout) holds.
has() { grep -q -F -- "$2" "$1" || fail "$1 lacks '$2': $(head -c 300 "$1")"; }
lacks() { ! grep -q -F -- "$2" "$1" || fail "$1 has '$2': $(head -c 300 "$1")"; }

# 1. Every command (found through --help) takes --json and --quiet (and those with long steps
#    --progress), and a misspelt flag exits 2 naming it, even where a required argument is missing.
python3 - "$exe" <<'PY' || fail "the commands' --json, --quiet or misspelt-flag message (above)"
import subprocess, sys
exe, bad, leaves = sys.argv[1], [], 0
def walk(path):
    global leaves
    text = subprocess.run([exe, *path, "--help"], capture_output=True, text=True).stdout
    subs, inside = [], False
    for line in text.splitlines():
        if line.startswith("Subcommands:"): inside = True; continue
        if inside and line.startswith("  ") and line.split(): subs.append(line.split()[0])
        elif inside and line.strip(): inside = False
    if not subs or path == ["experiment"]:  # experiment runs, and has merge and report
        leaves += 1
        name = " ".join(["gengrasp", *path])
        long_steps = path in (["demo"], ["train"], ["plan"], ["evaluate"], ["experiment"])
        for flag in ("--json", "--quiet") + (("--progress",) if long_steps else ()):
            if not any(l.split()[:1] == [flag] for l in text.splitlines()): bad.append(name + " has no " + flag)
        r = subprocess.run([exe, *path, "--jsno"], capture_output=True, text=True)
        want = name + ": error: unknown option '--jsno'; did you mean --json?"
        if r.returncode != 2 or want not in r.stderr: bad.append("%s --jsno: exit %d, %r" % (name, r.returncode, r.stderr))
    for s in subs: walk(path + [s])
walk([])
if leaves < 30: bad.append("found only %d commands" % leaves)
print("\n".join(bad))
sys.exit(1 if bad else 0)
PY
run 2 "gengrasp plan: error: unknown option '--modle'; did you mean --model?" plan --modle m.ggm --cloud v.pcd -o g.json
run 2 "gengrasp cloud: error: unknown command 'inspct'; did you mean inspect?" cloud inspct v.pcd
run 2 "gengrasp: error: unknown command 'plam'; did you mean plan?" plam
run 2 "unexpected argument 'extra'" model info m.ggm extra
# plan without -o or --json: refused before anything is read (the files are not there).
run 2 "give -o GRASPS.json or --json" plan --model "$tmp/none.ggm" --cloud "$tmp/none.pcd"
lacks "$tmp/err" "none.ggm"

demos=$src/assets/demos
small=(--set initial_grasps=600 --set annealing.steps=30 --set 'annealing.selection_steps=[1,8]' --set query.kernels=1000)
ball=$src/assets/scenes/ball.json

# 2. train: piped, no progress; --progress: a line per demonstration on stderr; --quiet wins.
json train train "$demos/pinch" "$demos/power-tube" -o "$tmp/m.ggm"
check train "j['output'] == '$tmp/m.ggm' and len(j['demonstrations']) == 2 and 'stage_time_s' in j"
lacks "$tmp/train.err" "train:"
run 0 "wrote $tmp/m2.ggm" train "$demos/pinch" "$demos/power-tube" -o "$tmp/m2.ggm" --progress
has "$tmp/err" "train: grasp 1/2"
lacks "$tmp/out" "train: grasp"
quiet train "$demos/pinch" "$demos/power-tube" -o "$tmp/m3.ggm" --quiet --progress
json model model info "$tmp/m.ggm"
check model "len(j['prototypes']) > 0"
run 0 "demonstrations: 2" model info "$tmp/m.ggm" --quiet  # the report is the result

# 3. A view, the cloud commands and render.
json capture sim capture "$ball" -o "$tmp/view.pcd"
check capture "j['out'] == '$tmp/view.pcd' and j['finite_points'] > 0"
quiet sim capture "$ball" -o "$tmp/view2.pcd" --quiet
json inspect cloud inspect "$tmp/view.pcd" --segment
check inspect "j['points'] > 0 and j['object']['points'] > 0"
json convert cloud convert "$tmp/view.pcd" "$tmp/ascii.pcd" --encoding ascii
check convert "j['out'] == '$tmp/ascii.pcd' and j['points'] > 0 and j['encoding'] == 'ascii'"
quiet cloud convert "$tmp/view.pcd" "$tmp/ascii2.pcd" --quiet
urdf=$src/assets/hands/five_finger/five_finger.urdf
json render render hand "$urdf" --size 160x120 --supersample 1 -o "$tmp/hand.png"
check render "j['kind'] == 'hand' and j['out'] == '$tmp/hand.png' and (j['width'], j['height']) == (160, 120)"
quiet render hand "$urdf" --size 160x120 --supersample 1 -o "$tmp/hand2.png" --quiet
json hand hand info "$urdf"
check hand "j['dof'] > 0"

# 4. plan: piped, no progress; --progress on stderr (stdout still only the JSON); --quiet wins;
#    on a terminal progress shows by itself.
json plan plan --model "$tmp/m.ggm" --cloud "$tmp/view.pcd" "${small[@]}"
check plan "j['candidates'][0]['rank'] == 1"
lacks "$tmp/plan.err" "plan:"
json plan_progress plan --model "$tmp/m.ggm" --cloud "$tmp/view.pcd" "${small[@]}" -o "$tmp/grasps.json" --progress
has "$tmp/plan_progress.err" "plan: query densities"
has "$tmp/plan_progress.err" "plan: optimisation"
quiet plan --model "$tmp/m.ggm" --cloud "$tmp/view.pcd" "${small[@]}" -o "$tmp/grasps2.json" --quiet --progress
[ -s "$tmp/grasps2.json" ] || fail "plan --quiet wrote no GRASPS.json"
if script -qec true /dev/null >/dev/null 2>&1; then
  script -qec "'$exe' plan --model '$tmp/m.ggm' --cloud '$tmp/view.pcd' ${small[*]@Q} -o '$tmp/grasps3.json' >/dev/null" \
    /dev/null >"$tmp/tty" 2>&1 </dev/null || fail "plan on a terminal failed: $(head -c 300 "$tmp/tty")"
  has "$tmp/tty" "plan: query densities"
else
  echo "note: no script(1); progress on a terminal not checked"
fi

# 5. sim trial, approve, execute.
json ok1-trial sim trial "$ball" "$tmp/grasps.json" --rank 1 --no-pushes
check ok1-trial "'lift_success' in j"
json approve approve "$tmp/grasps.json" --rank 1 --view "$tmp/view.pcd" -o "$tmp/approval.json" --operator tester
check approve "j['approval'] == '$tmp/approval.json'"
quiet approve "$tmp/grasps.json" --rank 1 --view "$tmp/view.pcd" -o "$tmp/approval.json" --operator tester --force --quiet
json ok1-execute execute --approval "$tmp/approval.json" --sim "$ball" --view "$tmp/view.pcd" --no-pushes
check ok1-execute "'lift_success' in j"

# 6. teach.
python3 - "$demos/power-box.json" "$tmp/spec.json" <<'PY'
import json, os, sys
s = json.load(open(sys.argv[1]))
for k in ("scene", "hand"):
    s[k] = os.path.normpath(os.path.join(os.path.dirname(sys.argv[1]), s[k]))
json.dump(s, open(sys.argv[2], "w"))
PY
json ok1-teach teach "$tmp/spec.json" -o "$tmp/taught" --no-trial
check ok1-teach "j['views'] > 0"
quiet teach "$tmp/spec.json" -o "$tmp/taught2" --no-trial --quiet

# 7. evaluate: stdout is the report -o writes; progress per case with --progress only;
#    --quiet with the results going nowhere is refused before any work.
json evaluate evaluate --model "$tmp/m.ggm" "$ball" "${small[@]}" -o "$tmp/eval.json"
cmp -s <(python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1])), sort_keys=True))' "$tmp/evaluate.json") \
       <(python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1])), sort_keys=True))' "$tmp/eval.json") \
  || fail "evaluate --json printed another report than -o wrote"
check evaluate "j['summary']['scenes'] == 1"
lacks "$tmp/evaluate.err" "evaluate:"
run 0 "best grasp lifted" evaluate --model "$tmp/m.ggm" "$ball" "${small[@]}" --progress
has "$tmp/err" "evaluate: [1/1] ball:"
lacks "$tmp/out" "evaluate: ["
quiet evaluate --model "$tmp/m.ggm" "$ball" "${small[@]}" -o "$tmp/eval2.json" --quiet --progress
run 2 "--quiet with neither -o REPORT.json, --json nor --learn DIR" evaluate --model "$tmp/m.ggm" "$ball" --quiet

# 8. experiment, experiment report, experiment merge (three trials: A4 on the first five).
study=(--testset "$src/tests/data/study/mini.json" --variants A4 --train 5 --physics-check 0 --no-pictures "${small[@]}")
json experiment experiment "${study[@]}" -o "$tmp/study"
check experiment "j['trials'] == 3 and j['out'] == '$tmp/study' and [r['condition'] for r in j['testsets']['mini']['table7']] == ['A4(5)']"
lacks "$tmp/experiment.err" "experiment: ["
quiet experiment "${study[@]}" -o "$tmp/study" --quiet  # reuses the trials
json report experiment report "$tmp/study"
check report "j['report_json'] == '$tmp/study/report.json' and j['testsets']['mini']['table7'][0]['trials'] == 3"
quiet experiment report "$tmp/study" --quiet
json merge experiment merge "$tmp/study" -o "$tmp/merged"
check merge "j['out'] == '$tmp/merged' and j['testsets']['mini']['table7'][0]['trials'] == 3"

# 9. demo (small): the report it writes, with where it is; --quiet prints nothing.
demo=(--initial-grasps 600 --steps 30 --physics-check 1)
json ok1-demo demo --out "$tmp/demo" "${demo[@]}"
check ok1-demo "j['report'] == '$tmp/demo/report.json' and j['model']['train_s'] > 0 and 'timing_s' in j['plan'] and 'trial' in j"
python3 -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); b.pop("report"); assert a == b' \
  "$tmp/demo/report.json" "$tmp/ok1-demo.json" || fail "demo --json is not its report.json"
quiet demo --out "$tmp/demo2" "${demo[@]}" --quiet

[ "$fails" -eq 0 ] && echo "common_flags: all passed" || { echo "common_flags: $fails failure(s)"; exit 1; }
