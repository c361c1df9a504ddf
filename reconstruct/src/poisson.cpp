// Poisson surface reconstruction with CGAL (implicit function solved with
// Eigen), trimmed to the points.

#include "palpate/reconstruct/poisson.hpp"

#include <CGAL/Random.h>
#include <CGAL/exceptions.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>

#include <utility>
#include <vector>

#include "cgal_conversions.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"
#include "spans_volume.hpp"
#include "surface_trimming.hpp"

namespace palpate::reconstruct {
namespace {

/// The seed of CGAL's default random generator for each reconstruction.
constexpr unsigned int kCgalSeed = 1;

}  // namespace

void PoissonOptions::validate() const {
  core::require_at_least(spacing_neighbours, 1, "PoissonOptions::spacing_neighbours");
  core::require_in_range(min_triangle_angle_deg, 1e-9, 30.0, "PoissonOptions::min_triangle_angle_deg");
  core::require_positive(max_triangle_radius_spacings, "PoissonOptions::max_triangle_radius_spacings");
  core::require_positive(max_surface_distance_spacings, "PoissonOptions::max_surface_distance_spacings");
  core::require_in_range(min_thickness_ratio, 0.0, 1.0, "PoissonOptions::min_thickness_ratio");
  core::require_non_negative(trim_distance_spacings, "PoissonOptions::trim_distance_spacings");
}

Eigen::Index poisson_minimum_points(const PoissonOptions& options) {
  return std::max<Eigen::Index>(options.spacing_neighbours + 1, 4);
}

core::TriangleMesh reconstruct_poisson(const OrientedPoints& points, const PoissonOptions& options) {
  options.validate();
  const Eigen::Index minimum = poisson_minimum_points(options);
  if (points.size() < minimum) {
    throw core::InputError(points.source, "poisson needs at least " + std::to_string(minimum) +
                                              " points after preprocessing, got " + std::to_string(points.size()));
  }
  if (!points.has_normals()) throw core::InputError(points.source, "poisson needs normals");
  require_spanning_volume(points, "poisson", options.min_thickness_ratio);

  using PointWithNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  std::vector<PointWithNormal> input;
  input.reserve(static_cast<std::size_t>(points.size()));
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    input.emplace_back(Kernel::Point_3(points.points(i, 0), points.points(i, 1), points.points(i, 2)),
                       Kernel::Vector_3(points.normals(i, 0), points.normals(i, 1), points.normals(i, 2)));
  }
  const double spacing_m = average_spacing_m(points.points, options.spacing_neighbours);
  SurfaceMesh mesh;
  bool solved = false;
  // CGAL's default random generator, which the reconstruction draws from, is
  // seeded from the clock: the same cloud gave another surface each run.
  CGAL::get_default_random() = CGAL::Random(kCgalSeed);
  try {
    solved = CGAL::poisson_surface_reconstruction_delaunay(
        input.begin(), input.end(), CGAL::First_of_pair_property_map<PointWithNormal>(),
        CGAL::Second_of_pair_property_map<PointWithNormal>(), mesh, spacing_m, options.min_triangle_angle_deg,
        options.max_triangle_radius_spacings, options.max_surface_distance_spacings);
  } catch (const CGAL::Failure_exception& e) {
    // CGAL's checks fire on some inputs (nearly planar clouds): a property of
    // the data the user gave, not a bug the user can do anything else about.
    throw core::InputError(points.source, "poisson failed on these " + std::to_string(points.size()) +
                                              " points (CGAL: " + e.message() + "); try alpha-wrap");
  }
  if (!solved || mesh.number_of_faces() == 0) {
    throw core::InputError(points.source, "poisson found no surface through the " + std::to_string(points.size()) +
                                              " points (too few, or normals inconsistent)");
  }
  if (options.trim_distance_spacings > 0.0) {
    trim_to_points(mesh, points.points, options.trim_distance_spacings * spacing_m, spacing_m);
    if (mesh.number_of_faces() == 0) {
      throw core::InputError(points.source, "poisson's surface passes farther than " +
                                                core::format_number(options.trim_distance_spacings) +
                                                " average spacings from every one of the " +
                                                std::to_string(points.size()) + " points (normals inconsistent?)");
    }
  }
  return to_triangle_mesh(mesh);
}

}  // namespace palpate::reconstruct
