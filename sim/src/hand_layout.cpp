#include "palpate/sim/hand_layout.hpp"

#include <string>

#include "palpate/core/input_error.hpp"

namespace palpate::sim {

control::HandArmLayout hand_arm_layout(const RobotModel& robot, const Eigen::VectorXd& rest_posture,
                                       double time_step_s) {
  const std::optional<int> palm = robot.find_link(kPalmLink);
  if (!palm) throw core::InputError(robot.source, std::string("the hand has no link '") + kPalmLink + "'");
  control::HandArmLayout layout;
  layout.n = robot.num_dofs();
  layout.palm_link = *palm;
  layout.rest_posture = rest_posture;
  layout.time_step_s = time_step_s;
  layout.first_hand_dof = layout.n;
  for (int d = 0; d < layout.n; ++d)
    if (in_subtree(robot, robot.dof_joint(d).child_link, *palm)) {
      layout.first_hand_dof = d;
      break;
    }
  for (int d = layout.first_hand_dof; d < layout.n; ++d)
    if (!in_subtree(robot, robot.dof_joint(d).child_link, *palm))
      throw core::InputError(robot.source, "joint " + robot.dof_joint(d).name + " of the arm comes after the hand's");
  if (layout.first_hand_dof == layout.n) throw core::InputError(robot.source, "the hand has no joints");
  // A finger is named by the palm's child link its joints hang from.
  for (int d = layout.first_hand_dof; d < layout.n; ++d) {
    int below_palm = robot.dof_joint(d).child_link;
    while (below_palm != *palm && robot.links[below_palm].parent != *palm) below_palm = robot.links[below_palm].parent;
    layout.finger.push_back(below_palm);
  }
  for (int link = 0; link < robot.num_links(); ++link) {
    if (!robot.links[link].tactile) continue;
    const std::vector<geometry::LinkPrimitive> primitives = link_primitives(robot, link);
    if (!primitives.empty()) layout.tactile_surfaces.push_back(primitives.front());
  }
  return layout;
}

std::vector<geometry::LinkPrimitive> hand_primitives(const RobotModel& robot) {
  std::vector<geometry::LinkPrimitive> primitives;
  const std::optional<int> palm = robot.find_link(kPalmLink);
  if (!palm) return primitives;
  for (int link = 0; link < robot.num_links(); ++link) {
    if (!in_subtree(robot, link, *palm)) continue;
    const std::vector<geometry::LinkPrimitive> of_link = link_primitives(robot, link);
    primitives.insert(primitives.end(), of_link.begin(), of_link.end());
  }
  return primitives;
}

}  // namespace palpate::sim
