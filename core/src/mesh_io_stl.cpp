#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "mesh_readers.hpp"
#include "palpate/core/input_error.hpp"
#include "text_words.hpp"
#include "welded_mesh_builder.hpp"

namespace palpate::core::detail {
namespace {

constexpr std::uintmax_t kBinaryHeaderBytes = 84;  // 80 of anything, then the triangle count
constexpr std::uintmax_t kBinaryTriangleBytes = 50;

void add_triangle(WeldedMeshBuilder& builder, const std::array<std::array<double, 3>, 3>& corners,
                  const std::filesystem::path& path, const std::string& where) {
  std::array<int, 3> welded{};
  for (int c = 0; c < 3; ++c) {
    for (const double x : corners[c])
      if (!std::isfinite(x)) throw InputError(path, where + ": vertex is not finite");
    welded[c] = builder.add_vertex(corners[c]);
  }
  builder.add_polygon(welded);
}

float little_endian_float(const unsigned char* bytes) {
  const std::uint32_t bits = static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 |
                             static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
  float value = 0.0F;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TriangleMesh read_binary(std::ifstream& in, std::uintmax_t triangles, const std::filesystem::path& path) {
  WeldedMeshBuilder builder;
  in.seekg(static_cast<std::streamoff>(kBinaryHeaderBytes));
  std::array<unsigned char, kBinaryTriangleBytes> record{};
  for (std::uintmax_t t = 0; t < triangles; ++t) {
    in.read(reinterpret_cast<char*>(record.data()), record.size());
    if (in.gcount() != static_cast<std::streamsize>(record.size())) throw InputError(path, "binary STL is truncated");
    std::array<std::array<double, 3>, 3> corners{};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) corners[c][k] = little_endian_float(record.data() + 12 + 12 * c + 4 * k);
    add_triangle(builder, corners, path, "triangle " + std::to_string(t));
  }
  return builder.build();
}

/// solid / facet normal / outer loop / vertex ×3 / endloop / endfacet / endsolid,
/// each on a line of its own.
TriangleMesh read_ascii(std::ifstream& in, const std::filesystem::path& path) {
  WeldedMeshBuilder builder;
  std::string text;
  int line = 0;
  int facet_line = 0;  // 0: not inside a facet
  bool in_loop = false;
  std::vector<std::array<double, 3>> corners;
  while (std::getline(in, text)) {
    ++line;
    const std::vector<std::string_view> words = split_words(text);
    if (words.empty()) continue;
    const std::string_view key = words[0];
    const auto expect = [&](bool ok, const std::string& what) {
      if (!ok) throw InputError(path, line, "ascii STL: " + what);
    };
    if (key == "solid" || key == "endsolid") {
      expect(facet_line == 0, std::string(key) + " inside the facet of line " + std::to_string(facet_line));
    } else if (key == "facet") {
      expect(facet_line == 0, "'facet' inside the facet of line " + std::to_string(facet_line));
      expect(words.size() == 5 && words[1] == "normal", "'facet' is not 'facet normal nx ny nz'");
      facet_line = line;
    } else if (key == "outer") {
      expect(facet_line != 0 && !in_loop && words.size() == 2 && words[1] == "loop", "'outer loop' out of place");
      in_loop = true;
    } else if (key == "vertex") {
      expect(in_loop, "'vertex' outside an 'outer loop'");
      expect(words.size() == 4, "'vertex' needs x y z");
      std::array<double, 3> p{};
      for (int k = 0; k < 3; ++k) {
        const std::optional<double> value = parse_number(words[1 + k]);
        expect(value.has_value(), "vertex value '" + std::string(words[1 + k]) + "' is not a number");
        p[k] = *value;
      }
      corners.push_back(p);
    } else if (key == "endloop") {
      expect(in_loop, "'endloop' without 'outer loop'");
      expect(corners.size() == 3, "facet has " + std::to_string(corners.size()) + " vertices (STL facets are triangles)");
      in_loop = false;
    } else if (key == "endfacet") {
      expect(facet_line != 0 && !in_loop && corners.size() == 3, "'endfacet' out of place");
      add_triangle(builder, {corners[0], corners[1], corners[2]}, path, "line " + std::to_string(facet_line));
      corners.clear();
      facet_line = 0;
    } else {
      expect(false, "unexpected '" + std::string(key) + "'");
    }
  }
  if (facet_line != 0) throw InputError(path, "ascii STL ends inside the facet of line " + std::to_string(facet_line));
  return builder.build();
}

}  // namespace

TriangleMesh read_stl_mesh(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, "cannot open");
  // A binary STL's header may begin with "solid" too: its size decides.
  std::array<unsigned char, kBinaryHeaderBytes> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  const auto read = static_cast<std::uintmax_t>(in.gcount());
  std::optional<std::uintmax_t> triangles;
  if (read == kBinaryHeaderBytes) {
    triangles = static_cast<std::uintmax_t>(header[80]) | static_cast<std::uintmax_t>(header[81]) << 8 |
                static_cast<std::uintmax_t>(header[82]) << 16 | static_cast<std::uintmax_t>(header[83]) << 24;
    if (kBinaryHeaderBytes + kBinaryTriangleBytes * *triangles == size) return read_binary(in, *triangles, path);
  }
  std::string_view start(reinterpret_cast<const char*>(header.data()), read);
  start.remove_prefix(std::min(start.find_first_not_of(" \t\r\n"), start.size()));
  if (start.starts_with("solid")) {
    in.clear();
    in.seekg(0);
    return read_ascii(in, path);
  }
  if (!triangles) throw InputError(path, "not an STL file (too short for binary STL, no 'solid' for ascii)");
  throw InputError(path, "binary STL header declares " + std::to_string(*triangles) + " triangles, which need " +
                             std::to_string(kBinaryHeaderBytes + kBinaryTriangleBytes * *triangles) +
                             " bytes; the file has " + std::to_string(size));
}

}  // namespace palpate::core::detail
