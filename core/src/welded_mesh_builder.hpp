#pragma once
// What every mesh reader hands over: vertices welded as they are read (files
// from other tools repeat a vertex per face, STL always does; welding exactly
// equal positions restores the connectivity that watertightness checks and
// area sampling rely on) and polygons split into fans, in file order.

#include <array>
#include <cstddef>
#include <map>
#include <span>
#include <vector>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::core::detail {

class WeldedMeshBuilder {
 public:
  /// The welded index of `position`: its first occurrence's.
  int add_vertex(const std::array<double, 3>& position);
  /// A polygon of welded indices (at least 3), as the fan from its first corner.
  void add_polygon(std::span<const int> corners);
  [[nodiscard]] std::size_t num_vertices() const { return vertices_.size(); }
  [[nodiscard]] TriangleMesh build() const;

 private:
  std::map<std::array<double, 3>, int> index_of_;
  std::vector<std::array<double, 3>> vertices_;
  std::vector<std::array<int, 3>> faces_;
};

}  // namespace palpate::core::detail
