#pragma once
// Exp 3 of the thesis: a mailbox, a box with a half-cylinder roof and a raised
// flag on one side: many sharp edges for the hand to keep contact across.

#include "palpate/objects/generated_object.hpp"

namespace palpate::objects {

struct MailboxParams {
  /// Along x (the mailbox's long axis), m.
  double length_m = 0.45;
  /// Along y, m; the roof is a half cylinder of this diameter.
  double width_m = 0.17;
  /// Total height to the top of the roof, m (more than width_m / 2).
  double height_m = 0.22;
  /// The flag stands on the +y side near the back (−x end): a vertical arm of
  /// this width (x) and thickness (y), m, held off the wall by a pivot block.
  double flag_arm_width_m = 0.015;
  double flag_thickness_m = 0.004;
  /// Top of the flag above the ground, m.
  double flag_top_m = 0.27;
  /// The flag plate at the top of the arm, pointing toward +x: length (x) and height (z), m.
  double flag_plate_length_m = 0.07;
  double flag_plate_height_m = 0.05;
  /// Gap between the side wall and the arm, m.
  double flag_gap_m = 0.012;
  /// Edge length of the triangles, m: the longest edge of the pieces before
  /// the union and the target of the final remeshing.
  double edge_m = 0.005;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Body, pivot, arm and plate fused by boolean union, then remeshed
/// isotropically keeping the sharp edges; region `exposed`
/// (add_exposed_region: all but the bottom).
/// Named `mailbox`.
[[nodiscard]] GeneratedObject build_mailbox(const MailboxParams& params);

}  // namespace palpate::objects
