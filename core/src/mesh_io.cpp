#include "palpate/core/mesh_io.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <memory>
#include <vector>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "mesh_io_ply.hpp"

namespace palpate::core {
namespace {

struct MeshFormat {
  const char* extension;
  bool readable;
  const char* assimp_export_id;  // nullptr: read only
};

// Open3D-style extension table: one row per format palpate reads or writes.
constexpr std::array<MeshFormat, 4> kMeshFormats{{
    {".ply", true, "plyb"},
    {".obj", true, "objnomtl"},
    {".stl", true, "stlb"},
    {".off", true, nullptr},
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

// Files from other tools often repeat a vertex per face (STL always does);
// welding exactly equal positions restores the connectivity that
// watertightness checks and area sampling rely on.
void append_welded(const aiMesh& source, const aiMatrix4x4& transform,
                   std::map<std::array<double, 3>, int>& index_of, std::vector<std::array<double, 3>>& vertices,
                   std::vector<std::array<int, 3>>& faces) {
  std::vector<int> local(source.mNumVertices);
  for (unsigned v = 0; v < source.mNumVertices; ++v) {
    const aiVector3D p = transform * source.mVertices[v];
    const std::array<double, 3> key{p.x, p.y, p.z};
    const auto [it, inserted] = index_of.emplace(key, static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(key);
    local[v] = it->second;
  }
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines carry no surface
    faces.push_back({local[face.mIndices[0]], local[face.mIndices[1]], local[face.mIndices[2]]});
  }
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::map<std::array<double, 3>, int>& index_of, std::vector<std::array<double, 3>>& vertices,
             std::vector<std::array<int, 3>>& faces) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    append_welded(*scene.mMeshes[node.mMeshes[m]], transform, index_of, vertices, faces);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    collect(scene, *node.mChildren[c], transform, index_of, vertices, faces);
  }
}

/// The mesh as assimp reads it (OBJ, STL, OFF), welded; read_mesh checks it.
TriangleMesh read_with_assimp(const std::filesystem::path& path) {
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TEXCOORDS |
                                                          aiComponent_COLORS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_MATERIALS);
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_RemoveComponent | aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  std::map<std::array<double, 3>, int> index_of;
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> faces;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), index_of, vertices, faces);

  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    mesh.vertices.row(static_cast<Eigen::Index>(v)) << vertices[v][0], vertices[v][1], vertices[v][2];
  }
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    mesh.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
  return mesh;
}

}  // namespace

TriangleMesh read_mesh(const std::filesystem::path& path) {
  const MeshFormat* format = find_format(path);
  if (format == nullptr || !format->readable) {
    throw InputError(path, "unsupported mesh extension '" + path.extension().string() + "' (supported: " +
                               supported_list(false) + ")");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "no such file");
  TriangleMesh mesh = lower_extension(path) == ".ply" ? detail::read_ply_mesh(path) : read_with_assimp(path);
  if (mesh.num_faces() == 0) throw InputError(path, "mesh has no triangles");
  if (const std::string defect = find_mesh_defect(mesh); !defect.empty()) throw InputError(path, defect);
  return mesh;
}

void check_mesh_output_path(const std::filesystem::path& path) {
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
