#include "ply_format.hpp"

#include <cmath>
#include <optional>

#include "text_words.hpp"

namespace palpate::core::detail {
namespace {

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

PlyScalar require_scalar(const std::string& name, const std::filesystem::path& path, int line) {
  const std::optional<PlyScalar> scalar = scalar_named(name);
  if (!scalar) throw InputError(path, line, "unknown PLY property type '" + name + "'");
  return *scalar;
}

PlyFormat parse_format(const std::string& name, const std::filesystem::path& path, int line) {
  if (name == "ascii") return PlyFormat::ascii;
  if (name == "binary_little_endian") return PlyFormat::binary_little_endian;
  if (name == "binary_big_endian") return PlyFormat::binary_big_endian;
  throw InputError(path, line, "unknown PLY format '" + name + "'");
}

PlyElement parse_element(const std::vector<std::string>& words, const std::filesystem::path& path, int line) {
  const std::optional<std::int64_t> count = parse_integer(words[2]);
  if (!count || *count < 0)
    throw InputError(path, line, "PLY element count '" + words[2] + "' is not a non-negative integer");
  return PlyElement{words[1], static_cast<std::size_t>(*count), {}};
}

PlyProperty parse_property(const std::vector<std::string>& words, const std::string& text,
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
  } else {
    throw InputError(path, line, "malformed PLY property line '" + text + "'");
  }
  return property;
}

}  // namespace

int PlyElement::property_index(const std::string& name) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == name) return static_cast<int>(i);
  return -1;
}

int PlyHeader::element_index(const std::string& name) const {
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == name) return static_cast<int>(i);
  return -1;
}

PlyHeader read_ply_header(std::istream& in, const std::filesystem::path& path) {
  std::string line;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r"))
    throw InputError(path, "not a PLY file (no 'ply' magic)");
  int line_number = 1;
  std::optional<PlyFormat> format;
  PlyHeader header;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> words = split_words_copied(line);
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
      header.elements.back().properties.push_back(parse_property(words, line, path, line_number));
    } else {
      throw InputError(path, line_number, "unexpected PLY header line '" + line + "'");
    }
  }
  throw InputError(path, "PLY header has no end_header");
}

PlyBodyReader::PlyBodyReader(std::istream& in, PlyFormat format, const std::filesystem::path& path)
    : in_(in), format_(format), path_(path) {}

InputError PlyBodyReader::truncated() const {
  return InputError(path_, "PLY body ends before the header's element counts");
}

double PlyBodyReader::read(const PlyScalar& type) {
  if (format_ == PlyFormat::ascii) {
    std::string word;
    if (!(in_ >> word)) throw truncated();
    const std::optional<double> value = parse_number(word);
    if (!value) throw InputError(path_, "'" + word + "' in the PLY body is not a number");
    return *value;
  }
  unsigned char bytes[8];
  in_.read(reinterpret_cast<char*>(bytes), type.size);
  if (in_.gcount() != type.size) throw truncated();
  return decode_scalar(bytes, type.kind, type.size, format_ == PlyFormat::binary_big_endian);
}

std::size_t PlyBodyReader::read_count(const PlyProperty& list) {
  const double count = read(list.list_count_type);
  if (!(count >= 0.0) || count != std::floor(count)) throw InputError(path_, "PLY list length is not a whole number ≥ 0");
  // Longer than any file: what follows cannot hold it (and it would not fit a size_t).
  if (count > 1e15) throw truncated();
  return static_cast<std::size_t>(count);
}

void PlyBodyReader::skip_property(const PlyProperty& property) {
  if (!property.is_list) {
    read(property.type);
    return;
  }
  const std::size_t count = read_count(property);
  for (std::size_t i = 0; i < count; ++i) read(property.type);
}

void PlyBodyReader::skip_element(const PlyElement& element) {
  if (element.properties.empty()) return;  // holds no bytes, however many it counts
  for (std::size_t i = 0; i < element.count; ++i)
    for (const PlyProperty& property : element.properties) skip_property(property);
}

void PlyBodyReader::check_fits(const PlyElement& element) {
  const std::streampos here = in_.tellg();
  in_.seekg(0, std::ios::end);
  const std::streampos end = in_.tellg();
  in_.seekg(here);
  if (here < 0 || end < 0) return;
  const auto remaining = static_cast<std::uintmax_t>(end - here);
  std::uintmax_t bytes_each = 0;
  for (const PlyProperty& property : element.properties) {
    const bool ascii = format_ == PlyFormat::ascii;
    bytes_each += ascii ? 1 : static_cast<std::uintmax_t>(property.is_list ? property.list_count_type.size
                                                                           : property.type.size);
  }
  if (bytes_each > 0 && element.count > remaining / bytes_each)
    throw InputError(path_, "PLY header declares " + std::to_string(element.count) + " '" + element.name +
                                "' elements, more than the " + std::to_string(remaining) + " bytes after it can hold");
}

}  // namespace palpate::core::detail
