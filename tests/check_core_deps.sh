#!/usr/bin/env bash
# Fails when core links or includes anything graphical, simulated or from other modules.
set -u
exe=$1; core_dir=$2; status=0
libs=$(ldd "$exe")
if echo "$libs" | grep -i -E 'vtk|libGL|OSMesa|mujoco|opencv|pcl_io|pcl_visualization'; then
  echo "FAIL: a program linked with gengrasp::core alone loads the libraries above"; status=1
fi
if grep -rn -E '#include\s*[<"](vtk|GL/|mujoco|opencv2|pcl/io|pcl/visualization|render/|hardware/|app/)' "$core_dir"; then
  echo "FAIL: core includes the headers above"; status=1
fi
[ $status -eq 0 ] && echo "core depends on no graphics, simulation or other module"
exit $status
