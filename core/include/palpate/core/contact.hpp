#pragma once
// One sensed contact: what the tactile skin reports for one link in one step,
// and what a controller reads.

#include <Eigen/Core>

namespace palpate::core {

struct Contact {
  /// Contact point on the object's surface, world frame, m.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Unit normal of the object's surface at `position`, pointing out of the
  /// object, world frame.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Normal contact force, N, ≥ 0.
  double force_N = 0.0;
  /// Index of the link that senses it (the robot model's link numbering).
  int link = -1;
};

}  // namespace palpate::core
