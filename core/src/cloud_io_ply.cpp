// PLY point clouds: the vertex element of an ascii, binary_little_endian or
// binary_big_endian file. Elements before the vertices (rare) are skipped;
// elements after them (faces of a mesh) are not read at all.

#include <fstream>
#include <optional>
#include <vector>

#include "cloud_fields.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "ply_format.hpp"
#include "sample_record.hpp"

namespace palpate::core {

TactileCloud read_ply_cloud(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  const detail::PlyHeader header = detail::read_ply_header(in, path);
  const int vertex_index = header.element_index("vertex");
  if (vertex_index < 0) throw InputError(path, "PLY file has no vertex element");
  const detail::PlyElement& vertex = header.elements[static_cast<std::size_t>(vertex_index)];
  // Which sample member each vertex property fills (none for lists and unknown names).
  std::vector<std::optional<detail::SampleField>> targets;
  detail::PresentFields present;
  for (const detail::PlyProperty& property : vertex.properties) {
    targets.push_back(property.is_list ? std::nullopt : detail::sample_field_named(property.name));
    if (targets.back()) present.mark(*targets.back());
  }
  TactileCloud cloud;
  present.apply_to(cloud, path.string());

  // Elements before the vertices (rare) are skipped; those after them (a
  // mesh's faces) are not read at all.
  detail::PlyBodyReader body(in, header.format, path);
  for (int e = 0; e < vertex_index; ++e) body.skip_element(header.elements[static_cast<std::size_t>(e)]);
  body.check_fits(vertex);
  cloud.samples.resize(vertex.count);
  for (std::size_t i = 0; i < cloud.samples.size(); ++i) {
    TactileSample& sample = cloud.samples[i];
    for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
      if (targets[p]) {
        detail::set_sample_field(sample, *targets[p], body.read(vertex.properties[p].type), path, i);
      } else {
        body.skip_property(vertex.properties[p]);
      }
    }
  }
  return cloud;
}

void write_ply_cloud(const TactileCloud& cloud, std::ostream& out) {
  out << "ply\nformat binary_little_endian 1.0\ncomment palpate tactile cloud (m, N, s)\n"
      << "element vertex " << cloud.size() << "\n";
  for (std::size_t i = 0; i < detail::kPlyFieldNames.size(); ++i)
    out << "property " << (i < detail::kFloatFields ? "float " : "int ") << detail::kPlyFieldNames[i] << "\n";
  out << "end_header\n";
  for (const TactileSample& sample : cloud.samples) {
    const detail::SampleRecord record = detail::to_record(sample);
    out.write(reinterpret_cast<const char*>(&record), sizeof record);
  }
}

}  // namespace palpate::core
