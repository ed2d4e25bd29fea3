#include "core/learning/model_io.h"

#include <cmath>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/binary_io.h"
#include "core/common/error.h"

namespace gengrasp {

namespace {

constexpr char kMagic[8] = {'G', 'G', 'M', 'O', 'D', 'E', 'L', '\0'};

std::uint64_t fnv1a(const std::string& bytes, std::size_t begin, std::size_t end) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = begin; i < end; ++i) {
    h ^= static_cast<unsigned char>(bytes[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

void write_density(BinaryWriter& w, const KernelDensity& d) {
  w.i32(d.descriptor_dim());
  const KernelBandwidth& b = d.bandwidth();
  w.f64(b.sigma_p), w.f64(b.kappa), w.f64(b.sigma_r);
  const DensityCutoffs& c = d.cutoffs();
  w.f64(c.position_sigmas), w.f64(c.orientation_log), w.f64(c.descriptor_sigmas);
  w.u64(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Eigen::Vector3d& p = d.position(i);
    const Eigen::Quaterniond& q = d.orientation(i);
    w.f64(p.x()), w.f64(p.y()), w.f64(p.z());
    w.f64(q.w()), w.f64(q.x()), w.f64(q.y()), w.f64(q.z());
    const float* r = d.descriptor(i);
    for (int k = 0; k < d.descriptor_dim(); ++k) w.f32(r[k]);
    w.f64(d.weight(i));
  }
}

KernelDensity read_density(BinaryReader& r) {
  const int nr = r.i32();
  if (nr < 0 || nr > 64) throw InputError(r.source(), "corrupt: descriptor size " + std::to_string(nr));
  KernelBandwidth b;
  b.sigma_p = r.f64(), b.kappa = r.f64(), b.sigma_r = r.f64();
  DensityCutoffs c;
  c.position_sigmas = r.f64(), c.orientation_log = r.f64(), c.descriptor_sigmas = r.f64();
  const std::uint64_t n = r.count(64 + 4 * static_cast<std::size_t>(nr), "kernel");
  KernelDensity d(nr);
  d.reserve(n);
  std::vector<float> desc(static_cast<std::size_t>(nr));
  for (std::uint64_t i = 0; i < n; ++i) {
    double v[7];
    for (double& x : v) x = r.f64();
    for (int k = 0; k < nr; ++k) desc[static_cast<std::size_t>(k)] = r.f32();
    const double weight = r.f64();
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(r.source(), "corrupt: non-finite kernel");
    d.add(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized(),
          desc.data(), weight);
  }
  try {
    d.finalize(b, c);
  } catch (const std::exception& e) {
    throw InputError(r.source(), std::string("corrupt density: ") + e.what());
  }
  return d;
}

void write_ints(BinaryWriter& w, const std::vector<int>& v) {
  w.u64(v.size());
  for (int x : v) w.i32(x);
}
std::vector<int> read_ints(BinaryReader& r, const char* what) {
  const std::uint64_t n = r.count(4, what);
  std::vector<int> v(n);
  for (auto& x : v) x = r.i32();
  return v;
}
void write_vector(BinaryWriter& w, const Eigen::VectorXd& v) {
  w.u64(static_cast<std::uint64_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) w.f64(v[i]);
}
Eigen::VectorXd read_vector(BinaryReader& r) {
  const std::uint64_t n = r.count(8, "vector");
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = r.f64();
  return v;
}

void check_index(const BinaryReader& r, int i, std::size_t n, const char* what) {
  if (i < 0 || static_cast<std::size_t>(i) >= n)
    throw InputError(r.source(), std::string("corrupt: ") + what + " index " + std::to_string(i) +
                                     " out of range (0.." + std::to_string(n) + ")");
}

std::string encode_payload(const GraspModel& m) {
  BinaryWriter w;
  w.str(model_metadata(m).dump());
  w.u64(m.link_names.size());
  for (const auto& s : m.link_names) w.str(s);
  w.u64(m.dof_names.size());
  for (const auto& s : m.dof_names) w.str(s);
  w.u64(m.contact_models.size());
  for (std::size_t k = 0; k < m.contact_models.size(); ++k) {
    const ContactModel& c = m.contact_models[k];
    w.i32(c.link), w.i32(c.view), w.i32(c.grasp), w.f64(c.norm), w.i32(m.prototype_of[k]);
    write_density(w, c.density);
  }
  w.u64(m.prototypes.size());
  for (const auto& p : m.prototypes) {
    w.i32(p.exemplar);
    write_ints(w, p.members);
    w.u64(p.member_weights.size());
    for (double x : p.member_weights) w.f64(x);
    write_density(w, p.density);
  }
  w.u64(m.hand_configs.size());
  for (const auto& h : m.hand_configs) {
    write_vector(w, h.grasp());
    write_vector(w, h.approach());
    const HandConfigParams& hp = h.params();
    w.f64(hp.alpha), w.f64(hp.beta), w.i32(hp.num_kernels), w.f64(hp.sigma), w.f64(hp.cutoff_sigmas);
  }
  for (const Pose& X : m.approach_offsets) {
    const auto a = pose_to_array(X);
    for (double v : a) w.f64(v);
  }
  w.u64(m.grasp_views.size());
  for (const auto& gv : m.grasp_views) {
    w.i32(gv.grasp), w.i32(gv.view);
    write_ints(w, gv.links);
    write_ints(w, gv.prototypes);
  }
  return w.bytes();
}

}  // namespace

nlohmann::json model_metadata(const GraspModel& m) {
  nlohmann::json demos = nlohmann::json::array();
  for (const auto& d : m.demonstrations) demos.push_back({{"name", d.name}, {"path", d.path}, {"hash", d.hash}});
  return {{"format", "gengrasp-model"},
          {"format_version", kModelFormatVersion},
          {"program_version", m.program_version},
          {"variant", describe(m.variant)},
          {"variant_flags", {{"view_based", m.variant.view_based}, {"new_evaluation", m.variant.new_evaluation},
                             {"merging", m.variant.merging}, {"descriptor", descriptor_name(m.variant.descriptor)}}},
          {"hand", {{"urdf", m.hand_urdf}, {"hash", m.hand_hash}, {"dof", m.dof_names.size()}}},
          {"demonstrations", demos},
          {"counts", {{"candidate_contact_models", m.candidate_contact_models},
                      {"contact_models", m.contact_models.size()},
                      {"prototypes", m.prototypes.size()},
                      {"grasp_views", m.grasp_views.size()}}},
          {"params", m.params}};
}

void save_grasp_model(const std::string& path, const GraspModel& model) {
  const std::string payload = encode_payload(model);
  BinaryWriter w;
  w.raw(std::string(kMagic, 8));
  w.u32(kModelFormatVersion);
  w.u64(payload.size());
  w.raw(payload);
  w.u64(fnv1a(payload, 0, payload.size()));
  write_file_atomic(path, w.bytes());
}

static GraspModel load_grasp_model_unchecked(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.size() < 28 || bytes.compare(0, 8, std::string(kMagic, 8)) != 0)
    throw InputError(path, "not a gengrasp model file (bad magic)");
  BinaryReader head(bytes, path, 8);
  const std::uint32_t version = head.u32();
  if (version != kModelFormatVersion)
    throw InputError(path, "model format version " + std::to_string(version) + " is not supported (this program reads " +
                               std::to_string(kModelFormatVersion) + "); retrain with `gengrasp train`");
  const std::uint64_t size = head.u64();
  const std::size_t begin = head.position();
  if (size != bytes.size() - begin - 8)
    throw InputError(path, "truncated or padded model file (payload " + std::to_string(size) + " bytes, file holds " +
                               std::to_string(bytes.size() - begin - 8) + ")");
  BinaryReader tail(bytes, path, begin + size);
  if (tail.u64() != fnv1a(bytes, begin, begin + size))
    throw InputError(path, "checksum mismatch: the model file is corrupted");

  BinaryReader r(bytes, path, begin, begin + size);
  GraspModel m;
  nlohmann::json meta;
  try {
    meta = parse_json_input(r.str(), path);
    m.program_version = meta.at("program_version").get<std::string>();
    const auto& vf = meta.at("variant_flags");
    m.variant.name = meta.at("variant").get<std::string>();
    m.variant.view_based = vf.at("view_based").get<bool>();
    m.variant.new_evaluation = vf.at("new_evaluation").get<bool>();
    m.variant.merging = vf.at("merging").get<bool>();
    m.variant.descriptor = vf.at("descriptor").get<std::string>() == "fpfh" ? DescriptorKind::kFpfh
                                                                            : DescriptorKind::kCurvature;
    m.hand_urdf = meta.at("hand").at("urdf").get<std::string>();
    m.hand_hash = meta.at("hand").at("hash").get<std::string>();
    for (const auto& d : meta.at("demonstrations"))
      m.demonstrations.push_back({d.at("name"), d.at("path"), d.at("hash")});
    m.candidate_contact_models = meta.at("counts").at("candidate_contact_models").get<int>();
    m.params = meta.at("params");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("corrupt metadata: ") + e.what());
  }
  for (std::uint64_t n = r.count(8, "link"), i = 0; i < n; ++i) m.link_names.push_back(r.str());
  for (std::uint64_t n = r.count(8, "dof"), i = 0; i < n; ++i) m.dof_names.push_back(r.str());
  const std::uint64_t nc = r.count(20, "contact model");
  for (std::uint64_t k = 0; k < nc; ++k) {
    ContactModel c;
    c.link = r.i32(), c.view = r.i32(), c.grasp = r.i32(), c.norm = r.f64();
    check_index(r, c.link, m.link_names.size(), "link");
    m.prototype_of.push_back(r.i32());
    c.density = read_density(r);
    rebuild_patch(c, 0.01);
    m.contact_models.push_back(std::move(c));
  }
  const std::uint64_t np = r.count(4, "prototype");
  for (std::uint64_t k = 0; k < np; ++k) {
    ContactPrototype p;
    p.exemplar = r.i32();
    check_index(r, p.exemplar, m.contact_models.size(), "exemplar");
    p.members = read_ints(r, "member");
    for (int x : p.members) check_index(r, x, m.contact_models.size(), "member");
    for (std::uint64_t n = r.count(8, "member weight"), i = 0; i < n; ++i) p.member_weights.push_back(r.f64());
    p.density = read_density(r);
    ContactModel tmp;
    tmp.density = p.density;
    rebuild_patch(tmp, 0.01);
    p.patch = std::move(tmp.patch);
    m.prototypes.push_back(std::move(p));
  }
  for (int x : m.prototype_of) check_index(r, x, m.prototypes.size(), "prototype");
  const std::uint64_t nh = r.count(16, "hand configuration model");
  for (std::uint64_t k = 0; k < nh; ++k) {
    const Eigen::VectorXd hg = read_vector(r), ht = read_vector(r);
    HandConfigParams hp;
    hp.alpha = r.f64(), hp.beta = r.f64(), hp.num_kernels = r.i32(), hp.sigma = r.f64(), hp.cutoff_sigmas = r.f64();
    if (hg.size() != ht.size() || hg.size() != static_cast<Eigen::Index>(m.dof_names.size()) ||
        hp.num_kernels < 2 || !(hp.sigma > 0) || !(hp.beta > 0))
      throw InputError(path, "corrupt hand-configuration model " + std::to_string(k));
    m.hand_configs.emplace_back(hg, ht, hp);
  }
  for (std::uint64_t k = 0; k < nh; ++k) {
    double v[7];
    for (double& x : v) x = r.f64();
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(path, "corrupt approach offset");
    m.approach_offsets.push_back(make_pose(v[0], v[1], v[2], v[3], v[4], v[5], v[6]));
  }
  const std::uint64_t ng = r.count(16, "grasp-view pair");
  for (std::uint64_t k = 0; k < ng; ++k) {
    GraspView gv;
    gv.grasp = r.i32(), gv.view = r.i32();
    check_index(r, gv.grasp, m.hand_configs.size(), "grasp");
    gv.links = read_ints(r, "link");
    gv.prototypes = read_ints(r, "prototype");
    if (gv.links.size() != gv.prototypes.size()) throw InputError(path, "corrupt grasp-view pair");
    for (int x : gv.links) check_index(r, x, m.link_names.size(), "link");
    for (int x : gv.prototypes) check_index(r, x, m.prototypes.size(), "prototype");
    m.grasp_views.push_back(std::move(gv));
  }
  if (!r.at_end()) throw InputError(path, "corrupt: unread bytes at the end of the payload");
  return m;
}

GraspModel load_grasp_model(const std::string& path) {
  // A model whose numbers pass the checksum but not the densities' own checks (a weight of -1,
  // a zero quaternion) is a damaged file, not a program error.
  try {
    return load_grasp_model_unchecked(path);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, std::string("invalid model content: ") + e.what());
  } catch (const std::logic_error& e) {
    throw InputError(path, std::string("invalid model content: ") + e.what());
  }
}

}  // namespace gengrasp
