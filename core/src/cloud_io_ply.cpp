// PLY point clouds: the vertex element of an ascii, binary_little_endian or
// binary_big_endian file. Elements before the vertices (rare) are skipped;
// elements after them (faces of a mesh) are not read at all.

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cloud_fields.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "sample_record.hpp"

namespace palpate::core {
namespace {

using detail::SampleField;
using detail::ScalarKind;

struct PlyScalar {
  ScalarKind kind = ScalarKind::floating;
  int size = 4;
};

struct PlyProperty {
  std::string name;
  PlyScalar type;
  bool is_list = false;
  PlyScalar list_count_type;
  std::optional<SampleField> target;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

std::optional<PlyScalar> scalar_named(const std::string& name) {
  if (name == "char" || name == "int8") return PlyScalar{ScalarKind::signed_int, 1};
  if (name == "uchar" || name == "uint8") return PlyScalar{ScalarKind::unsigned_int, 1};
  if (name == "short" || name == "int16") return PlyScalar{ScalarKind::signed_int, 2};
  if (name == "ushort" || name == "uint16") return PlyScalar{ScalarKind::unsigned_int, 2};
  if (name == "int" || name == "int32") return PlyScalar{ScalarKind::signed_int, 4};
  if (name == "uint" || name == "uint32") return PlyScalar{ScalarKind::unsigned_int, 4};
  if (name == "float" || name == "float32") return PlyScalar{ScalarKind::floating, 4};
  if (name == "double" || name == "float64") return PlyScalar{ScalarKind::floating, 8};
  return std::nullopt;
}

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream words(line);
  return {std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
}

PlyScalar require_scalar(const std::string& name, const std::filesystem::path& path, int line) {
  const std::optional<PlyScalar> scalar = scalar_named(name);
  if (!scalar) throw InputError(path, line, "unknown PLY property type '" + name + "'");
  return *scalar;
}

class PlyBodyReader {
 public:
  PlyBodyReader(std::istream& in, PlyFormat format, const std::filesystem::path& path)
      : in_(in), format_(format), path_(path) {}

  double read(const PlyScalar& type) {
    if (format_ == PlyFormat::ascii) {
      std::string word;
      if (!(in_ >> word)) throw truncated();
      try {
        return std::stod(word);
      } catch (const std::exception&) {
        throw InputError(path_, "'" + word + "' in the PLY body is not a number");
      }
    }
    unsigned char bytes[8];
    in_.read(reinterpret_cast<char*>(bytes), type.size);
    if (in_.gcount() != type.size) throw truncated();
    return detail::decode_scalar(bytes, type.kind, type.size, format_ == PlyFormat::binary_big_endian);
  }

  void skip_property(const PlyProperty& property) {
    if (!property.is_list) {
      read(property.type);
      return;
    }
    const double count = read(property.list_count_type);
    if (count < 0) throw InputError(path_, "negative PLY list length");
    for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) read(property.type);
  }

 private:
  InputError truncated() const { return InputError(path_, "PLY body ends before the header's element counts"); }

  std::istream& in_;
  PlyFormat format_;
  const std::filesystem::path& path_;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
};

PlyFormat parse_format(const std::string& name, const std::filesystem::path& path, int line) {
  if (name == "ascii") return PlyFormat::ascii;
  if (name == "binary_little_endian") return PlyFormat::binary_little_endian;
  if (name == "binary_big_endian") return PlyFormat::binary_big_endian;
  throw InputError(path, line, "unknown PLY format '" + name + "'");
}

PlyElement parse_element(const std::vector<std::string>& words, const std::filesystem::path& path, int line) {
  try {
    const long long count = std::stoll(words[2]);
    if (count < 0) throw std::invalid_argument(words[2]);
    return PlyElement{words[1], static_cast<std::size_t>(count), {}};
  } catch (const std::exception&) {
    throw InputError(path, line, "PLY element count '" + words[2] + "' is not a non-negative integer");
  }
}

/// A property line; only the vertex element's properties name sample fields.
PlyProperty parse_property(const std::vector<std::string>& words, const std::string& text, bool of_vertex,
                           const std::filesystem::path& path, int line) {
  PlyProperty property;
  if (words.size() == 5 && words[1] == "list") {
    property.is_list = true;
    property.list_count_type = require_scalar(words[2], path, line);
    property.type = require_scalar(words[3], path, line);
    property.name = words[4];
  } else if (words.size() == 3) {
    property.type = require_scalar(words[1], path, line);
    property.name = words[2];
    if (of_vertex) property.target = detail::sample_field_named(property.name);
  } else {
    throw InputError(path, line, "malformed PLY property line '" + text + "'");
  }
  return property;
}

/// The header after the magic line, up to and including end_header.
PlyHeader read_header(std::istream& in, const std::filesystem::path& path) {
  std::string line;
  int line_number = 1;
  std::optional<PlyFormat> format;
  PlyHeader header;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> words = split_words(line);
    if (words.empty()) continue;
    const std::string& key = words[0];
    if (key == "end_header") {
      if (!format) throw InputError(path, "PLY header has no format line");
      header.format = *format;
      return header;
    }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format" && words.size() == 3) {
      format = parse_format(words[1], path, line_number);
    } else if (key == "element" && words.size() == 3) {
      header.elements.push_back(parse_element(words, path, line_number));
    } else if (key == "property" && !header.elements.empty()) {
      PlyElement& element = header.elements.back();
      element.properties.push_back(parse_property(words, line, element.name == "vertex", path, line_number));
    } else {
      throw InputError(path, line_number, "unexpected PLY header line '" + line + "'");
    }
  }
  throw InputError(path, "PLY header has no end_header");
}

/// Refuses a vertex count the rest of the file cannot hold, before the samples
/// are allocated: a binary vertex takes the sum of its scalar sizes (at least),
/// an ascii value at least one byte.
void check_vertex_count(const PlyHeader& header, const PlyElement& vertex, std::istream& in,
                        const std::filesystem::path& path) {
  const std::streampos body_start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.seekg(body_start);
  if (body_start < 0 || end < 0) return;
  const auto remaining = static_cast<std::uintmax_t>(end - body_start);
  std::uintmax_t bytes_per_vertex = 0;
  for (const PlyProperty& property : vertex.properties) {
    const bool ascii = header.format == PlyFormat::ascii;
    bytes_per_vertex += ascii ? 1 : static_cast<std::uintmax_t>(property.is_list ? property.list_count_type.size
                                                                                 : property.type.size);
  }
  if (bytes_per_vertex > 0 && vertex.count > remaining / bytes_per_vertex)
    throw InputError(path, "PLY header declares " + std::to_string(vertex.count) + " vertices, more than the " +
                               std::to_string(remaining) + " bytes after it can hold");
}

void read_vertices(PlyBodyReader& body, const PlyElement& vertex, TactileCloud& cloud) {
  cloud.samples.resize(vertex.count);
  for (TactileSample& sample : cloud.samples) {
    for (const PlyProperty& property : vertex.properties) {
      if (property.target && !property.is_list) {
        detail::set_sample_field(sample, *property.target, body.read(property.type));
      } else {
        body.skip_property(property);
      }
    }
  }
}

}  // namespace

TactileCloud read_ply_cloud(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  std::string magic;
  if (!std::getline(in, magic) || (magic != "ply" && magic != "ply\r"))
    throw InputError(path, "not a PLY file (no 'ply' magic)");
  const PlyHeader header = read_header(in, path);
  const auto vertex = std::find_if(header.elements.begin(), header.elements.end(),
                                   [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == header.elements.end()) throw InputError(path, "PLY file has no vertex element");
  detail::PresentFields present;
  for (const PlyProperty& property : vertex->properties) {
    if (property.target) present.mark(*property.target);
  }
  TactileCloud cloud;
  present.apply_to(cloud, path.string());

  PlyBodyReader body(in, header.format, path);
  for (auto element = header.elements.begin(); element != vertex; ++element) {
    for (std::size_t i = 0; i < element->count; ++i) {
      for (const PlyProperty& property : element->properties) body.skip_property(property);
    }
  }
  check_vertex_count(header, *vertex, in, path);
  read_vertices(body, *vertex, cloud);
  return cloud;
}

void write_ply_cloud(const TactileCloud& cloud, std::ostream& out) {
  out << "ply\nformat binary_little_endian 1.0\ncomment palpate tactile cloud (m, N, s)\n"
      << "element vertex " << cloud.size() << "\n";
  for (std::size_t i = 0; i + 1 < detail::kPlyFieldNames.size(); ++i) {
    out << "property float " << detail::kPlyFieldNames[i] << "\n";
  }
  out << "property int link\nend_header\n";
  for (const TactileSample& sample : cloud.samples) {
    const detail::SampleRecord record = detail::to_record(sample);
    out.write(reinterpret_cast<const char*>(&record), sizeof record);
  }
}

}  // namespace palpate::core
