#include "core/geometry/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>

#include "core/common/error.h"
#include "core/geometry/mesh_topology.h"

namespace gengrasp {
namespace {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2,
      m.d3, m.d4;
  return out;
}

void collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& X_parent,
             TriangleMesh& out) {
  const Eigen::Matrix4d X = X_parent * to_eigen(node->mTransformation);
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& a = m->mVertices[v];
      const Eigen::Vector4d p = X * Eigen::Vector4d(a.x, a.y, a.z, 1.0);
      out.vertices.emplace_back(p.head<3>());
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                 base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], X, out);
}

bool is_collada(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".dae";
}

}  // namespace

TriangleMesh load_triangle_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "mesh file not found");
  if (!scale.allFinite() || scale.cwiseAbs().minCoeff() <= 0.0)
    throw InputError(path, "mesh scale must be finite and non-zero");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw InputError(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  // assimp turns COLLADA scenes y-up (after their <up_axis> and <unit>); URDF is z-up, so
  // rotate +90 degrees about x: y -> z, z -> -y. A Z_UP file comes back as written.
  Eigen::Matrix4d X_root = Eigen::Matrix4d::Identity();
  if (is_collada(path)) X_root.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  TriangleMesh raw;
  collect(scene, scene->mRootNode, X_root, raw);
  for (Eigen::Vector3d& v : raw.vertices) {
    v = v.cwiseProduct(scale);
    if (!v.allFinite()) throw InputError(path, "mesh has non-finite vertex coordinates");
  }
  if (scale.prod() < 0.0) flip_winding(raw);
  TriangleMesh mesh = weld_vertices(raw);
  if (mesh.triangles.empty()) throw InputError(path, "mesh has no triangles");
  return mesh;
}

}  // namespace gengrasp
