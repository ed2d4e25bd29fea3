// A link's surface: the union of its collision shapes, queried in the link frame.
//
// Receptive fields (method.md, Eq. 10) need a, the closest point of link i's surface to a
// point p; the soft collision expert needs how deep a point lies inside a link. Both are
// answered here exactly for boxes, cylinders and spheres, and for triangle meshes through
// their bounding-volume hierarchy (see mesh_surface.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/common/random.h"
#include "core/hand/shape.h"
#include "core/hand/surface_point.h"

namespace gengrasp {

class LinkSurface {
 public:
  LinkSurface() = default;
  // Shapes without geometry (missing meshes) are left out.
  explicit LinkSurface(const std::vector<Shape>& shapes);

  bool empty() const { return shapes_.empty(); }
  const std::vector<Shape>& shapes() const { return shapes_; }

  // Bounds in the link frame: axis-aligned box and a sphere around its centre.
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  const Eigen::Vector3d& sphere_center() const { return sphere_center_; }
  double sphere_radius() const { return sphere_radius_; }
  // Total area of the shapes [m^2] (overlaps counted twice).
  double area() const { return area_; }

  // Closest point of the surface to p_LQ (link frame) and the signed distance, negative
  // inside (reference: method.md, Eq. 10, the point a). Outside all shapes this is exact for
  // the union; inside, the shape the point is deepest in answers (the union's distance is
  // min over shapes of their signed distances). Empty surface: distance +infinity.
  SurfacePoint closest(const Eigen::Vector3d& p_LQ) const;

  // min over shapes of the signed distance [m].
  double signed_distance(const Eigen::Vector3d& p_LQ) const;

  // How deep p_LQ lies inside the link [m]: max(0, -signed_distance), rejecting shapes by
  // their bounds first, so points outside cost a few comparisons. Exact whenever the depth
  // exceeds `known_depth`; below it an inside point may get any value in (0, depth] (see
  // MeshSurface::penetration_depth): > 0 exactly when inside, and a running maximum over
  // points stays exact. Allocates nothing.
  double penetration_depth(const Eigen::Vector3d& p_LQ, double known_depth = 0.0) const;

 private:
  struct Part {
    Pose X_SL;                 // link frame in the shape frame
    Eigen::AlignedBox3d box_S; // shape bounds in its own frame
  };
  std::vector<Shape> shapes_;
  std::vector<Part> parts_;
  Eigen::AlignedBox3d bounds_;
  Eigen::Vector3d sphere_center_ = Eigen::Vector3d::Zero();
  double sphere_radius_ = 0.0;
  double area_ = 0.0;
};

// A point on a link's surface with its outward normal, both in the link frame.
struct SurfaceSample {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  int shape = 0;  // index into LinkSurface::shapes()
};

struct SurfaceSamplingParams {
  int count = 500;          // samples wanted
  bool drop_hidden = true;  // drop samples inside another shape of the link (not on the union)
  int max_tries = 20;       // draws per wanted sample before giving up (fewer samples returned)
};

// Area-uniform samples of the link's surface with outward normals, in the link frame.
std::vector<SurfaceSample> sample_surface(const LinkSurface& surface,
                                          const SurfaceSamplingParams& params, Rng& rng);

}  // namespace gengrasp
