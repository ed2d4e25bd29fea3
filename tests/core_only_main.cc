// Linked with gengrasp::core alone; check_core_deps.sh inspects what it loads.
#include <iostream>

#include "core/common/pose.h"

int main() {
  const gengrasp::Pose X = gengrasp::make_pose(0, 0, 0, 1, 0, 0, 0);
  std::cout << X.translation().norm() << "\n";
  return 0;
}
