#include "palpate/core/mesh_io.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <memory>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/input_file.hpp"
#include "mesh_readers.hpp"

namespace palpate::core {
namespace {

struct MeshFormat {
  const char* extension;
  TriangleMesh (*read)(const std::filesystem::path&);
  const char* assimp_export_id;  // nullptr: read only
};

// Open3D-style extension table: one row per format palpate reads or writes.
// palpate reads every format itself (why: mesh_readers.hpp); assimp writes.
constexpr std::array<MeshFormat, 4> kMeshFormats{{
    {".ply", detail::read_ply_mesh, "plyb"},
    {".obj", detail::read_obj_mesh, "objnomtl"},
    {".stl", detail::read_stl_mesh, "stlb"},
    {".off", detail::read_off_mesh, nullptr},
}};

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

const MeshFormat* find_format(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  for (const MeshFormat& format : kMeshFormats) {
    if (ext == format.extension) return &format;
  }
  return nullptr;
}

std::string supported_list(bool for_writing) {
  std::string list;
  for (const MeshFormat& format : kMeshFormats) {
    if (for_writing && format.assimp_export_id == nullptr) continue;
    if (!list.empty()) list += ", ";
    list += format.extension;
  }
  return list;
}

}  // namespace

TriangleMesh read_mesh(const std::filesystem::path& path) {
  require_input_file(path, "mesh");
  const MeshFormat* format = find_format(path);
  if (format == nullptr) {
    throw InputError(path, "unsupported mesh extension '" + path.extension().string() + "' (supported: " +
                               supported_list(false) + ")");
  }
  TriangleMesh mesh = format->read(path);
  if (mesh.num_faces() == 0) throw InputError(path, "mesh has no triangles");
  if (const std::string defect = find_mesh_defect(mesh); !defect.empty()) throw InputError(path, defect);
  return mesh;
}

void check_mesh_output_path(const std::filesystem::path& path) {
  check_output_file(path);
  const MeshFormat* format = find_format(path);
  if (format == nullptr || format->assimp_export_id == nullptr) {
    throw InputError(path, "unsupported mesh extension '" + path.extension().string() +
                               "' for writing (supported: " + supported_list(true) + ")");
  }
}

void write_mesh(const TriangleMesh& mesh, const std::filesystem::path& path) {
  check_mesh_output_path(path);
  const MeshFormat* format = find_format(path);
  if (const std::string defect = find_mesh_defect(mesh); !defect.empty()) throw InputError(path, defect);
  if (mesh.num_faces() == 0) throw InputError(path, "refusing to write a mesh without faces");

  // assimp's exporter takes a scene it can free with its own destructors, so
  // the arrays are allocated the way assimp allocates them.
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene->mNumMaterials = 1;
  scene->mMeshes = new aiMesh*[1]{new aiMesh()};
  scene->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mRootNode->mNumMeshes = 1;

  aiMesh& out = *scene->mMeshes[0];
  out.mMaterialIndex = 0;
  out.mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out.mNumVertices = static_cast<unsigned>(mesh.num_vertices());
  out.mVertices = new aiVector3D[out.mNumVertices];
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    out.mVertices[v] = aiVector3D(static_cast<ai_real>(mesh.vertices(v, 0)), static_cast<ai_real>(mesh.vertices(v, 1)),
                                  static_cast<ai_real>(mesh.vertices(v, 2)));
  }
  out.mNumFaces = static_cast<unsigned>(mesh.num_faces());
  out.mFaces = new aiFace[out.mNumFaces];
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    aiFace& face = out.mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3]{static_cast<unsigned>(mesh.faces(f, 0)), static_cast<unsigned>(mesh.faces(f, 1)),
                                    static_cast<unsigned>(mesh.faces(f, 2))};
  }

  replace_atomically(path, [&](const std::filesystem::path& tmp) {
    Assimp::Exporter exporter;
    if (exporter.Export(scene.get(), format->assimp_export_id, tmp.string()) != aiReturn_SUCCESS) {
      throw InputError(path, std::string("cannot write mesh: ") + exporter.GetErrorString());
    }
  });
}

}  // namespace palpate::core
