#include "palpate/geometry/ray_cast.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <stdexcept>
#include <vector>

namespace palpate::geometry {
namespace {

// Exact predicates: a ray through the shared edge of two triangles hits one of them.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 to_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d to_vector(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct RayCastTree::Tree {
  Triangles triangles;
  std::vector<int> face_of_triangle;
  AabbTree aabb;
};

RayCastTree::RayCastTree(const core::TriangleMesh& mesh) : tree_(std::make_unique<Tree>()) {
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const auto corner = [&](int c) { return to_point(mesh.vertices.row(mesh.faces(f, c)).transpose()); };
    const Kernel::Triangle_3 triangle(corner(0), corner(1), corner(2));
    if (triangle.is_degenerate()) continue;
    tree_->triangles.push_back(triangle);
    tree_->face_of_triangle.push_back(static_cast<int>(f));
  }
  if (tree_->triangles.empty()) throw std::invalid_argument("RayCastTree: the mesh has no face with area");
  tree_->aabb.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->aabb.build();
}

RayCastTree::~RayCastTree() = default;
RayCastTree::RayCastTree(RayCastTree&&) noexcept = default;
RayCastTree& RayCastTree::operator=(RayCastTree&&) noexcept = default;

std::optional<RayHit> RayCastTree::first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  const Kernel::Ray_3 ray(to_point(origin), Kernel::Direction_3(direction.x(), direction.y(), direction.z()));
  const auto hit = tree_->aabb.first_intersection(ray);
  if (!hit) return std::nullopt;
  RayHit result;
  result.face = tree_->face_of_triangle[static_cast<std::size_t>(hit->second - tree_->triangles.cbegin())];
  if (const auto* point = boost::get<Kernel::Point_3>(&hit->first)) {
    result.point = to_vector(*point);
  } else {
    const auto& overlap = boost::get<Kernel::Segment_3>(hit->first);
    const Eigen::Vector3d source = to_vector(overlap.source()), target = to_vector(overlap.target());
    result.point = (source - origin).squaredNorm() <= (target - origin).squaredNorm() ? source : target;
  }
  return result;
}

}  // namespace palpate::geometry
