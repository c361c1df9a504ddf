#include "palpate/control/approach_velocity.hpp"

namespace palpate::control {

std::optional<int> closest_contact(std::span<const core::Contact> contacts, const Eigen::Vector3d& p_world) {
  std::optional<int> closest;
  double best_squared = 0.0;
  for (int i = 0; i < static_cast<int>(contacts.size()); ++i) {
    const double squared = (contacts[i].position - p_world).squaredNorm();
    if (!closest || squared < best_squared) {
      closest = i;
      best_squared = squared;
    }
  }
  return closest;
}

Eigen::Vector3d approach_velocity(const core::Contact& closest, const Eigen::Vector3d& p_world, double speed_m_s) {
  // Below a micrometre the direction toward the point is round-off.
  constexpr double kCoincident_m = 1e-6;
  const Eigen::Vector3d to_contact = closest.position - p_world;
  const double distance = to_contact.norm();
  Eigen::Vector3d direction = -closest.normal;
  if (distance > kCoincident_m) direction += to_contact / distance;
  const double norm = direction.norm();
  // −n and the direction toward the contact cancel only when p_j is straight
  // out of the surface behind it: fall back to the direction toward it.
  if (norm < 1e-9) return speed_m_s * to_contact / distance;
  return speed_m_s * direction / norm;
}

}  // namespace palpate::control
