#pragma once
// The outer surface of a tactile link, as the exploration controller sees it:
// one primitive (the link's collision shape) from which it picks the point
// that should touch the object next.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace palpate::control {

struct LinkSurface {
  enum class Kind { box, sphere, cylinder };

  /// Model link index.
  int link = -1;
  Kind kind = Kind::box;
  /// The primitive's frame in the link frame; the primitive is centred on it.
  /// Its +z axis points to the link's distal end (URDF links along z).
  Eigen::Isometry3d T_link_shape = Eigen::Isometry3d::Identity();
  /// Box: half edge lengths, m. Sphere: radius in x. Cylinder: radius in x,
  /// half length in z (axis z).
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
};

/// The desired contact point of a link (seed §4.4.1, "desired contact point"):
/// the point of its surface facing `toward_world` (unit, world frame), moved
/// toward the link's distal end by distal_fraction ∈ [0, 1] of the face's
/// half length along z. On a box, the face is the one whose outward normal
/// is closest to `toward_world`; on a sphere, the point in that direction;
/// on a cylinder, the side point in that direction (or the cap it faces).
/// Distal points gave more contacts than face centres in a probe (BULLET-NOTES).
[[nodiscard]] Eigen::Vector3d desired_contact_point(const LinkSurface& surface, const Eigen::Isometry3d& T_world_link,
                                                    const Eigen::Vector3d& toward_world, double distal_fraction);

}  // namespace palpate::control
