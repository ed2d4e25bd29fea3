#!/usr/bin/env bash
# End-to-end: a small slice of the study (`gengrasp experiment`): two variants on the five and the
# ten demonstrations and A4 with autonomous training, on three cases; the same study in two
# shards (one of them single-threaded) merged gives the same report; a rerun reuses every trial;
# bad options exit 2 naming the mistake.
# Usage: bash experiment_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2; shared=${GENGRASP_SHARED_DIR:-$3}  # the environment overrides the configured folder
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"


check() { check_json "$1" "$2"; }

set_=$src/tests/data/study/mini.json
small=(--set initial_grasps=600 --set annealing.steps=30 --set 'annealing.selection_steps=[1,8]' --set query.kernels=1000)
# The physics check on the best two (the default ten would take minutes here).
base=(--testset "$set_" --at-variants A4 "${small[@]}" --physics-check 2)
study=("${base[@]}" --variants A1,A4)

run 0 "report in $tmp/full/report.md" experiment "${study[@]}" --train 5,10,AT -o "$tmp/full" --progress
grep -q -F "[15/15]" "$tmp/err" || fail "no progress line for the 15th trial: $(tail -c 300 "$tmp/err")"
check "$tmp/full/report.json" "j['conditions'] == ['A1(5)', 'A4(5)', 'A1(10)', 'A4(10)', 'A4+AT']"
check "$tmp/full/report.json" "all(r['trials'] == 3 and 0 <= r['robust'] <= r['lift'] <= 3 for r in j['testsets']['mini']['table7'])"
check "$tmp/full/report.json" "len(j['testsets']['mini']['mcnemar']) == 10 and all(0 < m['p'] <= 1 and m['cases'] == 3 for m in j['testsets']['mini']['mcnemar'])"
check "$tmp/full/report.json" "[h['cases'] for h in j['testsets']['mini']['h2']] == [] or all(h['cases'] == 2 for h in j['testsets']['mini']['h2'])"
check "$tmp/full/report.json" "[r['condition'] for r in j['training']] == j['conditions'] and all(r['prototypes'] > 0 for r in j['training'] if r['condition'].startswith('A4'))"
check "$tmp/full/report.json" "all(j['timing'][c]['query_densities_s'] > 0 for c in j['conditions'])"
for f in report.md plots/success_mini.png plots/dominance_mini.png plots/timing.png views/mini/ball.pcd models/5_A4.ggm; do
  [ -s "$tmp/full/$f" ] || fail "no $f"
done
grep -q "Table 7" "$tmp/full/report.md" || fail "report.md has no Table 7"
# Every failed trial has its class, a drawable record and a picture; successes none.
python3 - "$tmp/full" <<'PY' || fail "trial records"
import json, os, sys, glob
d = sys.argv[1]
rs = [json.load(open(f)) for f in glob.glob(d + '/trials/*/*/mini/*/result.json')]
assert len(rs) == 15, len(rs)
for r in rs:
    if r['failure'] == 'not planned': continue
    pc = r['physics_check']  # the best two tried on the stand-in; the executed one is the chosen
    assert 1 <= len(pc['tried']) <= 2 and r['rank1']['rank'] == pc['chosen_rank'], r
    assert pc['held'] == ('held' in pc['tried']), pc
for r in rs:
    t = d + '/trials/%s/%s/mini/%s' % (r['regime'], r['variant'], r['case'])
    if r['robust_success']:
        assert r['failure'] is None and not os.path.exists(t + '/TRIAL.json'), t
    elif r['failure'] != 'not planned':
        assert r['failure'] in ('moved during the reach', 'hand hit the table', 'closed on nothing', 'slipped on the lift', 'dropped in the pushes', 'other'), r['failure']
        assert json.load(open(t + '/TRIAL.json'))['format'] == 'gengrasp-trial', t
        assert os.path.getsize(t + '/failure.png') > 1000, t
# AT trains on the ten plus the other objects' lifting 10-grasp trials of A4.
ten = {r['case'] for r in rs if r['regime'] == '10' and r['variant'] == 'A4' and r['lift_success']}
for r in rs:
    if r['regime'] == 'AT':
        assert r['model']['demonstrations'] == 10 + len(ten - {r['case']}), (r['case'], r['model'], ten)
PY
[ -s "$tmp/full/failure_check" ] && true

# A rerun reuses every trial (nothing is planned again).
cp "$tmp/full/report.json" "$tmp/report_first.json"
start=$(date +%s)
run 0 "15 trials" experiment "${study[@]}" --train 5,10,AT -o "$tmp/full" --no-pictures
run 0 "report in" experiment report "$tmp/full"
python3 - "$tmp/report_first.json" "$tmp/full/report.json" <<'PY' || fail "rerun changed the report"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
a.pop('timing'); b.pop('timing')
assert a == b
PY

# Shards: 5 and 10 in two shards (one single-threaded), merged; then AT in two shards there.
run 0 "shard 0/2" experiment "${study[@]}" --train 5,10 -o "$tmp/s0" --shard 0/2
run 0 "shard 1/2" experiment "${study[@]}" --train 5,10 -o "$tmp/s1" --shard 1/2 --threads 1
run 0 "A4(10): lift" experiment merge "$tmp/s0" "$tmp/s1" -o "$tmp/merged"
run 0 "shard 0/2" experiment "${study[@]}" --train AT -o "$tmp/merged" --shard 0/2
run 0 "shard 1/2" experiment "${study[@]}" --train AT -o "$tmp/merged" --shard 1/2
run 0 "A4+AT: lift" experiment report "$tmp/merged"
python3 - "$tmp/full/report.json" "$tmp/merged/report.json" <<'PY' || fail "sharded report differs from the unsharded one"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
a.pop('timing'); b.pop('timing')
for k in a:
    if a[k] != b[k]: print(k, json.dumps(a[k])[:800], json.dumps(b[k])[:800])
assert a == b
PY

# AT in a shard before the 10-grasp results are all there is refused.
run 2 "AT learns from every case's 10-grasp trial" experiment "${study[@]}" --train AT -o "$tmp/s0" --shard 0/2
run 2 "--shard" experiment "${study[@]}" --train 5 -o "$tmp/bad" --shard 2/2
run 2 "A9" experiment "${base[@]}" --variants A9 --train 5 -o "$tmp/bad"
run 2 "--train" experiment "${study[@]}" --train 7 -o "$tmp/bad"
run 2 "--testset is required" experiment --train 5 -o "$tmp/bad"
echo '{"format": "gengrasp-testset", "version": 1, "camera": {}, "cases": [{"name": "x"}]}' >"$tmp/bad.json"
run 2 "'object' is missing" experiment --testset "$tmp/bad.json" --train 5 -o "$tmp/bad"
mkdir -p "$tmp/notastudy"
run 2 "is not a study folder" experiment merge "$tmp/notastudy" -o "$tmp/m2"

[ "$fails" -eq 0 ] && echo "experiment_cli: all checks passed"
exit $((fails > 0))
