// Runs the built `palpate evaluate` on tiny files in a temporary directory.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "../support/cli_run.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/mesh_io.hpp"
#include "support/scratch_dir.hpp"

namespace palpate {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// A 0.1 m square (4 triangles) at z = 0.
core::TriangleMesh square(double z = 0.0) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(9, 3);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) mesh.vertices.row(j * 3 + i) << 0.05 * i, 0.05 * j, z;
  }
  mesh.faces.resize(8, 3);
  int f = 0;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const int a = j * 3 + i;
      mesh.faces.row(f++) << a, a + 1, a + 4;
      mesh.faces.row(f++) << a, a + 4, a + 3;
    }
  }
  return mesh;
}

/// A cloud on a 2 mm grid over the half x ≤ 0.05 of the square, t from 0 to 2 s.
core::TactileCloud half_square_cloud() {
  core::TactileCloud cloud;
  for (int i = 0; i <= 25; ++i) {
    for (int j = 0; j <= 50; ++j) {
      core::TactileSample sample;
      sample.position = Eigen::Vector3d(0.002 * i, 0.002 * j, 0.0);
      sample.normal = Eigen::Vector3d::UnitZ();
      sample.force_N = 0.5;
      sample.t_s = 2.0 * i / 25.0;
      sample.link = 0;
      cloud.samples.push_back(sample);
    }
  }
  return cloud;
}

class EvaluateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = palpate::testing::fresh_test_dir();
    core::write_mesh(square(), dir_ / "square.ply");
    core::write_mesh(square(0.001), dir_ / "reconstruction.ply");
    core::write_cloud(half_square_cloud(), dir_ / "cloud.pcd");
    std::ofstream(dir_ / "square.yaml") << "name: square\nunits: m\nmesh: square.ply\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  palpate::testing::CliResult run(const std::string& arguments) const {
    return palpate::testing::run_palpate("evaluate " + arguments, dir_);
  }

  std::string path(const std::string& name) const { return palpate::testing::quoted(dir_ / name); }

  /// Runs with bad arguments: the bad-input contract, naming `expected`, and no metrics.json.
  void expect_bad_input(const std::string& arguments, const std::string& expected) const {
    SCOPED_TRACE(arguments);
    palpate::testing::expect_rejected(run(arguments + " --samples 2000 --out " + path("metrics.json")), expected,
                                      dir_ / "metrics.json");
  }

  fs::path dir_;
};

TEST_F(EvaluateCli, WritesMetricsWithTheKeys) {
  const palpate::testing::CliResult result = run("--gt " + path("square.yaml") + " --cloud " + path("cloud.pcd") + " --mesh " +
                         path("reconstruction.ply") + " --samples 20000 --seed 3 --out " + path("metrics.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("coverage"));
  const nlohmann::json json = nlohmann::json::parse(palpate::testing::read_text(dir_ / "metrics.json"));
  for (const char* key : {"coverage", "coverage_over_time", "accuracy", "chamfer", "hausdorff", "normal_consistency",
                          "fscore", "inputs", "region"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_NEAR(json["coverage"]["0.002"].get<double>(), 0.52, 0.02);
  EXPECT_NEAR(json["chamfer"].get<double>(), 0.001, 1e-9);
  EXPECT_EQ(json["fscore"]["0.002"]["f"].get<double>(), 1.0);
  EXPECT_EQ(json["inputs"]["seed"], 3);
  EXPECT_EQ(json["coverage_over_time"].size(), 3U);  // t = 0, 1, 2 s
}

TEST_F(EvaluateCli, BadInputsExitTwoWithOneLineAndNoOutput) {
  const std::string cloud = " --cloud " + path("cloud.pcd");
  const std::string gt = "--gt " + path("square.yaml");
  expect_bad_input("--gt " + path("missing.ply") + cloud, "missing.ply");
  std::ofstream(dir_ / "broken.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n";
  expect_bad_input("--gt " + path("broken.ply") + cloud, "broken.ply");
  expect_bad_input(gt + cloud + " --region inside", "'inside'");
  expect_bad_input(gt + cloud + " --delta 0", "--delta");
  expect_bad_input(gt + cloud + " --tau -0.001", "--tau");
  expect_bad_input(gt + cloud + " --samples 0", "--samples");
  expect_bad_input(gt + cloud + " --mesh " + path("missing_reconstruction.ply"), "missing_reconstruction.ply");

  core::write_cloud(core::TactileCloud{}, dir_ / "empty.pcd");
  expect_bad_input(gt + " --cloud " + path("empty.pcd"), "empty.pcd");
  core::TactileCloud with_nan = half_square_cloud();
  with_nan.samples[4].position.x() = std::numeric_limits<double>::quiet_NaN();
  core::write_cloud(with_nan, dir_ / "nan.pcd");
  expect_bad_input(gt + " --cloud " + path("nan.pcd"), "nan.pcd");
}

}  // namespace
}  // namespace palpate
