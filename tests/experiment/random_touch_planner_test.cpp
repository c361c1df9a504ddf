// The random touch planner without any world or object (it is given none):
// each touch is above, down until touching, a press, a stroke, and (from the
// second on) a lift; approaches lie over the region's top face, palm down, reachable;
// the draws repeat for a seed; a region out of the arm's reach gives no touch.

#include "palpate/experiment/random_touch_planner.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "palpate/core/option_check.hpp"
#include "palpate/experiment/scene.hpp"
#include "palpate/sim/hand_layout.hpp"

namespace palpate::experiment {
namespace {

const std::filesystem::path kScene = std::filesystem::path(PALPATE_DATA_DIR) / "scenes/explore-table-random.yaml";

class RandomTouchPlannerTest : public ::testing::Test {
 protected:
  RandomTouchPlanner planner(std::uint64_t seed, const Scene::Region& region) const {
    std::vector<int> tactile_links;
    for (const geometry::LinkPrimitive& surface : layout.tactile_surfaces) tactile_links.push_back(surface.link);
    return RandomTouchPlanner(region, TouchKinematics{robot, scene.T_world_base, layout.palm_link, layout.first_hand_dof, q},
                              tactile_links, seed);
  }
  Scene scene = load_scene(kScene);
  sim::RobotModel robot = build_scene_robot(scene);
  Eigen::VectorXd q = initial_posture(scene, robot);
  control::HandArmLayout layout = sim::hand_arm_layout(robot, q, 1e-3);
  Scene::Region region = *scene.exploration->region;
};

TEST_F(RandomTouchPlannerTest, ATouchComesDownPalmFirstOverTheRegionAndStrokesAtTheTouchedHeight) {
  RandomTouchPlanner touches = planner(1, region);
  const std::vector<control::ArmReference> first = touches.first_references();
  ASSERT_EQ(first.size(), 4u);
  const Eigen::Vector3d above = first[0].T_world_palm.translation(), down = first[1].T_world_palm.translation(),
                        pressed = first[2].T_world_palm.translation(), stroke = first[3].T_world_palm.translation();
  const Eigen::Vector3d low = region.center_m - region.size_m / 2, high = region.center_m + region.size_m / 2;
  // The fingers reach forward of the palm: the hand's centre, not the palm, is over the region.
  EXPECT_GT(touches.p_palm_hand_center().head<2>().norm(), 0.03);
  const Eigen::Vector3d hand_center = first[0].T_world_palm * touches.p_palm_hand_center();
  EXPECT_GE(hand_center.x(), low.x());
  EXPECT_LE(hand_center.x(), high.x());
  EXPECT_GE(hand_center.y(), low.y());
  EXPECT_LE(hand_center.y(), high.y());
  // The hand (about 14 cm beyond the palm, fingers bent) is clear of the region's top.
  EXPECT_GT(above.z() - high.z(), 0.12);
  EXPECT_LT(above.z() - high.z(), 0.2);
  EXPECT_NEAR(first[0].T_world_palm.linear().col(2).z(), -1.0, 1e-12) << "palm down";
  // Straight down to the floor (the hand's reach above it), ending on the first touch.
  EXPECT_NEAR((down - above).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(above.z() - down.z(), region.size_m.z() + TouchOptions{}.clearance_m, 1e-12);
  ASSERT_EQ(first[1].until_touching.size(), 1u);
  EXPECT_EQ(first[1].until_touching[0].size(), layout.tactile_surfaces.size()) << "any tactile link ends it";
  EXPECT_TRUE(first[2].until_touching.empty());
  EXPECT_TRUE(first[3].until_touching.empty());
  // Planned below the floor: the arm task shifts the press and the stroke up to where the descent touched.
  EXPECT_NEAR((pressed - down).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(down.z() - pressed.z(), TouchOptions{}.press_m, 1e-12);
  EXPECT_NEAR(stroke.z(), pressed.z(), 1e-12);
  EXPECT_NEAR((stroke - pressed).norm(), TouchOptions{}.stroke_m, 1e-12);
  ASSERT_EQ(touches.approaches().size(), 1u);
  EXPECT_EQ(touches.approaches()[0].outcome, "unfinished");
  EXPECT_EQ(touches.touches(), 1);

  // The descent (reference 1) touched; the next touch opens with a lift straight up.
  touches.reference_ended(1, control::ReferenceEnd::touched, 1.0);
  EXPECT_EQ(touches.approaches()[0].outcome, "touched");
  Eigen::Isometry3d T_world_palm = first[3].T_world_palm;
  T_world_palm.translation().z() += 0.03;
  const std::vector<control::ArmReference> next = touches.next_references(2.0, T_world_palm);
  ASSERT_EQ(next.size(), 5u);
  EXPECT_NEAR((next[0].T_world_palm.translation() - T_world_palm.translation()).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(next[0].T_world_palm.translation().z(), above.z(), 1e-12);
  EXPECT_EQ(touches.touches(), 2);
  // Its descent is reference 4 + 2 = 6; a descent that reached the floor touched nothing.
  touches.reference_ended(5, control::ReferenceEnd::touched, 3.0);
  EXPECT_EQ(touches.approaches().back().outcome, "unfinished") << "the lift is not the descent";
  touches.reference_ended(6, control::ReferenceEnd::arrived, 3.0);
  EXPECT_EQ(touches.approaches().back().outcome, "no_contact");
  EXPECT_DOUBLE_EQ(touches.approaches().back().t_s, 2.0);
}

TEST_F(RandomTouchPlannerTest, TheDrawsRepeatForASeedAndDifferAcrossSeeds) {
  RandomTouchPlanner a = planner(7, region), b = planner(7, region), c = planner(8, region);
  const auto first_a = a.first_references(), first_b = b.first_references(), first_c = c.first_references();
  ASSERT_FALSE(first_a.empty());
  EXPECT_TRUE(first_a[0].T_world_palm.isApprox(first_b[0].T_world_palm, 0.0));
  EXPECT_FALSE(first_a[0].T_world_palm.translation().isApprox(first_c[0].T_world_palm.translation(), 1e-6));
}

TEST_F(RandomTouchPlannerTest, ARegionOutOfReachGivesNoTouchAndRecordsEveryDrawUnreachable) {
  Scene::Region far = region;
  far.center_m.x() += 3.0;
  RandomTouchPlanner touches = planner(1, far);
  EXPECT_TRUE(touches.first_references().empty());
  ASSERT_EQ(touches.approaches().size(), static_cast<std::size_t>(TouchOptions{}.max_draws));
  for (const Approach& approach : touches.approaches()) EXPECT_EQ(approach.outcome, "unreachable");
  EXPECT_EQ(touches.touches(), 0);
}

TEST_F(RandomTouchPlannerTest, BadOptionsNameTheirField) {
  TouchOptions options;
  options.stroke_m = -0.01;
  EXPECT_THROW(
      {
        try {
          RandomTouchPlanner(region, TouchKinematics{robot, scene.T_world_base, layout.palm_link, layout.first_hand_dof, q},
                             {}, 1, options);
        } catch (const core::OptionError& error) {
          EXPECT_EQ(error.name(), "TouchOptions::stroke_m");
          throw;
        }
      },
      core::OptionError);
}

}  // namespace
}  // namespace palpate::experiment
