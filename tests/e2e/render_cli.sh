#!/usr/bin/env bash
# e2e: `gengrasp render` writes real, deterministic PNGs with no display.
# Usage: bash render_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2; shared=${GENGRASP_SHARED_DIR:-$3}  # the environment overrides the configured folder
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
unset DISPLAY WAYLAND_DISPLAY
. "$src/tests/e2e/lib/common.sh"  # fail, run, check_json: one copy for every script

png="$src/tests/e2e/lib/png.py"  # PNG size, coverage, comparison: one copy for every script

# The program must not link libOSMesa or libGL: libOSMesa is dlopen'ed.
if ldd "$exe" | grep -E 'libOSMesa|libGL\.so'; then fail "gengrasp links the libraries above"; fi

# Built-in scene: written, right size, not blank, the same as the snapshot golden.
"$exe" render scene-test -o "$tmp/a.png" --size 320x240 > "$tmp/out.txt" 2>&1 || fail "scene-test: $(cat "$tmp/out.txt")"
read -r w h frac < <(png_info "$tmp/a.png")
[ "$w" = 320 ] && [ "$h" = 240 ] || fail "scene-test size ${w}x${h}, want 320x240"
python3 -c "import sys; sys.exit(0 if $frac > 0.1 else 1)" || fail "scene-test image is blank ($frac)"
match=$(python3 "$png" compare "$tmp/a.png" "$src/screenshots/scene_test.png")
python3 -c "import sys; sys.exit(0 if ${match% *} >= 0.995 else 1)" ||
  fail "scene-test matches screenshots/scene_test.png on only $match of pixels"

# Same inputs, same bytes.
"$exe" render scene-test -o "$tmp/b.png" --size 320x240 > /dev/null 2>&1
cmp -s "$tmp/a.png" "$tmp/b.png" || fail "two renders of the same scene differ"

# --size and --camera are obeyed.
"$exe" render scene-test -o "$tmp/c.png" --size 200x100 --camera 0,0.6,0.3,0,0,0.05 > /dev/null 2>&1 ||
  fail "scene-test with --camera failed"
read -r w h frac < <(png_info "$tmp/c.png")
[ "$w" = 200 ] && [ "$h" = 100 ] || fail "--size 200x100 gave ${w}x${h}"

# Bad options are input errors (exit 2) that name the option.
"$exe" render scene-test -o "$tmp/d.png" --size 10 > "$tmp/err.txt" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- '--size' "$tmp/err.txt" || fail "--size 10: exit $rc, $(cat "$tmp/err.txt")"
"$exe" render scene-test -o "$tmp/d.png" --camera 1,2,3 > "$tmp/err.txt" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- '--camera' "$tmp/err.txt" || fail "--camera 1,2,3: exit $rc, $(cat "$tmp/err.txt")"

# A hand posed by forward kinematics (shared Allegro hand), when present.
urdf="$shared/assets/hands/allegro_right/allegro_hand_right.urdf"
if [ -f "$urdf" ]; then
  "$exe" render hand "$urdf" --joints joint_1.0=0.8,joint_2.0=0.8 -o "$tmp/hand.png" --size 320x240 \
    > "$tmp/out.txt" 2>&1 || fail "render hand: $(cat "$tmp/out.txt")"
  read -r w h frac < <(png_info "$tmp/hand.png")
  python3 -c "import sys; sys.exit(0 if $frac > 0.05 else 1)" || fail "hand image is blank ($frac)"
  "$exe" render hand "$urdf" --joints joint_1.0=0 -o "$tmp/hand0.png" --size 320x240 > /dev/null 2>&1
  cmp -s "$tmp/hand.png" "$tmp/hand0.png" && fail "the joint values do not change the hand picture"
  "$exe" render hand "$urdf" --joints nope=1 -o "$tmp/x.png" > "$tmp/err.txt" 2>&1; rc=$?
  [ $rc -eq 2 ] && grep -q nope "$tmp/err.txt" || fail "unknown joint: exit $rc, $(cat "$tmp/err.txt")"
else
  echo "skip: no $urdf"
fi
"$exe" render hand "$tmp/missing.urdf" -o "$tmp/x.png" > "$tmp/err.txt" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "missing URDF: exit $rc, $(cat "$tmp/err.txt")"

# A captured view coloured by height, when present.
scan="$shared/assets/scans/milk_cartoon_all_small_clorox.pcd"
if [ -f "$scan" ]; then
  "$exe" render cloud "$scan" -o "$tmp/cloud.png" --size 320x240 > "$tmp/out.txt" 2>&1 ||
    fail "render cloud: $(cat "$tmp/out.txt")"
  read -r w h frac < <(png_info "$tmp/cloud.png")
  python3 -c "import sys; sys.exit(0 if $frac > 0.1 else 1)" || fail "cloud image is blank ($frac)"
  # The scan has rgba: drawn in its colours by default, by height on request (another picture).
  "$exe" render cloud "$scan" -o "$tmp/cloud_h.png" --size 320x240 --colour height > "$tmp/out.txt" 2>&1 ||
    fail "render cloud --colour height: $(cat "$tmp/out.txt")"
  cmp -s "$tmp/cloud.png" "$tmp/cloud_h.png" && fail "--colour height drew the same picture as the file's colours"
else
  echo "skip: no $scan"
fi
"$exe" render cloud "$tmp/missing.pcd" -o "$tmp/x.png" > "$tmp/err.txt" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "missing cloud: exit $rc, $(cat "$tmp/err.txt")"

[ $fails -eq 0 ] && echo "render CLI: all checks passed"
exit $((fails > 0))
