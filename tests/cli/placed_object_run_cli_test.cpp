// The whole path on a moved object: palpate explore of cup1 placed off the
// origin and turned, then palpate evaluate and reconstruct --occupancy of that
// run, which place the ground truth with the pose run.json records.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/arm_hand_scene.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

TEST(PlacedObjectRunCli, ScoresAMovedCupWhereTheRunPutIt) {
  const fs::path dir = palpate::testing::fresh_dir("placed_object_run_cli");
  const std::string data = PALPATE_DATA_DIR;
  // cup1 at (0.02, -0.01), turned 0.5 rad; the hand enters along its axis
  // (fingertips from 2 mm above the rim to 4 cm below it in 3 s).
  std::ofstream(dir / "scene.yaml")
      << palpate::testing::arm_hand_robot_yaml("[-0.6, 0, 0.5]")
      << "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6, index_joint_1: 0.25, index_joint_2: 0.25,\n"
         "  index_joint_3: 0.25, middle_joint_1: 0.25, middle_joint_2: 0.25, middle_joint_3: 0.25,\n"
         "  ring_joint_1: 0.25, ring_joint_2: 0.25, ring_joint_3: 0.25, thumb_joint_0: 0.3}\n"
         "object: {mesh: " << data << "/objects/cup1.ply, pose: {xyz: [0.02, -0.01, 0], rpy: [0, 0, 0.5]}}\n"
         "controller: {name: active, parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300}}\n"
         "references:\n"
         "  - {xyz: [0.008, -0.01, 0.24], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [0.008, -0.01, 0.20], rpy: [3.14159265, 0, 0]}\n"
         "duration_s: 3\n";
  const fs::path run = dir / "run";
  auto result = palpate::testing::run_palpate("explore " + quoted(dir / "scene.yaml") + " --out " + quoted(run), dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;

  const fs::path metrics = dir / "metrics.json";
  result = palpate::testing::run_palpate("evaluate --gt " + quoted(fs::path(data) / "objects/cup1.yaml") +
                                             " --region inside --samples 20000 --cloud " +
                                             quoted(run / "tactile.pcd") + " --out " + quoted(metrics),
                                         dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json m = nlohmann::json::parse(palpate::testing::read_text(metrics));
  ASSERT_GT(m["inputs"]["cloud_samples"].get<long>(), 100);
  // Contacts lie on the placed cup's surface; against the unplaced cup they
  // would be about 2 cm off.
  EXPECT_LT(m["accuracy"]["mean"].get<double>(), 5e-4);
  EXPECT_GT(m["coverage"]["0.010"].get<double>(), 0.0);
  EXPECT_EQ(m["inputs"]["object_pose"]["from"], (run / "run.json").string());

  result = palpate::testing::run_palpate(
      "reconstruct --occupancy " + quoted(run) + " --gt " + quoted(fs::path(data) / "objects/cup1.yaml"), dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::size_t at = result.out.find("box of the ground truth [");
  ASSERT_NE(at, std::string::npos) << result.out;
  double lo[3], hi[3];
  ASSERT_EQ(std::sscanf(result.out.c_str() + at, "box of the ground truth [%lf %lf %lf] to [%lf %lf %lf]", &lo[0],
                        &lo[1], &lo[2], &hi[0], &hi[1], &hi[2]),
            6)
      << result.out;
  // The cup's outer radius is 0.080 m: its box is centred on (0.02, -0.01).
  EXPECT_NEAR(0.5 * (lo[0] + hi[0]), 0.02, 1e-3);
  EXPECT_NEAR(0.5 * (lo[1] + hi[1]), -0.01, 1e-3);
  EXPECT_NEAR(hi[0] - lo[0], 0.16, 2e-3);
}

}  // namespace
