# Helpers the end-to-end scripts share (sourced after $exe and $tmp are set).
# Each failure is counted, not fatal, so a script reports every one; it ends
# with `exit $((fails > 0))` or its own summary.
fails=0
e2e_lib=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# run CODE NEEDLE ARGS...: gengrasp ARGS exits CODE and says NEEDLE (stdout or stderr);
# its output stays in $tmp/out and $tmp/err.
run() {
  local code=$1 needle=$2; shift 2
  "$exe" "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  [ "$rc" -eq "$code" ] || fail "gengrasp $* exited $rc, expected $code: $(head -c 600 "$tmp/err")"
  grep -q -F -- "$needle" "$tmp/out" "$tmp/err" || fail "gengrasp $* did not say '$needle': $(head -c 400 "$tmp/out" "$tmp/err")"
}

# png_info PNG: "WIDTH HEIGHT FOREGROUND_FRACTION" (lib/png.py).
png_info() { python3 "$e2e_lib/png.py" info "$1"; }

# check_json FILE EXPR: the Python expression EXPR holds of the JSON document j in FILE.
check_json() {
  python3 - "$1" "$2" <<'PY' || fail "check failed: $2"
import json, sys
j = json.load(open(sys.argv[1]))
if not eval(sys.argv[2]):
    print(json.dumps(j, indent=1)[:2000]); sys.exit(1)
PY
}
