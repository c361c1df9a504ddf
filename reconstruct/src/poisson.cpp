// Poisson surface reconstruction with CGAL (implicit function solved with Eigen).

#include "palpate/reconstruct/poisson.hpp"

#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Poisson_reconstruction_function.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/exceptions.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/property_map.h>


#include <utility>
#include <vector>

#include "cgal_conversions.hpp"
#include "option_checks.hpp"
#include "palpate/core/input_error.hpp"
#include "spans_volume.hpp"

namespace palpate::reconstruct {

void PoissonOptions::validate() const {
  if (spacing_neighbours < 1) throw core::InputError(std::string("--poisson-spacing-neighbours"), "must be >= 1");
  require_in_range(min_triangle_angle_deg, 1e-9, 30.0, "--poisson-angle");
  require_positive(max_triangle_radius_spacings, "--poisson-radius");
  require_positive(max_surface_distance_spacings, "--poisson-distance");
  require_in_range(bounding_sphere_ratio, 1.0, 5.0, "--poisson-sphere");
  require_in_range(min_thickness_ratio, 0.0, 1.0, "--poisson-min-thickness");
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

  // CGAL's poisson_surface_reconstruction_delaunay, with the mesher's bounding
  // sphere drawn around the points rather than 5 times larger: the level set
  // of an open cloud (a band inside a cup) runs out to that sphere, and all of
  // it beyond the points is surface nobody touched.
  using Function = CGAL::Poisson_reconstruction_function<Kernel>;
  using Triangulation = CGAL::Surface_mesher::Surface_mesh_default_triangulation_3_generator<Kernel>::Type;
  using Complex = CGAL::Surface_mesh_complex_2_in_triangulation_3<Triangulation>;
  using Surface = CGAL::Implicit_surface_3<Kernel, Function>;
  SurfaceMesh mesh;
  try {
    Function function(input.begin(), input.end(), CGAL::First_of_pair_property_map<PointWithNormal>(),
                      CGAL::Second_of_pair_property_map<PointWithNormal>());
    if (!function.compute_implicit_function()) {
      throw core::InputError(points.source, "poisson: the implicit function could not be solved from the " +
                                                std::to_string(points.size()) + " points");
    }
    const Kernel::Point_3 inner = function.get_inner_point();
    const Kernel::Sphere_3 bounds = function.bounding_sphere();
    const double radius_m = options.bounding_sphere_ratio * std::sqrt(bounds.squared_radius()) +
                            std::sqrt(CGAL::squared_distance(inner, bounds.center()));
    const double dichotomy_error_m = options.max_surface_distance_spacings * spacing_m / 1000.0;
    const Surface surface(function, Kernel::Sphere_3(inner, radius_m * radius_m), dichotomy_error_m / radius_m);
    const CGAL::Surface_mesh_default_criteria_3<Triangulation> criteria(
        options.min_triangle_angle_deg, options.max_triangle_radius_spacings * spacing_m,
        options.max_surface_distance_spacings * spacing_m);
    Triangulation triangulation;
    Complex complex(triangulation);
    CGAL::make_surface_mesh(complex, surface, criteria, CGAL::Manifold_with_boundary_tag());
    CGAL::facets_in_complex_2_to_triangle_mesh(complex, mesh);
  } catch (const CGAL::Failure_exception& e) {
    // CGAL's checks fire on some inputs (nearly planar clouds): a property of
    // the data the user gave, not a bug the user can do anything else about.
    throw core::InputError(points.source, "poisson failed on these " + std::to_string(points.size()) +
                                              " points (CGAL: " + e.message() + "); try alpha-wrap");
  }
  if (mesh.number_of_faces() == 0) {
    throw core::InputError(points.source, "poisson found no surface through the " + std::to_string(points.size()) +
                                              " points (too few, or normals inconsistent)");
  }
  return to_triangle_mesh(mesh);
}

}  // namespace palpate::reconstruct
