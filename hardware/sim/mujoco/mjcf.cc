#include "hardware/sim/mujoco/mjcf.h"

#include <array>
#include <cstdio>
#include <sstream>

namespace gengrasp::sim {

std::string mjcf_numbers(const double* values, int n) {
  std::string out;
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", values[i] == 0.0 ? 0.0 : values[i]);  // no "-0"
    if (i) out += ' ';
    out += buf;
  }
  return out;
}

std::string mjcf_vec(const Eigen::Vector3d& v) { return mjcf_numbers(v.data(), 3); }

std::string mjcf_quat(const Pose& X) {
  Eigen::Quaterniond q(X.rotation());
  q.normalize();
  const double w[4] = {q.w(), q.x(), q.y(), q.z()};
  return mjcf_numbers(w, 4);
}

void add_table_and_object(const Scene& scene, const ObjectModel& object, const Pose& X_WO,
                          MjcfParts& parts) {
  std::ostringstream asset, body;
  // The table top collides as the plane z = 0: MuJoCo 2.2's box-mesh collider
  // makes a single contact point, so an object standing on a box would rock;
  // the plane collider makes one per touching vertex. The plane's size only
  // sets how it is drawn; the camera sees the finite table (scene_surface).
  const TableSpec& t = scene.table;
  const double table_half[3] = {0.5 * t.size.x(), 0.5 * t.size.y(), 0.5 * t.thickness};
  const double table_pos[3] = {t.center.x(), t.center.y(), 0.0};
  const double fr[3] = {object.friction.sliding, object.friction.torsional, object.friction.rolling};
  body << "<geom name=\"" << kTableGeom << "\" type=\"plane\" size=\"" << mjcf_numbers(table_half, 3)
       << "\" pos=\"" << mjcf_numbers(table_pos, 3) << "\" friction=\"" << mjcf_numbers(fr, 3)
       << "\" rgba=\"0.6 0.5 0.4 1\"/>\n";

  body << "<body name=\"" << kObjectBody << "\" pos=\"" << mjcf_vec(X_WO.translation()) << "\" quat=\""
       << mjcf_quat(X_WO) << "\">\n<freejoint name=\"object_free\"/>\n";
  const Eigen::Matrix3d& I = object.inertia;
  const double full[6] = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
  body << "<inertial pos=\"" << mjcf_vec(object.com) << "\" mass=\"" << mjcf_numbers(&object.mass, 1)
       << "\" fullinertia=\"" << mjcf_numbers(full, 6) << "\"/>\n";
  for (size_t i = 0; i < object.pieces.size(); ++i) {
    const std::string name = "object_piece_" + std::to_string(i);
    const auto& v = object.pieces[i].vertices;
    asset << "<mesh name=\"" << name << "\" vertex=\"";
    for (size_t k = 0; k < v.size(); ++k) asset << (k ? " " : "") << mjcf_vec(v[k]);
    asset << "\"/>\n";
    body << "<geom name=\"" << name << "\" type=\"mesh\" mesh=\"" << name << "\" friction=\""
         << mjcf_numbers(fr, 3) << "\" rgba=\"0.8 0.3 0.3 1\"/>\n";
  }
  body << "</body>\n";
  parts.asset += asset.str();
  parts.worldbody += body.str();
}

std::string assemble_mjcf(const MjcfParts& parts, const PhysicsOptions& physics, const std::string& model_name) {
  std::ostringstream x;
  x << "<mujoco model=\"" << model_name << "\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"auto\" boundmass=\"1e-5\" boundinertia=\"1e-10\" balanceinertia=\"true\"/>\n"
    << "<option timestep=\"" << mjcf_numbers(&physics.timestep, 1) << "\" impratio=\""
    << mjcf_numbers(&physics.impratio, 1) << "\" noslip_iterations=\"" << physics.noslip_iterations
    << "\" cone=\"" << (physics.elliptic_cones ? "elliptic" : "pyramidal") << "\" gravity=\"0 0 "
    << mjcf_numbers(std::array<double, 1>{-physics.gravity}.data(), 1) << "\"/>\n"
    << "<size nconmax=\"" << physics.max_contacts << "\" njmax=\"" << physics.max_constraints << "\"/>\n"
    << "<default><geom condim=\"" << physics.condim << "\" solref=\""
    << mjcf_numbers(&physics.contact_timeconst, 1) << " 1\"/></default>\n";
  auto section = [&](const char* tag, const std::string& body) {
    if (!body.empty()) x << "<" << tag << ">\n" << body << "</" << tag << ">\n";
  };
  section("asset", parts.asset);
  x << "<worldbody>\n" << parts.worldbody << "</worldbody>\n";
  section("contact", parts.contact);
  section("equality", parts.equality);
  section("actuator", parts.actuator);
  section("sensor", parts.sensor);
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace gengrasp::sim
