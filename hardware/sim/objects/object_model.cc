#include "hardware/sim/objects/object_model.h"

#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_topology.h"
#include "hardware/sim/objects/procedural_object.h"

namespace gengrasp::sim {
namespace {

// Pieces smaller than this are dropped (MuJoCo cannot weigh or collide them well).
constexpr double kMinPieceVolume = 1e-9;  // m^3, one cubic millimetre

std::vector<TriangleMesh> pieces_from_files(const ObjectSpec& spec) {
  std::vector<TriangleMesh> pieces;
  for (const std::string& file : spec.collision) {
    const TriangleMesh mesh = load_triangle_mesh(file, spec.scale);
    int kept = 0;
    for (const TriangleMesh& component : connected_components(mesh)) {
      TriangleMesh hull = convex_hull(component.vertices);
      if (hull.empty() || mass_properties(hull).volume < kMinPieceVolume) continue;
      pieces.push_back(std::move(hull));
      ++kept;
    }
    if (kept == 0) throw InputError(file, "collision mesh holds no solid convex piece");
  }
  return pieces;
}

}  // namespace

ObjectModel build_object(const ObjectSpec& spec) {
  ObjectModel m;
  m.name = spec.name;
  m.friction = spec.friction;
  double default_mass = -1.0;
  std::string source = spec.where;
  if (!spec.procedural.empty()) {
    ProceduralObject p = make_procedural(spec.procedural, spec.params, spec.where);
    m.visual = std::move(p.visual);
    m.pieces = std::move(p.pieces);
    default_mass = p.default_mass;
  } else {
    source = spec.mesh;
    m.visual = load_triangle_mesh(spec.mesh, spec.scale);
    if (!spec.collision.empty()) {
      m.pieces = pieces_from_files(spec);
    } else {
      m.pieces = convex_decomposition(m.visual, spec.mesh, spec.decomposition);
      m.decomposed = true;
    }
  }
  // Mass properties from the closed visual surface when it is one, otherwise
  // from the convex pieces.
  MassProperties mp;
  if (check_edges(m.visual).nearly_watertight()) {
    mp = mass_properties(m.visual);
    if (mp.volume < 0) {  // inside out: turn the faces around
      flip_winding(m.visual);
      mp = mass_properties(m.visual);
    }
  }
  if (!(mp.volume > kMinPieceVolume)) {
    std::vector<MassProperties> parts;
    for (const auto& piece : m.pieces) parts.push_back(mass_properties(piece));
    mp = combine(parts);
  }
  if (!(mp.volume > kMinPieceVolume)) throw InputError(source, "object has no volume");
  m.volume = mp.volume;
  m.com = mp.com;

  if (spec.mass && spec.density) throw InputError(spec.where, "give the object's mass or its density, not both");
  if (spec.mass) {
    if (!(*spec.mass > 0.0) || !std::isfinite(*spec.mass))
      throw InputError(spec.where, "object mass must be positive, got " + std::to_string(*spec.mass));
    m.mass = *spec.mass;
  } else if (spec.density) {
    if (!(*spec.density > 0.0) || !std::isfinite(*spec.density))
      throw InputError(spec.where, "object density must be positive, got " + std::to_string(*spec.density));
    m.mass = *spec.density * m.volume;
  } else {
    m.mass = default_mass > 0 ? default_mass : kDefaultDensity * m.volume;
  }
  m.inertia = mp.inertia * (m.mass / m.volume);
  return m;
}

}  // namespace gengrasp::sim
