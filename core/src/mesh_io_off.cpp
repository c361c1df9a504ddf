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

/// The non-empty lines of the file with their numbers, comments removed.
class OffLines {
 public:
  OffLines(std::ifstream& in, const std::filesystem::path& path) : in_(in), path_(path) {}

  /// The next line's words; empty at the end of the file.
  std::vector<std::string_view> next() {
    while (std::getline(in_, text_)) {
      ++line_;
      std::vector<std::string_view> words = split_words(std::string_view(text_).substr(0, text_.find('#')));
      if (!words.empty()) return words;
    }
    return {};
  }
  [[nodiscard]] int line() const { return line_; }

  /// `words[k]` as a number.
  double number(const std::vector<std::string_view>& words, std::size_t k) const {
    const std::optional<double> value = parse_number(words[k]);
    if (!value) throw InputError(path_, line_, "'" + std::string(words[k]) + "' is not a number");
    return *value;
  }

  /// `words[k]` as a whole number in [0, limit).
  std::int64_t index(const std::vector<std::string_view>& words, std::size_t k, std::int64_t limit,
                     const std::string& what) const {
    const std::optional<std::int64_t> value = parse_integer(words[k]);
    if (!value || *value < 0 || *value >= limit)
      throw InputError(path_, line_, what + " '" + std::string(words[k]) + "' is not a whole number in [0, " +
                                         std::to_string(limit) + ")");
    return *value;
  }

 private:
  std::ifstream& in_;
  const std::filesystem::path& path_;
  std::string text_;
  int line_ = 0;
};

}  // namespace

TriangleMesh read_off_mesh(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open");
  OffLines lines(in, path);
  std::vector<std::string_view> words = lines.next();
  const bool known_magic = !words.empty() && (words[0] == "OFF" || words[0] == "COFF" || words[0] == "NOFF" ||
                                              words[0] == "CNOFF");
  if (!known_magic) throw InputError(path, "not an OFF file (no OFF, COFF, NOFF or CNOFF line first)");
  // The counts follow the magic word on its line or on the next one.
  words.erase(words.begin());
  if (words.empty()) words = lines.next();
  if (words.size() != 3) throw InputError(path, lines.line(), "OFF counts are not 'vertices faces edges'");
  constexpr std::int64_t kNoLimit = std::int64_t{1} << 62;
  const std::int64_t num_vertices = lines.index(words, 0, kNoLimit, "vertex count");
  const std::int64_t num_faces = lines.index(words, 1, kNoLimit, "face count");
  (void)lines.index(words, 2, kNoLimit, "edge count");

  WeldedMeshBuilder builder;
  std::vector<int> welded;  // file index → welded index, grown as read: the counts are not trusted
  for (std::int64_t v = 0; v < num_vertices; ++v) {
    words = lines.next();
    if (words.empty())
      throw InputError(path, "OFF ends after " + std::to_string(v) + " of " + std::to_string(num_vertices) + " vertices");
    if (words.size() < 3) throw InputError(path, lines.line(), "vertex " + std::to_string(v) + " needs x y z");
    std::array<double, 3> p{};
    for (std::size_t k = 0; k < words.size(); ++k) {
      const double value = lines.number(words, k);
      if (k < 3) p[k] = value;
    }
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(path, lines.line(), "vertex " + std::to_string(v) + " is not finite");
    welded.push_back(builder.add_vertex(p));
  }
  std::vector<int> polygon;
  for (std::int64_t f = 0; f < num_faces; ++f) {
    words = lines.next();
    if (words.empty())
      throw InputError(path, "OFF ends after " + std::to_string(f) + " of " + std::to_string(num_faces) + " faces");
    const std::int64_t corners = lines.index(words, 0, kNoLimit, "face corner count");
    if (corners < 3) throw InputError(path, lines.line(), "face " + std::to_string(f) + " has fewer than 3 corners");
    // After the corners, an optional colour: an index or 3 or 4 components.
    const auto extra = static_cast<std::int64_t>(words.size()) - 1 - corners;
    if (extra < 0 || extra > 4)
      throw InputError(path, lines.line(), "face " + std::to_string(f) + " declares " + std::to_string(corners) +
                                               " corners and gives " + std::to_string(words.size() - 1) + " values");
    polygon.clear();
    for (std::int64_t c = 1; c <= corners; ++c) {
      const std::int64_t index =
          lines.index(words, static_cast<std::size_t>(c), static_cast<std::int64_t>(welded.size()), "vertex index");
      polygon.push_back(welded[static_cast<std::size_t>(index)]);
    }
    for (std::size_t k = static_cast<std::size_t>(corners) + 1; k < words.size(); ++k) (void)lines.number(words, k);
    builder.add_polygon(polygon);
  }
  if (!lines.next().empty())
    throw InputError(path, lines.line(), "more data after the header's " + std::to_string(num_faces) + " faces");
  return builder.build();
}

}  // namespace palpate::core::detail
