#include "palpate/sim/robot_model.hpp"

#include <type_traits>

namespace palpate::sim {

std::optional<int> RobotModel::find_link(std::string_view link_name) const {
  for (int i = 0; i < num_links(); ++i)
    if (links[i].name == link_name) return i;
  return std::nullopt;
}

bool in_subtree(const RobotModel& robot, int link, int root) {
  for (int i = link; i >= 0; i = robot.links[i].parent)
    if (i == root) return true;
  return false;
}

std::vector<geometry::LinkPrimitive> link_primitives(const RobotModel& robot, int link) {
  std::vector<geometry::LinkPrimitive> primitives;
  for (const CollisionShape& collision : robot.links[link].collisions) {
    const auto as_primitive = [&](const auto& shape) {
      if constexpr (!std::is_same_v<std::decay_t<decltype(shape)>, MeshGeometry>)
        primitives.push_back({.link = link, .T_link_shape = collision.T_link_shape, .shape = shape});
    };
    std::visit(as_primitive, collision.geometry);
  }
  return primitives;
}

}  // namespace palpate::sim
