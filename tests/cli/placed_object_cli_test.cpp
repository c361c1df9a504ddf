// A run's cloud is in world coordinates; its run.json records where the
// object was. palpate evaluate, bump and reconstruct --occupancy place the
// ground truth there: a scan of the table moved with its object scores as the
// unmoved scan does, and the moved cloud outside a run directory does not.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "palpate/core/cloud_io.hpp"
#include "palpate/experiment/run_record.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

const fs::path kData = PALPATE_DATA_DIR;

class PlacedObjectCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = palpate::testing::fresh_dir(std::string("placed_object_cli_") +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    // The table 0.1 m along x, 0.05 m back, turned 0.6 rad about z.
    T_ = Eigen::Translation3d(0.1, -0.05, 0.0) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ());
    palpate::core::TactileCloud scan = palpate::core::read_cloud(kData / "examples/table-bump-scan.pcd");
    palpate::core::write_cloud(scan, dir_ / "unmoved.pcd");
    for (palpate::core::TactileSample& sample : scan.samples) {
      sample.position = T_ * sample.position;
      sample.normal = T_.linear() * sample.normal;
    }
    fs::create_directories(dir_ / "run");
    palpate::core::write_cloud(scan, dir_ / "run" / "tactile.pcd");
    palpate::core::write_cloud(scan, dir_ / "loose.pcd");
    palpate::experiment::RunRecord record;
    record.scene = "table.yaml";
    record.controller = "active";
    record.object_mesh = "table-bump.ply";
    record.T_world_object = T_;
    palpate::experiment::write_run_record(dir_ / "run" / "run.json", record);
  }

  nlohmann::json evaluate(const fs::path& cloud, const std::string& name) {
    const fs::path out = dir_ / (name + ".json");
    const auto result = palpate::testing::run_palpate("evaluate --gt " + quoted(kData / "objects/table-bump.yaml") +
                                                          " --region top --samples 20000 --cloud " + quoted(cloud) +
                                                          " --out " + quoted(out),
                                                      dir_);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    output_ = result.out;
    return nlohmann::json::parse(palpate::testing::read_text(out));
  }

  fs::path dir_;
  Eigen::Isometry3d T_;
  std::string output_;
};

TEST_F(PlacedObjectCli, EvaluatePlacesTheTruthWhereTheRunPutTheObject) {
  const nlohmann::json unmoved = evaluate(dir_ / "unmoved.pcd", "unmoved");
  const nlohmann::json run = evaluate(dir_ / "run" / "tactile.pcd", "run");
  EXPECT_LT(run["accuracy"]["mean"].get<double>(), 1e-4);
  EXPECT_NEAR(run["accuracy"]["mean"].get<double>(), unmoved["accuracy"]["mean"].get<double>(), 1e-9);
  for (const char* delta : {"0.002", "0.005", "0.010"}) {
    EXPECT_GT(run["coverage"][delta].get<double>(), 0.1) << delta;
    EXPECT_NEAR(run["coverage"][delta].get<double>(), unmoved["coverage"][delta].get<double>(), 1e-3) << delta;
  }
  EXPECT_EQ(run["inputs"]["object_pose"]["from"], (dir_ / "run" / "run.json").string());
  EXPECT_NE(output_.find("ground truth placed where the run put its object"), std::string::npos) << output_;
  EXPECT_NE(output_.find("turned 34.4 deg"), std::string::npos) << output_;

  // Outside a run directory nothing says where the object was.
  const nlohmann::json loose = evaluate(dir_ / "loose.pcd", "loose");
  EXPECT_TRUE(loose["inputs"]["object_pose"].is_null());
  EXPECT_GT(loose["accuracy"]["mean"].get<double>(), 0.01);
}

TEST_F(PlacedObjectCli, BumpScoresAgainstThePlacedTruth) {
  const fs::path out = dir_ / "bump.json";
  const auto result = palpate::testing::run_palpate("bump " + quoted(dir_ / "run" / "tactile.pcd") + " --truth " +
                                                        quoted(kData / "objects/table-bump.yaml") + " --out " +
                                                        quoted(out),
                                                    dir_);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json bump = nlohmann::json::parse(palpate::testing::read_text(out));
  EXPECT_TRUE(bump["hit"].get<bool>());
  EXPECT_LT(bump["center_error"].get<double>(), 0.001);
  const Eigen::Vector3d center = T_ * Eigen::Vector3d(0.06, -0.04, 0.05);
  EXPECT_NEAR(bump["truth"]["center"][0].get<double>(), center.x(), 1e-12);
  EXPECT_NEAR(bump["truth"]["center"][1].get<double>(), center.y(), 1e-12);
  EXPECT_FALSE(bump["object_pose"].is_null());
}

TEST_F(PlacedObjectCli, RejectsAMalformedRunPoseAndWritesNothing) {
  // The writer's record with a word where the pose's y was.
  std::ifstream in(dir_ / "run" / "run.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t xyz = text.find("\"xyz\": [");
  ASSERT_NE(xyz, std::string::npos);
  const std::size_t y = text.find(',', xyz) + 1, y_end = text.find(',', y);
  text.replace(y, y_end - y, " \"a\"");
  std::ofstream(dir_ / "run" / "run.json") << text;
  const fs::path out = dir_ / "metrics.json";
  const auto result = palpate::testing::run_palpate("evaluate --gt " + quoted(kData / "objects/table-bump.yaml") +
                                                        " --cloud " + quoted(dir_ / "run" / "tactile.pcd") +
                                                        " --out " + quoted(out),
                                                    dir_);
  palpate::testing::expect_rejected(result, (dir_ / "run" / "run.json").string() + ": object.pose.xyz", out);
}

}  // namespace
