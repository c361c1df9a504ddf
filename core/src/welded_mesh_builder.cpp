#include "welded_mesh_builder.hpp"

namespace palpate::core::detail {

int WeldedMeshBuilder::add_vertex(const std::array<double, 3>& position) {
  const auto [it, inserted] = index_of_.emplace(position, static_cast<int>(vertices_.size()));
  if (inserted) vertices_.push_back(position);
  return it->second;
}

void WeldedMeshBuilder::add_polygon(std::span<const int> corners) {
  for (std::size_t c = 1; c + 1 < corners.size(); ++c) faces_.push_back({corners[0], corners[c], corners[c + 1]});
}

TriangleMesh WeldedMeshBuilder::build() const {
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices_.size()), 3);
  for (std::size_t v = 0; v < vertices_.size(); ++v)
    mesh.vertices.row(static_cast<Eigen::Index>(v)) << vertices_[v][0], vertices_[v][1], vertices_[v][2];
  mesh.faces.resize(static_cast<Eigen::Index>(faces_.size()), 3);
  for (std::size_t f = 0; f < faces_.size(); ++f)
    mesh.faces.row(static_cast<Eigen::Index>(f)) << faces_[f][0], faces_[f][1], faces_[f][2];
  return mesh;
}

}  // namespace palpate::core::detail
