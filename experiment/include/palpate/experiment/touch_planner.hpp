#pragma once
// The touch planners (`random`, `next-best-touch`) and the touch both make.
//
// An approach is a line into the region: a point drawn uniformly in the
// region's box and a direction within max_tilt_rad of straight down (random
// azimuth), the palm facing along it with a random yaw about it. Its touch
// is five arm references: over the entry at the travel height, to the entry
// (the hand's lowest point just outside the box, on the line), a descent
// along the line (at full speed through what the hand has swept free, slower
// from a voxel before the first place its links may meet the object: the
// planner's map) that ends at the first contact of any tactile link
// (or with the hand's lowest point at the box's far side), a press a little
// further on (slower still, shifted by the arm task to where the descent
// touched) so that more links meet the surface, and, planned when the press
// ends, a stroke that pulls the hand back against its fingers along the
// surface felt (across the contacts' force-weighted mean normal) and ends
// where the hand has gone stroke_off_contact_m touching nothing. When the
// arm task asks for more, a back-off along the line out of the box and a
// rise to the travel height open the next touch. The travel height keeps the whole hand clear of the region's top in
// both touches' orientations and while it turns from one to the other
// (measured from the hand's collision shapes at the seed posture). Every
// pose of a touch is checked reachable by the arm's inverse kinematics, with
// every arm joint clear of its limits: the descent and the press end early
// where the arm cannot follow the line further (a cup's bottom), the stroke
// is shortened, and an approach whose entry or first centimetres in the box
// are out of reach is recorded unreachable and another tried. A retreat of
// the force guard ends the descent, the press and a plunge's opening where
// the hand backed off to (ArmReference::ends_on_retreat), as touching does.
//
// `random` takes the first reachable draw. `next-best-touch` draws
// `candidates` approaches and takes the reachable one that is expected to
// meet the most unfelt surface per distance travelled: its links' rays
// through the planner's own occupancy map (revealed_voxels.hpp), a map it
// builds as a step recorder from the contacts sensed and the volumes the
// hand's links sweep, at map_resolution_m; each kind's (touch, plunge, side)
// expected gain weighed by what that kind's touches have revealed in the run
// so far (touch_yield.hpp).
//
// A plunge (with a plunge posture given: TouchOptions::plunge_fraction of
// the draws) is how a hand enters an opening narrower than its spread
// fingers, a cup's say: straight down with the hand in the plunge posture
// (the finger row closed), the closed hand's lowest point over the drawn
// point, until the first contact (a cup's bottom, or whatever the closed hand
// does not fit into); there the hand opens to its rest posture and waits
// (plunge_open_s), so that its links spread against the walls around it,
// turns about its approach (plunge_turn_rad, planned where the opening
// ended, toward the middle of the yaws drawn, or the other way where the arm
// cannot reach that, or half as far), so that they sweep the walls as Exp 2's
// turn does, and the back-off then rises along
// the line at the stroke's speed with the hand open, its links trailing up
// the walls, to a little below the region's top, where the hand closes
// again before it leaves. next-best-touch scores a plunge by
// the closed hand's rays down and, at three depths down to the first felt
// surface below it, rays out from the closed hand to where the open hand's
// links reach.
//
// A side touch (TouchOptions::side_fraction of the other draws) is how a
// hand feels an object's sides: the fingers hanging down, the palm's face
// (its x, toward which the fingers curl) level toward a drawn direction,
// the centre of the face's pressed links along the line through the drawn
// point (high enough that the hand's lowest point clears the box's floor),
// entering from far enough out that the hand's side is beside the box too;
// down beside the box from the travel height, level into it until touching,
// the press, and a stroke up the surface felt, the hanging fingers trailing,
// until the face's centre reaches the box's top.
//
// The planner's inputs are the region, the robot's kinematics, its tactile
// links, the seed and (as a recorder) what the skin senses and where the
// links are: it is given no mesh and no scene, so it cannot read the object
// (only the physics does).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "palpate/control/arm_task.hpp"
#include "palpate/core/step_recorder.hpp"
#include "palpate/experiment/run_record.hpp"
#include "palpate/experiment/scene.hpp"
#include "palpate/experiment/touch_options.hpp"
#include "palpate/experiment/touch_yield.hpp"
#include "palpate/reconstruct/occupancy.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::experiment {

/// The robot's kinematics as the planner may use them.
struct TouchKinematics {
  sim::RobotModel robot;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  int palm_link = -1;
  /// The arm is joints [0, num_arm_dofs).
  int num_arm_dofs = 0;
  /// Posture (size n) the inverse kinematics starts from, keeping its branch.
  Eigen::VectorXd q_seed;
  /// The rest posture (size n; its hand joints are read) in which a plunge
  /// comes down; empty: no plunges.
  Eigen::VectorXd plunge_posture;
};

enum class TouchChoice { random, next_best };

class TouchPlanner final : public control::ReferenceSource, public core::StepRecorder {
 public:
  /// `tactile_links`: the descent ends when any of them touches. Throws what
  /// options.validate() throws.
  TouchPlanner(TouchChoice choice, const Scene::Region& region, TouchKinematics kinematics,
               std::vector<int> tactile_links, std::uint64_t seed, const TouchOptions& options = {});

  /// The first touch's references (from the hand's start, t = 0); empty when
  /// no draw was reachable.
  [[nodiscard]] std::vector<control::ArmReference> first_references();
  void reference_ended(int index, control::ReferenceEnd end, double t_s) override;
  std::vector<control::ArmReference> next_references(double t_s, const Eigen::Isometry3d& T_world_palm) override;

  /// Builds the planner's map from the step's contacts and link poses.
  void record(const core::StepRecord& step) override;

  /// Every approach drawn so far, in order, as run.json records it:
  /// T_world_palm is the palm at the entry, its z axis the approach
  /// direction; the score is next-best-touch's (unknown voxels expected, over
  /// travel), none for random; the outcome "touched" (the descent ended on
  /// contact), "no_contact" (it reached the far side or timed out),
  /// "unreachable" (not executed) or "unfinished" (the budget ended before
  /// the descent did).
  [[nodiscard]] const std::vector<RunApproach>& approaches() const { return approaches_; }
  /// Touches begun so far (reachable approaches).
  [[nodiscard]] int touches() const { return touches_; }
  /// Occupied volume of the planner's map inside the region so far, m³.
  [[nodiscard]] double occupied_m3() const;
  /// In the palm frame at the seed posture, m: the mean centre of the tactile
  /// shapes that reach within press_m of the hand's lowest point (those a
  /// touch presses onto a flat surface); a touch brings it along the approach line.
  [[nodiscard]] const Eigen::Vector3d& p_palm_hand_center() const { return rest_hand_.p_palm_pressed_center; }
  /// The same for a side touch: the centre of the tactile shapes that reach
  /// within press_m of the hand's foremost point along the palm's x (the
  /// side its fingers curl to), which a side touch brings along its line.
  [[nodiscard]] const Eigen::Vector3d& p_palm_face_center() const { return side_hand_.p_palm_pressed_center; }
  /// The palm's height (world z) at which the hand, turning from palm
  /// orientation R_from to R_to, stays clear of the region's top, m.
  [[nodiscard]] double travel_z_m(const Eigen::Matrix3d& R_from, const Eigen::Matrix3d& R_to) const;

 private:
  /// What a touch leads with and how it ends: a touch with the fingers,
  /// pressed and stroked; a plunge with the closed fingers, opened and
  /// turned; a side touch with the palm's face, the fingers hanging down,
  /// pressed and stroked up. The values index the yield's accounts.
  enum class Kind { touch = 0, plunge = 1, side = 2 };
  static_assert(TouchYield::kKinds == 3, "one yield account per kind");
  /// One drawn approach and the palm poses of its touch.
  struct Touch {
    Eigen::Isometry3d over, entry, bottom, pressed;
    Eigen::Vector3d direction;
    Kind kind = Kind::touch;
  };
  /// Where the hand is, in the palm frame at the seed posture or, for
  /// plunges, at the plunge posture.
  struct HandShape {
    /// The palm-frame direction the hand leads with (its z, or its x for a
    /// side touch), and the one a stroke pulls it back in, against the
    /// fingers (its −x, or its −z: up, for a side touch).
    Eigen::Vector3d lead_axis = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d back_axis = -Eigen::Vector3d::UnitX();
    /// The palm-frame point at the hand's lowest reach under the pressed
    /// links' centre: the point a touch brings along its line.
    Eigen::Vector3d p_palm_lead = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_palm_pressed_center = Eigen::Vector3d::Zero();
    /// Under each tactile shape's centre (across the palm: x, y), its
    /// lowest reach (z).
    std::vector<Eigen::Vector3d> p_palm_tactile_bottoms;
    /// The pressed tactile shapes' farthest corner from the lead's line (the
    /// palm's z through p_palm_lead), m.
    double footprint_radius_m = 0.0;
    /// Points on that outline at the lead's height.
    std::vector<Eigen::Vector3d> p_palm_outline;
    /// `p_palm` from the lead point, across the lead axis.
    [[nodiscard]] Eigen::Vector3d across(const Eigen::Vector3d& p_palm) const {
      const Eigen::Vector3d from_lead = p_palm - p_palm_lead;
      return from_lead - from_lead.dot(lead_axis) * lead_axis;
    }
  };
  [[nodiscard]] const HandShape& hand(Kind kind) const {
    return kind == Kind::plunge ? plunge_hand_ : kind == Kind::side ? side_hand_ : rest_hand_;
  }
  [[nodiscard]] const HandShape& hand(const Touch& touch) const { return hand(touch.kind); }
  /// The touch's kind for the yield's accounts.
  [[nodiscard]] static int kind(const Touch& touch) { return static_cast<int>(touch.kind); }
  /// A touch from the palm's current orientation R_from.
  [[nodiscard]] Touch draw_touch(const Eigen::Matrix3d& R_from);
  /// How far a stroke from the pressed links' lead point `p_lead` runs
  /// along `direction` (unit): until that point leaves the region's
  /// footprint (its box without top or bottom; a side touch's stroke, which
  /// rises, its box), at most stroke_m; 0 when it starts outside.
  [[nodiscard]] double stroke_length_m(const Eigen::Vector3d& p_lead, const Eigen::Vector3d& direction, Kind kind) const;
  /// How far the entry at T_world_palm of a touch of `kind` must move back
  /// against its `direction` for every corner of the hand to be a clearance
  /// off the box (a side touch: beside it), m.
  [[nodiscard]] double entry_back_m(const Eigen::Isometry3d& T_world_palm, const Eigen::Vector3d& direction,
                                    Kind kind) const;
  [[nodiscard]] double expected_gain(const Touch& touch) const;
  [[nodiscard]] double expected_plunge_gain(const Touch& touch) const;
  /// How far the touch's links can come down its line from the entry through
  /// space known free, m.
  [[nodiscard]] double free_descent_m(const Touch& touch) const;
  /// Draws (and for next-best-touch scores) approaches, recording the
  /// unreachable ones, and appends the chosen touch to `references`; false
  /// when none was reachable.
  bool plan_touch(double t_s, const Eigen::Isometry3d& T_world_palm, std::vector<control::ArmReference>& references);
  /// Records the approach drawn at t_s (with its score, if any) and, when the
  /// arm reaches it, begins its touch; false when it is unreachable.
  bool try_touch(double t_s, Touch touch, std::optional<double> score, std::vector<control::ArmReference>& references);
  [[nodiscard]] bool reachable(const Eigen::Isometry3d& T_world_palm) const;
  /// Whether the arm reaches the touch's poses, ending its descent (and
  /// press) early on the line where the arm cannot follow it further.
  [[nodiscard]] bool make_reachable(Touch& touch) const;
  void begin_touch(const Touch& touch, std::vector<control::ArmReference>& references);
  /// The stroke from T_world_palm; empty when the last step felt nothing or
  /// no part of it is reachable.
  [[nodiscard]] std::vector<control::ArmReference> stroke(const Eigen::Isometry3d& T_world_palm);
  /// A plunge's turn from where its opening left the palm (T_world_palm):
  /// plunge_turn_rad toward the middle of the yaws drawn, or the other way,
  /// or half as far, whichever the arm reaches first; empty when the last
  /// step felt nothing or none is reachable.
  [[nodiscard]] std::vector<control::ArmReference> turn(const Eigen::Isometry3d& T_world_palm);
  /// T_world_palm in the orientation R_world_palm, turned about the closed
  /// hand's lead point (which stays where it is).
  [[nodiscard]] Eigen::Isometry3d oriented_about_lead(const Eigen::Isometry3d& T_world_palm,
                                                      const Eigen::Matrix3d& R_world_palm) const;
  /// T_world_palm turned by plunge_turn_rad, toward the middle of the yaws
  /// drawn or the other way, or half as far: the first the arm reaches.
  [[nodiscard]] std::optional<Eigen::Isometry3d> reachable_turn(const Eigen::Isometry3d& T_world_palm) const;

  TouchChoice choice_;
  Eigen::AlignedBox3d box_;
  TouchKinematics kinematics_;
  std::vector<int> tactile_links_;
  HandShape rest_hand_, plunge_hand_, side_hand_;
  bool plunges_ = false;
  /// The corners of the hand's collision shapes' boxes in the palm frame at
  /// the seed posture and the plunge posture, and their largest distance
  /// from the palm's origin, m.
  std::vector<Eigen::Vector3d> p_palm_corners_;
  double hand_radius_m_ = 0.0;
  /// The palm at the seed posture, where the first touch's travel starts.
  Eigen::Isometry3d T_world_palm_start_ = Eigen::Isometry3d::Identity();
  TouchOptions options_;
  std::mt19937_64 generator_;
  reconstruct::OccupancyRecorder map_;
  std::vector<RunApproach> approaches_;
  int touches_ = 0;
  /// References handed to the arm task so far; the current touch's descent
  /// (an index among them) and its approach (an index of approaches_).
  int references_given_ = 0;
  int descent_index_ = -1;
  int approach_index_ = -1;
  /// The current touch's approach direction and palm orientation, for its back-off.
  Eigen::Vector3d direction_ = -Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R_world_palm_ = Eigen::Matrix3d::Identity();
  /// The current touch's orientation at its entry.
  Eigen::Matrix3d R_entry_ = Eigen::Matrix3d::Identity();
  /// The press has ended (or will) and the stroke is still to be planned.
  bool stroke_pending_ = false;
  /// The current touch's kind: a plunge's back-off is its rise. A plunge's
  /// opening has ended (or will) and its turn is still to be planned.
  Kind kind_ = Kind::touch;
  bool turn_pending_ = false;
  /// The plunge turned where its opening ended.
  bool turned_ = false;
  /// Force-weighted mean normal of the last step's contacts; zero without.
  Eigen::Vector3d felt_normal_ = Eigen::Vector3d::Zero();
  /// next-best-touch's weights of each kind's expected gain; the current
  /// touch's first reference (over its entry: an index among those handed
  /// out); the kind and unweighed expected gain of the touch next-best-touch chose.
  TouchYield yield_;
  int over_index_ = -1;
  int planned_kind_ = 0;
  double planned_expected_ = 0.0;
};

}  // namespace palpate::experiment
