#pragma once
// The tactile skin: each step, one contact per tactile link touching a static
// object, from the manifold points of the step just taken.
//
// Per link, only real points count (positive impulse or distance ≤ 0; Bullet's
// speculative points ahead of contact do not). They merge into one contact:
// the impulse-weighted mean of the object-side points (so a perfect sensor's
// samples lie on the object's surface), the impulse-weighted mean normal
// renormalized (out of the object), and the summed normal force
// (Σ impulse / time step). The sensor model then adds its noise and drops
// contacts below its force threshold.

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "palpate/core/contact.hpp"
#include "palpate/sim/robot_model.hpp"
#include "palpate/sim/world.hpp"

namespace palpate::sim {

struct SensorModel {
  /// Contacts whose (noisy) normal force is below this are not reported, N; ≥ 0.
  double force_threshold_N = 0.01;
  /// Standard deviation of zero-mean Gaussian noise added to each coordinate
  /// of the contact point, m; ≥ 0 (0: none).
  double position_noise_m = 0.0;
  /// Standard deviation of Gaussian noise added to each component of the unit
  /// normal before renormalizing (about the tilt in rad for small values); ≥ 0.
  double normal_noise = 0.0;
  /// Standard deviation of Gaussian noise on the normal force, N; ≥ 0. The
  /// noisy force is clamped at 0.
  double force_noise_N = 0.0;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

class TactileSkin {
 public:
  /// The links with LinkInfo::tactile set in `model` are sensed; `seed` seeds
  /// the noise (std::mt19937_64), so equal seeds give equal samples.
  /// `time_step_s` converts impulses to forces.
  TactileSkin(const RobotModel& model, const SensorModel& sensor, double time_step_s, std::uint64_t seed);

  /// Senses the contacts of the step `world` just took. The span, in link
  /// order, stays valid until the next call. Allocates nothing once its
  /// buffers have grown to the largest manifold seen.
  std::span<const core::Contact> sense(const World& world);

  /// The same from given manifold points (what sense(world) does once it has
  /// read them); points of non-tactile links are ignored.
  std::span<const core::Contact> sense(std::span<const LinkContactPoint> points);

  /// The contacts of the last sense() call.
  [[nodiscard]] std::span<const core::Contact> contacts() const { return contacts_; }
  [[nodiscard]] const SensorModel& sensor() const { return sensor_; }

 private:
  /// Per link: the sums the merge needs.
  struct LinkSum {
    double impulse_N_s = 0.0;
    Eigen::Vector3d weighted_position = Eigen::Vector3d::Zero();
    Eigen::Vector3d weighted_normal = Eigen::Vector3d::Zero();
    // For links whose real points carry no impulse (force 0).
    Eigen::Vector3d position_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
    int points = 0;
  };

  void add_noise(core::Contact& contact);

  SensorModel sensor_;
  double time_step_s_;
  std::vector<bool> tactile_;
  std::mt19937_64 random_;
  std::normal_distribution<double> standard_normal_{0.0, 1.0};
  // Scratch, reused every step.
  std::vector<LinkContactPoint> points_;
  std::vector<LinkSum> sums_;
  std::vector<core::Contact> contacts_;
};

}  // namespace palpate::sim
