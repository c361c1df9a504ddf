// 3-D alpha wrapping of a point set with CGAL.

#include "palpate/reconstruct/alpha_wrap.hpp"

#include <CGAL/alpha_wrap_3.h>

#include "cgal_conversions.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::reconstruct {

void AlphaWrapOptions::validate() const {
  core::require_positive(relative_alpha, "AlphaWrapOptions::relative_alpha");
  core::require_positive(relative_offset, "AlphaWrapOptions::relative_offset");
  core::require_non_negative(alpha_m, "AlphaWrapOptions::alpha_m");
  core::require_non_negative(offset_m, "AlphaWrapOptions::offset_m");
}

core::TriangleMesh reconstruct_alpha_wrap(const OrientedPoints& points, const AlphaWrapOptions& options) {
  options.validate();
  if (points.size() < kAlphaWrapMinimumPoints) {
    throw core::InputError(points.source, "alpha-wrap needs at least " + std::to_string(kAlphaWrapMinimumPoints) +
                                              " points after preprocessing, got " + std::to_string(points.size()));
  }
  const double diagonal_m = (points.points.colwise().maxCoeff() - points.points.colwise().minCoeff()).norm();
  if (!(diagonal_m > 0.0)) {
    throw core::InputError(points.source, "alpha-wrap: all " + std::to_string(points.size()) +
                                              " points coincide, the cloud has no extent to wrap");
  }
  const double alpha_m = options.alpha_m > 0.0 ? options.alpha_m : diagonal_m / options.relative_alpha;
  const double offset_m = options.offset_m > 0.0 ? options.offset_m : diagonal_m / options.relative_offset;
  SurfaceMesh wrap;
  CGAL::alpha_wrap_3(to_cgal_points(points.points), alpha_m, offset_m, wrap);
  return to_triangle_mesh(wrap);
}

}  // namespace palpate::reconstruct
