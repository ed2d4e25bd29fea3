#include "core/learning/contact_model.h"

#include "core/density/vmf.h"
#include "core/hand/link_surface.h"

namespace gengrasp {

KernelBandwidth ContactModelParams::bandwidth(DescriptorKind kind) const {
  KernelBandwidth b;
  b.sigma_p = sigma_p;
  b.kappa = vmf_kappa_for_rotation_stddev(rotation_sigma);
  b.sigma_r = kind == DescriptorKind::kFpfh ? sigma_r_fpfh : sigma_r_curvature;
  return b;
}

void SurfacePatch::build_index(double cell) {
  grid.build(p_L, cell);
  box.setEmpty();
  for (const Eigen::Vector3f& p : p_L) box.extend(p);
  for (auto* v : {&gx, &gy, &gz, &gnx, &gny, &gnz}) v->clear();
  for (int i : grid.order()) {
    const Eigen::Vector3f& p = p_L[static_cast<std::size_t>(i)];
    const Eigen::Vector3f& n = n_L[static_cast<std::size_t>(i)];
    gx.push_back(p.x()), gy.push_back(p.y()), gz.push_back(p.z());
    gnx.push_back(n.x()), gny.push_back(n.y()), gnz.push_back(n.z());
  }
}

namespace {
// The surface frame V in the link frame L from u = X_VL: X_LV = u^-1.
void add_patch_point(SurfacePatch& patch, const Pose& X_VL) {
  const Pose X_LV = X_VL.inverse();
  patch.p_L.push_back(X_LV.translation().cast<float>());
  patch.n_L.push_back(X_LV.linear().col(2).cast<float>());
}
}  // namespace

ContactModel learn_contact_model(const LinkSurface& surface, const Pose& X_WL,
                                 const SurfaceFeatures& features, const ContactModelParams& params) {
  ContactModel m;
  m.density = KernelDensity(features.descriptor_dim());
  std::vector<float> r(static_cast<size_t>(features.descriptor_dim()));
  std::vector<std::pair<size_t, double>> hits;
  for (size_t j = 0; j < features.size(); ++j) {
    const double F = receptive_field_weight(surface, X_WL, features.points[j].p, params.field);
    if (F > 0.0) hits.emplace_back(j, F);
  }
  if (static_cast<int>(hits.size()) < params.min_points) return m;
  m.density.reserve(hits.size());
  for (const auto& [j, F] : hits) {
    const SurfaceFeature& f = features.points[j];
    Pose X_WV = Pose::Identity();
    X_WV.linear() = f.R;
    X_WV.translation() = f.p;
    // Eq. 12: u = v^-1 o s, the link pose in the surface feature's frame.
    const Pose X_VL = X_WV.inverse() * X_WL;
    features.descriptor_of(j, r.data());
    m.density.add(X_VL.translation(), Eigen::Quaterniond(X_VL.rotation()).normalized(), r.data(), F);
    m.norm += F;  // Eq. 14
    add_patch_point(m.patch, X_VL);
  }
  m.density.finalize(params.bandwidth(features.descriptor));
  m.patch.build_index(0.01);
  return m;
}

void rebuild_patch(ContactModel& model, double grid_cell) {
  model.patch = SurfacePatch{};
  const size_t n = model.density.size();
  model.patch.p_L.resize(n);
  model.patch.n_L.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Pose X_VL = Pose::Identity();
    X_VL.linear() = model.density.orientation(i).toRotationMatrix();
    X_VL.translation() = model.density.position(i);
    const Pose X_LV = X_VL.inverse();
    model.patch.p_L[i] = X_LV.translation().cast<float>();
    model.patch.n_L[i] = X_LV.linear().col(2).cast<float>();
  }
  model.patch.build_index(grid_cell);
}

}  // namespace gengrasp
