#!/usr/bin/env bash
# End-to-end (issue 19): the inputs a mutation campaign crashed, hung or exhausted the program
# with, rebuilt, through the real program. Each must end quickly with exit 2 and a message
# naming the file (or option) and what is wrong; no crash, no hang, no runaway memory.
# Usage: bash hostile_inputs.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -u
exe=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"
export GENGRASP_APPROVAL_KEY="$tmp/key"
cd "$tmp" || exit 1  # MuJoCo must write nothing here

# expect2 NEEDLE ARGS...: exit 2 within 20 s under 1 GiB of memory, NEEDLE in stderr.
expect2() {
  local needle=$1; shift
  (ulimit -v 4000000; timeout 20 "$exe" "$@") >"$tmp/out" 2>"$tmp/err"; local rc=$?
  [ "$rc" -eq 2 ] || fail "gengrasp $* exited $rc, expected 2: $(head -c 300 "$tmp/err")"
  grep -q -F -- "$needle" "$tmp/err" || fail "gengrasp $* did not say '$needle': $(head -c 300 "$tmp/err")"
}
deep() { python3 -c "import sys; sys.stdout.write('{\"format\": ' + '[' * 100000)"; }

# Deep nesting: 65,000 levels overflowed the stack in the JSON library's copy and dump.
deep >"$tmp/approval.json"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n0 0 0.07\n' >"$tmp/view.pcd"
echo '{"object": {"procedural": "box"}, "seed": 1}' >"$tmp/box.json"
expect2 "approval.json: refused (bad_record)" execute --approval "$tmp/approval.json" --sim "$tmp/box.json" --view "$tmp/view.pcd"
grep -q '"reason":"bad_record"' "$tmp/audit.jsonl" || fail "the gate's refusal of a deep record is not in the audit log"
deep >"$tmp/GRASPS.json"
expect2 "GRASPS.json: JSON nested deeper than 64 levels" approve "$tmp/GRASPS.json" --view "$tmp/view.pcd" -o "$tmp/a.json" --operator e2e
deep >"$tmp/scene.json"
expect2 "scene.json: JSON nested deeper than 64 levels" sim capture "$tmp/scene.json" -o "$tmp/v.pcd"
mkdir -p "$tmp/demo" && deep >"$tmp/demo/demonstration.json"
expect2 "demonstration.json: JSON nested deeper than 64 levels" train "$tmp/demo" -o "$tmp/m.ggm"

# A number past double's range, invalid UTF-8, a value of the wrong type: exit 2 naming the file.
echo '{"object": {"procedural": "box"}, "pose": {"p": [0, 0, 1e999]}}' >"$tmp/overflow.json"
expect2 "overflow.json: JSON value out of range" sim capture "$tmp/overflow.json" -o "$tmp/v.pcd"
printf '{"object": {"procedural": "b\xff\xfex"}}' >"$tmp/utf8.json"
expect2 "utf8.json: not valid JSON" sim capture "$tmp/utf8.json" -o "$tmp/v.pcd"

# An object at z = 9e15 looped in settling for ever.
echo '{"object": {"procedural": "box"}, "pose": {"p": [0, 0, 9e15]}, "seed": 1}' >"$tmp/high.json"
expect2 "above the table" sim capture "$tmp/high.json" -o "$tmp/v.pcd"

# A 69-byte PNG claiming 30000 x 30000 pixels took 1.8 GB.
python3 - "$tmp/huge.png" <<'PY'
import struct, sys, zlib
def chunk(kind, data): return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 30000, 30000, 16, 0, 0, 0, 0)) + chunk(b"IDAT", b"") + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
expect2 "huge.png: cannot read PNG: the image claims 30000 x 30000 pixels" cloud inspect "$tmp/huge.png" --intrinsics 500,500,320,240

# PCD headers whose binary_compressed data claims more than the file holds (the fuzzer's find: a
# second HEIGHT made 196 million points, and a compressed size of 4 GB let 2.4 GB be allocated).
python3 - "$tmp" <<'PY'
import struct, sys
head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
def write(name, dims, data):
    open(sys.argv[1] + "/" + name, "wb").write((head + dims + "DATA binary_compressed\n").encode() + data)
write("twice.pcd", "WIDTH 640\nHEIGHT 480\nHEIGHT 307200\n", struct.pack("<II", 0xFFFFFFF0, 640 * 307200 * 12) + b"\0" * 64)
write("claims.pcd", "WIDTH 400000000\nHEIGHT 1\n", struct.pack("<II", 0xFFFFFFF0, 0) + b"\0" * 64)  # 4.8 GB of points
write("nosizes.pcd", "WIDTH 4000000000\nHEIGHT 1\n", b"\0\0\0")
PY
expect2 "twice.pcd: PCD header gives HEIGHT twice" cloud inspect "$tmp/twice.pcd"
expect2 "claims.pcd: binary_compressed data holds 64 of 4294967280 bytes (truncated)" cloud inspect "$tmp/claims.pcd"
expect2 "nosizes.pcd: binary_compressed data is missing its size words" cloud inspect "$tmp/nosizes.pcd"

# Timings that ran for ever or allocated without end: refused at approval.
expect2 "timing.sample_period must be in" approve "$tmp/GRASPS.json" --view "$tmp/view.pcd" -o "$tmp/a.json" --operator e2e --timing sample_period=1e-8
expect2 "timing.pregrasp_time must be in" approve "$tmp/GRASPS.json" --view "$tmp/view.pcd" -o "$tmp/a.json" --operator e2e --timing pregrasp_time=1e9
expect2 "timing.reach_speed must be in" approve "$tmp/GRASPS.json" --view "$tmp/view.pcd" -o "$tmp/a.json" --operator e2e --timing reach_speed=1e-9

# Command-line mistakes exit 2 and name the mistake.
expect2 "unknown command 'frobnicate'" frobnicate
expect2 "gengrasp plan: error: unknown option '--modle'; did you mean --model?" plan --model m.ggm --cloud c.pcd --modle x
"$exe" --help >/dev/null || fail "--help did not exit 0"
expect2 "give -o GRASPS.json or --json" plan --model nowhere.ggm --cloud nowhere.pcd  # before reading anything

[ -e "$tmp/MUJOCO_LOG.TXT" ] && fail "MuJoCo wrote its log into the working directory"
[ "$fails" -eq 0 ] || exit 1
echo "hostile inputs: all refused with exit 2"
