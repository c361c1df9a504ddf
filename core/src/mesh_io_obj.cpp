#include <array>
#include <cmath>
#include <cstdint>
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

struct ObjFace {
  int line = 0;
  std::vector<std::int64_t> corners;  // 0-based file vertex indices, not yet range checked
};

/// The vertex index of a face corner `i`, `i/t`, `i//n` or `i/t/n`, 0-based;
/// `vertices_so_far` resolves a negative (relative) index.
std::int64_t corner_index(std::string_view word, std::size_t vertices_so_far, const std::filesystem::path& path,
                          int line) {
  const std::string_view vertex = word.substr(0, word.find('/'));
  const std::optional<std::int64_t> index = parse_integer(vertex);
  if (!index || *index == 0)
    throw InputError(path, line, "face corner '" + std::string(word) + "' has no vertex index (a non-zero integer)");
  return *index > 0 ? *index - 1 : static_cast<std::int64_t>(vertices_so_far) + *index;
}

}  // namespace

TriangleMesh read_obj_mesh(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  WeldedMeshBuilder builder;
  std::vector<int> welded;  // file index → welded index
  std::vector<ObjFace> faces;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::vector<std::string_view> words = split_words(std::string_view(text).substr(0, text.find('#')));
    if (words.empty()) continue;
    if (words[0] == "v") {
      // x y z, optionally w or an r g b colour after them.
      if (words.size() < 4 || words.size() > 8)
        throw InputError(path, line, "vertex has " + std::to_string(words.size() - 1) + " values (x y z expected)");
      std::array<double, 3> p{};
      for (std::size_t k = 1; k < words.size(); ++k) {
        const std::optional<double> value = parse_number(words[k]);
        if (!value) throw InputError(path, line, "vertex value '" + std::string(words[k]) + "' is not a number");
        if (k <= 3) p[k - 1] = *value;
      }
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw InputError(path, line, "vertex " + std::to_string(welded.size() + 1) + " is not finite");
      welded.push_back(builder.add_vertex(p));
    } else if (words[0] == "f") {
      if (words.size() < 4)
        throw InputError(path, line, "face has " + std::to_string(words.size() - 1) +
                                         " corners (a face needs at least 3)");
      ObjFace face{line, {}};
      for (std::size_t k = 1; k < words.size(); ++k)
        face.corners.push_back(corner_index(words[k], welded.size(), path, line));
      faces.push_back(std::move(face));
    }
    // vt, vn, vp, o, g, s, l, p, mtllib, usemtl and the rest carry no triangles.
  }
  // Faces may name vertices given after them: indices are checked once all are read.
  std::vector<int> polygon;
  for (const ObjFace& face : faces) {
    polygon.clear();
    for (const std::int64_t index : face.corners) {
      if (index < 0 || index >= static_cast<std::int64_t>(welded.size()))
        throw InputError(path, face.line, "face refers to vertex " + std::to_string(index + 1) + " of " +
                                              std::to_string(welded.size()));
      polygon.push_back(welded[static_cast<std::size_t>(index)]);
    }
    builder.add_polygon(polygon);
  }
  return builder.build();
}

}  // namespace palpate::core::detail
