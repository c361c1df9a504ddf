// PLY point clouds: the vertex element of an ascii, binary_little_endian or
// binary_big_endian file. Elements before the vertices (rare) are skipped;
// elements after them (faces of a mesh) are not read at all.

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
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

}  // namespace

TactileCloud read_ply_cloud(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  std::string line;
  int line_number = 1;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r")) throw InputError(path, "not a PLY file (no 'ply' magic)");

  std::optional<PlyFormat> format;
  std::vector<PlyElement> elements;
  bool header_done = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> words = split_words(line);
    if (words.empty()) continue;
    const std::string& key = words[0];
    if (key == "end_header") {
      header_done = true;
      break;
    } else if (key == "comment" || key == "obj_info") {
      continue;
    } else if (key == "format" && words.size() == 3) {
      if (words[1] == "ascii") format = PlyFormat::ascii;
      else if (words[1] == "binary_little_endian") format = PlyFormat::binary_little_endian;
      else if (words[1] == "binary_big_endian") format = PlyFormat::binary_big_endian;
      else throw InputError(path, line_number, "unknown PLY format '" + words[1] + "'");
    } else if (key == "element" && words.size() == 3) {
      try {
        const long long count = std::stoll(words[2]);
        if (count < 0) throw std::invalid_argument(words[2]);
        elements.push_back(PlyElement{words[1], static_cast<std::size_t>(count), {}});
      } catch (const std::exception&) {
        throw InputError(path, line_number, "PLY element count '" + words[2] + "' is not a non-negative integer");
      }
    } else if (key == "property" && !elements.empty()) {
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        property.list_count_type = require_scalar(words[2], path, line_number);
        property.type = require_scalar(words[3], path, line_number);
        property.name = words[4];
      } else if (words.size() == 3) {
        property.type = require_scalar(words[1], path, line_number);
        property.name = words[2];
        if (elements.back().name == "vertex") property.target = detail::sample_field_named(property.name);
      } else {
        throw InputError(path, line_number, "malformed PLY property line '" + line + "'");
      }
      elements.back().properties.push_back(property);
    } else {
      throw InputError(path, line_number, "unexpected PLY header line '" + line + "'");
    }
  }
  if (!header_done) throw InputError(path, "PLY header has no end_header");
  if (!format) throw InputError(path, "PLY header has no format line");

  const auto vertex = std::find_if(elements.begin(), elements.end(), [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == elements.end()) throw InputError(path, "PLY file has no vertex element");
  detail::PresentFields present;
  for (const PlyProperty& property : vertex->properties) {
    if (property.target) present.mark(*property.target);
  }
  TactileCloud cloud;
  present.apply_to(cloud, path.string());

  PlyBodyReader body(in, *format, path);
  for (auto element = elements.begin(); element != vertex; ++element) {
    for (std::size_t i = 0; i < element->count; ++i) {
      for (const PlyProperty& property : element->properties) body.skip_property(property);
    }
  }
  cloud.samples.resize(vertex->count);
  for (TactileSample& sample : cloud.samples) {
    for (const PlyProperty& property : vertex->properties) {
      if (property.target && !property.is_list) {
        detail::set_sample_field(sample, *property.target, body.read(property.type));
      } else {
        body.skip_property(property);
      }
    }
  }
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
