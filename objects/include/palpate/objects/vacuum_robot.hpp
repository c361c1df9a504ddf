#pragma once
// Exp 3 of the thesis: a round vacuum-cleaning robot (iRobot-Create-like disk)
// with the concave cargo pocket left by its removed dust holder.

#include "palpate/objects/generated_object.hpp"

namespace palpate::objects {

struct VacuumRobotParams {
  double diameter_m = 0.34;
  double height_m = 0.09;
  /// Radius of the rounded edge between the side and the top, m.
  double top_edge_radius_m = 0.015;
  /// The pocket: a box cut from the top at the back (−x), open at the top and
  /// at the back. Width across (y), m.
  double pocket_width_m = 0.12;
  /// How far the pocket reaches from the back rim toward the centre, along x at y = 0, m.
  double pocket_reach_m = 0.08;
  /// Depth below the top, m.
  double pocket_depth_m = 0.05;
  /// Edge length of the triangles, m: the longest step along the revolved
  /// profile and on the cut box, and the target of the final remeshing.
  double edge_m = 0.005;
  /// Steps around the axis.
  int segments = 128;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The robot body minus the pocket (boolean difference, then isotropic
/// remeshing keeping the sharp edges), region `exposed`
/// (add_exposed_region: all but the bottom).
/// Named `vacuum-robot`.
[[nodiscard]] GeneratedObject build_vacuum_robot(const VacuumRobotParams& params);

}  // namespace palpate::objects
