#pragma once
// The PLY format shared by the cloud and the mesh readers (private to core):
// the header (format, elements, their properties) and a reader of the body's
// scalars, ascii or binary. Sizes are checked against the file before
// anything is allocated.

#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "cloud_fields.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::core::detail {

struct PlyScalar {
  ScalarKind kind = ScalarKind::floating;
  int size = 4;
};

struct PlyProperty {
  std::string name;
  PlyScalar type;
  bool is_list = false;
  PlyScalar list_count_type;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;

  /// Index of the property called `name`, −1 when there is none.
  [[nodiscard]] int property_index(const std::string& name) const;
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;

  /// Index of the element called `name`, −1 when there is none.
  [[nodiscard]] int element_index(const std::string& name) const;
};

/// Reads the header from the start of `in` (the "ply" magic line included)
/// up to end_header. Throws InputError naming `path` (and the line) for a
/// file that is not PLY or a malformed header.
[[nodiscard]] PlyHeader read_ply_header(std::istream& in, const std::filesystem::path& path);

class PlyBodyReader {
 public:
  PlyBodyReader(std::istream& in, PlyFormat format, const std::filesystem::path& path);

  /// One scalar of `type`. Throws InputError on a truncated body or an ascii
  /// word that is not wholly a number.
  double read(const PlyScalar& type);
  /// A list's length: a whole number ≥ 0.
  std::size_t read_count(const PlyProperty& list);
  void skip_property(const PlyProperty& property);
  void skip_element(const PlyElement& element);

  /// Throws InputError when what is left of the file cannot hold `element`'s
  /// count: at least the sum of its scalars' sizes each (lists: their count)
  /// in a binary file, one byte per value in an ascii one.
  void check_fits(const PlyElement& element);

 private:
  [[nodiscard]] InputError truncated() const;

  std::istream& in_;
  PlyFormat format_;
  const std::filesystem::path& path_;
};

}  // namespace palpate::core::detail
