#include "palpate/control/link_surface.hpp"

#include <cmath>

namespace palpate::control {

Eigen::Vector3d desired_contact_point(const geometry::LinkPrimitive& surface, const Eigen::Isometry3d& T_world_link,
                                      const Eigen::Vector3d& toward_world, double distal_fraction) {
  const Eigen::Isometry3d T_world_shape = T_world_link * surface.T_link_shape;
  const Eigen::Vector3d d = T_world_shape.linear().transpose() * toward_world;  // shape frame
  Eigen::Vector3d p_shape = Eigen::Vector3d::Zero();
  if (const auto* sphere = std::get_if<geometry::Sphere>(&surface.shape)) {
    p_shape = sphere->radius_m * d.normalized();
  } else if (const auto* box = std::get_if<geometry::Box>(&surface.shape)) {
    // The face whose outward normal ±e_a best matches d: the largest |d_a|.
    const Eigen::Vector3d h = box->size_m / 2.0;
    Eigen::Index axis = 0;
    d.cwiseAbs().maxCoeff(&axis);
    p_shape[axis] = std::copysign(h[axis], d[axis]);
    if (axis != 2) p_shape.z() = distal_fraction * h.z();
  } else {
    const auto& cylinder = std::get<geometry::Cylinder>(surface.shape);
    const Eigen::Vector2d radial = d.head<2>();
    const double half_length_m = cylinder.length_m / 2.0;
    if (std::abs(d.z()) > radial.norm()) {
      p_shape.z() = std::copysign(half_length_m, d.z());
    } else {
      p_shape.head<2>() = cylinder.radius_m * radial.normalized();
      p_shape.z() = distal_fraction * half_length_m;
    }
  }
  return T_world_shape * p_shape;
}

}  // namespace palpate::control
