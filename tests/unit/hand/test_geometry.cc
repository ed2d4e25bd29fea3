// Closest points and signed distances of primitives and meshes against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/random.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_topology.h"
#include "core/hand/mesh_surface.h"
#include "core/hand/primitive_distance.h"
#include "core/hand/shape.h"

using namespace gengrasp;

namespace {

Eigen::Vector3d random_point(Rng& rng, double extent) {
  return Eigen::Vector3d(rng.uniform(-extent, extent), rng.uniform(-extent, extent),
                         rng.uniform(-extent, extent));
}

// Closest point of an axis-aligned rectangle {c + u a + v b : |u| <= ha, |v| <= hb}.
Eigen::Vector3d closest_on_rectangle(const Eigen::Vector3d& p, const Eigen::Vector3d& c,
                                     const Eigen::Vector3d& a, double ha, const Eigen::Vector3d& b,
                                     double hb) {
  const double u = std::clamp((p - c).dot(a), -ha, ha);
  const double v = std::clamp((p - c).dot(b), -hb, hb);
  return c + u * a + v * b;
}

// Brute force: the nearest of the box's six faces; inside by coordinates.
double box_reference(const Eigen::Vector3d& h, const Eigen::Vector3d& p, Eigen::Vector3d* best_q) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    for (double s : {-1.0, 1.0}) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      c[k] = s * h[k];
      const Eigen::Vector3d q = closest_on_rectangle(p, c, Eigen::Vector3d::Unit(i), h[i],
                                                     Eigen::Vector3d::Unit(j), h[j]);
      if ((p - q).norm() < best) {
        best = (p - q).norm();
        *best_q = q;
      }
    }
  const bool inside = (p.cwiseAbs() - h).maxCoeff() < 0.0;
  return inside ? -best : best;
}

// Brute force: nearest of the tube and the two discs.
double cylinder_reference(double r, double hl, const Eigen::Vector3d& p, Eigen::Vector3d* best_q) {
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector2d dir = rho > 0 ? Eigen::Vector2d(p.x() / rho, p.y() / rho) : Eigen::Vector2d(1, 0);
  Eigen::Vector3d candidates[3];
  candidates[0] = Eigen::Vector3d(r * dir.x(), r * dir.y(), std::clamp(p.z(), -hl, hl));
  for (int s = 0; s < 2; ++s) {
    const double rr = std::min(rho, r);
    candidates[1 + s] = Eigen::Vector3d(rr * dir.x(), rr * dir.y(), s ? hl : -hl);
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& q : candidates)
    if ((p - q).norm() < best) {
      best = (p - q).norm();
      *best_q = q;
    }
  const bool inside = rho < r && std::abs(p.z()) < hl;
  return inside ? -best : best;
}

// Ray parity: does the +x..random ray from p cross the closed mesh an odd number of times?
bool inside_by_parity(const TriangleMesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  int crossings = 0;
  for (const Eigen::Vector3i& t : m.triangles) {
    // Moller-Trumbore.
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Eigen::Vector3d h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d qv = s.cross(e1);
    const double v = dir.dot(qv) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(qv) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

// A closed, non-convex torus mesh (major radius R, minor r) with outward triangles.
TriangleMesh make_torus(double R, double r, int nu, int nv) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      m.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                              r * std::sin(v));
    }
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

}  // namespace

TEST(Primitives, BoxMatchesBruteForce) {
  Rng rng(11);
  const Eigen::Vector3d h(0.02, 0.035, 0.01);
  for (int n = 0; n < 5000; ++n) {
    const Eigen::Vector3d p = random_point(rng, 0.06);
    Eigen::Vector3d q_ref;
    const double ref = box_reference(h, p, &q_ref);
    const SurfacePoint sp = closest_on_box(h, p);
    ASSERT_NEAR(sp.signed_distance, ref, 1e-12) << p.transpose();
    ASSERT_NEAR(signed_distance_box(h, p), ref, 1e-12);
    ASSERT_NEAR((sp.p - p).norm(), std::abs(ref), 1e-12);
    ASSERT_NEAR(sp.n.norm(), 1.0, 1e-12);
    // The normal points from inside to outside along the segment.
    ASSERT_NEAR((sp.p + sp.signed_distance * sp.n - p).norm(), 0.0, 1e-12);
  }
}

TEST(Primitives, CylinderMatchesBruteForce) {
  Rng rng(12);
  const double r = 0.0125, hl = 0.03;
  for (int n = 0; n < 5000; ++n) {
    const Eigen::Vector3d p = random_point(rng, 0.06);
    Eigen::Vector3d q_ref;
    const double ref = cylinder_reference(r, hl, p, &q_ref);
    const SurfacePoint sp = closest_on_cylinder(r, hl, p);
    ASSERT_NEAR(sp.signed_distance, ref, 1e-12) << p.transpose();
    ASSERT_NEAR(signed_distance_cylinder(r, hl, p), ref, 1e-12);
    ASSERT_NEAR((sp.p - p).norm(), std::abs(ref), 1e-12);
    ASSERT_NEAR((sp.p + sp.signed_distance * sp.n - p).norm(), 0.0, 1e-12);
  }
}

TEST(Primitives, SphereMatchesBruteForce) {
  Rng rng(13);
  const double r = 0.02;
  // Brute force against a dense Fibonacci sampling of the sphere.
  std::vector<Eigen::Vector3d> samples;
  const int ns = 20000;
  for (int i = 0; i < ns; ++i) {
    const double z = 1 - 2 * (i + 0.5) / ns, rho = std::sqrt(1 - z * z), phi = i * M_PI * (3 - std::sqrt(5.0));
    samples.emplace_back(r * rho * std::cos(phi), r * rho * std::sin(phi), r * z);
  }
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d p = random_point(rng, 0.05);
    double best = 1e9;
    for (const auto& s : samples) best = std::min(best, (s - p).norm());
    const SurfacePoint sp = closest_on_sphere(r, p);
    ASSERT_NEAR(std::abs(sp.signed_distance), best, 6e-4);  // sample spacing ~ 0.5 mm
    ASSERT_LE(std::abs(sp.signed_distance), best + 1e-12);
    ASSERT_EQ(sp.signed_distance < 0, p.norm() < r);
  }
  const SurfacePoint centre = closest_on_sphere(r, Eigen::Vector3d::Zero());
  EXPECT_NEAR(centre.signed_distance, -r, 1e-15);
  EXPECT_NEAR(centre.p.norm(), r, 1e-15);
}

TEST(Triangle, ClosestPointMatchesDenseSampling) {
  Rng rng(14);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d a = random_point(rng, 1), b = random_point(rng, 1), c = random_point(rng, 1);
    const Eigen::Vector3d p = random_point(rng, 2);
    const Eigen::Vector3d q = closest_on_triangle(p, a, b, c);
    double best = 1e9;
    const int k = 300;
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const Eigen::Vector3d s = a + (b - a) * (double(i) / k) + (c - a) * (double(j) / k);
        best = std::min(best, (s - p).norm());
      }
    ASSERT_LE((q - p).norm(), best + 1e-9);
    ASSERT_GE((q - p).norm(), best - 0.02);  // grid spacing bound
  }
}

TEST(MeshSurface, BoxMeshMatchesBoxPrimitive) {
  const Eigen::Vector3d size(0.04, 0.02, 0.06);
  const MeshSurface mesh(make_box_mesh(size));
  ASSERT_TRUE(mesh.closed());
  Rng rng(15);
  for (int n = 0; n < 5000; ++n) {
    const Eigen::Vector3d p = random_point(rng, 0.06);
    const SurfacePoint a = mesh.closest(p);
    const SurfacePoint b = closest_on_box(0.5 * size, p);
    ASSERT_NEAR(a.signed_distance, b.signed_distance, 1e-12) << p.transpose();
  }
}

TEST(MeshSurface, TorusMatchesBruteForceAndParity) {
  const TriangleMesh torus = make_torus(0.05, 0.02, 48, 24);
  ASSERT_TRUE(is_closed(torus));
  ASSERT_GT(mass_properties(torus).volume, 0.0);
  const MeshSurface mesh(torus);
  Rng rng(16);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3d p = random_point(rng, 0.08);
    // Brute force over all triangles.
    double best = 1e9;
    for (const auto& t : torus.triangles)
      best = std::min(best, (closest_on_triangle(p, torus.vertices[t[0]], torus.vertices[t[1]],
                                                 torus.vertices[t[2]]) - p).norm());
    const SurfacePoint sp = mesh.closest(p);
    ASSERT_NEAR(std::abs(sp.signed_distance), best, 1e-12);
    ASSERT_NEAR((sp.p - p).norm(), best, 1e-12);
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    ASSERT_EQ(sp.signed_distance < 0, inside_by_parity(torus, p, dir)) << p.transpose();
  }
}

TEST(MeshSurface, OpenMeshHasNoInside) {
  TriangleMesh sheet;
  sheet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  sheet.triangles = {{0, 1, 2}};
  const MeshSurface mesh(sheet);
  EXPECT_FALSE(mesh.closed());
  // Above and below: the sign follows the face normal (+z).
  EXPECT_NEAR(mesh.closest({0.2, 0.2, 0.5}).signed_distance, 0.5, 1e-12);
  EXPECT_NEAR(mesh.closest({0.2, 0.2, -0.5}).signed_distance, -0.5, 1e-12);
}

TEST(Shape, DispatchAndBounds) {
  Shape s;
  s.type = ShapeType::kCylinder;
  s.radius = 0.01;
  s.length = 0.04;
  s.X_LS = make_pose(0.1, 0, 0, std::cos(M_PI / 4), std::sin(M_PI / 4), 0, 0);  // axis along -y
  const Eigen::AlignedBox3d b = shape_bounds_in_link(s);
  EXPECT_NEAR(b.min().x(), 0.09, 1e-9);
  EXPECT_NEAR(b.max().y(), 0.02, 1e-9);
  EXPECT_NEAR(shape_area(s), 2 * M_PI * 0.01 * 0.05, 1e-12);
  EXPECT_NEAR(closest_on_shape(s, Eigen::Vector3d(0, 0, 0.03)).signed_distance, 0.01, 1e-12);
  EXPECT_STREQ(shape_type_name(ShapeType::kMesh), "mesh");
}

TEST(MeshSurface, DistanceGridGivesTheSameAnswers) {
  const TriangleMesh torus = make_torus(0.05, 0.02, 48, 24);
  const MeshSurface plain(torus), gridded(torus, true);
  ASSERT_FALSE(plain.has_distance_grid());
  ASSERT_TRUE(gridded.has_distance_grid());
  Rng rng(17);
  for (int n = 0; n < 5000; ++n) {
    const Eigen::Vector3d p = random_point(rng, 0.08);
    const SurfacePoint a = plain.closest(p), b = gridded.closest(p);
    ASSERT_EQ(a.signed_distance, b.signed_distance) << p.transpose();
    ASSERT_EQ(a.p, b.p);
    const double depth = std::max(0.0, -a.signed_distance);
    ASSERT_EQ(plain.penetration_depth(p), depth);
    ASSERT_EQ(gridded.penetration_depth(p), depth);
    // With a known depth: exact above it; a positive bound below it for inside points.
    const double bounded = gridded.penetration_depth(p, 0.01);
    if (depth > 0.01) {
      ASSERT_EQ(bounded, depth);
    } else {
      ASSERT_EQ(bounded > 0, depth > 0);
      ASSERT_LE(bounded, depth + 1e-15);
    }
  }
}
