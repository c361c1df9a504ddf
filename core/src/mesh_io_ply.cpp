#include "mesh_readers.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <vector>

#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "ply_format.hpp"
#include "welded_mesh_builder.hpp"

namespace palpate::core::detail {
namespace {

/// The face element's index list: "vertex_indices" (the PLY convention) or
/// "vertex_index" (what assimp and MeshLab write).
int index_list(const PlyElement& face, const std::filesystem::path& path) {
  for (const char* name : {"vertex_indices", "vertex_index"}) {
    const int index = face.property_index(name);
    if (index >= 0 && face.properties[static_cast<std::size_t>(index)].is_list) return index;
  }
  throw InputError(path, "PLY face element has no vertex_indices list");
}

}  // namespace

TriangleMesh read_ply_mesh(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  const PlyHeader header = read_ply_header(in, path);
  const int vertex_element = header.element_index("vertex");
  const int face_element = header.element_index("face");
  if (vertex_element < 0) throw InputError(path, "PLY file has no vertex element");
  if (face_element < 0) throw InputError(path, "PLY file has no face element (a point cloud, not a mesh?)");
  const PlyElement& vertex = header.elements[static_cast<std::size_t>(vertex_element)];
  const PlyElement& face = header.elements[static_cast<std::size_t>(face_element)];
  std::array<int, 3> xyz{};
  for (int axis = 0; axis < 3; ++axis) {
    const char* name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    xyz[axis] = vertex.property_index(name);
    if (xyz[axis] < 0 || vertex.properties[static_cast<std::size_t>(xyz[axis])].is_list)
      throw InputError(path, std::string("PLY vertex element has no property ") + name);
  }
  const int indices = index_list(face, path);

  PlyBodyReader body(in, header.format, path);
  WeldedMeshBuilder builder;
  std::vector<int> welded;  // file index → welded index
  for (int e = 0; e < static_cast<int>(header.elements.size()); ++e) {
    const PlyElement& element = header.elements[static_cast<std::size_t>(e)];
    if (e != vertex_element && e != face_element) {
      if (e > vertex_element && e > face_element) break;  // nothing after them is needed
      body.skip_element(element);
      continue;
    }
    body.check_fits(element);
    for (std::size_t i = 0; i < element.count; ++i) {
      if (e == vertex_element) {
        std::array<double, 3> p{};
        for (int k = 0; k < static_cast<int>(element.properties.size()); ++k) {
          const PlyProperty& property = element.properties[static_cast<std::size_t>(k)];
          if (k == xyz[0] || k == xyz[1] || k == xyz[2]) {
            p[k == xyz[0] ? 0 : k == xyz[1] ? 1 : 2] = body.read(property.type);
          } else {
            body.skip_property(property);
          }
        }
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
          throw InputError(path, "vertex " + std::to_string(i) + " is not finite");
        welded.push_back(builder.add_vertex(p));
        continue;
      }
      if (vertex_element > face_element)
        throw InputError(path, "PLY faces come before the vertices they index (not supported)");
      for (int k = 0; k < static_cast<int>(element.properties.size()); ++k) {
        const PlyProperty& property = element.properties[static_cast<std::size_t>(k)];
        if (k != indices) {
          body.skip_property(property);
          continue;
        }
        const std::size_t count = body.read_count(property);
        if (count < 3)
          throw InputError(path, "face " + std::to_string(i) + " has " + std::to_string(count) +
                                     " vertex indices (a face needs at least 3)");
        std::vector<int> polygon;
        for (std::size_t c = 0; c < count; ++c) {
          const double index = body.read(property.type);
          if (!(index >= 0.0 && index < static_cast<double>(welded.size())) || index != std::floor(index))
            throw InputError(path, "face " + std::to_string(i) + ": vertex index " + format_number(index) +
                                       " is out of range (" + std::to_string(welded.size()) + " vertices)");
          polygon.push_back(welded[static_cast<std::size_t>(index)]);
        }
        builder.add_polygon(polygon);
      }
    }
  }
  return builder.build();
}

}  // namespace palpate::core::detail
