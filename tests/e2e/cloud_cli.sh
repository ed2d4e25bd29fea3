#!/usr/bin/env bash
# End-to-end: `gengrasp cloud inspect | convert` on the real scan and on bad inputs.
# Usage: cloud_cli.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2; shared=${GENGRASP_SHARED_DIR:-$3}  # the environment overrides the configured folder
scan="$shared/assets/scans/milk_cartoon_all_small_clorox.pcd"
ws="-0.6,-0.5,0.4,0.6,0.3,1.2"
# The checks of the real scan (third-party data) run only where it is; the rest always.
have_scan=0; [ -f "$scan" ] && have_scan=1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"

# expect CODE NEEDLE -- ARGS...: exit code CODE and NEEDLE in stdout+stderr (lib/common.sh's run).
expect() { local code=$1 needle=$2; shift 3; run "$code" "$needle" "$@"; }

# check PYTHON_EXPR: evaluated with j = the JSON in $tmp/out.
check() { check_json "$tmp/out" "$1"; }

if [ "$have_scan" -eq 1 ]; then
# The real scan: organised, NaNs, extent in metres.
expect 0 '"points"' -- cloud inspect "$scan" --json
check 'j["points"] == 307200 and 200000 < j["finite"] < 307200 and j["nan"] == j["points"] - j["finite"]'
check 'j["organised"] and j["width"] == 640 and j["height"] == 480'
check 'len(j["extent"]) == 3 and all(0.1 < e < 5 for e in j["extent"])'

# Segmenting: the table goes, the object cluster stays, inside the workspace.
expect 0 '"object"' -- cloud inspect "$scan" --segment --workspace "$ws" --json
check 'j["object"]["points"] > 1000 and j["object"]["plane_inliers"] > 100000'
check 'all(lo < c < hi for c, lo, hi in zip(j["object"]["centroid"], [-0.6, -0.5, 0.4], [0.6, 0.3, 1.2]))'
check 'all(0.03 < e < 0.35 for e in j["object"]["extent"]) and j["object"]["clusters"] >= 3'
check 'j["object"]["normals"] > 0.95 * j["object"]["points"]'
check 'abs(j["object"]["curvature"]["k1"]["median"]) < 200'
expect 0 'curvature' -- cloud inspect "$scan" --segment --workspace "$ws" --descriptor fpfh --save-object "$tmp/object.pcd"
expect 0 '"points"' -- cloud inspect "$tmp/object.pcd" --json
check 'j["points"] > 1000 and j["finite"] == j["points"]'
expect 0 'NaN' -- cloud inspect "$scan"

# Conversions round-trip; a millimetre copy is refused, naming --scale, and accepted with it.
expect 0 'wrote' -- cloud convert "$scan" "$tmp/ascii.pcd" --encoding ascii
expect 0 '"finite"' -- cloud inspect "$tmp/ascii.pcd" --json
check 'j["points"] == 307200 and 200000 < j["finite"]'
expect 0 'wrote' -- cloud convert "$scan" "$tmp/mm.pcd" --scale 1000 --encoding binary_compressed
expect 2 '--scale' -- cloud inspect "$tmp/mm.pcd"
expect 2 'millimetres' -- cloud inspect "$tmp/mm.pcd" --segment
expect 0 '"object"' -- cloud inspect "$tmp/mm.pcd" --scale 0.001 --segment --workspace "$ws" --json
check 'j["object"]["points"] > 1000'
fi

# Bad inputs: a clear message and exit code 2, never a crash.
expect 2 'no such file' -- cloud inspect "$tmp/missing.pcd"
if [ "$have_scan" -eq 1 ]; then
  head -c 1000000 "$scan" > "$tmp/truncated.pcd"
  expect 2 'truncated' -- cloud inspect "$tmp/truncated.pcd"
fi
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n' > "$tmp/empty.pcd"
expect 2 'no points' -- cloud inspect "$tmp/empty.pcd"
{ printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n'
  printf 'nan nan nan\nnan nan nan\nnan nan nan\n'; } > "$tmp/nan.pcd"
expect 2 'NaN' -- cloud inspect "$tmp/nan.pcd"
{ printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 5\nHEIGHT 1\nPOINTS 5\nDATA ascii\n'
  for i in 1 2 3 4 5; do echo "0.00$i 0 0.5"; done; } > "$tmp/few.pcd"
expect 0 '"points": 5' -- cloud inspect "$tmp/few.pcd" --json
expect 2 'no cluster of at least' -- cloud inspect "$tmp/few.pcd" --segment --no-plane
expect 2 'neighbours' -- cloud inspect "$tmp/few.pcd" --segment --no-plane --min-cluster 1
if [ "$have_scan" -eq 1 ]; then
  expect 2 '--workspace' -- cloud inspect "$scan" --segment --workspace 1,2,3
  expect 2 'workspace box' -- cloud inspect "$scan" --segment --workspace 5,5,5,6,6,6
fi
echo "not a cloud" > "$tmp/x.xyz"
expect 2 'unknown point cloud format' -- cloud inspect "$tmp/x.xyz"

# A 16-bit depth PNG: refused without intrinsics, back-projected with them.
python3 - "$tmp/depth.png" <<'PY'
import struct, sys, zlib
w, h = 8, 6
rows = b"".join(b"\x00" + b"".join(struct.pack(">H", 800 + 10 * u + v) for u in range(w)) for v in range(h))
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 0, 0, 0, 0)) \
    + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
expect 2 'intrinsics' -- cloud inspect "$tmp/depth.png"
expect 0 '"points": 48' -- cloud inspect "$tmp/depth.png" --intrinsics 525,525,3.5,2.5 --json
check 'j["finite"] == 48 and j["organised"] and 0.79 < j["min"][2] < 0.81'
echo '{"fx": 525, "fy": 525, "cx": 3.5, "cy": 2.5}' > "$tmp/depth.camera.json"
echo '{"X_WC": [0, 0, 1, 1, 0, 0, 0]}' > "$tmp/depth.pose.json"
expect 0 '"points": 48' -- cloud inspect "$tmp/depth.png" --json
check '1.79 < j["min"][2] < 1.81 and abs(j["X_WC"][2] - 1) < 1e-9'

if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
if [ "$have_scan" -eq 0 ]; then echo "skip: the checks of the real scan need $scan (third-party data, not here)"; exit 77; fi
echo "cloud CLI: all checks passed"
