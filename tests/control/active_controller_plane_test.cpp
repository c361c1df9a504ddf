// One fingertip on a plane under the active controller: while the held arm
// slides the hand along the table, the sensed force stays at f_d = 0.5 N.

#include <gtest/gtest.h>


#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/arm_hand_scene.hpp"
#include "support/scratch_dir.hpp"

namespace {

using namespace palpate;

std::string plane_scene() {
  const std::string data = PALPATE_DATA_DIR;
  // Only the middle fingertip is tactile; it is bent so that the table's
  // normal has a lever about its joints (a finger pointing straight along
  // the normal turns torque errors of 1e-3 N·m into 0.1 N). The other
  // fingers are curled out of the way.
  return palpate::testing::arm_hand_robot_yaml("[-0.5, 0, 0.35]") +
         "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6,\n"
         "  index_joint_1: 0.9, index_joint_2: 0.9, index_joint_3: 0.5,\n"
         "  middle_joint_1: 0.6, middle_joint_2: 0.6, middle_joint_3: 0.4,\n"
         "  ring_joint_1: 0.9, ring_joint_2: 0.9, ring_joint_3: 0.5, thumb_joint_0: 0.3}\n"
         "object: {mesh: " + data + "/objects/table-bump.ply, pose: {xyz: [0, 0.05, 0]}}\n"
         "sensor: {tactile_links: [middle_tip]}\n"
         "controller: {name: active, parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300,\n"
         "  arm_rotational_stiffness_N_m_rad: 200, arm_rotational_damping_N_m_s_rad: 15}}\n"
         "references:\n"
         "  - {xyz: [-0.12, 0, 0.16], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [-0.12, 0, 0.132], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [-0.02, 0, 0.132], rpy: [3.14159265, 0, 0]}\n"
         "duration_s: 6\n"
         "friction: 0.4\n";
}

TEST(ActiveControllerPlane, FingertipHoldsTheDesiredForceWhileSliding) {
  const std::filesystem::path dir = palpate::testing::fresh_dir("active_plane");
  const experiment::Scene scene = experiment::parse_scene(plane_scene(), dir / "plane.yaml");
  const experiment::ExploreResult result = experiment::explore(scene, dir / "run", {});
  ASSERT_EQ(result.info.status, "completed") << result.info.error;

  int sliding_steps = 0, in_contact = 0;
  double force_sum = 0.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(result.run_dir / "timeseries.csv")) {
    if (row.reference_index != 2 || row.t_s < 2.0 || row.t_s > 5.5) continue;  // the slide, once settled
    ++sliding_steps;
    if (row.n_contacts == 1) {
      ++in_contact;
      force_sum += row.max_force_N;
    }
  }
  ASSERT_GT(sliding_steps, 3000);
  // The contact drops out for single steps about every 60 ms (1.2 mm of
  // sliding) as the tip crosses mesh edges; it is there for the rest.
  EXPECT_GE(in_contact, 0.9 * sliding_steps);
  EXPECT_NEAR(force_sum / in_contact, 0.5, 0.05);
}

}  // namespace
