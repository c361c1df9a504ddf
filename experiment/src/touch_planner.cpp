#include "palpate/experiment/touch_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "palpate/experiment/revealed_voxels.hpp"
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
/// A pose whose solution brings an arm joint this close to a limit is not
/// reachable: a stroke's turn or the arm's drift along its redundancy would
/// run the joint into the limit, and the palm would leave its frame, rad.
constexpr double kReachLimitMargin_rad = 0.15;
/// The least a reachable descent goes into the region's box, m.
constexpr double kLeastDescentIntoBox_m = 0.03;
/// A stroke shorter than this is not made: the press is the touch, m.
constexpr double kLeastStroke_m = 0.01;
/// Stroke positions (fractions of its length) at which next-best-touch casts its rays.
constexpr double kStrokeSamples[] = {0.0, 0.5, 1.0};
/// A plunge's descent stops on a surface facing it that a link meets this
/// close behind the closed hand's front (the fingertips' radius and some), m.
constexpr double kPlungeFrontDepth_m = 0.02;
/// A plunge's rise closes the hand when its lowest point is this far below
/// the box's top, m, and waits this long for it to close, s.
constexpr double kPlungeCloseBelowTop_m = 0.03;
constexpr double kPlungeClose_s = 1.0;
/// Beyond anything a box bounds: a footprint's open top or bottom, m.
constexpr double kUnbounded_m = 1e3;
/// The fewest points on the circle about a plunge's lead that bounds the
/// closed hand; a larger outline gets one a voxel apart, so that a felt rim
/// between two of them is not missed.
constexpr int kLeastOutlinePoints = 8;

const char* kind_name(int kind) {
  static constexpr const char* kNames[] = {"touch", "plunge", "side"};
  return kNames[kind];
}

std::mt19937_64 touch_generator(std::uint64_t seed) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), kTouchStream};
  return std::mt19937_64(sequence);
}

/// The axes of a hand's lead frame in the palm frame: across (u, v), the
/// way the hand leads (w = u × v), and the way a stroke pulls it back.
struct LeadAxes {
  Eigen::Vector3d u, v, w, back;
};
/// A touch and a plunge lead with the fingers (the palm's z) and stroke
/// back toward the palm's −x; a side touch leads with the palm's face (its
/// x: the fingers curl toward +x) and strokes up its hanging fingers (−z).
const LeadAxes kFingersLead{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                            -Eigen::Vector3d::UnitX()};
const LeadAxes kFaceLead{Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                         -Eigen::Vector3d::UnitZ()};

/// At the seed posture, in the lead frame (`LeadAxes` about the palm's
/// origin): how far the hand's collision shapes (their bounding boxes'
/// corners) reach along the lead (+z here) and from the palm's origin, and
/// where the tactile shapes lie: those that reach within `press_m` of the
/// foremost (the links a touch presses onto a flat surface) give the hand's
/// centre, all of them the rays.
struct HandExtent {
  double reach_m = 0.0;
  double radius_m = 0.0;
  Eigen::Isometry3d T_world_palm = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> p_corners;
  Eigen::Vector3d p_pressed_center = Eigen::Vector3d::Zero();
  /// Under each tactile shape's centre, at its lowest reach.
  std::vector<Eigen::Vector3d> p_tactile_bottoms;
  /// The middle of the pressed tactile shapes' extent across the palm, and
  /// the farthest of their corners from it, m: the outline of the part of the
  /// hand that goes first into an opening.
  Eigen::Vector2d p_footprint_center = Eigen::Vector2d::Zero();
  double footprint_radius_m = 0.0;
};

HandExtent measure_hand(const TouchKinematics& kinematics, const Eigen::VectorXd& q,
                        const std::vector<int>& tactile_links, double press_m, const LeadAxes& axes) {
  sim::MultibodyDynamics dynamics(kinematics.robot, kinematics.T_world_base, Eigen::Vector3d::Zero());
  dynamics.set_state(q, Eigen::VectorXd::Zero(q.size()));
  Eigen::Matrix3d R_lead_palm;
  R_lead_palm << axes.u.transpose(), axes.v.transpose(), axes.w.transpose();
  const Eigen::Isometry3d T_lead_world = Eigen::Isometry3d(R_lead_palm) * dynamics.link_pose(kinematics.palm_link).inverse();
  HandExtent extent;
  extent.T_world_palm = dynamics.link_pose(kinematics.palm_link);
  struct Shape {
    Eigen::Vector3d p_center;
    double reach_m;
    bool tactile;
    std::vector<Eigen::Vector2d> p_corners_across;
  };
  std::vector<Shape> shapes;
  for (const geometry::LinkPrimitive& primitive : sim::hand_primitives(kinematics.robot)) {
    const Eigen::Isometry3d T_lead_shape = T_lead_world * dynamics.link_pose(primitive.link) * primitive.T_link_shape;
    const Eigen::Vector3d half = geometry::half_extents(primitive.shape);
    Shape& shape = shapes.emplace_back(Shape{T_lead_shape.translation(), 0.0,
                                             std::find(tactile_links.begin(), tactile_links.end(), primitive.link) !=
                                                 tactile_links.end(),
                                             {}});
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_shape((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                                    (corner & 4 ? 1 : -1) * half.z());
      const Eigen::Vector3d p_lead_frame = T_lead_shape * p_shape;
      extent.p_corners.push_back(p_lead_frame);
      shape.p_corners_across.push_back(p_lead_frame.head<2>());
      shape.reach_m = std::max(shape.reach_m, p_lead_frame.z());
      extent.radius_m = std::max(extent.radius_m, p_lead_frame.norm());
    }
    extent.reach_m = std::max(extent.reach_m, shape.reach_m);
  }
  int pressed = 0;
  Eigen::AlignedBox2d footprint;
  std::vector<Eigen::Vector2d> pressed_corners;
  for (const Shape& shape : shapes) {
    if (!shape.tactile) continue;
    extent.p_tactile_bottoms.emplace_back(shape.p_center.x(), shape.p_center.y(), shape.reach_m);
    if (shape.reach_m >= extent.reach_m - press_m) {
      extent.p_pressed_center += shape.p_center;
      ++pressed;
      for (const Eigen::Vector2d& corner : shape.p_corners_across) footprint.extend(corner);
      pressed_corners.insert(pressed_corners.end(), shape.p_corners_across.begin(), shape.p_corners_across.end());
    }
  }
  if (pressed == 0) return extent;
  extent.p_pressed_center /= pressed;
  extent.p_footprint_center = footprint.center();
  for (const Eigen::Vector2d& corner : pressed_corners)
    extent.footprint_radius_m = std::max(extent.footprint_radius_m, (corner - extent.p_footprint_center).norm());
  return extent;
}

/// The palm's orientation facing along `direction` (its z axis), with `yaw`
/// about it from the orientation that turns palm-down (rpy [π, 0, 0]) onto
/// it the shortest way.
Eigen::Matrix3d palm_facing(const Eigen::Vector3d& direction, double yaw) {
  const Eigen::Matrix3d palm_down =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), direction).toRotationMatrix() * palm_down;
}

/// The stroke pulls the hand back against its fingers (`back`, world), so
/// that the fingertips trail over the surface rather than dig in, along the
/// surface felt: across `normal` (unit, out of the object; zero when nothing
/// is felt, then across `lead`, the way the hand leads).
Eigen::Vector3d stroke_direction(const Eigen::Vector3d& back, const Eigen::Vector3d& lead,
                                 const Eigen::Vector3d& normal) {
  const Eigen::Vector3d across = normal.squaredNorm() > 0.0 ? normal : lead;
  const Eigen::Vector3d along = back - back.dot(across) * across;
  // The hand leads straight into the surface: `back` lies nearly along its normal.
  return along.norm() > 0.3 ? along.normalized() : back;
}

reconstruct::OccupancyOptions map_options(const TouchOptions& options) {
  options.validate();
  reconstruct::OccupancyOptions map;
  map.resolution_m = options.map_resolution_m;
  return map;
}

}  // namespace

TouchPlanner::TouchPlanner(TouchChoice choice, const Scene::Region& region, TouchKinematics kinematics,
                           std::vector<int> tactile_links, std::uint64_t seed, const TouchOptions& options)
    : choice_(choice),
      box_(region.center_m - region.size_m / 2.0, region.center_m + region.size_m / 2.0),
      kinematics_(std::move(kinematics)),
      tactile_links_(std::move(tactile_links)),
      options_(options),
      generator_(touch_generator(seed)),
      map_(sim::hand_primitives(kinematics_.robot), {}, map_options(options)) {
  // A touch brings the pressed links' centre along its line, a plunge the
  // middle of the closed hand's outline (to fit it into an opening).
  const auto hand_shape = [&](const HandExtent& extent, const LeadAxes& axes, bool plunge) {
    Eigen::Matrix3d R_palm_lead;
    R_palm_lead << axes.u, axes.v, axes.w;
    HandShape hand;
    hand.lead_axis = axes.w;
    hand.back_axis = axes.back;
    hand.p_palm_pressed_center = R_palm_lead * extent.p_pressed_center;
    const Eigen::Vector2d lead = plunge ? extent.p_footprint_center : extent.p_pressed_center.head<2>();
    hand.p_palm_lead = R_palm_lead * Eigen::Vector3d(lead.x(), lead.y(), extent.reach_m);
    for (const Eigen::Vector3d& bottom : extent.p_tactile_bottoms)
      hand.p_palm_tactile_bottoms.push_back(R_palm_lead * bottom);
    hand.footprint_radius_m = extent.footprint_radius_m;
    const int outline_points = std::max(
        kLeastOutlinePoints,
        static_cast<int>(std::floor(2.0 * std::numbers::pi * extent.footprint_radius_m / options_.map_resolution_m)));
    for (int k = 0; k < outline_points; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / outline_points;
      hand.p_palm_outline.push_back(hand.p_palm_lead + extent.footprint_radius_m *
                                                           (std::cos(angle) * axes.u + std::sin(angle) * axes.v));
    }
    return hand;
  };
  // Once per posture: the side touch's hand is the seed posture's, measured along another lead.
  const auto add_corners = [&](const HandExtent& extent) {
    p_palm_corners_.insert(p_palm_corners_.end(), extent.p_corners.begin(), extent.p_corners.end());
    hand_radius_m_ = std::max(hand_radius_m_, extent.radius_m);
  };
  const HandExtent rest = measure_hand(kinematics_, kinematics_.q_seed, tactile_links_, options_.press_m, kFingersLead);
  T_world_palm_start_ = rest.T_world_palm;
  rest_hand_ = hand_shape(rest, kFingersLead, false);
  add_corners(rest);
  side_hand_ = hand_shape(measure_hand(kinematics_, kinematics_.q_seed, tactile_links_, options_.press_m, kFaceLead),
                          kFaceLead, false);
  plunges_ = kinematics_.plunge_posture.size() > 0 && options_.plunge_fraction > 0.0;
  if (plunges_) {
    if (kinematics_.plunge_posture.size() != kinematics_.q_seed.size())
      throw std::invalid_argument("TouchKinematics::plunge_posture: expected one angle per joint");
    // The plunge posture's hand joints on the seed's arm.
    Eigen::VectorXd q = kinematics_.q_seed;
    q.tail(q.size() - kinematics_.num_arm_dofs) = kinematics_.plunge_posture.tail(q.size() - kinematics_.num_arm_dofs);
    const HandExtent closed = measure_hand(kinematics_, q, tactile_links_, options_.press_m, kFingersLead);
    plunge_hand_ = hand_shape(closed, kFingersLead, true);
    add_corners(closed);
  }
}

double TouchPlanner::travel_z_m(const Eigen::Matrix3d& R_from, const Eigen::Matrix3d& R_to) const {
  double depth_m = 0.0;
  for (const Eigen::Vector3d& p_palm : p_palm_corners_)
    depth_m = std::max({depth_m, -(R_from * p_palm).z(), -(R_to * p_palm).z()});
  // While turning by θ a point r from the palm's origin runs on an arc, at
  // most r (1 − cos θ/2) deeper than the deeper of its ends.
  const double turn_rad = Eigen::AngleAxisd(R_from.transpose() * R_to).angle();
  return box_.max().z() + options_.clearance_m + depth_m + hand_radius_m_ * (1.0 - std::cos(turn_rad / 2.0));
}

void TouchPlanner::record(const core::StepRecord& step) {
  map_.record(step);
  felt_normal_.setZero();
  for (const core::Contact& contact : step.contacts) felt_normal_ += contact.force_N * contact.normal;
  if (felt_normal_.squaredNorm() > 0.0) felt_normal_.normalize();
}

std::vector<control::ArmReference> TouchPlanner::stroke(const Eigen::Isometry3d& T_world_palm) {
  stroke_pending_ = false;
  if (felt_normal_.squaredNorm() == 0.0) return {};  // the press ended off the surface: nothing to stroke
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  end.linear() = R_world_palm_;
  const HandShape& shape = hand(kind_);
  const Eigen::Vector3d direction =
      stroke_direction(R_world_palm_ * shape.back_axis, R_world_palm_ * shape.lead_axis, felt_normal_);
  // From where the press left the palm, until the pressed links leave the
  // region (nothing to feel beyond it); shorter when the arm cannot reach the whole length.
  const double length_m = stroke_length_m(T_world_palm * shape.p_palm_lead, direction, kind_);
  if (length_m < kLeastStroke_m) return {};
  for (const double fraction : {1.0, 0.5, 0.25}) {
    end.translation() = T_world_palm.translation() + fraction * length_m * direction;
    if (reachable(end)) {
      control::ArmReference reference(end);
      reference.speed_fraction = options_.stroke_speed_fraction;
      reference.ends_off_contact_m = options_.stroke_off_contact_m;
      return {reference};
    }
  }
  return {};
}

double TouchPlanner::occupied_m3() const { return map_.measure(box_).occupied_m3; }

bool TouchPlanner::reachable(const Eigen::Isometry3d& T_world_palm) const {
  double position_error_m = 0.0, orientation_error_rad = 0.0;
  const Eigen::VectorXd q =
      sim::solve_arm_ik(kinematics_.robot, kinematics_.T_world_base, kinematics_.palm_link, T_world_palm,
                        kinematics_.q_seed, kinematics_.num_arm_dofs, &position_error_m, &orientation_error_rad);
  if (position_error_m > kReachPosition_m || orientation_error_rad > kReachOrientation_rad) return false;
  for (int d = 0; d < kinematics_.num_arm_dofs; ++d) {
    const sim::JointInfo& joint = kinematics_.robot.dof_joint(d);
    if (q[d] < joint.lower_rad + kReachLimitMargin_rad || q[d] > joint.upper_rad - kReachLimitMargin_rad) return false;
  }
  return true;
}

bool TouchPlanner::make_reachable(Touch& touch) const {
  if (!reachable(touch.over) || !reachable(touch.entry)) return false;
  // The descent ends where the arm can still follow the line, if not at the
  // box's far side (a cup's bottom, beyond the wrist's reach); it must enter
  // the box by some centimetres.
  const Eigen::Vector3d lead_entry = touch.entry * hand(touch).p_palm_lead;
  const auto [s_in, s_out] = clip_line_to_box(lead_entry, touch.direction, box_);
  const double least_m = std::max(0.0, s_in) + kLeastDescentIntoBox_m;
  double s_reached = (touch.bottom.translation() - touch.entry.translation()).norm();
  if (s_reached < least_m) return false;
  const auto palm_after = [&](double s_m) {
    Eigen::Isometry3d T = touch.entry;
    T.translation() += s_m * touch.direction;
    return T;
  };
  if (!reachable(touch.bottom)) {
    double low = least_m, high = s_reached;
    if (!reachable(palm_after(low))) return false;
    for (int halving = 0; halving < 6; ++halving) {
      const double middle = (low + high) / 2.0;
      (reachable(palm_after(middle)) ? low : high) = middle;
    }
    s_reached = low;
    touch.bottom = palm_after(s_reached);
  }
  if (touch.kind == Kind::plunge) {
    touch.pressed = touch.bottom;
    return true;
  }
  // The press goes on from wherever the descent touches, so it needs room
  // below the descent's end: where the arm cannot follow the line beyond
  // it, the descent ends a press short of that (or the touch has no press
  // when the line is too short for both). Dropping the press there dropped
  // it from every touch whose line reaches past the arm (the mailbox's roof,
  // docs/NOTES.md, "Plunges into openings").
  touch.pressed = palm_after(s_reached + options_.press_m);
  if (!reachable(touch.pressed)) {
    touch.pressed = touch.bottom;
    if (s_reached - options_.press_m >= least_m) touch.bottom = palm_after(s_reached - options_.press_m);
  }
  return true;
}

TouchPlanner::Touch TouchPlanner::draw_touch(const Eigen::Matrix3d& R_from) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Touch touch;
  // A kind is drawn only when it can be, so that a planner without plunges
  // or side touches draws as before.
  if (plunges_ && unit(generator_) < options_.plunge_fraction) touch.kind = Kind::plunge;
  else if (options_.side_fraction > 0.0 && unit(generator_) < options_.side_fraction) touch.kind = Kind::side;
  const Eigen::Vector3d size = box_.sizes();
  Eigen::Vector3d p_target = box_.min() + Eigen::Vector3d(unit(generator_), unit(generator_), unit(generator_)).cwiseProduct(size);
  const double tilt = touch.kind == Kind::touch ? options_.max_tilt_rad * unit(generator_) : 0.0;
  const double azimuth = 2.0 * std::numbers::pi * unit(generator_);
  const double yaw = options_.max_yaw_rad * (2.0 * unit(generator_) - 1.0);
  Eigen::Matrix3d R;
  if (touch.kind == Kind::side) {
    // Level, the palm's face toward it, the fingers hanging straight down;
    // no lower than keeps the hand's lowest point a clearance over the box's floor.
    touch.direction = Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0);
    R.col(0) = touch.direction;
    R.col(2) = -Eigen::Vector3d::UnitZ();
    R.col(1) = R.col(2).cross(R.col(0));
    const double lowest_below_lead_m = rest_hand_.p_palm_lead.z() - side_hand_.p_palm_lead.z();
    p_target.z() = std::max(p_target.z(), std::min(box_.max().z(), box_.min().z() + options_.clearance_m + lowest_below_lead_m));
  } else {
    touch.direction =
        Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
    R = palm_facing(touch.direction, yaw);
  }
  const Eigen::Vector3d& a = touch.direction;
  const auto [s_in, s_out] = clip_line_to_box(p_target, a, box_);
  // The lead point (under the pressed links) runs along the line: from just
  // outside the box to its far side.
  const auto palm_at = [&](const Eigen::Vector3d& p_lead) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = p_lead - R * hand(touch).p_palm_lead;
    return T;
  };
  touch.entry = palm_at(p_target + (s_in - options_.clearance_m) * a);
  touch.entry.translation() -= entry_back_m(touch.entry, a, touch.kind) * a;
  touch.bottom = palm_at(p_target + s_out * a);
  touch.over = touch.entry;
  touch.over.translation().z() = std::max(travel_z_m(R_from, R), touch.entry.translation().z());
  touch.pressed = touch.bottom;
  if (touch.kind != Kind::plunge) touch.pressed.translation() += options_.press_m * a;
  return touch;
}

double TouchPlanner::entry_back_m(const Eigen::Isometry3d& T_world_palm, const Eigen::Vector3d& direction,
                                  Kind kind) const {
  // The hand comes down to its entry from the travel height at full speed,
  // so the whole hand, not only its lead, must stay a clearance off the box
  // there. A side touch comes down beside the box: a corner lower than a
  // clearance over its top must be a clearance outside its footprint, or
  // the hand's side would come down onto the object (the lead alone is
  // outside where the line crosses a face at a slant). A touch from above
  // stays a clearance over it: the fingers of a hand leaning into its line
  // reach below the lead.
  Eigen::AlignedBox3d keep_out = box_;
  keep_out.min().array() -= options_.clearance_m;
  keep_out.max().array() += options_.clearance_m;
  if (kind == Kind::side) keep_out.min().z() = -kUnbounded_m;
  double back_m = 0.0;
  for (const Eigen::Vector3d& p_palm : p_palm_corners_) {
    const Eigen::Vector3d corner = T_world_palm * p_palm;
    if (keep_out.contains(corner)) back_m = std::max(back_m, clip_line_to_box(corner, -direction, keep_out).second);
  }
  return back_m;
}

double TouchPlanner::stroke_length_m(const Eigen::Vector3d& p_lead, const Eigen::Vector3d& direction,
                                     Kind kind) const {
  // Over the region's footprint, whatever the height: a press may end a
  // little below the box (on the floor the object stands on) and a stroke
  // follows the surface felt up or down. A side touch's stroke rises along
  // a side, which ends at the box's top.
  Eigen::AlignedBox3d footprint = box_;
  if (kind != Kind::side) {
    footprint.min().z() = -kUnbounded_m;
    footprint.max().z() = kUnbounded_m;
  }
  const auto [s_in, s_out] = clip_line_to_box(p_lead, direction, footprint);
  return s_in <= 0.0 ? std::clamp(s_out, 0.0, options_.stroke_m) : 0.0;
}

double TouchPlanner::expected_gain(const Touch& touch) const {
  if (touch.kind == Kind::plunge) return expected_plunge_gain(touch);
  const Eigen::Matrix3d& R = touch.entry.linear();
  const HandShape& shape = hand(touch);
  const Eigen::Vector3d lead_entry = touch.entry * shape.p_palm_lead;
  // The stroke as it would run from where the line enters the box (the
  // surface felt is not known yet: across the way the hand leads).
  const Eigen::Vector3d stroke_along = stroke_direction(R * shape.back_axis, R * shape.lead_axis, Eigen::Vector3d::Zero());
  const auto [line_in, line_out] = clip_line_to_box(lead_entry, touch.direction, box_);
  const double stroke_m =
      stroke_length_m(lead_entry + std::max(0.0, line_in) * touch.direction, stroke_along, touch.kind);
  std::vector<RaySegment> rays;
  rays.reserve(shape.p_palm_tactile_bottoms.size() * std::size(kStrokeSamples));
  for (const double along : kStrokeSamples)
    for (const Eigen::Vector3d& bottom : shape.p_palm_tactile_bottoms) {
      const Eigen::Vector3d origin = lead_entry + R * shape.across(bottom) + along * stroke_m * stroke_along;
      // From the entry's plane, so that the rays' distances compare, to where they leave the box.
      const auto [s_in, s_out] = clip_line_to_box(origin, touch.direction, box_);
      if (s_in < s_out && s_out > 0.0) rays.push_back({origin, touch.direction, s_out});
    }
  // Past the first contact the hand goes on by the press (and a voxel).
  return count_revealed_voxels(map_, rays, box_, options_.press_m + map_.resolution_m());
}

double TouchPlanner::expected_plunge_gain(const Touch& touch) const {
  const Eigen::Matrix3d& R = touch.entry.linear();
  const Eigen::Vector3d& p_palm_lead = plunge_hand_.p_palm_lead;
  const Eigen::Vector3d lead_entry = touch.entry * p_palm_lead;
  const auto [line_in, line_out] = clip_line_to_box(lead_entry, touch.direction, box_);
  if (line_out <= 0.0) return 0.0;
  // Down: each of the closed hand's tactile shapes from its lowest point,
  // which stops where it touches (no press). The hand gets as deep as its
  // first shape to meet a felt surface lets it (the box's far side at most).
  std::vector<RaySegment> down;
  double depth_m = line_out;
  for (const Eigen::Vector3d& bottom : plunge_hand_.p_palm_tactile_bottoms) {
    const Eigen::Vector3d origin = touch.entry * bottom;
    const auto [s_in, s_out] = clip_line_to_box(origin, touch.direction, box_);
    if (!(s_in < s_out && s_out > 0.0)) continue;
    down.push_back({origin, touch.direction, s_out});
    depth_m = std::min(depth_m, felt_free_run_m(map_, down.back(), box_));
  }
  for (const Eigen::Vector3d& p_palm : plunge_hand_.p_palm_outline)
    depth_m = std::min(depth_m, felt_free_run_m(map_, {touch.entry * p_palm, touch.direction, line_out}, box_));
  double gain = count_revealed_voxels(map_, down, box_, map_.resolution_m());
  // Out: where the hand opens and rises, its lowest point from that depth up
  // to where it entered the box, every two voxels; its links spread from the
  // closed hand's outline to where they reach at rest.
  const Eigen::Vector3d& p_rest_lead = rest_hand_.p_palm_lead;
  const double level_step_m = 2.0 * map_.resolution_m();
  for (double s_m = depth_m; s_m >= std::max(0.0, line_in); s_m -= level_step_m) {
    const Eigen::Vector3d center = lead_entry + s_m * touch.direction;
    std::vector<RaySegment> out;
    for (const Eigen::Vector3d& bottom : rest_hand_.p_palm_tactile_bottoms) {
      const Eigen::Vector2d offset = bottom.head<2>();
      const Eigen::Vector2d from_axis = offset - p_rest_lead.head<2>();
      const double reach_m = from_axis.norm() + options_.press_m - plunge_hand_.footprint_radius_m;
      if (reach_m <= 0.0) continue;
      const Eigen::Vector3d direction = R * Eigen::Vector3d(from_axis.x(), from_axis.y(), 0.0).normalized();
      out.push_back({center + plunge_hand_.footprint_radius_m * direction, direction, reach_m});
    }
    gain += count_revealed_voxels(map_, out, box_, options_.press_m);
  }
  return gain;
}

Eigen::Isometry3d TouchPlanner::oriented_about_lead(const Eigen::Isometry3d& T_world_palm,
                                                     const Eigen::Matrix3d& R_world_palm) const {
  const Eigen::Vector3d& p_palm_lead = plunge_hand_.p_palm_lead;
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.linear() = R_world_palm;
  turned.translation() = T_world_palm * p_palm_lead - R_world_palm * p_palm_lead;
  return turned;
}

std::optional<Eigen::Isometry3d> TouchPlanner::reachable_turn(const Eigen::Isometry3d& T_world_palm) const {
  // A plunge comes straight down, its palm yawed about the world's up from
  // palm_facing's (x along the world's); the turn is about the approach (down).
  const double yaw_rad = std::atan2(R_entry_(1, 0), R_entry_(0, 0));
  const double toward_middle = yaw_rad > 0.0 ? 1.0 : -1.0;
  for (const double fraction : {1.0, 0.5})
    for (const double sign : {toward_middle, -toward_middle}) {
      const Eigen::Matrix3d R_turned =
          Eigen::AngleAxisd(sign * fraction * options_.plunge_turn_rad, direction_).toRotationMatrix() *
          T_world_palm.linear();
      const Eigen::Isometry3d turned = oriented_about_lead(T_world_palm, R_turned);
      if (reachable(turned)) return turned;
    }
  return std::nullopt;
}

std::vector<control::ArmReference> TouchPlanner::turn(const Eigen::Isometry3d& T_world_palm) {
  turn_pending_ = false;
  if (felt_normal_.squaredNorm() == 0.0) return {};  // the open hand touches nothing: nothing to sweep
  // From where the opening left the palm, in its planned orientation (as a stroke).
  Eigen::Isometry3d opened = Eigen::Isometry3d::Identity();
  opened.linear() = R_world_palm_;
  opened.translation() = T_world_palm.translation();
  const std::optional<Eigen::Isometry3d> turned = reachable_turn(opened);
  if (!turned) return {};
  control::ArmReference reference(*turned);
  reference.speed_fraction = options_.plunge_turn_speed_fraction;
  reference.ends_on_retreat = true;
  R_world_palm_ = turned->linear();
  turned_ = true;
  return {reference};
}

double TouchPlanner::free_descent_m(const Touch& touch) const {
  const Eigen::Matrix3d& R = touch.entry.linear();
  const HandShape& shape = hand(touch);
  const Eigen::Vector3d lead_entry = touch.entry * shape.p_palm_lead;
  const double length_m = (touch.bottom * shape.p_palm_lead - lead_entry).norm();
  double free_m = length_m;
  for (const Eigen::Vector3d& bottom : shape.p_palm_tactile_bottoms)
    free_m = std::min(free_m, clear_run_m(map_, {lead_entry + R * shape.across(bottom), touch.direction, length_m}, box_));
  // A plunge's outline must come down through swept space too: it may pass
  // close by a rim.
  if (touch.kind == Kind::plunge)
    for (const Eigen::Vector3d& p_palm : plunge_hand_.p_palm_outline)
      free_m = std::min(free_m, clear_run_m(map_, {touch.entry * p_palm, touch.direction, length_m}, box_));
  return free_m;
}

void TouchPlanner::begin_touch(const Touch& touch, std::vector<control::ArmReference>& references) {
  ++touches_;
  direction_ = touch.direction;
  R_world_palm_ = R_entry_ = touch.entry.linear();
  kind_ = touch.kind;
  const std::size_t first = references.size();
  over_index_ = references_given_ + static_cast<int>(first);
  references.emplace_back(touch.over);
  references.emplace_back(touch.entry);
  // At full speed through what the hand has already swept free, to a voxel
  // short of the first place the object may be; slower from there.
  const double full_speed_m = std::max(0.0, free_descent_m(touch) - 2.0 * map_.resolution_m());
  // From the entry on, a retreat of the force guard ends each part of the
  // touch as a touch would: resumed, it would press again what it backed off from.
  if (full_speed_m > 0.0) {
    Eigen::Isometry3d swept = touch.entry;
    swept.translation() += full_speed_m * touch.direction;
    references.emplace_back(swept, std::vector<std::vector<int>>{tactile_links_}).ends_on_retreat = true;
  }
  descent_index_ = references_given_ + static_cast<int>(references.size());
  // Planned to the far side: the arm task shifts the press to where it touched.
  control::ArmReference& descent = references.emplace_back(touch.bottom, std::vector<std::vector<int>>{tactile_links_});
  descent.speed_fraction = options_.descent_speed_fraction;
  descent.ends_on_retreat = true;
  if (touch.kind == Kind::plunge) {
    // Down the walls and past the rims the hand meets, until its front meets
    // what lies under it.
    descent.until_facing = touch.direction;
    descent.p_palm_front = plunge_hand_.p_palm_lead;
    descent.front_depth_m = kPlungeFrontDepth_m;
    // Closed from the travel height down to the touch; open there (the arm
    // task shifts this frame to where the descent touched).
    for (std::size_t k = first; k < references.size(); ++k) references[k].rest_posture = kinematics_.plunge_posture;
    control::ArmReference& open = references.emplace_back(touch.bottom);
    open.wait_s = options_.plunge_open_s;
    open.ends_on_retreat = true;
    stroke_pending_ = false;
    turn_pending_ = options_.plunge_turn_rad > 0.0;
    return;
  }
  control::ArmReference& press = references.emplace_back(touch.pressed);
  press.speed_fraction = options_.press_speed_fraction;
  press.ends_on_retreat = true;
  stroke_pending_ = true;
}

bool TouchPlanner::try_touch(double t_s, Touch touch, std::optional<double> score,
                             std::vector<control::ArmReference>& references) {
  approaches_.push_back(RunApproach{t_s, touch.entry, score, "unreachable", kind_name(kind(touch))});
  if (!make_reachable(touch)) return false;
  approaches_.back().outcome = "unfinished";
  approach_index_ = static_cast<int>(approaches_.size()) - 1;
  begin_touch(touch, references);
  return true;
}

bool TouchPlanner::plan_touch(double t_s, const Eigen::Isometry3d& T_world_palm,
                              std::vector<control::ArmReference>& references) {
  if (choice_ == TouchChoice::random) {
    for (int draw = 0; draw < options_.max_draws; ++draw)
      if (try_touch(t_s, draw_touch(T_world_palm.linear()), std::nullopt, references)) return true;
    return false;
  }
  // next-best-touch: score every candidate, then try them best first (ties
  // keep the draw order, so the choice repeats for a seed).
  std::vector<Touch> candidates;
  std::vector<double> expected, scores;
  for (int draw = 0; draw < options_.candidates; ++draw) {
    const Touch& touch = candidates.emplace_back(draw_touch(T_world_palm.linear()));
    const double travel_m = (touch.entry.translation() - T_world_palm.translation()).norm();
    expected.push_back(expected_gain(touch));
    scores.push_back(yield_.factor(kind(touch)) * expected.back() / (1.0 + travel_m / options_.travel_scale_m));
  }
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  for (const std::size_t k : order)
    if (try_touch(t_s, candidates[k], scores[k], references)) {
      planned_kind_ = kind(candidates[k]);
      planned_expected_ = expected[k];
      return true;
    }
  return false;
}

std::vector<control::ArmReference> TouchPlanner::first_references() {
  std::vector<control::ArmReference> references;
  if (!plan_touch(0.0, T_world_palm_start_, references)) return {};
  references_given_ += static_cast<int>(references.size());
  return references;
}

void TouchPlanner::reference_ended(int index, control::ReferenceEnd end, double) {
  // Over the touch's entry, the last touch's back-off done: that one's yield is known.
  if (index == over_index_ && choice_ == TouchChoice::next_best)
    yield_.begin(planned_kind_, planned_expected_, occupied_m3() / std::pow(map_.resolution_m(), 3));
  if (index != descent_index_ || approach_index_ < 0) return;
  // A descent the force guard abandoned had met the object too, and so had
  // a plunge that ends at its line's end with a link on a wall.
  const bool touched = end == control::ReferenceEnd::touched || end == control::ReferenceEnd::abandoned ||
                       (kind_ == Kind::plunge && felt_normal_.squaredNorm() > 0.0);
  approaches_[static_cast<std::size_t>(approach_index_)].outcome = touched ? "touched" : "no_contact";
}

std::vector<control::ArmReference> TouchPlanner::next_references(double t_s, const Eigen::Isometry3d& T_world_palm) {
  if (turn_pending_) {
    std::vector<control::ArmReference> references = turn(T_world_palm);
    if (!references.empty()) {
      references_given_ += static_cast<int>(references.size());
      return references;
    }
  }
  if (stroke_pending_) {
    std::vector<control::ArmReference> references = stroke(T_world_palm);
    if (!references.empty()) {
      references_given_ += static_cast<int>(references.size());
      return references;
    }
  }
  // Back along the approach until the lead point is out of the box again,
  // then up to the safe height.
  Eigen::Isometry3d back = Eigen::Isometry3d::Identity();
  back.linear() = R_world_palm_;
  back.translation() = T_world_palm.translation();
  // An open plunge backs off as a touch does.
  const Eigen::Vector3d lead = back * hand(kind_ == Kind::side ? Kind::side : Kind::touch).p_palm_lead;
  const auto [s_in, s_out] = clip_line_to_box(lead, direction_, box_);
  const double back_m = (s_in <= s_out && s_in < 0.0 ? -s_in : 0.0) + options_.clearance_m;
  std::vector<control::ArmReference> references;
  if (kind_ == Kind::plunge) {
    // A plunge's back-off is its rise: the open hand's links trail up the
    // walls to a little below the box's top, where the hand closes again
    // (open, a finger that springs out over a rim hooks it on the way up).
    // The rise turns too, so that the links sweep the walls on a helix: back
    // to the descent's orientation after a turn where the opening ended
    // (reachable: the descent came down so), else as that turn would have.
    const double open_rise_m = std::max(0.0, back_m - options_.clearance_m - kPlungeCloseBelowTop_m);
    Eigen::Isometry3d risen = back;
    risen.translation() -= open_rise_m * direction_;
    if (turned_) {
      risen = oriented_about_lead(risen, R_entry_);
    } else if (felt_normal_.squaredNorm() > 0.0 && options_.plunge_turn_rad > 0.0) {
      risen = reachable_turn(risen).value_or(risen);
    }
    turned_ = false;
    R_world_palm_ = risen.linear();
    back = risen;
    control::ArmReference& rise = references.emplace_back(risen);
    rise.speed_fraction = options_.stroke_speed_fraction;
    control::ArmReference& close = references.emplace_back(risen);
    close.rest_posture = kinematics_.plunge_posture;
    close.wait_s = kPlungeClose_s;
    back.translation() -= (back_m - open_rise_m) * direction_;
  } else {
    back.translation() -= back_m * direction_;
  }
  Eigen::Isometry3d up = back;
  up.translation().z() = std::max(travel_z_m(R_world_palm_, R_world_palm_), back.translation().z());
  references.emplace_back(back);
  references.emplace_back(up);
  if (kind_ == Kind::plunge)
    for (std::size_t k = references.size() - 3; k < references.size(); ++k)
      references[k].rest_posture = kinematics_.plunge_posture;
  const std::size_t up_index = references.size() - 1;
  if (plan_touch(t_s, up, references))  // up as high as the next touch's travel height, so that the hand turns only there
    references[up_index].T_world_palm.translation().z() =
        std::max(up.translation().z(), references[up_index + 1].T_world_palm.translation().z());
  references_given_ += static_cast<int>(references.size());
  return references;
}

}  // namespace palpate::experiment
