#!/usr/bin/env bash
# End-to-end: `gengrasp teach` on a bundled spec, a spec whose grasp does not lift (exit 1 unless
# --keep) and a closing target outside the joint limits (exit 2 naming the joint).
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

[ "$fails" -eq 0 ] && echo "teach_cli: all passed" || { echo "teach_cli: $fails failure(s)"; exit 1; }
