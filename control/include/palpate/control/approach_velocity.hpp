#pragma once
// Seed eq. 4.4.1: the velocity with which a free link's desired contact
// point p_j approaches the object, from the contacts already made. With i*
// the contact closest to p_j, its point p_i* and outward normal n_i*,
//   v_j = λ · unit(−n_i* + unit(p_i* − p_j)):
// the direction toward the closest contact always brings the link to the
// object, the normal brings in the surface's orientation without aiming at
// the very point already touched. (The seed writes +n for a normal that
// points into the object; ours point out of it.)

#include <Eigen/Core>
#include <optional>
#include <span>

#include "palpate/core/contact.hpp"

namespace palpate::control {

/// The index in `contacts` of the contact closest to p_world; none if empty.
[[nodiscard]] std::optional<int> closest_contact(std::span<const core::Contact> contacts,
                                                 const Eigen::Vector3d& p_world);

/// v_j (m/s, world frame) for p_j = p_world toward `closest` at speed λ =
/// speed_m_s. Where p_j already sits on the contact point, the direction is −n.
[[nodiscard]] Eigen::Vector3d approach_velocity(const core::Contact& closest, const Eigen::Vector3d& p_world,
                                                double speed_m_s);

}  // namespace palpate::control
