#pragma once
// What the controllers need to know of the robot beyond its dynamics: which
// joints are the arm's and which the hand's, the palm link the arm moves, the
// tactile links' surfaces, the rest posture and the control period. Built by
// the caller from the robot model (the CLI from sim's RobotModel).

#include <Eigen/Core>
#include <vector>

#include "palpate/control/link_surface.hpp"

namespace palpate::control {

struct HandArmLayout {
  /// n, all joints; the arm's are [0, first_hand_dof), the hand's
  /// [first_hand_dof, n). A hand without an arm has first_hand_dof = 0.
  int n = 0;
  int first_hand_dof = 0;
  /// The link whose frame the arm task moves (the palm); −1 for none.
  int palm_link = -1;
  /// For each hand joint (index d − first_hand_dof), the finger it moves:
  /// joints with the same value form one chain off the palm. A controller
  /// whose torques exceed the effort limits scales a finger's torques
  /// together, so that the chain is not twisted by a distal joint that kept
  /// its torque while the proximal ones lost theirs. Empty: every joint is
  /// limited alone.
  std::vector<int> finger;
  /// One per tactile link the controller may bring into contact.
  std::vector<geometry::LinkPrimitive> tactile_surfaces;
  /// q the posture terms pull toward, size n (the scene's initial posture).
  Eigen::VectorXd rest_posture;
  /// The control period, s: velocity feedback is integrated implicitly over it.
  double time_step_s = 1e-3;

  [[nodiscard]] int num_hand_dofs() const { return n - first_hand_dof; }
  /// Throws std::invalid_argument when the fields disagree with each other.
  void check() const;
};

}  // namespace palpate::control
