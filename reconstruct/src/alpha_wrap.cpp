// 3-D alpha wrapping of a point set with CGAL.

#include "palpate/reconstruct/alpha_wrap.hpp"

#include <CGAL/alpha_wrap_3.h>

#include "cgal_conversions.hpp"
#include "option_checks.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::reconstruct {

void AlphaWrapOptions::validate() const {
  require_positive(relative_alpha, "--relative-alpha");
  require_positive(relative_offset, "--relative-offset");
  require_non_negative(alpha_m, "--alpha");
  require_non_negative(offset_m, "--offset");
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
