#include "core/geometry/closest_point.h"

namespace gengrasp {

// reference: Ericson, Real-Time Collision Detection (2005), Sec. 5.1.5 (Voronoi regions).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                    TriangleFeature* feature) {
  TriangleFeature f = TriangleFeature::kFace;
  Eigen::Vector3d out;
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
  if (d1 <= 0.0 && d2 <= 0.0) {
    f = TriangleFeature::kVertexA;
    out = a;
  } else if (d3 >= 0.0 && d4 <= d3) {
    f = TriangleFeature::kVertexB;
    out = b;
  } else if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    f = TriangleFeature::kEdgeAB;
    out = a + (d1 / (d1 - d3)) * ab;
  } else if (d6 >= 0.0 && d5 <= d6) {
    f = TriangleFeature::kVertexC;
    out = c;
  } else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    f = TriangleFeature::kEdgeCA;
    out = a + (d2 / (d2 - d6)) * ac;
  } else if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    f = TriangleFeature::kEdgeBC;
    out = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  } else {
    const double denom = 1.0 / (va + vb + vc);
    out = a + ab * (vb * denom) + ac * (vc * denom);
  }
  if (feature) *feature = f;
  return out;
}

}  // namespace gengrasp
