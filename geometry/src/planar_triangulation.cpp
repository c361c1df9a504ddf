#include "palpate/geometry/planar_triangulation.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <stdexcept>
#include <utility>

namespace palpate::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
/// Face info: nesting depth across constrained edges, -1 until visited; odd = inside.
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<int, Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// No intersecting constraints: the boundary is simple, so the exact-predicates tag suffices.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

Point to_point(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

/// Flood fill from the infinite face; crossing a constraint increments the depth.
void mark_depths(Cdt& cdt) {
  for (Cdt::Face_handle f : cdt.all_face_handles()) f->info() = -1;
  std::list<std::pair<Cdt::Face_handle, int>> border{{cdt.infinite_face(), 0}};
  while (!border.empty()) {
    const auto [start, depth] = border.front();
    border.pop_front();
    if (start->info() != -1) continue;
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info() != -1) continue;
      f->info() = depth;
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          border.emplace_back(n, depth + 1);
        } else {
          queue.push_back(n);
        }
      }
    }
  }
}

}  // namespace

Eigen::MatrixX3i triangulate_polygon(const std::vector<Eigen::Vector2d>& boundary,
                                     const std::vector<Eigen::Vector2d>& interior) {
  if (boundary.size() < 3) throw std::invalid_argument("triangulate_polygon: fewer than 3 boundary points");
  std::vector<Point> polygon;
  polygon.reserve(boundary.size());
  for (const Eigen::Vector2d& p : boundary) polygon.push_back(to_point(p));

  Cdt cdt;
  std::vector<Cdt::Vertex_handle> boundary_vertices;
  boundary_vertices.reserve(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    boundary_vertices.push_back(cdt.insert(polygon[i]));
    boundary_vertices.back()->info() = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    cdt.insert_constraint(boundary_vertices[i], boundary_vertices[(i + 1) % boundary.size()]);
  }
  for (std::size_t i = 0; i < interior.size(); ++i) {
    const Point p = to_point(interior[i]);
    if (CGAL::bounded_side_2(polygon.begin(), polygon.end(), p, Kernel()) != CGAL::ON_BOUNDED_SIDE) {
      throw std::invalid_argument("triangulate_polygon: interior point " + std::to_string(i) +
                                  " is not strictly inside the boundary");
    }
    const Cdt::Vertex_handle v = cdt.insert(p);
    v->info() = static_cast<int>(boundary.size() + i);
  }
  if (cdt.number_of_vertices() != boundary.size() + interior.size()) {
    throw std::invalid_argument("triangulate_polygon: repeated points");
  }

  mark_depths(cdt);
  std::vector<Eigen::Vector3i> triangles;
  for (Cdt::Face_handle f : cdt.finite_face_handles()) {
    if (f->info() % 2 == 1) {
      triangles.emplace_back(f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info());
    }
  }
  Eigen::MatrixX3i out(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t) out.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  return out;
}

double distance_to_polygon(const std::vector<Eigen::Vector2d>& boundary, const Eigen::Vector2d& point) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const Eigen::Vector2d a = boundary[i];
    const Eigen::Vector2d ab = boundary[(i + 1) % boundary.size()] - a;
    const double t = std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (point - (a + t * ab)).norm());
  }
  return best;
}

std::vector<Eigen::Vector2d> lattice_points_inside(const std::vector<Eigen::Vector2d>& boundary, double spacing_m,
                                                   double clearance_m) {
  Eigen::Vector2d lo = boundary.front();
  Eigen::Vector2d hi = boundary.front();
  for (const Eigen::Vector2d& p : boundary) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<Point> polygon;
  for (const Eigen::Vector2d& p : boundary) polygon.push_back(to_point(p));
  const double row_step = spacing_m * std::sqrt(3.0) / 2.0;
  std::vector<Eigen::Vector2d> points;
  const int rows = static_cast<int>(std::floor((hi.y() - lo.y()) / row_step));
  const int columns = static_cast<int>(std::floor((hi.x() - lo.x()) / spacing_m)) + 1;
  for (int row = 0; row <= rows; ++row) {
    const double shift = (row % 2) * 0.5 * spacing_m;
    for (int column = 0; column <= columns; ++column) {
      const Eigen::Vector2d p(lo.x() + shift + column * spacing_m, lo.y() + row * row_step);
      if (CGAL::bounded_side_2(polygon.begin(), polygon.end(), to_point(p), Kernel()) != CGAL::ON_BOUNDED_SIDE) {
        continue;
      }
      if (distance_to_polygon(boundary, p) < clearance_m) continue;
      points.push_back(p);
    }
  }
  return points;
}

}  // namespace palpate::geometry
