#pragma once
// Small analytic meshes and point sets for the metric tests: a plane grid, an
// icosphere, seeded random points.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/triangle_mesh.hpp"

namespace palpate::testing {

/// count points uniform in the cube [0, 0.1]³ m, seeded.
inline Eigen::MatrixX3d random_points(Eigen::Index count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 0.1);
  Eigen::MatrixX3d points(count, 3);
  for (Eigen::Index i = 0; i < count; ++i) points.row(i) << uniform(rng), uniform(rng), uniform(rng);
  return points;
}

/// The rectangle [0, width] × [0, depth] at height z, cells × cells quads split
/// into two triangles each, normals +z.
inline core::TriangleMesh plane_grid(double width, double depth, int cells, double z = 0.0) {
  core::TriangleMesh mesh;
  const int n = cells + 1;
  mesh.vertices.resize(n * n, 3);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.vertices.row(j * n + i) << width * i / cells, depth * j / cells, z;
    }
  }
  mesh.faces.resize(2 * cells * cells, 3);
  int f = 0;
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const int a = j * n + i;
      mesh.faces.row(f++) << a, a + 1, a + n + 1;
      mesh.faces.row(f++) << a, a + n + 1, a + n;
    }
  }
  return mesh;
}

/// An icosahedron subdivided `subdivisions` times, vertices on the sphere of
/// `radius` about the origin, outward winding; 20·4^subdivisions faces.
inline core::TriangleMesh icosphere(double radius, int subdivisions) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                                           {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<Eigen::Vector3i> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Eigen::Vector3d& v : vertices) v.normalize();
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint_of_edge;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> edge = std::minmax(a, b);
      const auto it = midpoint_of_edge.find(edge);
      if (it != midpoint_of_edge.end()) return it->second;
      vertices.push_back((vertices[a] + vertices[b]).normalized());
      const int index = static_cast<int>(vertices.size()) - 1;
      midpoint_of_edge.emplace(edge, index);
      return index;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const Eigen::Vector3i& t : faces) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }
  core::TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) mesh.vertices.row(static_cast<Eigen::Index>(i)) = radius * vertices[i];
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) mesh.faces.row(static_cast<Eigen::Index>(i)) = faces[i];
  return mesh;
}

/// A cloud with the given N×3 positions, normals unknown, sample i at t = times[i] (0 when absent).
inline core::TactileCloud cloud_at(const Eigen::MatrixX3d& positions, const std::vector<double>& times = {}) {
  core::TactileCloud cloud;
  cloud.samples.resize(static_cast<std::size_t>(positions.rows()));
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    core::TactileSample& sample = cloud.samples[static_cast<std::size_t>(i)];
    sample.position = positions.row(i).transpose();
    if (!times.empty()) sample.t_s = times[static_cast<std::size_t>(i)];
  }
  return cloud;
}

/// A flat square of side `side_m` in the z = 0 plane of its frame, centred on
/// the origin, cut into cells × cells squares of two triangles each; normal +z.
inline core::TriangleMesh flat_square(double side_m, int cells) {
  core::TriangleMesh mesh;
  const int per_row = cells + 1;
  mesh.vertices.resize(per_row * per_row, 3);
  for (int i = 0; i < per_row; ++i)
    for (int j = 0; j < per_row; ++j)
      mesh.vertices.row(i * per_row + j) << side_m * (double(i) / cells - 0.5), side_m * (double(j) / cells - 0.5), 0.0;
  mesh.faces.resize(2 * cells * cells, 3);
  int f = 0;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      const int a = i * per_row + j, b = (i + 1) * per_row + j, c = (i + 1) * per_row + j + 1, d = i * per_row + j + 1;
      mesh.faces.row(f++) << a, b, c;  // counter-clockwise seen from +z
      mesh.faces.row(f++) << a, c, d;
    }
  return mesh;
}

}  // namespace palpate::testing
