#include "palpate/experiment/link_pose_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace palpate::experiment {
namespace {

/// Steps land on multiples of the time step up to rounding; a step this close
/// before a mark counts as on it.
constexpr double kMarkTolerance_s = 1e-9;

}  // namespace

std::vector<TrajectoryLink> trajectory_links(const sim::RobotModel& robot) {
  std::vector<TrajectoryLink> links;
  for (int i = 0; i < robot.num_links(); ++i) {
    const sim::LinkInfo& info = robot.links[static_cast<std::size_t>(i)];
    links.push_back({info.name, info.parent, info.tactile, sim::link_primitives(robot, i)});
  }
  return links;
}

LinkPoseRecorder::LinkPoseRecorder(std::vector<TrajectoryLink> links, const Eigen::Isometry3d& T_world_object,
                                   double time_step_s, std::filesystem::path links_json,
                                   std::filesystem::path trajectory_csv)
    : T_world_object_(T_world_object),
      time_step_s_(time_step_s),
      links_json_(std::move(links_json)),
      trajectory_csv_(std::move(trajectory_csv)) {
  if (!(time_step_s > 0.0)) throw std::invalid_argument("LinkPoseRecorder: time step must be > 0");
  trajectory_.links = std::move(links);
  last_T_world_link_.assign(trajectory_.links.size(), Eigen::Isometry3d::Identity());
}

void LinkPoseRecorder::begin(long long steps) {
  if (steps <= 0) return;
  const auto frames = static_cast<std::size_t>(std::ceil(static_cast<double>(steps) * time_step_s_ * kTrajectoryRate_Hz)) + 1;
  trajectory_.t_s.reserve(trajectory_.t_s.size() + frames);
  trajectory_.T_world_body.reserve(trajectory_.T_world_body.size() + frames * trajectory_.bodies());
}

void LinkPoseRecorder::record(const core::StepRecord& step) {
  const std::size_t links = trajectory_.links.size();
  if (step.T_world_link.size() < links) throw std::out_of_range("LinkPoseRecorder: a step has fewer poses than links");
  // The last step is kept as well, so that the replay ends where the run did
  // (finish adds it when it fell between two marks); the copy does not allocate.
  last_t_s_ = step.t_s;
  std::copy_n(step.T_world_link.begin(), links, last_T_world_link_.begin());
  if (step.t_s + kMarkTolerance_s < static_cast<double>(next_frame_) / kTrajectoryRate_Hz) return;
  add_frame(step.t_s, step.T_world_link.first(links));
  next_frame_ = static_cast<long long>(std::floor((step.t_s + kMarkTolerance_s) * kTrajectoryRate_Hz)) + 1;
}

void LinkPoseRecorder::add_frame(double t_s, std::span<const Eigen::Isometry3d> T_world_link) {
  trajectory_.t_s.push_back(t_s);
  trajectory_.T_world_body.insert(trajectory_.T_world_body.end(), T_world_link.begin(), T_world_link.end());
  trajectory_.T_world_body.push_back(T_world_object_);
}

void LinkPoseRecorder::finish() {
  if (last_t_s_ && (trajectory_.t_s.empty() || *last_t_s_ > trajectory_.t_s.back()))
    add_frame(*last_t_s_, last_T_world_link_);
  write_link_trajectory(trajectory_, links_json_, trajectory_csv_);
}

}  // namespace palpate::experiment
