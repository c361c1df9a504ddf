#pragma once
// The primitive solids a robot link is built from (URDF <box>, <cylinder>,
// <sphere>): one type for the simulator's colliders, the controller's link
// surfaces and the occupancy recorder's swept volumes.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <variant>

namespace palpate::geometry {

/// A box centred on its frame; full edge lengths along x, y, z, m.
struct Box {
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};
/// A solid cylinder centred on its frame, axis along z.
struct Cylinder {
  double radius_m = 0.0;
  double length_m = 0.0;
};
/// A ball centred on its frame.
struct Sphere {
  double radius_m = 0.0;
};
using PrimitiveShape = std::variant<Box, Cylinder, Sphere>;

/// Half edge lengths of the shape's bounding box in its own frame, m.
[[nodiscard]] Eigen::Vector3d half_extents(const PrimitiveShape& shape);

/// Whether p_shape (shape frame, m) lies in the solid, its boundary included.
[[nodiscard]] bool contains(const PrimitiveShape& shape, const Eigen::Vector3d& p_shape);

/// One primitive of a robot link, placed in the link's frame. URDF links
/// extend along z, so +z of the shape points to the link's distal end.
struct LinkPrimitive {
  /// Model link index (and index into core::StepRecord::T_world_link).
  int link = -1;
  Eigen::Isometry3d T_link_shape = Eigen::Isometry3d::Identity();
  PrimitiveShape shape;
};

}  // namespace palpate::geometry
