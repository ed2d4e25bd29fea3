// Collision tests with FCL (hidden behind this interface): the hand's links against each
// other, against a triangle mesh (an object, an obstacle) and against a table, the
// half-space z <= height.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/common/pose.h"
#include "core/geometry/triangle_mesh.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"

namespace gengrasp {

struct HandCollisionParams {
  // Links joined by a joint (also through links without collision geometry, and through
  // fixed joints) are never tested against each other.
  bool skip_adjacent = true;
  // Pairs already touching at the reference configuration (zero clamped into the limits) are
  // overlaps of the design, not collisions, and are not tested.
  bool skip_touching_at_reference = true;
};

struct LinkPair {
  int a = -1, b = -1;  // link indices, a < b
};

// A triangle mesh prepared for collision tests (FCL bounding-volume hierarchy).
class CollisionMesh {
 public:
  explicit CollisionMesh(const TriangleMesh& mesh_M);
  ~CollisionMesh();
  CollisionMesh(CollisionMesh&&) noexcept;
  CollisionMesh& operator=(CollisionMesh&&) noexcept;

  // Bounds of the mesh in its own frame M.
  const Eigen::AlignedBox3d& bounds() const;

 private:
  friend class HandCollision;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class HandCollision {
 public:
  // Copies the collision geometry of every link that has some (meshes shared).
  explicit HandCollision(const HandModel& model, const HandCollisionParams& params = {});
  ~HandCollision();
  HandCollision(HandCollision&&) noexcept;
  HandCollision& operator=(HandCollision&&) noexcept;

  // The link pairs self_collision tests.
  const std::vector<LinkPair>& self_pairs() const;

  // Whether any tested pair of links intersects for the pose in ws (after
  // forward_kinematics); with `pairs`, every intersecting pair is appended to it.
  bool self_collision(const HandWorkspace& ws, std::vector<LinkPair>* pairs = nullptr) const;

  // Whether any link intersects `mesh` placed at X_WM; with `links`, every such link index
  // is appended.
  bool mesh_collision(const HandWorkspace& ws, const CollisionMesh& mesh, const Pose& X_WM,
                      std::vector<int>* links = nullptr) const;

  // Whether any link reaches into the table, the half-space z <= table_height [m] of the
  // world; with `links`, every such link index is appended.
  bool table_collision(const HandWorkspace& ws, double table_height,
                       std::vector<int>* links = nullptr) const;
  // The same for a table given in frame P: the half-space z <= table_height of P, X_PW
  // taking world coordinates to P (the link poses in ws stay in the world).
  bool table_collision(const HandWorkspace& ws, const Pose& X_PW, double table_height,
                       std::vector<int>* links = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gengrasp
