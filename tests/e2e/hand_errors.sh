#!/usr/bin/env bash
# Malformed hand descriptions: `gengrasp hand info|fk` exits 2 with a message naming the file
# and the element, never crashes.
# Usage: bash hand_errors.sh GENGRASP_EXE SOURCE_ROOT SHARED_DIR
set -uo pipefail
exe=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
. "$src/tests/e2e/lib/common.sh"  # fail, run, check_json: one copy for every script

links='<link name="a"/><link name="b"/><link name="c"/>
<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
limit='<limit lower="0" upper="1" effort="1" velocity="1"/>'
write() { printf '<?xml version="1.0"?>\n<robot name="bad">\n%s\n</robot>\n' "$2" > "$tmp/$1.urdf"; }

write missing_mesh '<link name="a"><collision><geometry><mesh filename="meshes/none.stl"/></geometry></collision></link>'
printf '<robot name="bad">\n<link name="a"/>\n<joint name="x" \n' > "$tmp/malformed_xml.urdf"
write unknown_type "$links<joint name=\"j2\" type=\"fancy\"><parent link=\"b\"/><child link=\"c\"/></joint>"
write zero_axis "$links<joint name=\"j3\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 0\"/>$limit</joint>"
write loop "$links<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint><joint name=\"j3\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>"
write mimic_nowhere "$links<joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><mimic joint=\"ghost\"/>$limit</joint>"
write nan_origin "$links<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"0 NaN 0\"/></joint>"

# check info|fk FILE EXPECTED-MESSAGE: exit 2 with that message.
check() {
  local before=$fails
  run 2 "$3" hand "$1" "$2"
  [ "$fails" -eq "$before" ] && echo "ok: $(basename "$2"): $(head -1 "$tmp/err")"
}
check info "$tmp/none.urdf" "$tmp/none.urdf: file not found"
check info "$tmp/missing_mesh.urdf" "missing_mesh.urdf: link 'a' collision: mesh 'meshes/none.stl' not found"
check fk "$tmp/missing_mesh.urdf" "missing_mesh.urdf: link 'a' collision[0]: mesh 'meshes/none.stl' not found"
check info "$tmp/malformed_xml.urdf" "malformed_xml.urdf: malformed XML at line"
check info "$tmp/unknown_type.urdf" "unknown_type.urdf: joint 'j2' (line 5): unknown joint type 'fancy'"
check info "$tmp/zero_axis.urdf" "zero_axis.urdf: joint 'j3': zero axis"
check fk "$tmp/loop.urdf" "loop.urdf: joint 'j3': link 'b' already has parent joint 'j1' (kinematic loop"
check info "$tmp/mimic_nowhere.urdf" "mimic_nowhere.urdf: joint 'j2': mimics joint 'ghost', which does not exist"
check info "$tmp/nan_origin.urdf" "nan_origin.urdf: joint 'j2' <origin> (line 5) xyz=\"0 NaN 0\": 'NaN' is not a finite number"
# A folder and a binary file: still a clean error.
check info "$tmp" "is a folder"
head -c 4096 /dev/urandom > "$tmp/random.urdf"
check info "$tmp/random.urdf" "random.urdf:"
exit $((fails > 0))
