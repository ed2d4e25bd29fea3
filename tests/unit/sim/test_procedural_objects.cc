// Tests of the procedural object library (hardware/sim/objects/procedural_object.h):
// every kind is a closed outward surface with convex pieces inside its
// bounds, the new household kinds keep their openings open, and bad
// parameters are input errors that say what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_topology.h"
#include "hardware/sim/objects/procedural_object.h"
#include "sim_test_util.h"

using namespace gengrasp;
using namespace gengrasp::sim;

namespace {

using test::inside_convex;

// True when no piece of `o` holds the point p (an opening stays open).
bool open_at(const ProceduralObject& o, const Eigen::Vector3d& p) {
  for (const auto& piece : o.pieces)
    if (inside_convex(piece, p)) return false;
  return true;
}

// The hull of a piece's vertices has the piece's volume: the piece is convex.
void expect_convex(const TriangleMesh& piece) {
  const double v = mass_properties(piece).volume;
  EXPECT_GT(v, 0.0);
  EXPECT_NEAR(hull_volume(piece.vertices), v, 1e-6 * v);
}

// Expects make_procedural to throw an InputError whose message holds `needle`.
void expect_input_error(const std::string& name, const std::map<std::string, double>& params,
                        const std::string& needle) {
  SCOPED_TRACE(name + " / " + needle);
  try {
    make_procedural(name, params, "scene.json");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.json"), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

}  // namespace

TEST(ProceduralObjects, EveryKindIsClosedWithConvexPiecesInsideItsBounds) {
  const std::vector<std::string> names = procedural_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const ProceduralObject o = make_procedural(name, {}, "test");
    const EdgeReport edges = check_edges(o.visual);
    EXPECT_TRUE(edges.watertight()) << edges.boundary_edges << " boundary, " << edges.nonmanifold_edges
                                    << " non-manifold, " << edges.misoriented_edges << " misoriented";
    EXPECT_GT(mass_properties(o.visual).volume, 0.0);
    const Eigen::AlignedBox3d b = bounds(o.visual);
    EXPECT_NEAR(b.min().z(), 0.0, 1e-9);  // base on z = 0
    ASSERT_FALSE(o.pieces.empty());
    for (const auto& piece : o.pieces) {
      EXPECT_TRUE(check_edges(piece).watertight());
      expect_convex(piece);
      const Eigen::AlignedBox3d pb = bounds(piece);
      EXPECT_TRUE((pb.min().array() >= b.min().array() - 1e-6).all()) << pb.min().transpose();
      EXPECT_TRUE((pb.max().array() <= b.max().array() + 1e-6).all()) << pb.max().transpose();
    }
  }
}

TEST(ProceduralObjects, HouseholdKindsBuildAtTheirDefaultMassesAndSizes) {
  struct Expect {
    std::string name;
    double mass;
    Eigen::Vector3d size;  // of the visual's bounds, to 1 mm
  };
  const std::vector<Expect> expected = {
      {"cup", 0.22, {0.10, 0.10, 0.11}},
      {"saucepan", 0.70, {0.09 + 0.09 + 0.17, 0.18, 0.10}},
      {"kettle", 0.80, {0.08 + 0.08 + (0.07 + 0.012) * std::sqrt(0.5), 0.16, 0.16 + 0.045 + 0.009}},
      {"funnel", 0.12, {0.16, 0.16, 0.15}},
      {"spray_can", 0.35, {0.068, 0.068, 0.19 + 0.045 + 0.7 * 0.012}},
      {"half_pipe", 0.20, {0.25, 0.11, 0.055}},
      {"wedge", 0.35, {0.20, 0.05, 0.075}},
      {"tin", 0.60, {0.148, 0.098, 0.09}},
      {"tube", 0.12, {0.04, 0.04, 0.25}},
  };
  for (const Expect& e : expected) {
    SCOPED_TRACE(e.name);
    const ProceduralObject o = make_procedural(e.name, {}, "test");
    EXPECT_NEAR(o.default_mass, e.mass, 1e-9);
    const Eigen::Vector3d size = bounds(o.visual).sizes();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(size[k], e.size[k], 0.0025) << "axis " << k;
  }
}

TEST(ProceduralObjects, OpenKindsKeepTheirInsidesOpen) {
  const ProceduralObject cup = make_procedural("cup", {}, "test");
  EXPECT_TRUE(open_at(cup, {0, 0, 0.06}));
  EXPECT_FALSE(open_at(cup, {0, 0, 0.004}));  // the bottom is solid
  const ProceduralObject pan = make_procedural("saucepan", {}, "test");
  EXPECT_TRUE(open_at(pan, {0, 0, 0.05}));
  EXPECT_FALSE(open_at(pan, {0.09 + 0.1, 0, 0.085}));  // along the handle
  const ProceduralObject funnel = make_procedural("funnel", {}, "test");
  for (double z : {0.01, 0.05, 0.12}) EXPECT_TRUE(open_at(funnel, {0, 0, z})) << z;  // open through
  const ProceduralObject gutter = make_procedural("half_pipe", {}, "test");
  EXPECT_TRUE(open_at(gutter, {0, 0, 0.03}));
  EXPECT_FALSE(open_at(gutter, {0, 0.01, 0.002}));  // the bottom of the shell
  // The kettle is closed, and its handle's arch stays open under it.
  const ProceduralObject kettle = make_procedural("kettle", {}, "test");
  EXPECT_FALSE(open_at(kettle, {0, 0, 0.08}));
  EXPECT_TRUE(open_at(kettle, {0, 0, 0.16 + 0.02}));
  EXPECT_FALSE(open_at(kettle, {0.01, 0, 0.16 + 0.045}));  // the top of the arch
}

TEST(ProceduralObjects, ParametersChangeSizeAndMassScalesWithVolume) {
  const ProceduralObject big = make_procedural("wedge", {{"width", 0.10}}, "test");
  EXPECT_NEAR(big.default_mass, 0.70, 1e-9);  // twice as wide, twice the mass
  EXPECT_NEAR(bounds(big.visual).sizes().y(), 0.10, 1e-12);
  const ProceduralObject tall = make_procedural("tube", {{"height", 0.5}}, "test");
  EXPECT_NEAR(tall.default_mass, 0.24, 1e-9);
  const ProceduralObject flat = make_procedural("box", {{"size_z", 0.04}}, "test");  // a flat box
  EXPECT_NEAR(bounds(flat.visual).sizes().z(), 0.04, 1e-12);
}

TEST(ProceduralObjects, BadParametersAreInputErrorsThatSayWhy) {
  expect_input_error("cup", {{"bottom_radius", 0.06}}, "bottom_radius");
  expect_input_error("cup", {{"wall", 0.04}}, "wall");
  expect_input_error("saucepan", {{"handle_height", 0.2}}, "handle");
  expect_input_error("saucepan", {{"handle_width", 0.1}}, "handle_width");
  expect_input_error("kettle", {{"top_radius", 0.09}}, "top_radius");
  expect_input_error("kettle", {{"handle_radius", 0.07}}, "handle");
  expect_input_error("kettle", {{"spout_radius", 0.03}}, "spout_radius");
  expect_input_error("funnel", {{"stem_radius", 0.09}}, "stem_radius");
  expect_input_error("funnel", {{"wall", 0.02}}, "wall");
  expect_input_error("spray_can", {{"cap_radius", 0.04}}, "cap_radius");
  expect_input_error("spray_can", {{"nozzle", 0.03}}, "nozzle");
  expect_input_error("half_pipe", {{"wall", 0.06}}, "wall");
  expect_input_error("wedge", {{"low_height", 0.09}}, "low_height");
  expect_input_error("tin", {{"corner_radius", 0.05}}, "corner_radius");
  expect_input_error("tin", {{"lip_height", 0.05}}, "lip_height");
  expect_input_error("tube", {{"radius", -0.01}}, "a length in (0, 1] m");
  // Found by fuzz_testset (issue 19): a bottle of radius 5 m took seconds to build.
  expect_input_error("bottle", {{"radius", 5.042}}, "a length in (0, 1] m");
  expect_input_error("tube", {{"length", 0.3}}, "no parameter 'length'");
  expect_input_error("teapot", {}, "unknown procedural object");
}
