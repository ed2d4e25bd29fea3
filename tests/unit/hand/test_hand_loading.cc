// Loading hands: the bundled hand, the Allegro hand, mesh formats and paths, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../common/shared_data.h"
#include "core/common/atomic_file.h"
#include "core/common/random.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_io.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/hand/resource_path.h"
#include "hand_test_util.h"

using namespace gengrasp;
using test::input_error_of;
using test::robot;
using test::TempDir;

namespace {

const char* kTwoLinks =
    "<link name=\"a\"/><link name=\"b\"/>\n"
    "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
    "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";

// A link with one collision mesh.
std::string mesh_link(const std::string& name, const std::string& file,
                      const std::string& scale = "") {
  return "<link name=\"" + name + "\"><collision><geometry><mesh filename=\"" + file + "\"" +
         (scale.empty() ? "" : " scale=\"" + scale + "\"") + "/></geometry></collision></link>\n";
}

std::string load_error(const TempDir& dir, const std::string& body) {
  const std::string path = dir.write("hand.urdf", robot(body));
  return input_error_of([&] { load_hand(path); });
}

}  // namespace

TEST(BundledHand, FifteenActuatedJointsWithCoupledDistals) {
  const HandModel m = load_hand(test::bundled_hand_path());
  EXPECT_EQ(m.name(), "five_finger");
  EXPECT_EQ(m.link(m.wrist_link()).name, "palm");
  EXPECT_EQ(m.num_dof(), 15);
  EXPECT_EQ(m.num_links(), 21);
  EXPECT_EQ(m.num_joints(), 20);
  EXPECT_TRUE(m.warnings().empty()) << m.warnings().front();
  for (const std::string f : {"thumb", "index", "middle", "ring", "little"}) {
    for (const std::string j : {"_abduction", "_mcp", "_pip"}) EXPECT_GE(m.dof_index(f + j), 0) << f + j;
    const HandJoint& dip = m.joint(m.joint_index(f + "_dip"));
    ASSERT_TRUE(dip.has_mimic);
    EXPECT_EQ(m.joint(dip.mimic.joint).name, f + "_pip");
    EXPECT_EQ(dip.mimic.multiplier, 1.0);
    EXPECT_EQ(dip.dof, -1);
    EXPECT_EQ(dip.q_source, m.dof_index(f + "_pip"));
  }
  // Palm and 15 phalanges touch objects; the knuckle links have no geometry.
  EXPECT_EQ(m.contact_links().size(), 16u);
  double mass = 0;
  for (const HandLink& l : m.links()) {
    mass += l.inertial.mass;
    const Eigen::Vector3d d = l.inertial.inertia.diagonal();
    EXPECT_GT(d.minCoeff(), 0.0) << l.name;
    // Triangle inequality of principal moments: a physical body.
    EXPECT_LE(d.maxCoeff(), d.sum() - d.maxCoeff() + 1e-15) << l.name;
  }
  EXPECT_NEAR(mass, 1.475, 1e-9);
  for (int i = 0; i < m.num_dof(); ++i) EXPECT_LT(m.lower_limits()[i], m.upper_limits()[i]);
}

TEST(BundledHand, SizeIsAboutOneAndAHalfHumanHands) {
  const HandModel m = load_hand(test::bundled_hand_path());
  HandWorkspace ws = make_workspace(m);
  forward_kinematics(m, Pose::Identity(), Eigen::VectorXd::Zero(m.num_dof()), ws);
  const Eigen::AlignedBox3d box = hand_bounds(m, ws);
  // Wrist to middle fingertip: 0.150 + 0.060 + 0.038 + 0.030 + 0.0115 = 0.2895 m
  // (a human hand is about 0.19 m).
  EXPECT_NEAR(box.max().z(), 0.2895, 1e-9);
  EXPECT_NEAR(box.min().z(), 0.0, 1e-9);
  // Palm 0.126 m wide (a human palm: about 0.085 m); the thumb sticks out to the side at zero.
  EXPECT_NEAR(m.surface(0).bounds().sizes().y(), 0.126, 1e-12);
  EXPECT_NEAR(box.max().y() - box.min().y(), 0.22, 0.01);
}

TEST(AllegroHand, LoadsUnchangedWith16RevoluteDof) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandModel m = load_hand(test::allegro_path());
  EXPECT_EQ(m.num_dof(), 16);
  EXPECT_EQ(m.link(0).name, "base_link");
  EXPECT_EQ(m.num_links(), 23);
  int revolute = 0;
  for (const HandJoint& j : m.joints()) revolute += j.type == JointType::kRevolute;
  EXPECT_EQ(revolute, 16);
  // Document order, depth first: the first finger follows the palm's virtual links.
  EXPECT_EQ(m.link(1).name, "palm");
  EXPECT_EQ(m.link(3).name, "link_0.0");
  EXPECT_EQ(m.link(7).name, "link_3.0_tip");
  EXPECT_EQ(m.dof_names().front(), "joint_0.0");
  EXPECT_EQ(m.dof_names().back(), "joint_15.0");
  EXPECT_NEAR(m.lower_limits()[12], 0.263, 1e-12);
  // base_link and 20 finger links have boxes or meshes; palm and wrist are virtual.
  EXPECT_EQ(m.contact_links().size(), 21u);
  const HandLink& tip = m.link(m.link_index("link_3.0_tip"));
  ASSERT_EQ(tip.collision.size(), 1u);
  ASSERT_EQ(tip.collision[0].type, ShapeType::kMesh);
  ASSERT_TRUE(tip.collision[0].mesh);
  EXPECT_GT(tip.collision[0].mesh->mesh().triangles.size(), 500u);
  int visual_meshes = 0;
  for (const HandLink& l : m.links())
    for (const Shape& s : l.visual) visual_meshes += s.type == ShapeType::kMesh && s.mesh != nullptr;
  EXPECT_EQ(visual_meshes, 21);
}

TEST(AllegroHand, WristLinkSelectsASubtree) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  HandLoadOptions opts;
  opts.wrist_link = "link_4.0";
  const HandModel m = load_hand(test::allegro_path(), opts);
  EXPECT_EQ(m.num_links(), 5);
  EXPECT_EQ(m.num_dof(), 3);
  EXPECT_EQ(m.dof_names().front(), "joint_5.0");
  ASSERT_FALSE(m.warnings().empty());
  EXPECT_NE(m.warnings().back().find("left out"), std::string::npos);
}

TEST(AllegroHand, ContactLinksByName) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  HandLoadOptions opts;
  opts.contact_links = {"link_3.0_tip", "link_15.0_tip"};
  const HandModel m = load_hand(test::allegro_path(), opts);
  ASSERT_EQ(m.contact_links().size(), 2u);
  EXPECT_EQ(m.link(m.contact_links()[1]).name, "link_15.0_tip");
  opts.contact_links = {"palm"};
  EXPECT_NE(input_error_of([&] { load_hand(test::allegro_path(), opts); })
                .find("contact link 'palm' has no collision geometry"),
            std::string::npos);
  opts.contact_links = {"nope"};
  EXPECT_NE(input_error_of([&] { load_hand(test::allegro_path(), opts); }).find("'nope' not found"),
            std::string::npos);
}

TEST(Meshes, ObjWithScaleAndRelativePath) {
  TempDir dir("obj");
  dir.write("meshes/cube.obj", test::cube_obj());
  const std::string path =
      dir.write("hand.urdf", robot(mesh_link("a", "meshes/cube.obj", "0.01 0.02 0.03")));
  const HandModel m = load_hand(path);
  const LinkSurface& s = m.surface(0);
  ASSERT_FALSE(s.empty());
  EXPECT_TRUE(s.shapes()[0].mesh->closed());
  EXPECT_NEAR(s.bounds().max().x(), 0.005, 1e-12);
  EXPECT_NEAR(s.bounds().max().y(), 0.01, 1e-12);
  EXPECT_NEAR(s.bounds().min().z(), -0.015, 1e-12);
  EXPECT_NEAR(s.signed_distance(Eigen::Vector3d::Zero()), -0.005, 1e-12);
  EXPECT_NEAR(s.signed_distance(Eigen::Vector3d(0, 0, 0.02)), 0.005, 1e-12);
}

TEST(Meshes, MirroringScaleKeepsOutwardTriangles) {
  TempDir dir("mirror");
  dir.write("cube.obj", test::cube_obj());
  const std::string path = dir.write("hand.urdf", robot(mesh_link("a", "cube.obj", "-0.01 0.01 0.01")));
  const HandModel m = load_hand(path);
  EXPECT_GT(mass_properties(m.surface(0).shapes()[0].mesh->mesh()).volume, 0.0);
  EXPECT_LT(m.surface(0).signed_distance(Eigen::Vector3d::Zero()), 0.0);
}

TEST(Meshes, StlThroughPackagePaths) {
  TempDir dir("stl");
  std::string stl = "solid cube\n";
  const TriangleMesh box = make_box_mesh(Eigen::Vector3d(0.02, 0.02, 0.02));
  for (const auto& t : box.triangles) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = box.vertices[t[k]];
      stl += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
             std::to_string(v.z()) + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid cube\n";
  dir.write("share/mypkg/meshes/cube.stl", stl);
  const std::string body = mesh_link("a", "package://mypkg/meshes/cube.stl");
  const std::string path = dir.write("elsewhere/hand.urdf", robot(body));
  // Not found without a search path...
  const std::string err = input_error_of([&] { load_hand(path); });
  EXPECT_NE(err.find("link 'a' collision[0]: mesh 'package://mypkg/meshes/cube.stl' not found"),
            std::string::npos)
      << err;
  // ...found through DIR/NAME/... and through DIR named NAME.
  for (const std::string& search : {dir.path() + "/share", dir.path() + "/share/mypkg/"}) {
    HandLoadOptions opts;
    opts.package_paths = {search};
    const HandModel m = load_hand(path, opts);
    const Shape& s = m.link(0).collision[0];
    EXPECT_EQ(s.mesh_path, dir.path() + "/share/mypkg/meshes/cube.stl");
    // STL repeats vertices per facet: welded back to a closed box.
    EXPECT_EQ(s.mesh->mesh().vertices.size(), 8u);
    EXPECT_TRUE(s.mesh->closed());
  }
  // A URDF inside the package finds it by walking up.
  const std::string inside = dir.write("share/mypkg/urdf/hand.urdf", robot(body));
  EXPECT_NO_THROW(load_hand(inside));
}

TEST(Meshes, ColladaUpAxisAndUnits) {
  TempDir dir("dae");
  // One triangle with a vertex 20 units up the file's up axis; units are millimetres.
  const auto dae = [](const std::string& up, const std::string& verts) {
    return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
           "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
           "<asset><unit name=\"millimeter\" meter=\"0.001\"/><up_axis>" + up + "</up_axis></asset>\n"
           "<library_geometries><geometry id=\"g\"><mesh>\n"
           "<source id=\"p\"><float_array id=\"pa\" count=\"9\">" + verts + "</float_array>\n"
           "<technique_common><accessor source=\"#pa\" count=\"3\" stride=\"3\"><param name=\"X\" "
           "type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>"
           "</accessor></technique_common></source>\n"
           "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
           "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 2</p>"
           "</triangles></mesh></geometry></library_geometries>\n"
           "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\"><instance_geometry "
           "url=\"#g\"/></node></visual_scene></library_visual_scenes>\n"
           "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";
  };
  const std::string z_up = dir.write("z_up.dae", dae("Z_UP", "0 0 0 10 0 0 0 0 20"));
  const std::string y_up = dir.write("y_up.dae", dae("Y_UP", "0 0 0 10 0 0 0 20 0"));
  for (const std::string& file : {z_up, y_up}) {
    const TriangleMesh m = load_triangle_mesh(file);
    const Eigen::AlignedBox3d b = bounds(m);
    EXPECT_NEAR(b.max().z(), 0.02, 1e-8) << file;  // up is +z in the link frame
    EXPECT_NEAR(b.max().x(), 0.01, 1e-8) << file;
    EXPECT_NEAR(b.sizes().y(), 0.0, 1e-8) << file;
  }
  // As a URDF visual with a scale on top of the unit.
  const std::string path = dir.write(
      "hand.urdf", robot("<link name=\"a\"><visual><geometry><mesh filename=\"y_up.dae\" "
                         "scale=\"2 2 2\"/></geometry></visual></link>"));
  const HandModel m = load_hand(path);
  ASSERT_TRUE(m.link(0).visual[0].mesh);
  EXPECT_NEAR(m.link(0).visual[0].mesh->bounds().max().z(), 0.04, 1e-8);  // float files
  EXPECT_TRUE(m.contact_links().empty());  // visual only: nothing to touch with
}

TEST(Meshes, MissingMeshAllowedForReporting) {
  TempDir dir("missing_ok");
  const std::string path = dir.write("hand.urdf", robot(mesh_link("a", "meshes/none.obj")));
  HandLoadOptions opts;
  opts.allow_missing_meshes = true;
  const HandModel m = load_hand(path, opts);
  ASSERT_EQ(m.link(0).collision.size(), 1u);
  EXPECT_FALSE(m.link(0).collision[0].has_geometry());
  EXPECT_TRUE(m.link(0).collision[0].mesh_path.empty());
  EXPECT_TRUE(m.surface(0).empty());
}

TEST(ResourcePath, Forms) {
  TempDir dir("res");
  const std::string file = dir.write("a/b.obj", "x");
  EXPECT_EQ(resolve_resource("b.obj", dir.path() + "/a", {}).path, file);
  EXPECT_EQ(resolve_resource(file, "/nowhere", {}).path, file);
  EXPECT_EQ(resolve_resource("file://" + file, "/nowhere", {}).path, file);
  EXPECT_FALSE(resolve_resource("package://", dir.path(), {}).found());
  EXPECT_FALSE(resolve_resource("package://x/y.obj", dir.path(), {dir.path()}).found());
}

// --- Bad input: each gives a message naming the file and the element ---

TEST(BadUrdf, MissingFile) {
  const std::string msg = input_error_of([] { load_hand("/nonexistent/hand.urdf"); });
  EXPECT_EQ(msg, "/nonexistent/hand.urdf: file not found");
}

TEST(BadUrdf, MissingMesh) {
  TempDir dir("bad");
  const std::string msg = load_error(dir, mesh_link("a", "meshes/none.obj"));
  EXPECT_NE(msg.find("hand.urdf: link 'a' collision[0]: mesh 'meshes/none.obj' not found"),
            std::string::npos)
      << msg;
}

TEST(BadUrdf, UnreadableMesh) {
  TempDir dir("bad");
  dir.write("garbage.obj", "this is not a mesh\n");
  const std::string msg = load_error(dir, mesh_link("a", "garbage.obj"));
  EXPECT_NE(msg.find("link 'a' collision[0]:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("garbage.obj"), std::string::npos) << msg;
}

TEST(BadUrdf, MalformedXml) {
  TempDir dir("bad");
  const std::string path = dir.write("hand.urdf", "<robot name=\"r\">\n  <link name=\"a\"/>\n  <joint name=\"x\" ");
  const std::string msg = input_error_of([&] { load_hand(path); });
  EXPECT_NE(msg.find("hand.urdf: malformed XML at line 3"), std::string::npos) << msg;
  EXPECT_NE(input_error_of([&] { load_hand(dir.write("empty.urdf", "")); }).find("empty.urdf: malformed XML"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { load_hand(dir.write("html.urdf", "<html/>")); }).find("no <robot> element"),
            std::string::npos);
}

TEST(BadUrdf, UnknownJointType) {
  TempDir dir("bad");
  const std::string msg = load_error(
      dir, std::string(kTwoLinks) + "<link name=\"c\"/><joint name=\"j2\" type=\"fancy\"><parent "
                                    "link=\"b\"/><child link=\"c\"/></joint>");
  EXPECT_NE(msg.find("hand.urdf: joint 'j2' (line 5): unknown joint type 'fancy'"), std::string::npos)
      << msg;
  const std::string floating = load_error(
      dir, std::string(kTwoLinks) + "<link name=\"c\"/><joint name=\"f\" type=\"floating\"><parent "
                                    "link=\"b\"/><child link=\"c\"/></joint>");
  EXPECT_NE(floating.find("joint 'f' (line 5): type 'floating' is not supported"), std::string::npos)
      << floating;
}

TEST(BadUrdf, ZeroAxis) {
  TempDir dir("bad");
  const std::string msg = load_error(
      dir, std::string(kTwoLinks) + "<link name=\"c\"/><joint name=\"j3\" type=\"revolute\"><parent "
           "link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 0\"/><limit lower=\"0\" upper=\"1\" "
           "effort=\"1\" velocity=\"1\"/></joint>");
  EXPECT_NE(msg.find("hand.urdf: joint 'j3': zero axis"), std::string::npos) << msg;
}

TEST(BadUrdf, KinematicLoop) {
  TempDir dir("bad");
  // A link with two parents.
  const std::string two = load_error(
      dir, std::string(kTwoLinks) + "<link name=\"c\"/>"
           "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>"
           "<joint name=\"j3\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>");
  EXPECT_NE(two.find("hand.urdf: joint 'j3': link 'b' already has parent joint 'j1' (kinematic loop"),
            std::string::npos)
      << two;
  // A closed chain where every link has one parent.
  const std::string ring = load_error(
      dir, "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
           "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>"
           "<joint name=\"j3\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>");
  EXPECT_NE(ring.find("hand.urdf: joints 'j2', 'j3' form a kinematic loop"), std::string::npos) << ring;
  const std::string self = load_error(
      dir, "<link name=\"a\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child "
           "link=\"a\"/></joint>");
  EXPECT_NE(self.find("kinematic loop"), std::string::npos) << self;
}

TEST(BadUrdf, MimicPointingNowhere) {
  TempDir dir("bad");
  const std::string msg = load_error(
      dir, std::string(kTwoLinks) + "<link name=\"c\"/><joint name=\"j2\" type=\"revolute\"><parent "
           "link=\"b\"/><child link=\"c\"/><mimic joint=\"nowhere\"/><limit lower=\"0\" upper=\"1\" "
           "effort=\"1\" velocity=\"1\"/></joint>");
  EXPECT_NE(msg.find("hand.urdf: joint 'j2': mimics joint 'nowhere', which does not exist"),
            std::string::npos)
      << msg;
  const std::string cycle = load_error(
      dir, std::string(kTwoLinks) + "<link name=\"c\"/><joint name=\"j2\" type=\"revolute\"><parent "
           "link=\"b\"/><child link=\"c\"/><mimic joint=\"j2\"/><limit lower=\"0\" upper=\"1\" "
           "effort=\"1\" velocity=\"1\"/></joint>");
  EXPECT_NE(cycle.find("joint 'j2': mimics itself"), std::string::npos) << cycle;
}

TEST(BadUrdf, NanInOrigin) {
  TempDir dir("bad");
  const std::string msg = load_error(
      dir, std::string(kTwoLinks) + "<link name=\"c\"/><joint name=\"j2\" type=\"fixed\"><parent "
           "link=\"b\"/><child link=\"c\"/><origin xyz=\"0 nan 0\"/></joint>");
  EXPECT_NE(msg.find("hand.urdf: joint 'j2' <origin> (line 5) xyz=\"0 nan 0\": 'nan' is not a finite number"),
            std::string::npos)
      << msg;
  const std::string in_link = load_error(
      dir, "<link name=\"a\"><collision><origin rpy=\"0 inf 0\"/><geometry><box size=\"1 1 1\"/>"
           "</geometry></collision></link>");
  EXPECT_NE(in_link.find("link 'a' <collision> <origin> (line 3) rpy=\"0 inf 0\": 'inf'"),
            std::string::npos)
      << in_link;
}

TEST(BadUrdf, OtherProblems) {
  TempDir dir("bad");
  // urdfdom drops elements it cannot read and goes on; here that is an error.
  EXPECT_NE(load_error(dir, "<link name=\"a\"><collision><geometry><capsule radius=\"1\" "
                            "length=\"1\"/></geometry></collision></link>")
                .find("invalid URDF: Unknown geometry type 'capsule'"),
            std::string::npos);
  EXPECT_NE(load_error(dir, "<link name=\"a\"><collision><geometry><box size=\"1 0 1\"/></geometry>"
                            "</collision></link>")
                .find("link 'a' collision[0]: box size must be positive"),
            std::string::npos);
  EXPECT_NE(load_error(dir, std::string(kTwoLinks) + "<link name=\"c\"/><joint name=\"j2\" "
                            "type=\"prismatic\"><parent link=\"b\"/><child link=\"c\"/><limit "
                            "lower=\"1\" upper=\"0\" effort=\"1\" velocity=\"1\"/></joint>")
                .find("joint 'j2': lower limit 1 above upper limit 0"),
            std::string::npos);
  EXPECT_NE(load_error(dir, "<link name=\"a\"/><link name=\"b\"/>")
                .find("invalid URDF: Failed to find root link: Two root links found: [a] and [b]"),
            std::string::npos);
  HandLoadOptions opts;
  opts.wrist_link = "nope";
  const std::string path = dir.write("ok.urdf", robot(kTwoLinks));
  EXPECT_EQ(input_error_of([&] { load_hand(path, opts); }), path + ": wrist link 'nope' not found");
}

// Every truncation and many corruptions of a real file: an InputError or a model, never a crash.
TEST(BadUrdf, CorruptedFilesNeverCrash) {
  TempDir dir("fuzz");
  const std::string text = read_file(test::bundled_hand_path());
  Rng rng(99);
  for (int n = 0; n < 150; ++n) {
    std::string t = text;
    if (n % 2 == 0) {
      t = t.substr(0, rng.index(t.size()));
    } else {
      for (int k = 0; k < 3; ++k) t[rng.index(t.size())] = "<>\"/= x0-."[rng.index(10)];
    }
    const std::string path = dir.write("fuzz.urdf", t);
    try {
      const HandModel m = load_hand(path);
      EXPECT_GE(m.num_links(), 1);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
    }
  }
}

// Every link but the wrist names the joint that leads to it, and that joint names it back.
TEST(HandTree, ParentJointOfEveryLinkIsConsistent) {
  for (const std::string& path : {test::bundled_hand_path(), test::allegro_path()}) {
    if (path == test::allegro_path()) GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);  // the bundled hand first
    const HandModel m = load_hand(path);
    EXPECT_EQ(m.link(0).parent_joint, -1) << path;
    for (int l = 1; l < m.num_links(); ++l) {
      const int j = m.link(l).parent_joint;
      ASSERT_GE(j, 0) << path << " link " << m.link(l).name;
      EXPECT_EQ(m.joint(j).child_link, l) << path;
      EXPECT_EQ(m.joint(j).parent_link, m.link(l).parent) << path;
    }
  }
}
