// Test files: a fresh folder per test, and meshes written as OBJ and STL (core only, so the
// geometry tests and the simulation tests share them).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/geometry/triangle_mesh.h"

namespace gengrasp::test_files {

// A folder of its own under the system's temporary folder (unique per test and process, as
// ctest -j runs one program's tests side by side), removed with the object.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "dir") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "gengrasp_" + tag;
    if (info) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    std::string pattern = (std::filesystem::temp_directory_path() / (name + "_XXXXXX")).string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (std::filesystem::path(path_) / name).string(); }

  // Writes `text` to path()/relative (creating folders) and returns the full path.
  std::string write(const std::string& relative, const std::string& text) const {
    const std::filesystem::path p = std::filesystem::path(path_) / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << text;
    return p.string();
  }

 private:
  std::string path_;
};

// A fresh empty folder under the system's temporary folder, its own for each test and process
// (ctest -j runs the tests of one program in parallel: a folder shared by two tests races).
inline std::string temp_dir(const std::string& name) {
  std::string unique = name + "_" + std::to_string(::getpid());
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
    unique += std::string("_") + info->test_suite_name() + "_" + info->name();
  const auto dir = std::filesystem::temp_directory_path() / ("gengrasp_test_" + unique);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

// Writes a mesh as Wavefront OBJ.
inline void write_obj(const std::string& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : mesh.triangles) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}

// Writes a mesh as ASCII STL (no shared vertices, like V-HACD's output).
inline void write_stl(const std::string& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  out << "solid pieces\n";
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& c = mesh.vertices[f[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
    for (const auto* p : {&a, &b, &c}) out << "vertex " << p->x() << " " << p->y() << " " << p->z() << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid pieces\n";
}

}  // namespace gengrasp::test_files
