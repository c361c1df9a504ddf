#include "palpate/control/link_surface.hpp"

#include <cmath>

namespace palpate::control {

Eigen::Vector3d desired_contact_point(const LinkSurface& surface, const Eigen::Isometry3d& T_world_link,
                                      const Eigen::Vector3d& toward_world, double distal_fraction) {
  const Eigen::Isometry3d T_world_shape = T_world_link * surface.T_link_shape;
  const Eigen::Vector3d d = T_world_shape.linear().transpose() * toward_world;  // shape frame
  const Eigen::Vector3d& h = surface.half_extents_m;
  Eigen::Vector3d p_shape = Eigen::Vector3d::Zero();
  switch (surface.kind) {
    case LinkSurface::Kind::sphere:
      p_shape = h.x() * d.normalized();
      break;
    case LinkSurface::Kind::box: {
      // The face whose outward normal ±e_a best matches d: the largest |d_a|.
      Eigen::Index axis = 0;
      d.cwiseAbs().maxCoeff(&axis);
      p_shape[axis] = std::copysign(h[axis], d[axis]);
      if (axis != 2) p_shape.z() = distal_fraction * h.z();
      break;
    }
    case LinkSurface::Kind::cylinder: {
      const Eigen::Vector2d radial = d.head<2>();
      if (std::abs(d.z()) > radial.norm()) {
        p_shape.z() = std::copysign(h.z(), d.z());
      } else {
        p_shape.head<2>() = h.x() * radial.normalized();
        p_shape.z() = distal_fraction * h.z();
      }
      break;
    }
  }
  return T_world_shape * p_shape;
}

}  // namespace palpate::control
