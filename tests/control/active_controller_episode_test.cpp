// The active controller in a cup, end to end through experiment::explore: a short
// entry into cup1 (3 s: the fingertips start 2 cm above the rim and descend
// at the scenes' 0.02 m/s until every non-thumb finger touches) makes
// several contacts without jamming, below the control issue's 1.5 N. The
// highest force comes when a distal link, pushed toward the wall, lands on
// the rim's rounded edge: 1.3 N with the skin's compliance, 2.0 N with rigid
// contacts, where the link is stopped within one step (a link jammed by the
// arm gave 50–185 N).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/arm_hand_scene.hpp"
#include "support/scratch_dir.hpp"

namespace {

using namespace palpate;

std::string cup_scene() {
  const std::string data = PALPATE_DATA_DIR;
  return palpate::testing::arm_hand_robot_yaml("[-0.6, 0, 0.5]") +
         "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6,\n"
         "  index_joint_1: 0.25, index_joint_2: 0.25, index_joint_3: 0.25,\n"
         "  middle_joint_1: 0.25, middle_joint_2: 0.25, middle_joint_3: 0.25,\n"
         "  ring_joint_1: 0.25, ring_joint_2: 0.25, ring_joint_3: 0.25, thumb_joint_0: 0.3}\n"
         "object: {mesh: " + data + "/objects/cup1.ply, pose: {xyz: [0, 0, 0]}}\n"
         "controller: {name: active, parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300,\n"
         "  arm_rotational_stiffness_N_m_rad: 200, arm_rotational_damping_N_m_s_rad: 15, arm_speed_m_s: 0.02}}\n"
         "references:\n"
         "  - {xyz: [-0.012, 0, 0.25], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [-0.012, 0, 0.175], rpy: [3.14159265, 0, 0],\n"
         "     until_touching: [index_link_0, middle_link_0, ring_link_0]}\n"
         "duration_s: 3\n"
         "friction: 0.4\n";
}

TEST(ActiveControllerEpisode, EntersCupWithSeveralContactsWithoutJamming) {
  const std::filesystem::path dir = palpate::testing::fresh_dir("active_cup");
  const experiment::Scene scene = experiment::parse_scene(cup_scene(), dir / "cup.yaml");
  const experiment::ExploreResult result = experiment::explore(scene, dir / "run", {});
  ASSERT_EQ(result.info.status, "completed") << result.info.error;

  int most_contacts = 0;
  double largest_force_N = 0.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(result.run_dir / "timeseries.csv")) {
    most_contacts = std::max(most_contacts, row.n_contacts);
    largest_force_N = std::max(largest_force_N, row.max_force_N);
  }
  std::printf("most contacts %d, largest force %.3f N\n", most_contacts, largest_force_N);
  EXPECT_GE(most_contacts, 3);
  EXPECT_LT(largest_force_N, 1.5);
}

// Exp 2's held arm turns the hand 90° about the vertical and is then on the
// turned frame, so the lift starts as soon as the turn is done (7.9 s at
// 0.2 rad/s), not at the 15 s timeout. The arm's posture term once held
// the palm 11 mm off it.
TEST(ActiveControllerEpisode, HeldArmTurnsThePalmOntoItsReference) {
  const std::filesystem::path dir = palpate::testing::fresh_dir("active_turn");
  const std::string data = PALPATE_DATA_DIR;
  const std::string yaml =
      palpate::testing::arm_hand_robot_yaml("[-0.6, 0, 0.5]") +
      "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6}\n"
      "object: {mesh: " + data + "/objects/cup1.ply, pose: {xyz: [1.0, 1.0, 0]}}\n"
      "controller: {name: active, parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300,\n"
      "  arm_rotational_stiffness_N_m_rad: 200, arm_rotational_damping_N_m_s_rad: 15}}\n"
      "references:\n"
      "  - {xyz: [-0.012, 0, 0.25], rpy: [3.14159265, 0, 0]}\n"
      "  - {xyz: [0, -0.012, 0.25], rpy: [3.14159265, 0, 1.5707963]}\n"
      "  - {xyz: [0, -0.012, 0.30], rpy: [3.14159265, 0, 1.5707963]}\n"
      "duration_s: 10\n";
  const experiment::Scene scene = experiment::parse_scene(yaml, dir / "turn.yaml");
  const experiment::ExploreResult result = experiment::explore(scene, dir / "run", {});
  ASSERT_EQ(result.info.status, "completed") << result.info.error;

  double lift_starts_s = -1.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(result.run_dir / "timeseries.csv")) {
    if (row.reference_index == 2 && lift_starts_s < 0) lift_starts_s = row.t_s;
  }
  std::printf("the lift starts at %.3f s\n", lift_starts_s);
  EXPECT_GT(lift_starts_s, 7.8);  // the commanded frame turns 1.57 rad at 0.2 rad/s
  EXPECT_LT(lift_starts_s, 9.0);
}

}  // namespace
