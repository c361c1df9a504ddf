#include "palpate/sim/tactile_skin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "palpate/core/option_check.hpp"

namespace palpate::sim {
void SensorModel::validate() const {
  core::require_non_negative(force_threshold_N, "SensorModel::force_threshold_N");
  core::require_non_negative(position_noise_m, "SensorModel::position_noise_m");
  core::require_non_negative(normal_noise, "SensorModel::normal_noise");
  core::require_non_negative(force_noise_N, "SensorModel::force_noise_N");
}

TactileSkin::TactileSkin(const RobotModel& model, const SensorModel& sensor, double time_step_s, std::uint64_t seed)
    : sensor_(sensor), time_step_s_(time_step_s), random_(seed) {
  sensor_.validate();
  if (!(time_step_s > 0.0)) throw std::invalid_argument("TactileSkin: time_step_s must be > 0");
  for (const LinkInfo& link : model.links) tactile_.push_back(link.tactile);
  sums_.resize(model.links.size());
  contacts_.reserve(model.links.size());
}

std::span<const core::Contact> TactileSkin::sense(const World& world) {
  world.contact_points(points_);
  return sense(points_);
}

std::span<const core::Contact> TactileSkin::sense(std::span<const LinkContactPoint> points) {
  std::fill(sums_.begin(), sums_.end(), LinkSum{});
  for (const LinkContactPoint& point : points) {
    if (point.link < 0 || point.link >= static_cast<int>(tactile_.size()) || !tactile_[point.link]) continue;
    const bool real = point.impulse_N_s > 0.0 || point.distance_m <= 0.0;
    if (!real) continue;
    LinkSum& sum = sums_[point.link];
    const double impulse = std::max(point.impulse_N_s, 0.0);
    sum.impulse_N_s += impulse;
    sum.weighted_position += impulse * point.p_object_world;
    sum.weighted_normal += impulse * point.normal_world;
    sum.position_sum += point.p_object_world;
    sum.normal_sum += point.normal_world;
    ++sum.points;
  }
  contacts_.clear();
  for (int link = 0; link < static_cast<int>(sums_.size()); ++link) {
    const LinkSum& sum = sums_[link];
    if (sum.points == 0) continue;
    core::Contact contact;
    contact.link = link;
    contact.force_N = sum.impulse_N_s / time_step_s_;
    if (sum.impulse_N_s > 0.0) {
      contact.position = sum.weighted_position / sum.impulse_N_s;
      contact.normal = sum.weighted_normal.normalized();
    } else {
      contact.position = sum.position_sum / sum.points;
      contact.normal = sum.normal_sum.normalized();
    }
    add_noise(contact);
    if (contact.force_N >= sensor_.force_threshold_N) contacts_.push_back(contact);
  }
  return contacts_;
}

void TactileSkin::add_noise(core::Contact& contact) {
  // Draws happen only for the noise terms in use, in a fixed order, so a
  // noiseless sensor is exact and equal seeds give equal samples.
  if (sensor_.position_noise_m > 0.0)
    for (int axis = 0; axis < 3; ++axis) contact.position[axis] += sensor_.position_noise_m * standard_normal_(random_);
  if (sensor_.normal_noise > 0.0) {
    Eigen::Vector3d noisy = contact.normal;
    for (int axis = 0; axis < 3; ++axis) noisy[axis] += sensor_.normal_noise * standard_normal_(random_);
    if (noisy.norm() > 0.0) contact.normal = noisy.normalized();
  }
  if (sensor_.force_noise_N > 0.0)
    contact.force_N = std::max(0.0, contact.force_N + sensor_.force_noise_N * standard_normal_(random_));
}

}  // namespace palpate::sim
