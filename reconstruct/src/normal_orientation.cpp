// Consistent normal orientation with CGAL's minimum spanning tree (Hoppe et al. 1992).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <tuple>
#include <vector>

#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// The index travels with the point because mst_orient_normals reorders the range.
using Entry = std::tuple<Kernel::Point_3, Kernel::Vector_3, Eigen::Index>;

}  // namespace

void orient_normals_consistently(const Eigen::MatrixX3d& points, Eigen::MatrixX3d& normals, int neighbours) {
  const Eigen::Index n = points.rows();
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    entries.emplace_back(Kernel::Point_3(points(i, 0), points(i, 1), points(i, 2)),
                         Kernel::Vector_3(normals(i, 0), normals(i, 1), normals(i, 2)), i);
  }
  const auto k = static_cast<unsigned>(std::max<Eigen::Index>(1, std::min<Eigen::Index>(neighbours, n - 1)));
  const auto first_unoriented =
      n >= 2 ? CGAL::mst_orient_normals(entries, k, CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Entry>())
                                                       .normal_map(CGAL::Nth_of_tuple_property_map<1, Entry>()))
             : entries.end();
  const Eigen::RowVector3d centroid = points.colwise().mean();
  for (auto it = entries.begin(); it != entries.end(); ++it) {
    const Kernel::Vector_3& v = std::get<1>(*it);
    const Eigen::Index i = std::get<2>(*it);
    Eigen::RowVector3d normal(v.x(), v.y(), v.z());
    if (it >= first_unoriented && normal.dot(points.row(i) - centroid) < 0.0) normal = -normal;
    normals.row(i) = normal;
  }
}

}  // namespace palpate::reconstruct
