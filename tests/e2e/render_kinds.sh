#!/usr/bin/env bash
# e2e: `gengrasp render demo|receptive-field|clusters|query|candidates` on a tiny
# synthetic world made here (a two-finger gripper on a 6 cm cube standing on a
# table, two demonstrations seen from two sides), trained with `gengrasp train`.
# Usage: bash render_kinds.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
unset DISPLAY WAYLAND_DISPLAY
. "$src/tests/e2e/lib/common.sh"  # fail, run, check_json: one copy for every script

# The world: URDF, views (ASCII PCD, points in the world, VIEWPOINT = camera), demonstrations.
python3 - "$tmp" <<'PY'
import json, math, os, sys
root = sys.argv[1]
os.makedirs(root + '/hands', exist_ok=True)
open(root + '/hands/gripper.urdf', 'w').write('''<robot name="gripper">
  <link name="palm"><collision><geometry><box size="0.08 0.04 0.02"/></geometry></collision></link>
  <link name="finger_a"><collision><origin xyz="0 0 -0.03"/><geometry><box size="0.01 0.02 0.06"/></geometry></collision></link>
  <link name="finger_b"><collision><origin xyz="0 0 -0.03"/><geometry><box size="0.01 0.02 0.06"/></geometry></collision></link>
  <joint name="ja" type="prismatic"><parent link="palm"/><child link="finger_a"/>
    <origin xyz="0.045 0 -0.01"/><axis xyz="-1 0 0"/><limit lower="0" upper="0.03" effort="10" velocity="1"/></joint>
  <joint name="jb" type="prismatic"><parent link="palm"/><child link="finger_b"/>
    <origin xyz="-0.045 0 -0.01"/><axis xyz="1 0 0"/><limit lower="0" upper="0.03" effort="10" velocity="1"/></joint>
</robot>
''')
def view(cam, s=0.003):
    h, pts, n = 0.03, [], int(round(0.06 / s))
    for face in range(6):
        ax, sign = face // 2, (1 if face % 2 else -1)
        for i in range(n + 1):
            for j in range(n + 1):
                p = [0.0, 0.0, 0.0]
                p[ax] = sign * h
                p[(ax + 1) % 3] = -h + i * s
                p[(ax + 2) % 3] = -h + j * s
                p[2] += h
                nrm = [0.0, 0.0, 0.0]; nrm[ax] = sign
                if sum(nrm[k] * (cam[k] - p[k]) for k in range(3)) > 0:
                    pts.append(p)
    x = -0.15
    while x <= 0.15:
        y = -0.15
        while y <= 0.15:
            if abs(x) > 0.031 or abs(y) > 0.031: pts.append([x, y, 0.0])
            y += s
        x += s
    return pts
def write_pcd(path, pts, cam):
    with open(path, 'w') as f:
        f.write('VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n')
        f.write('WIDTH %d\nHEIGHT 1\nVIEWPOINT %g %g %g 1 0 0 0\nPOINTS %d\nDATA ascii\n' % (len(pts), cam[0], cam[1], cam[2], len(pts)))
        for p in pts: f.write('%.5f %.5f %.5f\n' % tuple(p))
cams = [(0.4, 0.3, 0.4), (-0.4, -0.3, 0.4)]
for g in range(2):
    d = root + '/demos/cube-%d' % g
    os.makedirs(d, exist_ok=True)
    yaw = g * math.pi / 2
    q = [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]
    views = []
    for v, cam in enumerate(cams):
        write_pcd(d + '/view%d.pcd' % v, view(cam), cam)
        views.append({'cloud': 'view%d.pcd' % v})
    json.dump({'format': 'gengrasp-demonstration', 'version': 1, 'name': 'cube-%d' % g,
               'hand': {'urdf': '../../hands/gripper.urdf'}, 'object': {'name': 'cube'},
               'trajectory': [{'wrist': {'p': [0, 0, 0.12], 'q': q}, 'joints': {'ja': 0.0, 'jb': 0.0}},
                              {'wrist': {'p': [0, 0, 0.07], 'q': q}, 'joints': {'ja': 0.01, 'jb': 0.01}}],
               'approach_index': 0, 'views': views}, open(d + '/demonstration.json', 'w'), indent=1)
write_pcd(root + '/test.pcd', view(cams[0]), cams[0])
cands = []
for r in range(5):
    yaw = 0.35 * r
    cands.append({'rank': r + 1, 'log_likelihood': -3.5 - 2.25 * r,
                  'wrist': {'p': [0.01 * r, -0.005 * r, 0.07 + 0.012 * r], 'q': [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]},
                  'joints': {'ja': 0.01 - 0.002 * r, 'jb': 0.01}})
json.dump({'format': 'gengrasp-grasps', 'version': 1, 'candidates': cands,
           'hand': {'urdf': 'hands/gripper.urdf'}, 'cloud': {'path': 'test.pcd'}},
          open(root + '/GRASPS.json', 'w'), indent=1)
PY
[ -f "$tmp/GRASPS.json" ] || { echo "FAIL: could not make the world"; exit 1; }

# PNG size and fraction of pixels that are not the background (tests/e2e/lib/png.py).
# render KIND ARGS... : writes $tmp/KIND.png at 320x240 and checks it is not blank.
check() {
  local kind=$1; shift
  "$exe" render "$kind" "$@" -o "$tmp/$kind.png" --size 320x240 > "$tmp/out.txt" 2>&1 ||
    { fail "render $kind: $(cat "$tmp/out.txt")"; return; }
  read -r w h frac < <(png_info "$tmp/$kind.png")
  [ "$w" = 320 ] && [ "$h" = 240 ] || fail "render $kind: size ${w}x${h}"
  python3 -c "import sys; sys.exit(0 if $frac > 0.03 else 1)" || fail "render $kind: image is blank ($frac)"
}
# expect_input_error TEXT ARGS...: exit 2 with TEXT in the message.
expect_input_error() {
  local text=$1; shift
  "$exe" render "$@" -o "$tmp/x.png" > "$tmp/err.txt" 2>&1; local rc=$?
  [ $rc -eq 2 ] && grep -q -- "$text" "$tmp/err.txt" || fail "render $*: exit $rc, $(cat "$tmp/err.txt")"
}

"$exe" train "$tmp/demos" -o "$tmp/model.ggm" --set selection.zeta=1 --threads 2 > "$tmp/train.txt" 2>&1 ||
  fail "train: $(cat "$tmp/train.txt")"

check demo "$tmp/demos/cube-0" --view 1
check receptive-field "$tmp/demos/cube-0" --link finger_a
check candidates "$tmp/GRASPS.json" --count 2
if [ -f "$tmp/model.ggm" ]; then
  check clusters "$tmp/model.ggm"
  check query "$tmp/model.ggm" "$tmp/test.pcd" --link finger_b --kernels 300
  expect_input_error --cluster clusters "$tmp/model.ggm" --cluster 999
  expect_input_error --link query "$tmp/model.ggm" "$tmp/test.pcd" --link nope --kernels 10
fi

# Same inputs, same bytes; another view, another picture.
"$exe" render demo "$tmp/demos/cube-0" --view 1 -o "$tmp/again.png" --size 320x240 > /dev/null 2>&1
cmp -s "$tmp/demo.png" "$tmp/again.png" || fail "two renders of the same demonstration differ"
"$exe" render demo "$tmp/demos/cube-0" --view 0 -o "$tmp/view0.png" --size 320x240 > /dev/null 2>&1
cmp -s "$tmp/demo.png" "$tmp/view0.png" && fail "views 0 and 1 give the same picture"

# Input errors (exit 2) name what is wrong.
expect_input_error --view demo "$tmp/demos/cube-0" --view 7
expect_input_error finger_a receptive-field "$tmp/demos/cube-0" --link thumb
expect_input_error missing.json candidates "$tmp/missing.json"

[ $fails -eq 0 ] && echo "render kinds: all checks passed"
exit $((fails > 0))
