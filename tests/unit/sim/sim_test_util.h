// Helpers shared by the simulation tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../common/shared_data.h"
#include "../test_files.h"
#include "core/geometry/triangle_mesh.h"

namespace gengrasp::sim::test {

using ::gengrasp::test_files::temp_dir;  // tests/unit/test_files.h
using ::gengrasp::test_files::write_obj;
using ::gengrasp::test_files::write_stl;
using ::gengrasp::test_files::write_text;

// True when p lies inside the convex hull mesh (all faces' planes).
inline bool inside_convex(const TriangleMesh& hull, const Eigen::Vector3d& p) {
  for (const auto& f : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[f[0]];
    const Eigen::Vector3d n = (hull.vertices[f[1]] - a).cross(hull.vertices[f[2]] - a);
    if (n.dot(p - a) > 1e-12) return false;
  }
  return true;
}

inline std::string shared_dir() { return ::gengrasp::testdata::shared_data_dir(); }
inline std::string source_dir() { return GENGRASP_SOURCE_DIR; }
inline std::string ycb_mug_dir() { return shared_dir() + "/assets/objects/ycb/025_mug/google_16k"; }
inline bool have_ycb_mug() { return std::filesystem::exists(ycb_mug_dir() + "/textured.obj"); }

}  // namespace gengrasp::sim::test
