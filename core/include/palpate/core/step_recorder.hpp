#pragma once
// What one step of an episode hands to its recorders, and the interface they
// implement. In core/ so that recorders in core/ (tactile cloud, time series)
// and reconstruct/ (occupancy) plug into sim/'s episode without depending on it.

#include <Eigen/Geometry>
#include <span>

#include "palpate/core/contact.hpp"
#include "palpate/core/tactile_cloud.hpp"

namespace palpate::core {

/// Valid only during StepRecorder::record: the spans point into the episode's
/// buffers, which the next step overwrites. Copy what you keep.
struct StepRecord {
  /// Simulated time of the state and contacts below, s.
  double t_s = 0.0;
  /// The contacts sensed at t_s (at most one per tactile link), in link order.
  std::span<const Contact> contacts;
  /// T_world_link of every link of the robot model at t_s, indexed by link.
  std::span<const Eigen::Isometry3d> T_world_link;
  /// Index of the reference frame the controller tracks at t_s; −1 for none.
  int reference_index = -1;
  /// Whether the skin is a grid of taxels: then `taxel_samples` is what the
  /// cloud records, and `contacts` stays what the controller and the
  /// per-link statistics see.
  bool taxel_skin = false;
  /// With a taxel skin, the samples sensed at t_s (t_s set), in link and
  /// taxel order; empty otherwise.
  std::span<const TactileSample> taxel_samples{};
};

class StepRecorder {
 public:
  virtual ~StepRecorder() = default;
  /// Called once before a run of `steps` more steps (Episode::run), so that
  /// buffers can be sized up front rather than grown during the run.
  virtual void begin(long long steps) { static_cast<void>(steps); }
  /// Called once per step, in time order. Should not allocate in the steady state.
  virtual void record(const StepRecord& step) = 0;
  /// Called once after the last step, also when the run stopped early
  /// (divergence): writes whatever the recorder produces from what it saw.
  virtual void finish() {}
};

}  // namespace palpate::core
