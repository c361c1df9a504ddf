#include "palpate/sim/compose.hpp"

#include <set>

#include "palpate/core/input_error.hpp"

namespace palpate::sim {

RobotModel compose_robot(const RobotModel& arm, std::string_view mount_link, const RobotModel& hand,
                         const Eigen::Isometry3d& T_mount_hand) {
  const std::string source = arm.source + "+" + hand.source;
  const std::optional<int> mount = arm.find_link(mount_link);
  if (!mount) throw core::InputError(source, "no arm link '" + std::string(mount_link) + "' to mount the hand on");
  if (hand.links.empty()) throw core::InputError(hand.source, "the hand has no links");

  JointInfo mount_joint;
  mount_joint.name = std::string(mount_link) + "_to_" + hand.links[0].name;
  mount_joint.type = JointType::fixed;
  mount_joint.parent_link = *mount;
  mount_joint.child_link = arm.num_links();
  mount_joint.T_parent_child_zero = T_mount_hand;

  std::set<std::string> names;
  auto claim = [&](const std::string& name, const char* what) {
    if (!names.insert(name).second)
      throw core::InputError(source, std::string(what) + " name '" + name + "' occurs in both the arm and the hand");
  };
  for (const LinkInfo& link : arm.links) claim(link.name, "link");
  for (const LinkInfo& link : hand.links) claim(link.name, "link");
  names.clear();
  for (const JointInfo& joint : arm.joints) claim(joint.name, "joint");
  claim(mount_joint.name, "joint");
  for (const JointInfo& joint : hand.joints) claim(joint.name, "joint");

  RobotModel robot = arm;
  robot.name = arm.name + "+" + hand.name;
  robot.source = source;
  const int link_offset = arm.num_links();
  const int dof_offset = arm.num_dofs();
  robot.joints.push_back(mount_joint);
  for (LinkInfo link : hand.links) {
    link.parent = link.parent < 0 ? *mount : link.parent + link_offset;
    robot.links.push_back(std::move(link));
  }
  const int joint_offset = static_cast<int>(robot.joints.size());
  for (JointInfo joint : hand.joints) {
    joint.parent_link += link_offset;
    joint.child_link += link_offset;
    if (joint.dof >= 0) joint.dof += dof_offset;
    robot.joints.push_back(std::move(joint));
  }
  for (const int joint : hand.dof_joints) robot.dof_joints.push_back(joint + joint_offset);
  return robot;
}

}  // namespace palpate::sim
