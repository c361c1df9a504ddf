// The touch planners without any world or object (they are given none):
// each touch is over, entry, along the approach until touching, a press, a
// stroke along the surface felt that ends where it runs off it, and (from the second on) a back-off and a
// rise; approaches run
// into the region within the tilt allowed, reachable; the draws repeat for a
// seed; a region out of the arm's reach gives no touch, and a line past it
// ends a press short of where the arm can follow; next-best-touch goes
// where its map holds no felt surface, and chooses fewer plunges where they
// feel nothing. A plunge comes down with the hand closed until its front
// meets a floor, opens there, turns about its approach when it touches
// something and the arm reaches the turn, and rises turning back. A side
// touch comes level with the palm's face leading, from an entry that keeps
// the whole hand beside the box on its way down, and strokes up the side felt.

#include "palpate/experiment/touch_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "palpate/core/option_check.hpp"
#include "palpate/experiment/revealed_voxels.hpp"
#include "palpate/experiment/scene.hpp"
#include "palpate/geometry/primitive_shape.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"

namespace palpate::experiment {
namespace {

const std::filesystem::path kScene = std::filesystem::path(PALPATE_DATA_DIR) / "scenes/explore-table-random.yaml";

class TouchPlannerTest : public ::testing::Test {
 protected:
  TouchPlanner planner(TouchChoice choice, std::uint64_t seed, const Scene::Region& region,
                       const TouchOptions& options = {}, const Eigen::VectorXd& plunge_posture = {}) const {
    return TouchPlanner(choice, region,
                        TouchKinematics{robot, scene.T_world_base, layout.palm_link, layout.first_hand_dof, q, plunge_posture},
                        tactile_links(), seed, options);
  }
  std::vector<int> tactile_links() const {
    std::vector<int> links;
    for (const geometry::LinkPrimitive& surface : layout.tactile_surfaces) links.push_back(surface.link);
    return links;
  }
  /// The seed posture with index and ring turned toward the middle finger.
  Eigen::VectorXd closed_row() const {
    Eigen::VectorXd closed = q;
    for (int d = 0; d < robot.num_dofs(); ++d) {
      if (robot.dof_joint(d).name == "index_joint_0") closed[d] = -0.45;
      if (robot.dof_joint(d).name == "ring_joint_0") closed[d] = 0.45;
    }
    return closed;
  }
  /// A step in which one tactile link presses a wall (its normal across the
  /// world's z unless given), every link far from the region.
  void feel_wall(TouchPlanner& touches, double t_s, const Eigen::Vector3d& normal = Eigen::Vector3d::UnitX()) const {
    std::vector<core::Contact> felt(1);
    felt[0].link = tactile_links().front();
    felt[0].force_N = 0.5;
    felt[0].normal = normal;
    touches.record({t_s, felt, std::vector<Eigen::Isometry3d>(robot.links.size(), Eigen::Isometry3d(Eigen::Translation3d(10, 10, 10))), -1});
  }
  /// The corners of the hand's collision shapes' boxes in the palm frame at
  /// the seed posture, as the planner measures them.
  std::vector<Eigen::Vector3d> hand_corners() const {
    sim::MultibodyDynamics dynamics(robot, scene.T_world_base, Eigen::Vector3d::Zero());
    dynamics.set_state(q, Eigen::VectorXd::Zero(q.size()));
    const Eigen::Isometry3d T_palm_world = dynamics.link_pose(layout.palm_link).inverse();
    std::vector<Eigen::Vector3d> p_palm_corners;
    for (const geometry::LinkPrimitive& primitive : sim::hand_primitives(robot)) {
      const Eigen::Isometry3d T_palm_shape = T_palm_world * dynamics.link_pose(primitive.link) * primitive.T_link_shape;
      const Eigen::Vector3d half = geometry::half_extents(primitive.shape);
      for (int corner = 0; corner < 8; ++corner)
        p_palm_corners.push_back(T_palm_shape * Eigen::Vector3d((corner & 1 ? 1 : -1) * half.x(),
                                                                (corner & 2 ? 1 : -1) * half.y(),
                                                                (corner & 4 ? 1 : -1) * half.z()));
    }
    return p_palm_corners;
  }
  Scene scene = load_scene(kScene);
  sim::RobotModel robot = build_scene_robot(scene);
  Eigen::VectorXd q = initial_posture(scene, robot);
  control::HandArmLayout layout = sim::hand_arm_layout(robot, q, 1e-3);
  Scene::Region region = *scene.exploration->region;
  Eigen::AlignedBox3d box{region.center_m - region.size_m / 2, region.center_m + region.size_m / 2};
  /// Side touches only, in a region as tall as a box on the table, so that
  /// the hand fits beside it.
  TouchOptions sides = [] {
    TouchOptions options;
    options.side_fraction = 1.0;
    return options;
  }();
  Scene::Region tall = [this] {
    Scene::Region taller = region;
    taller.size_m.z() = 0.14;
    taller.center_m.z() = 0.07;
    return taller;
  }();
  Eigen::AlignedBox3d tall_box{tall.center_m - tall.size_m / 2, tall.center_m + tall.size_m / 2};
};

TEST_F(TouchPlannerTest, ATouchComesDownPalmFirstOverTheRegionPressesAndStrokesAlongTheSurfaceFelt) {
  TouchOptions straight;
  straight.max_tilt_rad = 0.0;
  straight.side_fraction = 0.0;
  straight.stroke_m = 0.5;  // longer than the region: the region ends the stroke
  TouchPlanner touches = planner(TouchChoice::random, 1, region, straight);
  const std::vector<control::ArmReference> first = touches.first_references();
  ASSERT_EQ(first.size(), 4u);
  const Eigen::Vector3d over = first[0].T_world_palm.translation(), entry = first[1].T_world_palm.translation(),
                        down = first[2].T_world_palm.translation(), pressed = first[3].T_world_palm.translation();
  // The fingers reach forward of the palm: the hand's centre, not the palm, is over the region.
  EXPECT_GT(touches.p_palm_hand_center().head<2>().norm(), 0.03);
  const Eigen::Vector3d hand_center = first[1].T_world_palm * touches.p_palm_hand_center();
  EXPECT_GE(hand_center.x(), box.min().x());
  EXPECT_LE(hand_center.x(), box.max().x());
  EXPECT_GE(hand_center.y(), box.min().y());
  EXPECT_LE(hand_center.y(), box.max().y());
  // Over at the travel height, the hand (about 14 cm beyond the palm,
  // fingers bent) clear of the region's top at the entry.
  const Eigen::Matrix3d& R = first[0].T_world_palm.linear();
  EXPECT_GE(over.z(), touches.travel_z_m(R, R) - 1e-12);
  EXPECT_NEAR((over - entry).head<2>().norm(), 0.0, 1e-12);
  EXPECT_GT(entry.z() - box.max().z(), 0.12);
  EXPECT_LT(entry.z() - box.max().z(), 0.2);
  EXPECT_GE(over.z(), entry.z());
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(first[k].T_world_palm.linear().col(2).z(), -1.0, 1e-12) << "palm down";
  // Straight down to the floor, slower than the travel, ending on the first touch.
  EXPECT_NEAR((down - entry).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(entry.z() - down.z(), region.size_m.z() + TouchOptions{}.clearance_m, 1e-12);
  ASSERT_EQ(first[2].until_touching.size(), 1u);
  EXPECT_EQ(first[2].until_touching[0].size(), layout.tactile_surfaces.size()) << "any tactile link ends it";
  for (const int k : {0, 1, 3}) EXPECT_TRUE(first[k].until_touching.empty());
  EXPECT_EQ(first[0].speed_fraction, 1.0);
  EXPECT_EQ(first[2].speed_fraction, TouchOptions{}.descent_speed_fraction);
  EXPECT_EQ(first[3].speed_fraction, TouchOptions{}.press_speed_fraction);
  // Planned below the floor: the arm task shifts the press to where the descent touched.
  EXPECT_NEAR((pressed - down).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(down.z() - pressed.z(), TouchOptions{}.press_m, 1e-12);
  // Draws the arm cannot reach come first, if any (how many depends on the
  // inverse kinematics' round-off), then the touch made.
  ASSERT_GE(touches.approaches().size(), 1u);
  const std::size_t made = touches.approaches().size() - 1;
  for (std::size_t k = 0; k < made; ++k) EXPECT_EQ(touches.approaches()[k].outcome, "unreachable");
  EXPECT_EQ(touches.approaches()[made].outcome, "unfinished");
  EXPECT_FALSE(touches.approaches()[made].score) << "random scores nothing";
  EXPECT_EQ(touches.touches(), 1);

  // The descent (reference 2) touched; the press ends on a surface felt
  // sloping 0.3 rad about the palm's y: the stroke pulls the hand back
  // (against its fingers, the palm's x) along that slope.
  touches.reference_ended(2, control::ReferenceEnd::touched, 1.0);
  EXPECT_EQ(touches.approaches()[made].outcome, "touched");
  const Eigen::Vector3d normal = Eigen::AngleAxisd(0.3, R.col(1)) * Eigen::Vector3d::UnitZ();
  std::vector<core::Contact> felt(1);
  felt[0].link = layout.tactile_surfaces.front().link;
  felt[0].force_N = 0.5;
  felt[0].normal = normal;
  // The links far from the region: these steps sweep none of it.
  const std::vector<Eigen::Isometry3d> T_world_link(robot.links.size(),
                                                    Eigen::Isometry3d(Eigen::Translation3d(10.0, 10.0, 10.0)));
  touches.record({1.5, felt, T_world_link, -1});
  Eigen::Isometry3d T_world_palm = first[3].T_world_palm;
  T_world_palm.translation().z() = down.z() - 0.01;
  const std::vector<control::ArmReference> stroke = touches.next_references(2.0, T_world_palm);
  ASSERT_EQ(stroke.size(), 1u);
  const Eigen::Vector3d along = stroke[0].T_world_palm.translation() - T_world_palm.translation();
  // Until the hand's centre leaves the region, from where the press left it.
  EXPECT_LT(along.norm(), straight.stroke_m);
  EXPECT_GT(along.norm(), 0.05);
  const Eigen::Vector3d center_end = stroke[0].T_world_palm * touches.p_palm_hand_center();
  const Eigen::Vector2d to_min = center_end.head<2>() - box.min().head<2>();
  const Eigen::Vector2d to_max = box.max().head<2>() - center_end.head<2>();
  EXPECT_GE(std::min(to_min.minCoeff(), to_max.minCoeff()), -1e-9) << "still over the region";
  EXPECT_LT(std::min(to_min.minCoeff(), to_max.minCoeff()), 0.02) << "at its edge";
  EXPECT_NEAR(along.dot(normal), 0.0, 1e-12) << "along the surface";
  EXPECT_GT(along.normalized().dot(-R.col(0)), 0.9) << "the fingertips trail";
  EXPECT_TRUE(stroke[0].T_world_palm.linear().isApprox(R, 1e-12));
  EXPECT_EQ(stroke[0].ends_off_contact_m, straight.stroke_off_contact_m) << "it ends where it runs off the surface";
  for (const int k : {0, 1, 2, 3}) EXPECT_TRUE(std::isinf(first[k].ends_off_contact_m)) << "the touch's way down does not";

  // Then a back-off out of the box and a rise open the next touch.
  T_world_palm.translation() = stroke[0].T_world_palm.translation();
  const std::vector<control::ArmReference> next = touches.next_references(4.0, T_world_palm);
  ASSERT_EQ(next.size(), 6u);
  // Straight back up the line until the hand is as clear of the box as at the entry.
  EXPECT_NEAR((next[0].T_world_palm.translation() - T_world_palm.translation()).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(next[0].T_world_palm.translation().z(), entry.z(), 1e-9);
  // Up to the travel height of the turn to the next touch, then over to its entry at that height.
  EXPECT_GE(next[1].T_world_palm.translation().z(),
            touches.travel_z_m(next[1].T_world_palm.linear(), next[2].T_world_palm.linear()) - 1e-12);
  EXPECT_NEAR(next[1].T_world_palm.translation().z(), next[2].T_world_palm.translation().z(), 1e-12);
  EXPECT_EQ(touches.touches(), 2);
  // Its descent is reference 4 + 1 + 2 + 2 = 9; a descent that reached the floor touched nothing.
  touches.reference_ended(8, control::ReferenceEnd::arrived, 5.0);
  EXPECT_EQ(touches.approaches().back().outcome, "unfinished") << "the entry is not the descent";
  touches.reference_ended(9, control::ReferenceEnd::arrived, 5.0);
  EXPECT_EQ(touches.approaches().back().outcome, "no_contact");
  EXPECT_DOUBLE_EQ(touches.approaches().back().t_s, 4.0);
  // A press that ends with nothing felt has no stroke: the next touch follows.
  touches.record({5.5, {}, T_world_link, -1});
  EXPECT_EQ(touches.next_references(6.0, next[5].T_world_palm).size(), 6u);
}

TEST_F(TouchPlannerTest, APlungeComesDownClosedUntilItsFrontMeetsAFloorOpensTurnsAndRisesAtStrokeSpeed) {
  TouchOptions plunging;
  plunging.plunge_fraction = 1.0;
  const Eigen::VectorXd closed = closed_row();
  TouchPlanner touches = planner(TouchChoice::random, 1, region, plunging, closed);
  const std::vector<control::ArmReference> first = touches.first_references();
  // Over, entry, the descent (nothing swept yet: all of it slow) and the opening.
  ASSERT_EQ(first.size(), 4u);
  EXPECT_EQ(touches.approaches().back().kind, "plunge");
  for (const control::ArmReference& reference : first)
    EXPECT_NEAR(reference.T_world_palm.linear().col(2).z(), -1.0, 1e-12) << "straight down";
  const Eigen::Vector3d entry = first[1].T_world_palm.translation(), down = first[2].T_world_palm.translation();
  EXPECT_NEAR((down - entry).head<2>().norm(), 0.0, 1e-12);
  EXPECT_GT(entry.z() - down.z(), region.size_m.z());
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(first[k].rest_posture.isApprox(closed)) << "closed down to the touch";
  // The descent goes on past walls and rims: it ends on a surface facing up
  // at the closed hand's front, some 15 cm beyond the palm.
  EXPECT_TRUE(first[2].until_facing.isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_GT(first[2].p_palm_front.z(), 0.12);
  EXPECT_GT(first[2].front_depth_m, 0.0);
  EXPECT_LT(first[2].front_depth_m, 0.05);
  // It opens (to the layout's rest posture) where it touched (the arm task
  // shifts the frame there), and waits.
  EXPECT_EQ(first[3].rest_posture.size(), 0);
  EXPECT_DOUBLE_EQ(first[3].wait_s, plunging.plunge_open_s);
  EXPECT_TRUE(first[3].T_world_palm.isApprox(first[2].T_world_palm, 1e-12));

  touches.reference_ended(2, control::ReferenceEnd::touched, 3.0);
  EXPECT_EQ(touches.approaches().back().outcome, "touched");
  // The open hand touches a wall: it turns about the approach through the
  // closed hand's front, which stays where it is, toward the middle of the
  // yaws drawn, from where the opening left the palm.
  feel_wall(touches, 4.0);
  Eigen::Isometry3d opened = first[3].T_world_palm;
  opened.translation().z() = box.min().z() + 0.12;
  const std::vector<control::ArmReference> turn = touches.next_references(4.5, opened);
  ASSERT_EQ(turn.size(), 1u);
  const Eigen::Isometry3d& turned = turn[0].T_world_palm;
  EXPECT_EQ(turn[0].rest_posture.size(), 0);
  EXPECT_TRUE(turn[0].ends_on_retreat);
  EXPECT_DOUBLE_EQ(turn[0].speed_fraction, plunging.plunge_turn_speed_fraction);
  const Eigen::AngleAxisd turning(turned.linear() * opened.linear().transpose());
  EXPECT_NEAR(turning.angle(), plunging.plunge_turn_rad, 1e-9);
  EXPECT_NEAR(std::abs(turning.axis().z()), 1.0, 1e-9);
  EXPECT_NEAR((turned * first[2].p_palm_front - opened * first[2].p_palm_front).norm(), 0.0, 1e-9);
  const auto yaw = [](const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); };
  EXPECT_LT(std::abs(yaw(turned.linear())), std::max(std::abs(yaw(opened.linear())), plunging.plunge_turn_rad) + 1e-9);

  // No stroke: the rise back up the line, open, at the stroke's speed, to
  // 3 cm short of leaving the box, turning back to the descent's
  // orientation about the front; there the hand closes (a finger sprung out
  // over a rim would hook it), and leaves closed.
  const std::vector<control::ArmReference> next = touches.next_references(5.0, turned);
  ASSERT_GE(next.size(), 8u);
  EXPECT_TRUE(next[0].T_world_palm.linear().isApprox(opened.linear(), 1e-12));
  EXPECT_NEAR((next[0].T_world_palm * first[2].p_palm_front - turned * first[2].p_palm_front).head<2>().norm(), 0.0,
              1e-9);
  for (int k = 1; k < 3; ++k) {
    EXPECT_NEAR((next[k].T_world_palm.translation() - next[0].T_world_palm.translation()).head<2>().norm(), 0.0, 1e-12);
    EXPECT_TRUE(next[k].T_world_palm.linear().isApprox(opened.linear(), 1e-12)) << k;
  }
  EXPECT_EQ(next[0].rest_posture.size(), 0);
  EXPECT_DOUBLE_EQ(next[0].speed_fraction, plunging.stroke_speed_fraction);
  // As clear of the box as the entry, by the open hand's reach (within a centimetre of the closed one's).
  EXPECT_NEAR(next[2].T_world_palm.translation().z(), entry.z(), 0.01);
  EXPECT_NEAR(next[2].T_world_palm.translation().z() - next[0].T_world_palm.translation().z(),
              TouchOptions{}.clearance_m + 0.03, 1e-9);
  EXPECT_TRUE(next[1].T_world_palm.isApprox(next[0].T_world_palm, 1e-12));
  EXPECT_TRUE(next[1].rest_posture.isApprox(closed));
  EXPECT_GT(next[1].wait_s, 0.0);
  for (int k = 1; k < 4; ++k) EXPECT_TRUE(next[k].rest_posture.isApprox(closed)) << k;
  EXPECT_DOUBLE_EQ(next[3].speed_fraction, 1.0);
  EXPECT_TRUE(next[4].rest_posture.isApprox(closed)) << "the next plunge's travel, closed";
}

TEST_F(TouchPlannerTest, APlungeDoesNotTurnWhereItsOpenHandTouchesNothingOrWhereNoTurnIsReachable) {
  TouchOptions plunging;
  plunging.plunge_fraction = 1.0;
  // Nothing felt where the opening ends: straight to the rise, unturned.
  {
    TouchPlanner touches = planner(TouchChoice::random, 1, region, plunging, closed_row());
    const std::vector<control::ArmReference> first = touches.first_references();
    ASSERT_EQ(first.size(), 4u);
    const std::vector<control::ArmReference> next = touches.next_references(5.0, first[3].T_world_palm);
    ASSERT_GE(next.size(), 8u);
    EXPECT_TRUE(next[0].T_world_palm.linear().isApprox(first[3].T_world_palm.linear(), 1e-12));
  }
  // Felt, but every turned pose out of the arm's reach (the opening ended
  // 1.5 m out): no turn where it opened, none in the rise.
  {
    TouchPlanner touches = planner(TouchChoice::random, 1, region, plunging, closed_row());
    const std::vector<control::ArmReference> first = touches.first_references();
    feel_wall(touches, 4.0);
    Eigen::Isometry3d out_of_reach = first[3].T_world_palm;
    out_of_reach.translation().x() += 1.5;
    const std::vector<control::ArmReference> rise = touches.next_references(4.5, out_of_reach);
    ASSERT_GE(rise.size(), 8u) << "no turn: the rise comes next";
    EXPECT_TRUE(rise[0].T_world_palm.linear().isApprox(first[3].T_world_palm.linear(), 1e-12));
  }
  // Felt, within reach, but no turn asked for (plunge_turn_rad 0).
  {
    TouchOptions unturned = plunging;
    unturned.plunge_turn_rad = 0.0;
    TouchPlanner touches = planner(TouchChoice::random, 1, region, unturned, closed_row());
    const std::vector<control::ArmReference> first = touches.first_references();
    feel_wall(touches, 4.0);
    const std::vector<control::ArmReference> rise = touches.next_references(4.5, first[3].T_world_palm);
    ASSERT_GE(rise.size(), 8u);
    EXPECT_TRUE(rise[0].T_world_palm.linear().isApprox(first[3].T_world_palm.linear(), 1e-12));
  }
}

TEST_F(TouchPlannerTest, TiltedApproachesRunIntoTheRegionAlongThePalmNormal) {
  TouchOptions no_sides;
  no_sides.side_fraction = 0.0;
  TouchPlanner touches = planner(TouchChoice::random, 3, region, no_sides);
  std::vector<control::ArmReference> references = touches.first_references();
  int tilted = 0;
  for (int touch = 0; touch < 12; ++touch) {
    ASSERT_GE(references.size(), 4u);
    const std::size_t at = references.size() - 4;
    const Eigen::Isometry3d& entry = references[at + 1].T_world_palm;
    const Eigen::Isometry3d& bottom = references[at + 2].T_world_palm;
    const Eigen::Vector3d direction = entry.linear().col(2);
    EXPECT_LE(std::acos(std::clamp(-direction.z(), -1.0, 1.0)), TouchOptions{}.max_tilt_rad + 1e-9);
    if (-direction.z() < std::cos(0.1)) ++tilted;
    // The descent runs along the palm's normal, and its line crosses the region.
    const Eigen::Vector3d along = bottom.translation() - entry.translation();
    EXPECT_NEAR(along.normalized().dot(direction), 1.0, 1e-9);
    const Eigen::Vector3d lead = entry * touches.p_palm_hand_center();
    const auto [s_in, s_out] = clip_line_to_box(lead, direction, box);
    EXPECT_LT(s_in, s_out) << "touch " << touch;
    Eigen::Isometry3d at_end = references.back().T_world_palm;
    references = touches.next_references(touch + 1.0, at_end);
  }
  EXPECT_GT(tilted, 3) << "most draws lean";
}

TEST_F(TouchPlannerTest, ASideTouchComesLevelWithThePalmsFaceLeadingPressesAndStrokesUpTheSideFelt) {
  TouchPlanner touches = planner(TouchChoice::random, 1, tall, sides);
  const std::vector<control::ArmReference> first = touches.first_references();
  // Over, entry, the descent (at full speed outside the box, where nothing
  // of the object lies, then slower) and the press.
  ASSERT_GE(first.size(), 4u);
  ASSERT_LE(first.size(), 5u);
  EXPECT_EQ(touches.approaches().back().kind, "side");
  const std::size_t descent = first.size() - 2, press = first.size() - 1;
  const Eigen::Matrix3d& R = first[1].T_world_palm.linear();
  for (const control::ArmReference& reference : first) {
    EXPECT_TRUE(reference.T_world_palm.linear().isApprox(R, 1e-12));
    EXPECT_NEAR(reference.T_world_palm.linear().col(2).z(), -1.0, 1e-12) << "the fingers hang down";
  }
  EXPECT_NEAR(R.col(0).z(), 0.0, 1e-12) << "the palm's face looks level";
  // The fingers curl toward the palm's x: the face's centre is ahead of the palm.
  EXPECT_GT(touches.p_palm_face_center().x(), 0.02);
  const Eigen::Vector3d over = first[0].T_world_palm.translation(), entry = first[1].T_world_palm.translation(),
                        down = first[descent].T_world_palm.translation(), pressed = first[press].T_world_palm.translation();
  // Down beside the region from the travel height, then level along the
  // face's normal into it, until touching, and a press further on.
  EXPECT_NEAR((over - entry).head<2>().norm(), 0.0, 1e-12);
  EXPECT_GE(over.z(), touches.travel_z_m(R, R) - 1e-12);
  EXPECT_NEAR(down.z(), entry.z(), 1e-12);
  EXPECT_NEAR((down - entry).normalized().dot(R.col(0)), 1.0, 1e-9);
  EXPECT_NEAR((pressed - down).norm(), sides.press_m, 1e-12);
  EXPECT_NEAR((pressed - down).normalized().dot(R.col(0)), 1.0, 1e-9);
  ASSERT_EQ(first[descent].until_touching.size(), 1u);
  EXPECT_EQ(first[descent].until_touching[0].size(), layout.tactile_surfaces.size());
  EXPECT_EQ(first[descent].speed_fraction, sides.descent_speed_fraction);
  // The face's centre enters the box from outside it (far enough that the
  // hand's side comes down beside the box too), a clearance over its floor.
  const Eigen::Vector3d face_entry = first[1].T_world_palm * touches.p_palm_face_center();
  const auto [s_in, s_out] = clip_line_to_box(face_entry, R.col(0), tall_box);
  EXPECT_LT(s_in, s_out);
  EXPECT_GT(s_in, sides.clearance_m) << "outside the box";
  EXPECT_GE(face_entry.z(), tall_box.min().z() + sides.clearance_m);

  // The descent touched a side facing the hand: the stroke rises along it,
  // the fingers trailing, until the face's centre reaches the box's top.
  touches.reference_ended(static_cast<int>(descent), control::ReferenceEnd::touched, 1.0);
  EXPECT_EQ(touches.approaches().back().outcome, "touched");
  feel_wall(touches, 1.5, -R.col(0));
  // Where the press left the palm: 5 cm into the box.
  Eigen::Isometry3d T_world_palm = first[1].T_world_palm;
  T_world_palm.translation() += (s_in + 0.05) * R.col(0);
  const std::vector<control::ArmReference> stroke = touches.next_references(2.0, T_world_palm);
  ASSERT_EQ(stroke.size(), 1u);
  const Eigen::Vector3d along = stroke[0].T_world_palm.translation() - T_world_palm.translation();
  EXPECT_NEAR(along.normalized().z(), 1.0, 1e-9);
  const Eigen::Vector3d face_end = stroke[0].T_world_palm * touches.p_palm_face_center();
  EXPECT_LE(face_end.z(), tall_box.max().z() + 1e-9);
  EXPECT_GT(face_end.z(), tall_box.max().z() - 0.02);

  // Then back out level, away from the side, and up to the travel height.
  const std::vector<control::ArmReference> next = touches.next_references(4.0, stroke[0].T_world_palm);
  ASSERT_GE(next.size(), 2u);
  const Eigen::Vector3d back = next[0].T_world_palm.translation() - stroke[0].T_world_palm.translation();
  EXPECT_NEAR(back.z(), 0.0, 1e-12);
  EXPECT_NEAR(back.normalized().dot(-R.col(0)), 1.0, 1e-9);
  EXPECT_GT(next[1].T_world_palm.translation().z(), next[0].T_world_palm.translation().z());
}

TEST_F(TouchPlannerTest, ASideTouchComesDownBesideTheBoxWhateverTheSlantOfItsLine) {
  const std::vector<Eigen::Vector3d> p_palm_corners = hand_corners();
  TouchPlanner touches = planner(TouchChoice::random, 5, tall, sides);
  std::vector<control::ArmReference> references = touches.first_references();
  int slanted = 0;
  for (int touch = 0; touch < 10; ++touch) {
    // Over and entry first; after the first touch, behind its back-off and rise.
    const std::size_t entry = touch == 0 ? 1 : 3;
    ASSERT_GT(references.size(), entry + 2);
    const Eigen::Isometry3d& T_entry = references[entry].T_world_palm;
    const Eigen::Vector3d direction = T_entry.linear().col(0);
    if (std::min(std::abs(direction.x()), std::abs(direction.y())) > std::sin(0.3)) ++slanted;
    // Every corner lower than a clearance over the box's top is a clearance
    // outside its footprint at the entry, and so on the way down to it.
    for (const Eigen::Vector3d& p_palm : p_palm_corners) {
      const Eigen::Vector3d corner = T_entry * p_palm;
      if (corner.z() > tall_box.max().z() + sides.clearance_m) continue;
      const Eigen::Vector2d outside = (tall_box.min().head<2>() - corner.head<2>()).cwiseMax(corner.head<2>() - tall_box.max().head<2>());
      EXPECT_GE(outside.maxCoeff(), sides.clearance_m - 1e-9) << "touch " << touch;
    }
    references = touches.next_references(touch + 1.0, references.back().T_world_palm);
  }
  EXPECT_GE(slanted, 3) << "lines that cross a face at a slant";
}

TEST_F(TouchPlannerTest, ATiltedTouchComesDownToItsEntryWithTheWholeHandOverTheBox) {
  // The hand comes down to the entry at full speed: leaning into its line,
  // its fingers reach below the lead, which alone is a clearance off the box.
  const std::vector<Eigen::Vector3d> p_palm_corners = hand_corners();
  TouchOptions from_above;
  from_above.side_fraction = 0.0;
  TouchPlanner touches = planner(TouchChoice::random, 7, region, from_above);
  std::vector<control::ArmReference> references = touches.first_references();
  Eigen::AlignedBox3d keep_out = box;
  keep_out.min().array() -= from_above.clearance_m - 1e-9;
  keep_out.max().array() += from_above.clearance_m - 1e-9;
  int tilted = 0, lead_deeper = 0;
  for (int touch = 0; touch < 12; ++touch) {
    const std::size_t entry = touch == 0 ? 1 : 3;
    ASSERT_GT(references.size(), entry + 2);
    const Eigen::Isometry3d& T_entry = references[entry].T_world_palm;
    if (-T_entry.linear().col(2).z() < std::cos(0.3)) ++tilted;
    const double lead_z = (T_entry * touches.p_palm_hand_center()).z();
    double lowest_z = lead_z;
    for (const Eigen::Vector3d& p_palm : p_palm_corners) {
      const Eigen::Vector3d corner = T_entry * p_palm;
      lowest_z = std::min(lowest_z, corner.z());
      EXPECT_FALSE(keep_out.contains(corner)) << "touch " << touch << ", corner at " << corner.transpose();
    }
    if (lowest_z < lead_z - from_above.clearance_m) ++lead_deeper;
    references = touches.next_references(touch + 1.0, references.back().T_world_palm);
  }
  EXPECT_GE(tilted, 3);
  EXPECT_GE(lead_deeper, 2) << "touches whose fingers reach a clearance below the lead";
}

TEST_F(TouchPlannerTest, TheDrawsRepeatForASeedAndDifferAcrossSeeds) {
  for (const TouchChoice choice : {TouchChoice::random, TouchChoice::next_best}) {
    TouchPlanner a = planner(choice, 7, region), b = planner(choice, 7, region), c = planner(choice, 8, region);
    const auto first_a = a.first_references(), first_b = b.first_references(), first_c = c.first_references();
    ASSERT_FALSE(first_a.empty());
    EXPECT_TRUE(first_a[1].T_world_palm.isApprox(first_b[1].T_world_palm, 0.0));
    EXPECT_FALSE(first_a[1].T_world_palm.translation().isApprox(first_c[1].T_world_palm.translation(), 1e-6));
  }
}

TEST_F(TouchPlannerTest, ARegionOutOfReachGivesNoTouchAndRecordsEveryDrawUnreachable) {
  Scene::Region far = region;
  far.center_m.x() += 3.0;
  for (const TouchChoice choice : {TouchChoice::random, TouchChoice::next_best}) {
    TouchPlanner touches = planner(choice, 1, far);
    EXPECT_TRUE(touches.first_references().empty());
    const int draws = choice == TouchChoice::random ? TouchOptions{}.max_draws : TouchOptions{}.candidates;
    ASSERT_EQ(touches.approaches().size(), static_cast<std::size_t>(draws));
    for (const RunApproach& approach : touches.approaches()) EXPECT_EQ(approach.outcome, "unreachable");
    EXPECT_EQ(touches.touches(), 0);
  }
}

TEST_F(TouchPlannerTest, ALineRunningPastTheArmsReachEndsAPressShortOfItAndKeepsThePress) {
  // The region reaches far below the floor: the arm cannot follow a line to its bottom.
  Scene::Region deep = region;
  deep.size_m.z() = 1.0;
  deep.center_m.z() = region.center_m.z() + region.size_m.z() / 2.0 - deep.size_m.z() / 2.0;
  TouchOptions straight;
  straight.max_tilt_rad = 0.0;
  straight.side_fraction = 0.0;
  TouchPlanner touches = planner(TouchChoice::random, 1, deep, straight);
  const std::vector<control::ArmReference> first = touches.first_references();
  // Over, entry, (at full speed through swept space,) the descent until touching, the press.
  ASSERT_GE(first.size(), 4u);
  const control::ArmReference& descent = first[first.size() - 2];
  ASSERT_EQ(descent.until_touching.size(), 1u);
  const Eigen::Vector3d entry = first[1].T_world_palm.translation(), down = descent.T_world_palm.translation(),
                        pressed = first.back().T_world_palm.translation();
  EXPECT_LT(entry.z() - down.z(), deep.size_m.z()) << "the descent ends above the region's bottom";
  EXPECT_GT(entry.z() - down.z(), 0.1);
  // Shifted to wherever the descent touches, the press goes on by its whole length.
  EXPECT_NEAR((pressed - down).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(down.z() - pressed.z(), TouchOptions{}.press_m, 1e-12);
}

/// Steps that sweep the hand's shapes through the part of `box` with x below
/// `x_split` above `surface_z` (free), and touch the surface there (felt).
void feel_half(TouchPlanner& planner, const sim::RobotModel& robot, const Eigen::AlignedBox3d& box, double x_split,
               double surface_z) {
  const std::vector<geometry::LinkPrimitive> shapes = sim::hand_primitives(robot);
  std::vector<Eigen::Isometry3d> T_world_link(robot.links.size(), Eigen::Isometry3d::Identity());
  std::vector<core::Contact> contacts(1);
  contacts[0].link = shapes.front().link;
  contacts[0].force_N = 0.5;
  contacts[0].normal = Eigen::Vector3d::UnitZ();
  constexpr double kStep_m = 0.004;
  double t_s = 0.0;
  for (double x = box.min().x(); x < x_split; x += kStep_m)
    for (double y = box.min().y(); y <= box.max().y(); y += kStep_m) {
      for (double z = surface_z + 0.008; z <= box.max().z() + 0.01; z += kStep_m) {
        for (const geometry::LinkPrimitive& shape : shapes)
          T_world_link[static_cast<std::size_t>(shape.link)] =
              Eigen::Translation3d(x, y, z) * shape.T_link_shape.inverse();
        planner.record({t_s += 1e-3, {}, T_world_link, -1});
      }
      contacts[0].position = Eigen::Vector3d(x, y, surface_z);
      planner.record({t_s += 1e-3, contacts, T_world_link, -1});
    }
}

TEST_F(TouchPlannerTest, NextBestTouchGoesWhereNoSurfaceHasBeenFelt) {
  TouchPlanner touches = planner(TouchChoice::next_best, 1, region);
  const double split = region.center_m.x();
  const double surface_z = region.center_m.z();
  feel_half(touches, robot, box, split, surface_z);
  EXPECT_GT(touches.occupied_m3(), 0.0);
  const std::vector<control::ArmReference> first = touches.first_references();
  ASSERT_FALSE(first.empty());
  const RunApproach& chosen = touches.approaches().back();
  ASSERT_TRUE(chosen.score);
  EXPECT_GT(*chosen.score, 0.0);
  // The chosen approach's line meets the surface plane on the unfelt side.
  const Eigen::Vector3d lead = first[1].T_world_palm * touches.p_palm_hand_center();
  const Eigen::Vector3d direction = first[1].T_world_palm.linear().col(2);
  const Eigen::Vector3d on_surface = lead + ((surface_z - lead.z()) / direction.z()) * direction;
  EXPECT_GT(on_surface.x(), split);
  // Every candidate scored worse than the chosen one, or was unreachable.
  for (const RunApproach& approach : touches.approaches()) {
    if (approach.outcome == "unreachable") {
      EXPECT_GE(*approach.score, *chosen.score);
    }
  }
}

TEST_F(TouchPlannerTest, NextBestTouchChoosesFewerPlungesWherePlungesFeelNothing) {
  TouchOptions plunging;
  plunging.plunge_fraction = 0.5;
  plunging.side_fraction = 0.0;  // plunges against touches from above only
  plunging.candidates = 20;
  // Strokes about as long as the region is wide: the touches' expected rays
  // cross about the row of floor each is made to feel.
  plunging.stroke_m = 0.12;
  ASSERT_NEAR(region.size_m.x(), 0.24, 1e-9) << "a floor of 24 x 24 voxels to feel";
  const std::vector<int> links = tactile_links();
  const std::vector<Eigen::Isometry3d> T_world_link(robot.links.size(), Eigen::Isometry3d::Identity());
  // Plunges chosen among the touches after the first few, when every touch
  // feels a new row of the region's floor, or only the touches (not plunges) do.
  const auto late_plunges = [&](bool plunges_feel) {
    TouchPlanner touches = planner(TouchChoice::next_best, 1, region, plunging, closed_row());
    std::vector<control::ArmReference> batch = touches.first_references();
    int index = 0, begun = 0, plunges = 0;
    std::size_t drawn = 0;
    double t_s = 0.0;
    while (!batch.empty() && begun < 24) {
      for (std::size_t k = 0; k < batch.size(); ++k)
        touches.reference_ended(index++, control::ReferenceEnd::arrived, t_s += 0.1);
      if (touches.approaches().size() != drawn) {  // a touch began in this batch
        drawn = touches.approaches().size();
        const bool plunge = touches.approaches().back().kind == "plunge";
        if (++begun > 4 && plunge) ++plunges;
        if (!plunge || plunges_feel) {
          std::vector<core::Contact> row(10);
          for (int c = 0; c < 10; ++c) {
            row[c].link = links.front();
            row[c].force_N = 0.5;
            row[c].normal = Eigen::Vector3d::UnitZ();
            // A voxel of the floor (1 cm, at its centre) no touch has felt before.
            const int voxel = (begun - 1) * 10 + c;
            row[c].position = box.min() + Eigen::Vector3d(0.005 + 0.01 * (voxel % 24), 0.005 + 0.01 * (voxel / 24), 0.015);
            touches.record({t_s += 1e-3, std::span(&row[c], 1), T_world_link, -1});
          }
        }
      }
      batch = touches.next_references(t_s, batch.back().T_world_palm);
    }
    EXPECT_EQ(begun, 24);
    return plunges;
  };
  const int alike = late_plunges(true), plunges_blank = late_plunges(false);
  EXPECT_GT(alike, 0);
  EXPECT_LT(2 * plunges_blank, alike);
}

TEST_F(TouchPlannerTest, ADescentThroughSweptSpaceRunsAtFullSpeedToAVoxelAboveTheFeltSurface) {
  TouchOptions straight;
  straight.max_tilt_rad = 0.0;
  straight.side_fraction = 0.0;
  TouchPlanner touches = planner(TouchChoice::random, 1, region, straight);
  const double surface_z = region.center_m.z();
  feel_half(touches, robot, box, box.max().x() + 0.01, surface_z);
  const std::vector<control::ArmReference> first = touches.first_references();
  ASSERT_EQ(first.size(), 5u);
  EXPECT_EQ(first[2].speed_fraction, 1.0);
  EXPECT_FALSE(first[2].until_touching.empty()) << "a touch there still ends it";
  EXPECT_EQ(first[3].speed_fraction, TouchOptions{}.descent_speed_fraction);
  EXPECT_FALSE(first[3].until_touching.empty());
  const double lead_drop_m = first[1].T_world_palm.translation().z() - first[2].T_world_palm.translation().z();
  EXPECT_GT(lead_drop_m, 0.0);
  // The hand's lowest point stops above the felt surface.
  const double entry_lowest_z = box.max().z() + TouchOptions{}.clearance_m;
  EXPECT_GT(entry_lowest_z - lead_drop_m, surface_z);
}

TEST_F(TouchPlannerTest, BadOptionsNameTheirField) {
  const auto expect_field = [&](TouchOptions options, const std::string& field) {
    try {
      static_cast<void>(planner(TouchChoice::random, 1, region, options));
      ADD_FAILURE() << field << " accepted";
    } catch (const core::OptionError& error) {
      EXPECT_EQ(error.name(), field);
    }
  };
  TouchOptions options;
  options.stroke_m = -0.01;
  expect_field(options, "TouchOptions::stroke_m");
  options = {};
  options.stroke_off_contact_m = 0.0;
  expect_field(options, "TouchOptions::stroke_off_contact_m");
  options = {};
  options.max_tilt_rad = 1.5;
  expect_field(options, "TouchOptions::max_tilt_rad");
  options = {};
  options.candidates = options.max_draws + 1;
  expect_field(options, "TouchOptions::candidates");
  options = {};
  options.map_resolution_m = 0.001;
  expect_field(options, "TouchOptions::map_resolution_m");
}

}  // namespace
}  // namespace palpate::experiment
