#include "palpate/experiment/random_touch_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "palpate/core/option_check.hpp"
#include "palpate/sim/arm_ik.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"

namespace palpate::experiment {
namespace {

/// A stream apart from the skin's and the object placement's.
constexpr std::uint32_t kTouchStream = 0x70c4;
/// The inverse kinematics' residual below which a pose is reachable (m, rad):
/// the tolerance of the run's start on its first reference.
constexpr double kReachPosition_m = 1e-3;
constexpr double kReachOrientation_rad = 1e-2;

std::mt19937_64 touch_generator(std::uint64_t seed) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), kTouchStream};
  return std::mt19937_64(sequence);
}

/// At the seed posture, in the palm frame: how far the hand's collision
/// shapes (their bounding boxes' corners) reach along +z, m, and the mean
/// centre of the tactile shapes that reach within `press_m` of that: the
/// links a touch presses onto a flat surface.
struct HandExtent {
  double reach_m = 0.0;
  Eigen::Vector3d p_palm_pressed_center = Eigen::Vector3d::Zero();
};

HandExtent measure_hand(const TouchKinematics& kinematics, const std::vector<int>& tactile_links, double press_m) {
  sim::MultibodyDynamics dynamics(kinematics.robot, kinematics.T_world_base, Eigen::Vector3d::Zero());
  dynamics.set_state(kinematics.q_seed, Eigen::VectorXd::Zero(kinematics.q_seed.size()));
  const Eigen::Isometry3d T_palm_world = dynamics.link_pose(kinematics.palm_link).inverse();
  struct Shape {
    Eigen::Vector3d p_palm_center;
    double reach_m;
    bool tactile;
  };
  std::vector<Shape> shapes;
  HandExtent extent;
  for (const geometry::LinkPrimitive& primitive : sim::hand_primitives(kinematics.robot)) {
    const Eigen::Isometry3d T_palm_shape = T_palm_world * dynamics.link_pose(primitive.link) * primitive.T_link_shape;
    const Eigen::Vector3d half = geometry::half_extents(primitive.shape);
    Shape& shape = shapes.emplace_back(Shape{T_palm_shape.translation(), 0.0,
                                             std::find(tactile_links.begin(), tactile_links.end(), primitive.link) !=
                                                 tactile_links.end()});
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_shape((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                                    (corner & 4 ? 1 : -1) * half.z());
      shape.reach_m = std::max(shape.reach_m, (T_palm_shape * p_shape).z());
    }
    extent.reach_m = std::max(extent.reach_m, shape.reach_m);
  }
  int pressed = 0;
  for (const Shape& shape : shapes)
    if (shape.tactile && shape.reach_m >= extent.reach_m - press_m) {
      extent.p_palm_pressed_center += shape.p_palm_center;
      ++pressed;
    }
  if (pressed > 0) extent.p_palm_pressed_center /= pressed;
  return extent;
}

}  // namespace

void TouchOptions::validate() const {
  core::require_positive(clearance_m, "TouchOptions::clearance_m");
  core::require_non_negative(press_m, "TouchOptions::press_m");
  core::require_non_negative(stroke_m, "TouchOptions::stroke_m");
  core::require_non_negative(max_yaw_rad, "TouchOptions::max_yaw_rad");
  core::require_at_least(max_draws, 1, "TouchOptions::max_draws");
}

RandomTouchPlanner::RandomTouchPlanner(const Scene::Region& region, TouchKinematics kinematics,
                                       std::vector<int> tactile_links, std::uint64_t seed, const TouchOptions& options)
    : region_(region),
      kinematics_(std::move(kinematics)),
      tactile_links_(std::move(tactile_links)),
      options_(options),
      generator_(touch_generator(seed)) {
  options_.validate();
  const HandExtent extent = measure_hand(kinematics_, tactile_links_, options_.press_m);
  hand_reach_m_ = extent.reach_m;
  p_palm_hand_center_ = extent.p_palm_pressed_center;
}

bool RandomTouchPlanner::reachable(const Eigen::Isometry3d& T_world_palm) const {
  double position_error_m = 0.0, orientation_error_rad = 0.0;
  static_cast<void>(sim::solve_arm_ik(kinematics_.robot, kinematics_.T_world_base, kinematics_.palm_link, T_world_palm,
                                      kinematics_.q_seed, kinematics_.num_arm_dofs, &position_error_m,
                                      &orientation_error_rad));
  return position_error_m <= kReachPosition_m && orientation_error_rad <= kReachOrientation_rad;
}

bool RandomTouchPlanner::plan_touch(double t_s, std::vector<control::ArmReference>& references) {
  const Eigen::Vector3d low = region_.center_m - region_.size_m / 2.0, high = region_.center_m + region_.size_m / 2.0;
  const double above_z = high.z() + options_.clearance_m + hand_reach_m_;
  const double floor_z = low.z() + hand_reach_m_;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int draw = 0; draw < options_.max_draws; ++draw) {
    const double x = low.x() + region_.size_m.x() * unit(generator_);
    const double y = low.y() + region_.size_m.y() * unit(generator_);
    const double yaw = options_.max_yaw_rad * (2.0 * unit(generator_) - 1.0);
    Eigen::Isometry3d above = Eigen::Isometry3d::Identity();
    // Palm down: rpy [π, 0, yaw], as the scenes write it.
    above.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
    // The drawn point is where the links a touch presses come down, not the
    // palm's origin: the bent fingers reach forward of it.
    const Eigen::Vector3d center_offset = above.linear() * p_palm_hand_center_;
    above.translation() = Eigen::Vector3d(x - center_offset.x(), y - center_offset.y(), above_z);
    Eigen::Isometry3d bottom = above;
    bottom.translation().z() = floor_z;
    // Planned from the floor: the arm task shifts both up to the height touched.
    Eigen::Isometry3d pressed = bottom;
    pressed.translation().z() -= options_.press_m;
    Eigen::Isometry3d stroke_end = pressed;
    stroke_end.translation() += options_.stroke_m * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);

    Approach& approach = approaches_.emplace_back();
    approach.t_s = t_s;
    approach.T_world_palm = above;
    if (!reachable(above) || !reachable(bottom) || !reachable(pressed) || !reachable(stroke_end)) {
      approach.outcome = "unreachable";
      continue;
    }
    approach.outcome = "unfinished";
    approach_index_ = static_cast<int>(approaches_.size()) - 1;
    ++touches_;
    R_world_palm_ = above.linear();
    references.emplace_back(above);
    descent_index_ = references_given_ + static_cast<int>(references.size());
    references.emplace_back(bottom, std::vector<std::vector<int>>{tactile_links_});
    references.emplace_back(pressed);
    references.emplace_back(stroke_end);
    return true;
  }
  return false;
}

std::vector<control::ArmReference> RandomTouchPlanner::first_references() {
  std::vector<control::ArmReference> references;
  if (!plan_touch(0.0, references)) return {};
  references_given_ += static_cast<int>(references.size());
  return references;
}

void RandomTouchPlanner::reference_ended(int index, control::ReferenceEnd end, double) {
  if (index != descent_index_ || approach_index_ < 0) return;
  // A descent the force guard abandoned had met the object too.
  const bool touched = end == control::ReferenceEnd::touched || end == control::ReferenceEnd::abandoned;
  approaches_[static_cast<std::size_t>(approach_index_)].outcome = touched ? "touched" : "no_contact";
}

std::vector<control::ArmReference> RandomTouchPlanner::next_references(double t_s, const Eigen::Isometry3d& T_world_palm) {
  // The lift: straight up from where the stroke left the palm.
  Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
  lift.linear() = R_world_palm_;
  lift.translation() = T_world_palm.translation();
  lift.translation().z() = region_.center_m.z() + region_.size_m.z() / 2.0 + options_.clearance_m + hand_reach_m_;
  std::vector<control::ArmReference> references{control::ArmReference(lift)};
  if (!plan_touch(t_s, references)) references.resize(1);
  references_given_ += static_cast<int>(references.size());
  return references;
}

}  // namespace palpate::experiment
