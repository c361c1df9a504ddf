#pragma once
// The `random` touch strategy, and the touch every planner makes. A touch is
// five arm references: above the approach point (the hand clear of the
// region's top; how far the hand reaches beyond the palm is measured from
// its collision shapes at the seed posture), a descent along −z that ends at
// the first contact of any tactile link (or with the hand's lowest point at
// the region's floor), a press a little further down so that more links
// meet the surface, a stroke sideways at that height (the arm task shifts
// press and stroke to the height touched), and a lift back above the region,
// which opens the next touch. The approach points (where the links a touch
// presses come down) are drawn uniformly over the region's top face, palm
// down with a random yaw, each checked reachable by the arm's inverse kinematics (an
// unreachable draw is recorded and another drawn), from the run's seed.
//
// The planner's inputs are the region, the robot's kinematics, its tactile
// links and the seed: it is given no mesh and no scene, so it cannot read
// the object (only the physics does).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "palpate/control/arm_task.hpp"
#include "palpate/experiment/scene.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::experiment {

struct TouchOptions {
  /// Height of the hand's lowest point above the region's top before and
  /// after each touch, m; > 0.
  double clearance_m = 0.02;
  /// How far the palm goes on down after the first touch, so that more
  /// links than the first reach the surface, m; ≥ 0.
  double press_m = 0.03;
  /// Length of the stroke along the surface after the touch, m; ≥ 0.
  double stroke_m = 0.05;
  /// The palm's yaw about world z is drawn in [−max_yaw_rad, max_yaw_rad]; ≥ 0.
  double max_yaw_rad = 0.785;
  /// Draws per touch before the planner gives up (the arm then holds), > 0.
  int max_draws = 50;

  /// Throws core::OptionError naming the bad field ("TouchOptions::stroke_m").
  void validate() const;
};

/// One approach chosen, as run.json records it.
struct Approach {
  /// When it was chosen, s.
  double t_s = 0.0;
  /// The palm's frame above the approach point (world).
  Eigen::Isometry3d T_world_palm = Eigen::Isometry3d::Identity();
  /// The planner's score of it; none for random.
  std::optional<double> score;
  /// "touched" (the descent ended on contact), "no_contact" (it reached the
  /// region's floor or timed out), "unreachable" (not executed), or
  /// "unfinished" (the budget ended before the descent did).
  std::string outcome;
};

/// The robot's kinematics as the planner may use them.
struct TouchKinematics {
  sim::RobotModel robot;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  int palm_link = -1;
  /// The arm is joints [0, num_arm_dofs).
  int num_arm_dofs = 0;
  /// Posture (size n) the inverse kinematics starts from, keeping its branch.
  Eigen::VectorXd q_seed;
};

class RandomTouchPlanner final : public control::ReferenceSource {
 public:
  /// `tactile_links`: the descent ends when any of them touches. Throws what
  /// options.validate() throws.
  RandomTouchPlanner(const Scene::Region& region, TouchKinematics kinematics, std::vector<int> tactile_links,
                     std::uint64_t seed, const TouchOptions& options = {});

  /// The first touch's references (from the hand's start, t = 0); empty when
  /// no draw was reachable.
  [[nodiscard]] std::vector<control::ArmReference> first_references();
  void reference_ended(int index, control::ReferenceEnd end, double t_s) override;
  std::vector<control::ArmReference> next_references(double t_s, const Eigen::Isometry3d& T_world_palm) override;

  /// Every approach drawn so far, in order.
  [[nodiscard]] const std::vector<Approach>& approaches() const { return approaches_; }
  /// Touches begun so far (reachable approaches).
  [[nodiscard]] int touches() const { return touches_; }
  /// In the palm frame at the seed posture, m: the mean centre of the tactile
  /// shapes that reach within press_m of the hand's lowest point (those a
  /// touch presses onto a flat surface); a touch brings it down over the
  /// point drawn.
  [[nodiscard]] const Eigen::Vector3d& p_palm_hand_center() const { return p_palm_hand_center_; }

 private:
  /// Draws until a reachable approach (recording the unreachable ones) and
  /// appends its touch to `references`; false after max_draws.
  bool plan_touch(double t_s, std::vector<control::ArmReference>& references);
  [[nodiscard]] bool reachable(const Eigen::Isometry3d& T_world_palm) const;

  Scene::Region region_;
  TouchKinematics kinematics_;
  std::vector<int> tactile_links_;
  /// How far the hand's collision shapes reach along the palm frame's +z
  /// (down, palm down) at the seed posture, m; and p_palm_hand_center().
  double hand_reach_m_ = 0.0;
  Eigen::Vector3d p_palm_hand_center_ = Eigen::Vector3d::Zero();
  TouchOptions options_;
  std::mt19937_64 generator_;
  std::vector<Approach> approaches_;
  int touches_ = 0;
  /// References handed to the arm task so far; the current touch's descent
  /// (an index among them) and its approach (an index of approaches_).
  int references_given_ = 0;
  int descent_index_ = -1;
  int approach_index_ = -1;
  /// The current touch's palm orientation, for its lift.
  Eigen::Matrix3d R_world_palm_ = Eigen::Matrix3d::Identity();
};

}  // namespace palpate::experiment
