#include "core/hand/collision.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>

namespace gengrasp {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> make_bvh(const TriangleMesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(mesh.vertices.size()));
  bvh->addSubModel(mesh.vertices, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

Geometry make_geometry(const Shape& s) {
  Geometry g;
  switch (s.type) {
    case ShapeType::kBox: g = std::make_shared<fcl::Boxd>(s.box_size); break;
    case ShapeType::kCylinder: g = std::make_shared<fcl::Cylinderd>(s.radius, s.length); break;
    case ShapeType::kSphere: g = std::make_shared<fcl::Sphered>(s.radius); break;
    case ShapeType::kMesh: g = make_bvh(s.mesh->mesh()); break;
  }
  g->computeLocalAABB();
  return g;
}

bool collide(const fcl::CollisionGeometryd* a, const Pose& X_Wa, const fcl::CollisionGeometryd* b,
             const Pose& X_Wb) {
  fcl::CollisionRequestd request;  // one contact, no details: a yes/no answer
  fcl::CollisionResultd result;
  return fcl::collide(a, X_Wa, b, X_Wb, request, result) > 0;
}

}  // namespace

struct CollisionMesh::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
  Eigen::AlignedBox3d bounds;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

CollisionMesh::CollisionMesh(const TriangleMesh& mesh_M) : impl_(std::make_unique<Impl>()) {
  impl_->bvh = make_bvh(mesh_M);
  impl_->bounds = gengrasp::bounds(mesh_M);
  if (!impl_->bounds.isEmpty()) {
    impl_->center = impl_->bounds.center();
    for (const Eigen::Vector3d& v : mesh_M.vertices)
      impl_->radius = std::max(impl_->radius, (v - impl_->center).norm());
  }
}
CollisionMesh::~CollisionMesh() = default;
CollisionMesh::CollisionMesh(CollisionMesh&&) noexcept = default;
CollisionMesh& CollisionMesh::operator=(CollisionMesh&&) noexcept = default;
const Eigen::AlignedBox3d& CollisionMesh::bounds() const { return impl_->bounds; }

struct HandCollision::Impl {
  struct Part {
    Geometry geometry;
    Pose X_LS;
    // A mesh's vertices in its shape frame, for the table test: the lowest point of a mesh is
    // one of its vertices, so "a vertex at or below the plane" is exact. FCL's mesh-half-space
    // test gains nothing from its hierarchy (the half-space's bounding box overlaps every
    // node) and visits every triangle: 1,398 per Allegro fingertip.
    std::vector<Eigen::Vector3d> vertices_S;
  };
  struct Body {
    int link = -1;
    std::vector<Part> parts;
    Eigen::Vector3d center_L;  // bounding sphere in the link frame
    double radius = 0.0;
  };
  std::vector<Body> bodies;
  std::vector<LinkPair> pairs;
  std::vector<std::pair<int, int>> pair_bodies;  // indices into bodies, parallel to pairs

  bool spheres_apart(const Body& a, const Pose& X_Wa, const Body& b, const Pose& X_Wb) const {
    return (X_Wa * a.center_L - X_Wb * b.center_L).norm() > a.radius + b.radius;
  }
  bool bodies_collide(const Body& a, const Pose& X_Wa, const Body& b, const Pose& X_Wb) const {
    for (const Part& pa : a.parts)
      for (const Part& pb : b.parts)
        if (collide(pa.geometry.get(), X_Wa * pa.X_LS, pb.geometry.get(), X_Wb * pb.X_LS))
          return true;
    return false;
  }
};

HandCollision::HandCollision(const HandModel& model, const HandCollisionParams& params)
    : impl_(std::make_unique<Impl>()) {
  std::vector<int> body_of(model.num_links(), -1);
  for (int l = 0; l < model.num_links(); ++l) {
    const LinkSurface& surface = model.surface(l);
    if (surface.empty()) continue;
    Impl::Body body;
    body.link = l;
    for (const Shape& s : surface.shapes()) {
      Impl::Part part{make_geometry(s), s.X_LS, {}};
      if (s.type == ShapeType::kMesh) part.vertices_S = s.mesh->mesh().vertices;
      body.parts.push_back(std::move(part));
    }
    body.center_L = surface.sphere_center();
    body.radius = surface.sphere_radius();
    body_of[l] = static_cast<int>(impl_->bodies.size());
    impl_->bodies.push_back(std::move(body));
  }
  // Nearest ancestor with geometry: adjacency skips links without any.
  const auto geometric_parent = [&](int l) {
    int p = model.link(l).parent;
    while (p >= 0 && body_of[p] < 0) p = model.link(p).parent;
    return p;
  };
  HandWorkspace ws = make_workspace(model);
  forward_kinematics(model, Pose::Identity(), reference_configuration(model), ws);
  const int nb = static_cast<int>(impl_->bodies.size());
  for (int i = 0; i < nb; ++i)
    for (int k = i + 1; k < nb; ++k) {
      const Impl::Body& a = impl_->bodies[i];
      const Impl::Body& b = impl_->bodies[k];
      if (params.skip_adjacent &&
          (geometric_parent(a.link) == b.link || geometric_parent(b.link) == a.link))
        continue;
      if (params.skip_touching_at_reference &&
          impl_->bodies_collide(a, ws.X_WL[a.link], b, ws.X_WL[b.link]))
        continue;
      impl_->pairs.push_back({std::min(a.link, b.link), std::max(a.link, b.link)});
      impl_->pair_bodies.emplace_back(i, k);
    }
}
HandCollision::~HandCollision() = default;
HandCollision::HandCollision(HandCollision&&) noexcept = default;
HandCollision& HandCollision::operator=(HandCollision&&) noexcept = default;

const std::vector<LinkPair>& HandCollision::self_pairs() const { return impl_->pairs; }

bool HandCollision::self_collision(const HandWorkspace& ws, std::vector<LinkPair>* pairs) const {
  bool any = false;
  for (size_t i = 0; i < impl_->pairs.size(); ++i) {
    const Impl::Body& a = impl_->bodies[impl_->pair_bodies[i].first];
    const Impl::Body& b = impl_->bodies[impl_->pair_bodies[i].second];
    const Pose& X_Wa = ws.X_WL[a.link];
    const Pose& X_Wb = ws.X_WL[b.link];
    if (impl_->spheres_apart(a, X_Wa, b, X_Wb)) continue;
    if (!impl_->bodies_collide(a, X_Wa, b, X_Wb)) continue;
    any = true;
    if (!pairs) return true;
    pairs->push_back(impl_->pairs[i]);
  }
  return any;
}

bool HandCollision::mesh_collision(const HandWorkspace& ws, const CollisionMesh& mesh,
                                   const Pose& X_WM, std::vector<int>* links) const {
  bool any = false;
  const CollisionMesh::Impl& m = *mesh.impl_;
  const Eigen::Vector3d c_W = X_WM * m.center;
  for (const Impl::Body& body : impl_->bodies) {
    const Pose& X_WL = ws.X_WL[body.link];
    if ((X_WL * body.center_L - c_W).norm() > body.radius + m.radius) continue;
    bool hit = false;
    for (const Impl::Part& part : body.parts)
      if (collide(part.geometry.get(), X_WL * part.X_LS, m.bvh.get(), X_WM)) {
        hit = true;
        break;
      }
    if (!hit) continue;
    any = true;
    if (!links) return true;
    links->push_back(body.link);
  }
  return any;
}

bool HandCollision::table_collision(const HandWorkspace& ws, double table_height,
                                    std::vector<int>* links) const {
  return table_collision(ws, Pose::Identity(), table_height, links);
}

bool HandCollision::table_collision(const HandWorkspace& ws, const Pose& X_PW, double table_height,
                                    std::vector<int>* links) const {
  bool any = false;
  const fcl::Halfspaced table(Eigen::Vector3d::UnitZ(), table_height);
  for (const Impl::Body& body : impl_->bodies) {
    const Pose& X_WL = ws.X_WL[body.link];
    if ((X_PW * (X_WL * body.center_L)).z() - body.radius > table_height) continue;
    const Pose X_PL = X_PW * X_WL;
    bool hit = false;
    for (const Impl::Part& part : body.parts) {
      if (part.vertices_S.empty()) {
        hit = collide(part.geometry.get(), X_PL * part.X_LS, &table, Pose::Identity());
      } else {
        const Pose X_PS = X_PL * part.X_LS;
        const Eigen::Vector3d up_S = X_PS.rotation().row(2).transpose();  // P's z axis in S
        const double height_S = table_height - X_PS.translation().z();
        for (const Eigen::Vector3d& v : part.vertices_S)
          if (up_S.dot(v) <= height_S) {
            hit = true;
            break;
          }
      }
      if (hit) break;
    }
    if (!hit) continue;
    any = true;
    if (!links) return true;
    links->push_back(body.link);
  }
  return any;
}

}  // namespace gengrasp
