#pragma once
// Records every link's pose and the object's at kTrajectoryRate_Hz during a
// run and writes links.json and trajectory.csv at finish (link_trajectory.hpp),
// so that a viewer can replay the hand.

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "palpate/core/step_recorder.hpp"
#include "palpate/experiment/link_trajectory.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::experiment {

/// The robot's links as links.json describes them (names, parents, tactile
/// flags, primitive collision shapes; mesh shapes are left out).
[[nodiscard]] std::vector<TrajectoryLink> trajectory_links(const sim::RobotModel& robot);

class LinkPoseRecorder final : public core::StepRecorder {
 public:
  /// `time_step_s` (the episode's step, s, > 0) sizes the buffers in begin();
  /// the object stays at T_world_object (static objects).
  LinkPoseRecorder(std::vector<TrajectoryLink> links, const Eigen::Isometry3d& T_world_object, double time_step_s,
                   std::filesystem::path links_json, std::filesystem::path trajectory_csv);

  /// Reserves the frames of `steps` steps.
  void begin(long long steps) override;
  /// Keeps the step's poses when it is the first at or after the next 20 ms
  /// mark. Throws std::out_of_range when the step has fewer poses than links.
  void record(const core::StepRecord& step) override;
  /// Adds the last step as a frame when it fell between two marks, then
  /// writes the files.
  void finish() override;

  [[nodiscard]] const LinkTrajectory& trajectory() const { return trajectory_; }

 private:
  void add_frame(double t_s, std::span<const Eigen::Isometry3d> T_world_link);

  LinkTrajectory trajectory_;
  Eigen::Isometry3d T_world_object_;
  /// The last step seen, for finish().
  std::optional<double> last_t_s_;
  std::vector<Eigen::Isometry3d> last_T_world_link_;
  double time_step_s_;
  long long next_frame_ = 0;
  std::filesystem::path links_json_;
  std::filesystem::path trajectory_csv_;
};

}  // namespace palpate::experiment
