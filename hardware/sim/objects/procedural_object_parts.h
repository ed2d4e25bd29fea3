// Internal building blocks of the procedural objects (procedural_object.cc and
// procedural_object_shapes.cc): closed surfaces and convex collision pieces
// made by construction, in the object frame (z up, base at z = 0).
//
// Not a public header: only the procedural object sources include it.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "hardware/sim/objects/procedural_object.h"

namespace gengrasp::sim::parts {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSegments = 64;  // around the axis of revolved surfaces

using Params = std::map<std::string, double>;

// Throws InputError(where, what) unless `ok`.
void require(bool ok, const std::string& where, const std::string& what);

// Point at radius r, angle theta (from +x, about z) and height z.
Eigen::Vector3d on_circle(double r, double theta, double z);

// Appends the corners of a regular n-gon of radius r at height z to `pts`.
void add_circle(std::vector<Eigen::Vector3d>& pts, double r, double z, int n);

// A convex piece about the z axis between heights z0 and z1 with radii r0 and
// r1 (a cylinder when r0 == r1, a frustum otherwise); 32 corners per circle.
TriangleMesh frustum_piece(double r0, double z0, double r1, double z1);

// The faces turned around when the mesh is inside out (negative volume).
TriangleMesh outward(TriangleMesh mesh);

// A tube of radius `rt` swept along an arc in the xz-plane (centre (cx, cz),
// radius ra, angles a0..a1 from +x, `steps` straight steps, `sides` corners
// around the tube), capped at both ends; closed, outward.
TriangleMesh arc_tube(double cx, double cz, double ra, double a0, double a1, double rt, int steps, int sides);

// Convex pieces of the same tube: `segs` straight segments, each the hull of
// the tube's cross-sections (12 corners) at its two ends.
std::vector<TriangleMesh> arc_tube_pieces(double cx, double cz, double ra, double a0, double a1, double rt,
                                     int segs);

// Surface of revolution of a closed profile loop (r, z), all r > 0, counter-
// clockwise in the (r, z) plane: a closed ring-shaped solid (a shell open at
// both ends, like a funnel's wall), outward faces.
TriangleMesh lathe_loop(const std::vector<Eigen::Vector2d>& loop, int segments);

// Convex pieces of a revolved wall: the solid between an outer line
// (out0 -> out1) and an inner line (in0 -> in1) of the (r, z) profile, cut
// into `sectors` sectors about z (a divisor of kSegments). Each piece is the
// hull of its sector's outer arcs (on the visual lathe's vertices) and inner
// chords, so it leaves the inside open.
std::vector<TriangleMesh> wall_pieces(const Eigen::Vector2d& out0, const Eigen::Vector2d& out1,
                                 const Eigen::Vector2d& in0, const Eigen::Vector2d& in1, int sectors);

// A closed convex frustum along any axis: circles of radius r0 about p0 and r1
// about p1, `sides` corners each (a rod, a spout).
TriangleMesh rod(const Eigen::Vector3d& p0, double r0, const Eigen::Vector3d& p1, double r1, int sides);

// A prism along x (x0 < x1) whose cross-section in the (y, z) plane is the
// band between the polylines `outer` and `inner` (same number of points,
// corresponding points joined); closed, outward.
TriangleMesh extrude_band_x(const std::vector<Eigen::Vector2d>& outer, const std::vector<Eigen::Vector2d>& inner,
                       double x0, double x1);

// Makers of the kinds in procedural_object_shapes.cc; parameters as in
// procedural_object.h (already merged with the defaults), `where` for messages.
ProceduralObject make_cup(const Params& p, const std::string& where);
ProceduralObject make_saucepan(const Params& p, const std::string& where);
ProceduralObject make_kettle(const Params& p, const std::string& where);
ProceduralObject make_funnel(const Params& p, const std::string& where);
ProceduralObject make_spray_can(const Params& p, const std::string& where);
ProceduralObject make_half_pipe(const Params& p, const std::string& where);
ProceduralObject make_wedge(const Params& p, const std::string& where);
ProceduralObject make_tin(const Params& p, const std::string& where);

}  // namespace gengrasp::sim::parts
