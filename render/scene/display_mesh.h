// What the renderer draws of a surface: float vertices, optional normals and per-vertex colours,
// one colour and an opacity. Not a geometry type: every mesh the hand, the simulator and the
// camera compute with is core's gengrasp::TriangleMesh (core/geometry/triangle_mesh.h), which the
// builders turn into display meshes (hand_builder.cc). Primitives (box, sphere, ...): primitives.h.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "render/scene/color.h"

namespace gengrasp::render {

struct DisplayMesh {
  std::vector<Eigen::Vector3f> vertices;  // p_NV, in the owning node's frame
  // Unit normals, one per vertex; empty: flattening computes area-weighted
  // vertex normals (smooth where triangles share vertices).
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<Color> vertex_colors;  // one per vertex, or empty: the whole mesh has `color`
  Color color = colors::kGrey;
  float opacity = 1.0f;  // in [0, 1]; below 1 the mesh is drawn translucent

  friend bool operator==(const DisplayMesh& a, const DisplayMesh& b) {
    return a.vertices == b.vertices && a.normals == b.normals && a.triangles == b.triangles &&
           a.vertex_colors == b.vertex_colors && a.color == b.color && a.opacity == b.opacity;
  }
};

// Appends `b` to `a` (indices of b are shifted). Normals and vertex colours are
// kept only when both meshes have them, or when `a` is empty.
void append_mesh(DisplayMesh& a, const DisplayMesh& b);

// Area-weighted vertex normals (the sum of the face normals around each
// vertex); unreferenced vertices get +z.
std::vector<Eigen::Vector3f> compute_vertex_normals(const DisplayMesh& mesh);

}  // namespace gengrasp::render
