#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

std::optional<int> RobotModel::find_link(std::string_view link_name) const {
  for (int i = 0; i < num_links(); ++i)
    if (links[i].name == link_name) return i;
  return std::nullopt;
}

}  // namespace palpate::sim
