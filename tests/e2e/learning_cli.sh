#!/usr/bin/env bash
# End-to-end: train on bundled demonstrations with a report, inspect the model, plan on a simulated
# view of a novel object, evaluate in simulation with autonomous training (--learn), retrain with
# the self-generated demonstration, and bad inputs.
# Usage: bash learning_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2; shared=${GENGRASP_SHARED_DIR:-$3}  # the environment overrides the configured folder
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"

# run CODE NEEDLE ARGS...: exit code CODE and NEEDLE in stdout or stderr.

# check FILE EXPR: a Python expression over j, the JSON in FILE.
check() { check_json "$1" "$2"; }

demos=$src/assets/demos
small=(--set initial_grasps=800 --set annealing.steps=40 --set 'annealing.selection_steps=[1,8]' --set query.kernels=1500)

run 0 "wrote $tmp/m.ggm" train "$demos/pinch" "$demos/power-tube" --variant A4 -o "$tmp/m.ggm" --report "$tmp/report.json"
check "$tmp/report.json" "len(j['kept']) == len(j['distance_matrix']) > 0 and j['affinity_propagation']['converged'] and sorted(i for c in j['clusters'] for i in c['members']) == list(range(len(j['kept'])))"
check "$tmp/report.json" "set(j['views_kept']) == {'pinch', 'power-tube'} and all(m['norm'] >= 0 for m in j['models'])"
run 0 "demonstrations: 2" model info "$tmp/m.ggm"
# --clusters: every kept contact model in one cluster, the exemplar at distance 0, the rest in [0, 1].
run 0 "exemplar" model info "$tmp/m.ggm" --clusters
"$exe" model info "$tmp/m.ggm" --clusters --json >"$tmp/clusters.json" 2>/dev/null
check "$tmp/clusters.json" "sorted(k['model'] for c in j['clusters'] for k in c['members']) == list(range(j['counts']['contact_models'])) and all(c['members'][0]['exemplar'] and c['members'][0]['distance'] == 0 and all(0 <= k['distance'] <= 1 for k in c['members']) for c in j['clusters'])"

run 0 "wrote $tmp/view.pcd" sim capture "$src/assets/scenes/ball.json" -o "$tmp/view.pcd"
# A VIEWPOINT turned away from the points (the inverse pose, say) is warned about, naming the file.
run 0 "wrote" cloud convert "$tmp/view.pcd" "$tmp/ascii.pcd" --encoding ascii
sed 's/^VIEWPOINT \([^ ]*\) \([^ ]*\) \([^ ]*\) .*/VIEWPOINT \1 \2 \3 0.70710678 0 0.70710678 0/' "$tmp/ascii.pcd" > "$tmp/away.pcd"
run 0 "away.pcd: the camera pose (VIEWPOINT) puts every point behind" cloud inspect "$tmp/away.pcd"
run 0 "query densities" plan --model "$tmp/m.ggm" --cloud "$tmp/view.pcd" "${small[@]}" --physics-check 0 -o "$tmp/grasps.json"
check "$tmp/grasps.json" "len(j['candidates']) > 0 and j['candidates'][0]['rank'] == 1 and [t['label'] for t in j['candidates'][0]['trajectory']] == ['pregrasp', 'grasp', 'squeeze']"
# The physics check: the best three tried on a stand-in built from the view; the first that held
# there is rank 1, the other candidates follow in the likelihood's order.
run 0 "physics check:" plan --model "$tmp/m.ggm" --cloud "$tmp/view.pcd" "${small[@]}" --physics-check 3 -o "$tmp/checked.json"
python3 - "$tmp/grasps.json" "$tmp/checked.json" <<'PY' || fail "physics check's GRASPS.json"
import json, sys
plain, checked = (json.load(open(f)) for f in sys.argv[1:3])
pc = checked["physics_check"]
assert pc["candidates"] == 3 and 1 <= len(pc["tried"]) <= 3, pc
assert all(t in ("held", "lifted, not robust", "failed") for t in pc["tried"]), pc
assert pc["held"] == ("held" in pc["tried"]) and pc["proxy_pieces"] > 0 and pc["proxy_mass_kg"] > 0, pc
k = pc["chosen_rank"] - 1
a, b = plain["candidates"], checked["candidates"]
assert [c["rank"] for c in b] == list(range(1, len(b) + 1))
assert b[0]["wrist"] == a[k]["wrist"], "rank 1 is the chosen one"
assert [c["wrist"] for c in b[1:]] == [c["wrist"] for i, c in enumerate(a) if i != k], "the rest keep their order"
PY
run 2 "--physics-check" plan --model "$tmp/m.ggm" --cloud "$tmp/view.pcd" --physics-check 500 -o "$tmp/x.json"
# The plan's GRASPS.json goes straight into a simulated trial.
run 0 '"lift_success"' sim trial "$src/assets/scenes/ball.json" "$tmp/grasps.json" --rank 1 --no-pushes --json
run 2 "has no candidate of rank 99" sim trial "$src/assets/scenes/ball.json" "$tmp/grasps.json" --rank 99
# sim trial takes the hand GRASPS.json names.
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); j['hand']['urdf']='/nowhere/other_hand.urdf'; json.dump(j, open(sys.argv[2],'w'))" \
  "$tmp/grasps.json" "$tmp/other_hand.json"
run 2 "names hand /nowhere/other_hand.urdf" sim trial "$src/assets/scenes/ball.json" "$tmp/other_hand.json"

# Evaluate the bundled ball and can scenes, trying three grasps each; lifting grasps become
# demonstrations. At the paper's settings (about 10 s) the same seeds lift in both scenes (the can
# at rank 1, the ball at rank 3), so the retraining below always runs: a test that finds nothing to
# retrain on fails rather than skipping.
run 0 "best grasp lifted" evaluate --model "$tmp/m.ggm" "$src/assets/scenes/ball.json" "$src/assets/scenes/can_lying.json" \
  --tries 3 --learn "$tmp/self" -o "$tmp/eval.json"
check "$tmp/eval.json" "j['summary']['scenes'] == 2 and all(len(s['trials']) >= 1 for s in j['scenes'])"
check "$tmp/eval.json" "all(('self_demonstration' in s) == (s['first_lift_rank'] is not None) for s in j['scenes'])"
check "$tmp/eval.json" "any(s['first_lift_rank'] is not None for s in j['scenes'])"
n=$(ls -d "$tmp"/self/*/ 2>/dev/null | wc -l)
[ "$n" -ge 1 ] || fail "evaluate --learn wrote no self-generated demonstration"
run 0 "demonstration(s) from" train "$demos/pinch" "$tmp/self" -o "$tmp/m2.ggm"
run 0 "demonstrations: $((n + 1))" model info "$tmp/m2.ggm"

# Every case of a test set, each tried grasp with the terms it was ranked by.
run 0 "best grasp lifted" evaluate --model "$tmp/m.ggm" --testset "$src/tests/data/study/mini.json" "${small[@]}" \
  -o "$tmp/eval_set.json"
check "$tmp/eval_set.json" "j['summary']['scenes'] == 3 and all(s['scene'].split('#')[1] for s in j['scenes'])"
check "$tmp/eval_set.json" "all('log_collision' in t['terms'] and t['terms']['link_terms'] > 0 for s in j['scenes'] for t in s.get('trials', []))"
# With the physics check: what each of the best two did on the stand-in, and what the chosen one does.
run 0 "chosen by the physics check" evaluate --model "$tmp/m.ggm" --testset "$src/tests/data/study/mini.json" \
  "${small[@]}" --tries 2 --physics-check 2 -o "$tmp/eval_checked.json"
check "$tmp/eval_checked.json" "all(len(s['physics_check']['proxy']) == min(2, s['candidates']) and 1 <= s['physics_check']['chosen_rank'] <= 2 and s['physics_check']['lift_success'] == s['trials'][s['physics_check']['chosen_rank'] - 1]['lift_success'] for s in j['scenes'])"
check "$tmp/eval_checked.json" "j['summary']['checked_lifted'] == sum(s['physics_check']['lift_success'] for s in j['scenes'])"

# Bad input.
run 2 "needs a SCENE or a --testset" evaluate --model "$tmp/m.ggm"
run 2 "not a folder of demonstrations" train "$tmp/nowhere" -o "$tmp/x.ggm"
printf 'GGMODEL' > "$tmp/short.ggm"
run 2 "short.ggm" model info "$tmp/short.ggm"
run 2 "short.ggm" evaluate --model "$tmp/short.ggm" "$src/assets/scenes/ball.json"

[ "$fails" -eq 0 ] && echo "learning_cli: all passed" || { echo "learning_cli: $fails failure(s)"; exit 1; }
