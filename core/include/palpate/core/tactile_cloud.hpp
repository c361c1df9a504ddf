#pragma once
// What the tactile skin senses: a sample per link in contact per step, or,
// with a taxel skin, per pressed taxel that has moved since its last sample.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace palpate::core {

struct TactileSample {
  /// Contact point on the object surface, world frame, m.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Unit object-surface normal pointing out of the object, world frame; zero when unknown.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  /// Normal contact force, N.
  double force_N = 0.0;
  /// Simulation time of the step that sensed it, s.
  double t_s = 0.0;
  /// Index of the tactile link that sensed it; -1 when unknown.
  std::int32_t link = -1;
  /// Index of the taxel that sensed it in the skin's layout (taxels.json);
  /// -1 for a link's one merged sample or when unknown.
  std::int32_t taxel = -1;
};

struct TactileCloud {
  std::vector<TactileSample> samples;
  /// Which optional fields the source carried (a cloud written by another tool
  /// may hold only x y z); absent fields keep the TactileSample defaults.
  bool has_normals = true;
  bool has_force = true;
  bool has_time = true;
  bool has_link = true;
  bool has_taxel = true;

  [[nodiscard]] std::size_t size() const { return samples.size(); }
  [[nodiscard]] bool empty() const { return samples.empty(); }
};

/// Returns an empty string when every sample is finite, otherwise a one-line
/// description of the first bad sample (its index and field).
[[nodiscard]] std::string find_cloud_defect(const TactileCloud& cloud);

/// The samples with t_s <= t_max_s, in their original order.
[[nodiscard]] TactileCloud samples_up_to(const TactileCloud& cloud, double t_max_s);

/// N×3 positions.
[[nodiscard]] Eigen::MatrixX3d positions(const TactileCloud& cloud);

}  // namespace palpate::core
