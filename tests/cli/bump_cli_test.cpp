// Runs the built `palpate bump` as a user would, on small files in a temp dir.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/mesh_io.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::core::TactileCloud;
using palpate::core::TactileSample;

constexpr double kHeight = 0.010;
constexpr double kRadius = 0.015;
constexpr double kCenterX = 0.03;
constexpr double kCenterY = 0.05;

// A 0.2 × 0.2 m table top at z = 0 sampled every 2 mm, strokes along x of
// 0.2 s each, with a raised-cosine bump.
TactileCloud table_cloud() {
  TactileCloud cloud;
  for (int j = 0; j <= 100; ++j) {
    for (int i = 0; i <= 100; ++i) {
      TactileSample s;
      const double x = -0.1 + 0.002 * i;
      const double y = -0.1 + 0.002 * j;
      const double r = std::hypot(x - kCenterX, y - kCenterY);
      const double z = r < kRadius ? 0.5 * kHeight * (1.0 + std::cos(std::numbers::pi * r / kRadius)) : 0.0;
      s.position = Eigen::Vector3d(x, y, z);
      s.normal = Eigen::Vector3d::UnitZ();
      s.force_N = 0.5;
      s.t_s = 0.2 * (j + i / 101.0);
      s.link = 0;
      cloud.samples.push_back(s);
    }
  }
  return cloud;
}

class BumpCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = palpate::testing::fresh_test_dir();
    palpate::core::write_cloud(table_cloud(), dir_ / "tactile.pcd");

    palpate::core::TriangleMesh square;
    square.vertices.resize(4, 3);
    square.vertices << -0.1, -0.1, 0.0, 0.1, -0.1, 0.0, 0.1, 0.1, 0.0, -0.1, 0.1, 0.0;
    square.faces.resize(2, 3);
    square.faces << 0, 1, 2, 0, 2, 3;
    palpate::core::write_mesh(square, dir_ / "table.ply");
    std::ofstream(dir_ / "table.yaml") << "name: table\nunits: m\nmesh: table.ply\nbump:\n  center: [" << kCenterX
                                       << ", " << kCenterY << ", 0.0]\n  radius: " << kRadius
                                       << "\n  height: " << kHeight << "\n  plane_normal: [0, 0, 1]\n";
    std::ofstream(dir_ / "flat.yaml") << "name: flat\nunits: m\nmesh: table.ply\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Exit code of `palpate bump ARGS`; stdout and stderr land in out_ and err_.
  int run(const std::string& arguments) {
    const palpate::testing::CliResult result = palpate::testing::run_palpate("bump " + arguments, dir_);
    out_ = result.out;
    err_ = result.err;
    return result.exit_code;
  }
  std::string quoted(const std::string& name) const { return palpate::testing::quoted(dir_ / name); }

  fs::path dir_;
  std::string out_;
  std::string err_;
};

TEST_F(BumpCli, LocatesTheBumpAndScoresItAgainstTheTruth) {
  ASSERT_EQ(run(quoted("tactile.pcd") + " --truth " + quoted("table.yaml") + " --out " + quoted("bump.json")), 0)
      << err_;
  const nlohmann::json j = nlohmann::json::parse(palpate::testing::read_text(dir_ / "bump.json"));
  EXPECT_TRUE(j.at("detected").get<bool>());
  EXPECT_NEAR(j.at("center").at(0).get<double>(), kCenterX, 0.002);
  EXPECT_NEAR(j.at("center").at(1).get<double>(), kCenterY, 0.002);
  EXPECT_NEAR(j.at("height").get<double>(), kHeight, 0.001);
  EXPECT_LT(j.at("center_error").get<double>(), 0.002);
  EXPECT_LT(std::abs(j.at("height_error").get<double>()), 0.001);
  EXPECT_TRUE(j.at("hit").get<bool>());
  // Strokes 68 to 82 cross the bump's footprint, during [13.6, 16.6] s.
  EXPECT_GE(j.at("first_detected_t").get<double>(), 13.6);
  EXPECT_LE(j.at("first_detected_t").get<double>(), 16.6 + 0.25);
  EXPECT_EQ(j.at("false_bumps").get<int>(), 0);
  // A noiseless cloud: its noise estimate is far below the floors, which decide.
  EXPECT_LT(j.at("noise_sigma").get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(j.at("thresholds").at("lone_sample_rise").get<double>(), 0.002);
  EXPECT_NE(out_.find("bump: center"), std::string::npos) << out_;
  EXPECT_NE(out_.find("noise sigma"), std::string::npos) << out_;
}

TEST_F(BumpCli, WithoutTruthThereIsNoScore) {
  ASSERT_EQ(run(quoted("tactile.pcd") + " --out " + quoted("bump.json")), 0) << err_;
  const nlohmann::json j = nlohmann::json::parse(palpate::testing::read_text(dir_ / "bump.json"));
  EXPECT_TRUE(j.at("detected").get<bool>());
  EXPECT_FALSE(j.contains("hit"));
}

// Bad input: exit code 2, one line naming the culprit, no output file.
void expect_bad_input(int code, const std::string& err, const std::string& culprit, const fs::path& out) {
  palpate::testing::expect_rejected({code, "", err}, culprit, out);
}

TEST_F(BumpCli, TruthWithoutBumpIsBadInput) {
  const int code = run(quoted("tactile.pcd") + " --truth " + quoted("flat.yaml") + " --out " + quoted("bump.json"));
  expect_bad_input(code, err_, "flat.yaml", dir_ / "bump.json");
}

TEST_F(BumpCli, EmptyOrNonFiniteCloudIsBadInput) {
  palpate::core::write_cloud(TactileCloud{}, dir_ / "empty.pcd");
  expect_bad_input(run(quoted("empty.pcd") + " --out " + quoted("bump.json")), err_, "empty.pcd", dir_ / "bump.json");

  TactileCloud with_nan = table_cloud();
  with_nan.samples[7].position.z() = std::numeric_limits<double>::quiet_NaN();
  palpate::core::write_cloud(with_nan, dir_ / "nan.ply");
  expect_bad_input(run(quoted("nan.ply") + " --out " + quoted("bump.json")), err_, "nan.ply", dir_ / "bump.json");

  expect_bad_input(run(quoted("missing.pcd") + " --out " + quoted("bump.json")), err_, "missing.pcd",
                   dir_ / "bump.json");
}

TEST_F(BumpCli, BadOptionIsBadInput) {
  expect_bad_input(run(quoted("tactile.pcd") + " --min-rise -0.002 --out " + quoted("bump.json")), err_, "--min-rise",
                   dir_ / "bump.json");
  expect_bad_input(run(quoted("tactile.pcd") + " --time-step 0 --out " + quoted("bump.json")), err_, "--time-step",
                   dir_ / "bump.json");
  expect_bad_input(run(quoted("tactile.pcd") + " --rise-per-noise -1 --out " + quoted("bump.json")), err_,
                   "--rise-per-noise", dir_ / "bump.json");
  expect_bad_input(run(quoted("tactile.pcd") + " --rise-cell 0 --out " + quoted("bump.json")), err_, "--rise-cell",
                   dir_ / "bump.json");
  expect_bad_input(run(quoted("tactile.pcd") + " --plane-band-per-noise 0 --out " + quoted("bump.json")), err_,
                   "--plane-band-per-noise", dir_ / "bump.json");
}

}  // namespace
