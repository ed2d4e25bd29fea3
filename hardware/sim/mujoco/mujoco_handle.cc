#include "hardware/sim/mujoco/mujoco_handle.h"
#include "hardware/sim/mujoco/mujoco_warnings.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "core/common/error.h"

namespace gengrasp::sim {
namespace {

// MuJoCo's default error handler exits the process; ours throws instead.
void throw_mujoco_error(const char* msg) { throw std::runtime_error(std::string("MuJoCo: ") + msg); }

// MuJoCo's default warning handler also appends to MUJOCO_LOG.TXT in the working directory;
// ours writes to stderr only (the trial's outcome records the warnings too).
thread_local int quiet_depth = 0;  // QuietMujocoWarnings scopes open on this thread
std::atomic<std::uint64_t> printed_warnings{0};
void print_mujoco_warning(const char* msg) {
  if (quiet_depth != 0) return;
  std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
  printed_warnings.fetch_add(1, std::memory_order_relaxed);
}

struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

}  // namespace

std::uint64_t printed_mujoco_warnings() { return printed_warnings.load(std::memory_order_relaxed); }

QuietMujocoWarnings::QuietMujocoWarnings() { ++quiet_depth; }
QuietMujocoWarnings::~QuietMujocoWarnings() { --quiet_depth; }

MjHandle::MjHandle(const std::string& xml, const std::string& where) {
  mju_user_error = throw_mujoco_error;
  mju_user_warning = print_mujoco_warning;
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "gengrasp_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo virtual file system refused the model");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  m = mj_loadXML(name, vfs.get(), error, sizeof error);
  if (m == nullptr) throw InputError(where, std::string("MuJoCo cannot compile the world: ") + error);
  d = mj_makeData(m);
  if (d == nullptr) {
    mj_deleteModel(m);
    throw std::runtime_error("MuJoCo: cannot allocate data");
  }
}

MjHandle::~MjHandle() {
  if (d) mj_deleteData(d);
  if (m) mj_deleteModel(m);
}

int MjHandle::body(const std::string& n) const { return mj_name2id(m, mjOBJ_BODY, n.c_str()); }
int MjHandle::geom(const std::string& n) const { return mj_name2id(m, mjOBJ_GEOM, n.c_str()); }
int MjHandle::joint(const std::string& n) const { return mj_name2id(m, mjOBJ_JOINT, n.c_str()); }
int MjHandle::actuator(const std::string& n) const { return mj_name2id(m, mjOBJ_ACTUATOR, n.c_str()); }

Pose MjHandle::body_pose(int id) const {
  const mjtNum* p = d->xpos + 3 * id;
  const mjtNum* q = d->xquat + 4 * id;
  return make_pose(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

double MjHandle::linear_speed(int jnt) const {
  const mjtNum* v = d->qvel + m->jnt_dofadr[jnt];
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

double MjHandle::angular_speed(int jnt) const {
  const mjtNum* v = d->qvel + m->jnt_dofadr[jnt] + 3;
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

void MjHandle::set_free_pose(int jnt, const Pose& X) {
  mjtNum* q = d->qpos + m->jnt_qposadr[jnt];
  const Eigen::Vector3d p = X.translation();
  Eigen::Quaterniond r(X.rotation());
  r.normalize();
  q[0] = p.x(), q[1] = p.y(), q[2] = p.z();
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  for (int i = 0; i < 6; ++i) d->qvel[m->jnt_dofadr[jnt] + i] = 0;
}

std::vector<std::string> MjHandle::warnings() const {
  static const char* names[mjNWARNING] = {"inertia",       "contact buffer full", "constraint buffer full",
                                          "visual geom buffer full", "bad qpos", "bad qvel",
                                          "bad qacc",      "bad ctrl"};
  std::vector<std::string> out;
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number > 0) out.push_back(names[i]);
  return out;
}

bool MjHandle::blew_up() const { return d->warning[mjWARN_BADQACC].number > 0; }

}  // namespace gengrasp::sim
