// Where a file named in a URDF lives: relative paths, file:// and package:// URIs.
#pragma once

#include <string>
#include <vector>

namespace gengrasp {

struct ResolvedResource {
  std::string path;                // the file found, or "" when none exists
  std::vector<std::string> tried;  // every candidate looked at, in order
  bool found() const { return !path.empty(); }
};

// Resolves `uri` as written in the URDF at folder `base_dir`:
// - "package://NAME/REST": for each folder D of `package_paths`, then of the environment's
//   ROS_PACKAGE_PATH (colon-separated), D/NAME/REST, and D/REST when D itself is named NAME; then, walking up from base_dir, each ancestor A named NAME gives
//   A/REST and each ancestor gives A/NAME/REST (the usual layouts of ROS packages);
// - "file:///ABS" and absolute paths: as they are;
// - anything else: relative to base_dir.
ResolvedResource resolve_resource(const std::string& uri, const std::string& base_dir,
                                  const std::vector<std::string>& package_paths);

}  // namespace gengrasp
