#pragma once
// The outer surface of a tactile link, as the exploration controller sees it:
// one primitive (the link's first collision shape) from which it picks the
// point that should touch the object next.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "palpate/geometry/primitive_shape.hpp"

namespace palpate::control {

/// The desired contact point of a link (the thesis' §4.4.1, "desired contact point"):
/// the point of its surface facing `toward_world` (unit, world frame), moved
/// toward the link's distal end by distal_fraction ∈ [0, 1] of the face's
/// half length along z. On a box, the face is the one whose outward normal
/// is closest to `toward_world`; on a sphere, the point in that direction;
/// on a cylinder, the side point in that direction (or the cap it faces).
[[nodiscard]] Eigen::Vector3d desired_contact_point(const geometry::LinkPrimitive& surface, const Eigen::Isometry3d& T_world_link,
                                                    const Eigen::Vector3d& toward_world, double distal_fraction);

}  // namespace palpate::control
