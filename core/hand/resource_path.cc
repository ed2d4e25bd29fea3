#include "core/hand/resource_path.h"

#include <algorithm>
#include <cstdlib>

#include <filesystem>

namespace gengrasp {
namespace fs = std::filesystem;
namespace {

// Last component of a folder path, ignoring a trailing separator.
std::string folder_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

}  // namespace

ResolvedResource resolve_resource(const std::string& uri, const std::string& base_dir,
                                  const std::vector<std::string>& package_paths) {
  ResolvedResource out;
  std::error_code ec;
  const auto try_path = [&](const fs::path& candidate) {
    if (!out.path.empty()) return;
    const std::string s = candidate.lexically_normal().string();
    out.tried.push_back(s);
    if (fs::is_regular_file(candidate, ec)) out.path = s;
  };
  const std::string kPackage = "package://", kFile = "file://";
  if (uri.compare(0, kPackage.size(), kPackage) == 0) {
    const std::string rest_of_uri = uri.substr(kPackage.size());
    const size_t slash = rest_of_uri.find('/');
    if (slash == std::string::npos || slash == 0) return out;  // malformed: nothing to try
    const std::string name = rest_of_uri.substr(0, slash);
    const fs::path rest = rest_of_uri.substr(slash + 1);
    std::vector<std::string> dirs = package_paths;
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {  // ROS's own list, after the given ones
      std::string list(env);
      for (size_t start = 0; start <= list.size();) {
        const size_t colon = std::min(list.find(':', start), list.size());
        if (colon > start) dirs.push_back(list.substr(start, colon - start));
        start = colon + 1;
      }
    }
    for (const std::string& dir : dirs) {
      try_path(fs::path(dir) / name / rest);
      if (folder_name(dir) == name) try_path(fs::path(dir) / rest);
    }
    fs::path a = fs::absolute(base_dir.empty() ? fs::path(".") : fs::path(base_dir), ec);
    a = a.lexically_normal();
    for (int guard = 0; guard < 64; ++guard) {
      if (a.filename() == name) try_path(a / rest);
      try_path(a / name / rest);
      if (!a.has_parent_path() || a.parent_path() == a) break;
      a = a.parent_path();
    }
    return out;
  }
  if (uri.compare(0, kFile.size(), kFile) == 0) {
    try_path(fs::path(uri.substr(kFile.size())));
    return out;
  }
  const fs::path p(uri);
  try_path(p.is_absolute() ? p : fs::path(base_dir) / p);
  return out;
}

}  // namespace gengrasp
