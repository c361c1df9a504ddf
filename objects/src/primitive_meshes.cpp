#include "primitive_meshes.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "palpate/geometry/planar_triangulation.hpp"

namespace palpate::objects {
namespace {

int pieces_for(double length, double max_step) {
  if (!(max_step > 0.0)) throw std::invalid_argument("step must be > 0");
  return std::max(1, static_cast<int>(std::ceil(length / max_step - 1e-9)));
}

core::TriangleMesh to_mesh(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& faces) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t v = 0; v < vertices.size(); ++v) mesh.vertices.row(static_cast<Eigen::Index>(v)) = vertices[v];
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.faces.row(static_cast<Eigen::Index>(f)) = faces[f];
  return mesh;
}

}  // namespace

std::vector<double> even_levels(double from, double to, double max_step) {
  const int pieces = pieces_for(to - from, max_step);
  std::vector<double> levels;
  for (int i = 0; i <= pieces; ++i) levels.push_back(i == pieces ? to : from + (to - from) * i / pieces);
  return levels;
}

core::TriangleMesh box_mesh(const Eigen::Vector3d& min_m, const Eigen::Vector3d& max_m) {
  const std::vector<Eigen::Vector2d> rectangle{
      {min_m.x(), min_m.y()}, {max_m.x(), min_m.y()}, {max_m.x(), max_m.y()}, {min_m.x(), max_m.y()}};
  return prism_mesh(rectangle, {min_m.z(), max_m.z()}, {}, {}).mesh;
}

core::TriangleMesh geodesic_sphere(const Eigen::Vector3d& center_m, double radius_m, double max_edge_m) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("geodesic_sphere: radius must be > 0");
  // Icosahedron with poles on z: north, five upper, five lower (turned by π/5), south.
  std::array<Eigen::Vector3d, 12> corners;
  corners[0] = Eigen::Vector3d::UnitZ();
  corners[11] = -Eigen::Vector3d::UnitZ();
  const double ring_z = 1.0 / std::sqrt(5.0);
  const double ring_r = 2.0 / std::sqrt(5.0);
  for (int k = 0; k < 5; ++k) {
    const double upper = 2.0 * std::numbers::pi * k / 5.0;
    const double lower = upper + std::numbers::pi / 5.0;
    corners[1 + k] = {ring_r * std::cos(upper), ring_r * std::sin(upper), ring_z};
    corners[6 + k] = {ring_r * std::cos(lower), ring_r * std::sin(lower), -ring_z};
  }
  std::vector<std::array<int, 3>> icosahedron;
  for (int k = 0; k < 5; ++k) {
    const int u0 = 1 + k, u1 = 1 + (k + 1) % 5, l0 = 6 + k, l1 = 6 + (k + 1) % 5;
    icosahedron.push_back({0, u0, u1});
    icosahedron.push_back({u0, l0, u1});
    icosahedron.push_back({u1, l0, l1});
    icosahedron.push_back({11, l1, l0});
  }
  const double edge_unit = (corners[1] - corners[2]).norm();
  const int n = pieces_for(edge_unit * radius_m, max_edge_m);

  // A vertex is named by its nonzero barycentric weights on icosahedron
  // corners, in corner order, so faces sharing an edge compute it identically.
  std::map<std::array<int, 6>, int> index_of;
  std::vector<Eigen::Vector3d> vertices;
  const auto vertex = [&](const std::array<int, 3>& face, int wa, int wb, int wc) {
    std::array<std::pair<int, int>, 3> weights{{{face[0], wa}, {face[1], wb}, {face[2], wc}}};
    std::sort(weights.begin(), weights.end());
    std::array<int, 6> key{-1, 0, -1, 0, -1, 0};
    int slot = 0;
    for (const auto& [corner, weight] : weights) {
      if (weight == 0) continue;
      key[2 * slot] = corner;
      key[2 * slot + 1] = weight;
      ++slot;
    }
    const auto [it, inserted] = index_of.emplace(key, static_cast<int>(vertices.size()));
    if (inserted) {
      Eigen::Vector3d direction = Eigen::Vector3d::Zero();
      for (int s = 0; s < slot; ++s) direction += key[2 * s + 1] * corners[key[2 * s]];
      vertices.push_back(center_m + radius_m * direction.normalized());
    }
    return it->second;
  };
  std::vector<Eigen::Vector3i> faces;
  for (const std::array<int, 3>& face : icosahedron) {
    // (i, j): weight i on the second corner, j on the third, n − i − j on the first.
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        faces.emplace_back(vertex(face, n - i - j, i, j), vertex(face, n - i - j - 1, i + 1, j),
                           vertex(face, n - i - j - 1, i, j + 1));
        if (i + j + 2 <= n) {
          faces.emplace_back(vertex(face, n - i - j - 1, i + 1, j), vertex(face, n - i - j - 2, i + 1, j + 1),
                             vertex(face, n - i - j - 1, i, j + 1));
        }
      }
    }
  }
  return to_mesh(vertices, faces);
}

Prism prism_mesh(const std::vector<Eigen::Vector2d>& outline_uv, const std::vector<double>& levels_w,
                 const std::vector<Eigen::Vector2d>& bottom_interior_uv,
                 const std::vector<Eigen::Vector2d>& top_interior_uv) {
  if (levels_w.size() < 2) throw std::invalid_argument("prism_mesh: needs at least two levels");
  const int ring = static_cast<int>(outline_uv.size());
  std::vector<Eigen::Vector3d> vertices;
  for (const double w : levels_w) {
    for (const Eigen::Vector2d& p : outline_uv) vertices.emplace_back(p.x(), p.y(), w);
  }
  const int bottom_start = static_cast<int>(vertices.size());
  for (const Eigen::Vector2d& p : bottom_interior_uv) vertices.emplace_back(p.x(), p.y(), levels_w.front());
  const int top_start = static_cast<int>(vertices.size());
  for (const Eigen::Vector2d& p : top_interior_uv) vertices.emplace_back(p.x(), p.y(), levels_w.back());

  std::vector<Eigen::Vector3i> faces;
  std::vector<int> parts;
  // Cap triangles index [outline, interior]; map them to the mesh's vertices.
  const auto add_cap = [&](const std::vector<Eigen::Vector2d>& interior, int ring_start, int interior_start,
                           bool flip, int part) {
    const Eigen::MatrixX3i cap = geometry::triangulate_polygon(outline_uv, interior);
    for (Eigen::Index t = 0; t < cap.rows(); ++t) {
      Eigen::Vector3i face;
      for (int k = 0; k < 3; ++k) {
        const int local = cap(t, k);
        face[k] = local < ring ? ring_start + local : interior_start + (local - ring);
      }
      if (flip) std::swap(face[1], face[2]);
      faces.push_back(face);
      parts.push_back(part);
    }
  };
  add_cap(bottom_interior_uv, 0, bottom_start, true, 0);
  for (std::size_t level = 0; level + 1 < levels_w.size(); ++level) {
    const int lower = static_cast<int>(level) * ring;
    const int upper = lower + ring;
    for (int i = 0; i < ring; ++i) {
      const int next = (i + 1) % ring;
      // Outline counter-clockwise seen from +w: (lower i, lower next, upper i) faces outward.
      faces.emplace_back(lower + i, lower + next, upper + i);
      faces.emplace_back(lower + next, upper + next, upper + i);
      parts.push_back(1);
      parts.push_back(1);
    }
  }
  add_cap(top_interior_uv, static_cast<int>(levels_w.size() - 1) * ring, top_start, false, 2);

  Prism prism{to_mesh(vertices, faces), Eigen::VectorXi(static_cast<Eigen::Index>(parts.size()))};
  for (std::size_t f = 0; f < parts.size(); ++f) prism.face_part[static_cast<Eigen::Index>(f)] = parts[f];
  return prism;
}

core::TriangleMesh torus_mesh(const Eigen::Vector3d& center_m, const Eigen::Vector3d& axis, double ring_radius_m,
                              double tube_radius_m, int ring_segments, int tube_segments) {
  const Eigen::Vector3d w = axis.normalized();
  const Eigen::Vector3d u = w.unitOrthogonal(), v = w.cross(u);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  const auto index = [&](int i, int j) { return (i % ring_segments) * tube_segments + (j % tube_segments); };
  for (int i = 0; i < ring_segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / ring_segments;
    const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * v;
    for (int j = 0; j < tube_segments; ++j) {
      const double b = 2.0 * std::numbers::pi * j / tube_segments;
      vertices.push_back(center_m + (ring_radius_m + tube_radius_m * std::cos(b)) * radial +
                         tube_radius_m * std::sin(b) * w);
    }
  }
  // Counter-clockwise seen from outside: (radial, w) turn with b, the ring with a.
  for (int i = 0; i < ring_segments; ++i) {
    for (int j = 0; j < tube_segments; ++j) {
      faces.emplace_back(index(i, j), index(i + 1, j), index(i + 1, j + 1));
      faces.emplace_back(index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
  }
  return to_mesh(vertices, faces);
}

}  // namespace palpate::objects
