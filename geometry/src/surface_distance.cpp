#include "palpate/geometry/surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace palpate::geometry {
namespace {

// Plain double arithmetic is enough for distances, and several times faster
// than the exact-predicate kernels.
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point to_point(const Eigen::MatrixX3d& points, Eigen::Index row) {
  return {points(row, 0), points(row, 1), points(row, 2)};
}

/// Spreads the low 21 bits of v so that two zero bits follow each bit.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

/// Row indices of `points` sorted along a Z-order (Morton) curve over their bounding box.
std::vector<Eigen::Index> morton_order(const Eigen::MatrixX3d& points) {
  const Eigen::RowVector3d lower = points.colwise().minCoeff();
  const Eigen::RowVector3d extent = points.colwise().maxCoeff() - lower;
  const double scale = extent.maxCoeff() > 0.0 ? ((1 << 21) - 1) / extent.maxCoeff() : 0.0;
  std::vector<std::pair<std::uint64_t, Eigen::Index>> keyed(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    std::uint64_t code = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const auto cell = static_cast<std::uint64_t>((points(i, axis) - lower[axis]) * scale);
      code |= spread_bits(cell) << axis;
    }
    keyed[static_cast<std::size_t>(i)] = {code, i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Eigen::Index> order(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace

struct SurfaceDistanceTree::Tree {
  std::vector<Triangle> triangles;
  /// mesh face index of triangles[i]
  std::vector<int> face_of_triangle;
  /// index into triangles of mesh face f, −1 for a face without area
  std::vector<int> triangle_of_face;
  AabbTree aabb;

  /// The closest point to `query` and its triangle, the search bounded from
  /// the start by the closest point on triangle `hint` (any triangle: a poor
  /// hint only slows the search, the answer stays exact).
  [[nodiscard]] AabbTree::Point_and_primitive_id closest_from(const Point& query, TriangleIterator hint) const {
    return aabb.closest_point_and_primitive(query, {Kernel::Construct_projected_point_3()(*hint, query), hint});
  }

  /// Calls visit(row, query, closest point, triangle index) for each query
  /// row. Queries go in Morton order, each seeded with the previous answer:
  /// neighbours in that order are neighbours in space, so the hint bounds the
  /// search tightly from the start, whatever order the caller's points are in.
  template <class Visit>
  void for_each_closest(const Eigen::MatrixX3d& points, Visit&& visit) const {
    if (points.rows() == 0) return;
    const std::vector<Eigen::Index> order = morton_order(points);
    TriangleIterator hint = aabb.closest_point_and_primitive(to_point(points, order.front())).second;
    for (const Eigen::Index i : order) {
      const Point query = to_point(points, i);
      // The previous query's triangle is likely close to this query too, and
      // the closest point on it bounds the search far tighter than the
      // previous closest point.
      const AabbTree::Point_and_primitive_id found = closest_from(query, hint);
      hint = found.second;
      visit(i, query, found.first, static_cast<std::size_t>(hint - triangles.cbegin()));
    }
  }
};

SurfaceDistanceTree::SurfaceDistanceTree(const core::TriangleMesh& mesh) : tree_(std::make_unique<Tree>()) {
  tree_->triangles.reserve(static_cast<std::size_t>(mesh.num_faces()));
  tree_->face_of_triangle.reserve(static_cast<std::size_t>(mesh.num_faces()));
  tree_->triangle_of_face.assign(static_cast<std::size_t>(mesh.num_faces()), -1);
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Triangle triangle(to_point(mesh.vertices, mesh.faces(f, 0)), to_point(mesh.vertices, mesh.faces(f, 1)),
                            to_point(mesh.vertices, mesh.faces(f, 2)));
    if (triangle.is_degenerate()) continue;
    tree_->triangle_of_face[static_cast<std::size_t>(f)] = static_cast<int>(tree_->triangles.size());
    tree_->triangles.push_back(triangle);
    tree_->face_of_triangle.push_back(static_cast<int>(f));
  }
  if (tree_->triangles.empty()) throw std::invalid_argument("SurfaceDistanceTree: the mesh has no face with area");
  tree_->aabb.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->aabb.build();
  // Every query but the first is seeded with a hint, so the KD-tree that
  // CGAL would build to find hints is not worth its build time.
  tree_->aabb.do_not_accelerate_distance_queries();
}

SurfaceDistanceTree::~SurfaceDistanceTree() = default;
SurfaceDistanceTree::SurfaceDistanceTree(SurfaceDistanceTree&&) noexcept = default;
SurfaceDistanceTree& SurfaceDistanceTree::operator=(SurfaceDistanceTree&&) noexcept = default;

Eigen::VectorXd SurfaceDistanceTree::distances(const Eigen::MatrixX3d& points) const {
  Eigen::VectorXd distances(points.rows());
  tree_->for_each_closest(points, [&](Eigen::Index i, const Point& query, const Point& closest, std::size_t) {
    distances[i] = std::sqrt(CGAL::squared_distance(query, closest));
  });
  return distances;
}

ClosestSurfacePoints SurfaceDistanceTree::closest(const Eigen::MatrixX3d& points) const {
  ClosestSurfacePoints result;
  result.distances.resize(points.rows());
  result.faces.resize(points.rows());
  tree_->for_each_closest(points, [&](Eigen::Index i, const Point& query, const Point& closest, std::size_t t) {
    result.distances[i] = std::sqrt(CGAL::squared_distance(query, closest));
    result.faces[i] = tree_->face_of_triangle[t];
  });
  return result;
}

SurfacePoint SurfaceDistanceTree::closest_point(const Eigen::Vector3d& point, int hint_face) const {
  const Point query(point.x(), point.y(), point.z());
  const int hint_triangle = hint_face >= 0 && hint_face < static_cast<int>(tree_->triangle_of_face.size())
                                ? tree_->triangle_of_face[static_cast<std::size_t>(hint_face)]
                                : -1;
  // Without a hint, the first triangle serves: exact all the same, only
  // slower to bound the search.
  const AabbTree::Point_and_primitive_id found =
      tree_->closest_from(query, tree_->triangles.cbegin() + std::max(hint_triangle, 0));
  SurfacePoint result;
  result.point = Eigen::Vector3d(found.first.x(), found.first.y(), found.first.z());
  result.face = tree_->face_of_triangle[static_cast<std::size_t>(found.second - tree_->triangles.cbegin())];
  return result;
}

}  // namespace palpate::geometry
