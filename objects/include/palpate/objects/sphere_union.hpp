#pragma once
// Exp 1 of the thesis, the second shape: overlapping spheres of different radii
// fused into one non-convex surface (boolean union, not an overlapping soup).

#include <Eigen/Core>
#include <vector>

#include "palpate/objects/generated_object.hpp"

namespace palpate::objects {

struct Sphere {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

struct SphereUnionParams {
  /// At least one; the union must be connected and its lowest point z = 0.
  /// Defaults: five spheres of radius 0.03–0.08 m.
  std::vector<Sphere> spheres{
      {{0.000, 0.000, 0.080}, 0.080},
      {{0.095, 0.020, 0.070}, 0.055},
      {{-0.055, 0.075, 0.105}, 0.050},
      {{0.020, -0.060, 0.150}, 0.045},
      {{-0.070, -0.055, 0.055}, 0.035},
  };
  /// Edge length of the geodesic spheres (longest) and of the union once
  /// remeshed to even out the slivers along the intersection curves, m.
  double edge_m = 0.0035;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The fused spheres (boolean union, then isotropic remeshing), region `exposed`
/// (add_exposed_region: every face, the union touching the ground at a point). Named `spheres`.
[[nodiscard]] GeneratedObject build_sphere_union(const SphereUnionParams& params);

}  // namespace palpate::objects
