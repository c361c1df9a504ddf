// `palpate explore` run as a user would: on bad input, one error line naming
// the scene file and the problem, exit code 2, and no run directory; on good
// input, a run.json that says what was explored where and with what.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "palpate/core/cloud_io.hpp"
#include "palpate/experiment/object_placement.hpp"
#include "support/arm_hand_scene.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

/// A 2 s Exp 2 scene on cup1 with `controller` and `until` as the second
/// reference's until_touching list.
std::string cup_scene(const std::string& controller, const std::string& parameters, const std::string& until) {
  const std::string data = PALPATE_DATA_DIR;
  return palpate::testing::arm_hand_robot_yaml("[-0.6, 0, 0.5]") +
         "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6}\n"
         "object: {mesh: " + data + "/objects/cup1.ply}\n"
         "controller: {name: " + controller + ", parameters: {" + parameters + "}}\n"
         "references:\n"
         "  - {xyz: [-0.012, 0, 0.30], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [-0.012, 0, 0.25], rpy: [3.14159265, 0, 0], until_touching: [" + until + "]}\n"
         "duration_s: 2\n";
}

class ExploreCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = palpate::testing::fresh_dir(std::string("explore_cli_") +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs explore on `scene`; expects exit 2, one stderr line holding the
  /// scene file and `what`, and no run directory.
  void expect_rejected(const std::string& scene, const std::string& what) {
    const fs::path file = dir_ / "scene.yaml";
    std::ofstream(file) << scene;
    const fs::path run = dir_ / "run";
    const auto result = palpate::testing::run_palpate(
        "explore " + palpate::testing::quoted(file) + " --out " + palpate::testing::quoted(run), dir_);
    palpate::testing::expect_rejected(result, what, run);
    EXPECT_NE(result.err.find(file.string()), std::string::npos) << result.err;
  }

  /// The active cup scene with its `object:` value replaced, written to DIR/scene.yaml.
  fs::path write_scene_with_object(const std::string& object_yaml) {
    std::string scene = cup_scene("active", "", "index_link_0");
    const std::string object = "{mesh: " + std::string(PALPATE_DATA_DIR) + "/objects/cup1.ply}";
    scene.replace(scene.find(object), object.size(), object_yaml);
    const fs::path file = dir_ / "scene.yaml";
    std::ofstream(file) << scene;
    return file;
  }

  fs::path dir_;
};

TEST_F(ExploreCli, RejectsAnUnknownController) {
  expect_rejected(cup_scene("gentle", "", "index_link_0"), "unknown controller");
}

// The command line chose it, not the scene file: the line names the option.
TEST_F(ExploreCli, RejectsAnUnknownControllerOnTheCommandLine) {
  const fs::path file = dir_ / "scene.yaml";
  std::ofstream(file) << cup_scene("active", "", "index_link_0");
  const fs::path run = dir_ / "run";
  const auto result = palpate::testing::run_palpate(
      "explore " + palpate::testing::quoted(file) + " --controller gentle --out " + palpate::testing::quoted(run), dir_);
  palpate::testing::expect_rejected(
      result, "--controller: unknown controller 'gentle' (controllers: active, low-compliance, high-compliance)", run);
  EXPECT_EQ(result.err.find(file.string()), std::string::npos) << result.err;
}

// --strategy and --budget: each error names the flag, exits 2 and writes nothing.
TEST_F(ExploreCli, RejectsBadStrategiesAndBudgetsOnTheCommandLine) {
  const fs::path scene = fs::path(PALPATE_DATA_DIR) / "scenes/explore-table-random.yaml";
  const fs::path run = dir_ / "run";
  const auto explore = [&](const std::string& flags) {
    return palpate::testing::run_palpate(
        "explore " + palpate::testing::quoted(scene) + " " + flags + " --out " + palpate::testing::quoted(run), dir_);
  };
  palpate::testing::expect_rejected(explore("--strategy spiral"), "--strategy: unknown strategy 'spiral'", run);
  palpate::testing::expect_rejected(explore("--budget 0"), "--budget: must be in (0, 1800]", run);
  palpate::testing::expect_rejected(explore("--budget 5 --duration 5"), "--budget: give the budget or the duration", run);

  // A scene of references has no region to draw touches in.
  const fs::path file = dir_ / "scene.yaml";
  std::ofstream(file) << cup_scene("active", "", "index_link_0");
  const auto result = palpate::testing::run_palpate(
      "explore " + palpate::testing::quoted(file) + " --strategy random --out " + palpate::testing::quoted(run), dir_);
  palpate::testing::expect_rejected(result, "--strategy: strategy 'random' needs the scene's exploration.region", run);
}

TEST_F(ExploreCli, RejectsParametersOutOfRange) {
  expect_rejected(cup_scene("active", "f_d: 0", "index_link_0"), "f_d");
  expect_rejected(cup_scene("low-compliance", "arm_stiffness_N_m: -5", "index_link_0"), "arm_stiffness_N_m");
  expect_rejected(cup_scene("active", "stiffnes: 3", "index_link_0"), "unknown controller parameter");
}

TEST_F(ExploreCli, RejectsUntilTouchingLinksThatAreNotThere) {
  expect_rejected(cup_scene("active", "", "index_link_0, sixth_finger"), "no link 'sixth_finger'");
}

// Every hand posture is checked, also one no reference uses.
TEST_F(ExploreCli, RejectsHandPosturesThatMoveTheArmOrNameNoJoint) {
  const auto with_postures = [](const std::string& postures) {
    std::string scene = cup_scene("active", "", "index_link_0");
    scene.insert(scene.find("object:"), "hand_postures:\n" + postures);
    return scene;
  };
  expect_rejected(with_postures("  closed: {index_joint_0: -0.3}\n  bent: {lwr_a4: 1.0}\n"),
                  "hand_postures.bent: 'lwr_a4' is a joint of the arm");
  expect_rejected(with_postures("  closed: {index_joint_9: -0.3}\n"),
                  "hand_postures.closed: 'index_joint_9' is not a revolute joint");
}

TEST_F(ExploreCli, RunJsonRecordsTheObjectPoseAndTheVersions) {
  const fs::path file = write_scene_with_object(
      "{mesh: " + std::string(PALPATE_DATA_DIR) + "/objects/../objects/cup1.ply, pose: {xyz: [0.01, -0.02, 0], "
      "rpy: [0, 0, 0.5]}}");
  const fs::path run = dir_ / "run";
  const auto result = palpate::testing::run_palpate(
      "explore " + palpate::testing::quoted(file) + " --duration 0.05 --out " + palpate::testing::quoted(run), dir_);
  ASSERT_EQ(result.exit_code, 0) << result.err;

  const nlohmann::json info = nlohmann::json::parse(palpate::testing::read_text(run / "run.json"));
  EXPECT_EQ(info["object"]["mesh"], (fs::path(PALPATE_DATA_DIR) / "objects/cup1.ply").lexically_normal().string());
  const auto& pose = info["object"]["pose"];
  EXPECT_NEAR(pose["xyz"][0].get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(pose["xyz"][1].get<double>(), -0.02, 1e-12);
  EXPECT_NEAR(pose["rpy"][2].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(pose["quaternion_xyzw"][2].get<double>(), std::sin(0.25), 1e-12);
  EXPECT_NEAR(pose["quaternion_xyzw"][3].get<double>(), std::cos(0.25), 1e-12);
  EXPECT_GE(info["versions"]["bullet"].get<int>(), 300);
  EXPECT_EQ(info["versions"]["palpate"], info["palpate_version"]);
  EXPECT_FALSE(info["versions"]["eigen"].get<std::string>().empty());
}

TEST_F(ExploreCli, ATaxelSkinRecordsItsLayoutAndTaxelSamplesTheSameInEveryRun) {
  // Exp 2 on cup4 (its taxel skin) with noise added, up to 0.7 s after the
  // fingertips meet the wall (2.8 s): the same seed gives the same cloud.
  std::string scene = palpate::testing::read_text(fs::path(PALPATE_DATA_DIR) / "scenes/exp2-cup4.yaml");
  for (std::size_t at = scene.find("../"); at != std::string::npos; at = scene.find("../", at))
    scene.replace(at, 3, std::string(PALPATE_DATA_DIR) + "/");
  const std::size_t sensor = scene.find("\nsensor:\n");
  ASSERT_NE(sensor, std::string::npos);
  scene.insert(sensor + 9, "  position_noise_m: 0.0005\n  normal_noise: 0.01\n");
  const fs::path file = dir_ / "scene.yaml";
  std::ofstream(file) << scene;
  std::string clouds[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path run = dir_ / ("run" + std::to_string(k));
    const auto result = palpate::testing::run_palpate("explore " + palpate::testing::quoted(file) +
                                                          " --duration 3.5 --no-occupancy --out " +
                                                          palpate::testing::quoted(run),
                                                      dir_);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    clouds[k] = palpate::testing::read_text(run / "tactile.ply");
  }
  EXPECT_EQ(clouds[0], clouds[1]);

  const nlohmann::json layout = nlohmann::json::parse(palpate::testing::read_text(dir_ / "run0" / "taxels.json"));
  EXPECT_EQ(layout["pitch_m"].get<double>(), 0.004);
  EXPECT_EQ(layout["faces"], "all");
  const nlohmann::json& taxels = layout["taxels"];
  ASSERT_GT(taxels.size(), 100u);
  const palpate::core::TactileCloud cloud = palpate::core::read_cloud(dir_ / "run0" / "tactile.ply");
  ASSERT_TRUE(cloud.has_taxel);
  int from_taxels = 0;
  for (const palpate::core::TactileSample& sample : cloud.samples) {
    ASSERT_GE(sample.taxel, -1);
    ASSERT_LT(sample.taxel, static_cast<int>(taxels.size()));
    if (sample.taxel < 0) continue;
    ++from_taxels;
    EXPECT_EQ(taxels[static_cast<std::size_t>(sample.taxel)]["link"].get<int>(), sample.link);
  }
  EXPECT_GT(from_taxels, 0);
}

TEST_F(ExploreCli, RunJsonRecordsThePlacementDrawnForItsSeed) {
  const fs::path file = write_scene_with_object(
      "{mesh: " + std::string(PALPATE_DATA_DIR) +
      "/objects/cup1.ply, pose: {xyz: [0.01, 0, 0]}, placement_noise: {xy_m: 0.004, yaw_rad: 0.05}}");
  const auto placed = [&](int seed) {
    const fs::path run = dir_ / ("run" + std::to_string(seed));
    const auto result = palpate::testing::run_palpate("explore " + palpate::testing::quoted(file) +
                                                          " --duration 0.01 --seed " + std::to_string(seed) +
                                                          " --out " + palpate::testing::quoted(run),
                                                      dir_);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    const nlohmann::json info = nlohmann::json::parse(palpate::testing::read_text(run / "run.json"));
    const nlohmann::json& pose = info["object"]["pose"];
    const auto& q = pose["quaternion_xyzw"];
    return Eigen::Isometry3d(Eigen::Translation3d(pose["xyz"][0], pose["xyz"][1], pose["xyz"][2]) *
                             Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                                q[2].get<double>()));
  };
  const Eigen::Isometry3d scene_pose(Eigen::Translation3d(0.01, 0, 0));
  const Eigen::Isometry3d first = placed(1), second = placed(2);
  EXPECT_TRUE(first.isApprox(palpate::experiment::draw_object_pose(scene_pose, {0.004, 0.05}, 1), 1e-12));
  EXPECT_TRUE(second.isApprox(palpate::experiment::draw_object_pose(scene_pose, {0.004, 0.05}, 2), 1e-12));
  EXPECT_FALSE(first.isApprox(scene_pose, 1e-6));
  EXPECT_FALSE(first.isApprox(second, 1e-6));
}

}  // namespace
