#include "palpate/control/hand_arm_layout.hpp"

#include <stdexcept>

namespace palpate::control {

void HandArmLayout::check() const {
  if (n <= 0) throw std::invalid_argument("HandArmLayout: n must be positive");
  if (first_hand_dof < 0 || first_hand_dof >= n)
    throw std::invalid_argument("HandArmLayout: first_hand_dof must be in [0, n)");
  if (rest_posture.size() != n) throw std::invalid_argument("HandArmLayout: rest_posture must have size n");
  if (!(time_step_s > 0.0)) throw std::invalid_argument("HandArmLayout: time_step_s must be positive");
  if (!finger.empty() && static_cast<int>(finger.size()) != n - first_hand_dof)
    throw std::invalid_argument("HandArmLayout: finger must be empty or have one entry per hand joint");
  for (const geometry::LinkPrimitive& surface : tactile_surfaces)
    if (surface.link < 0) throw std::invalid_argument("HandArmLayout: a tactile surface has no link");
}

}  // namespace palpate::control
