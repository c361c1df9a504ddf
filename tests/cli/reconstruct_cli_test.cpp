// Runs the built `palpate reconstruct` as a user would: every method and mesh
// format, scored by `palpate evaluate`; occupancy volumes; bad input.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "../support/cli_run.hpp"
#include "../support/scratch_dir.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/ground_truth.hpp"
#include "palpate/evaluate/surface_sampling.hpp"
#include "palpate/reconstruct/occupancy.hpp"
#include "reconstruct/reconstruct_test_clouds.hpp"

namespace palpate {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSpheresYaml = std::string(PALPATE_DATA_DIR) + "/objects/spheres.yaml";

/// `count` uniform samples of the spheres object with its outward normals.
core::TactileCloud spheres_cloud(Eigen::Index count, bool with_normals = true) {
  return testing::cloud_from(evaluate::sample_surface_uniformly(testing::load_object("spheres").mesh, count, 4),
                             with_normals);
}

class ReconstructCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::fresh_dir("reconstruct_cli");
    core::write_cloud(spheres_cloud(4000), dir_ / "cloud.ply");
  }
  void TearDown() override { fs::remove_all(dir_); }

  palpate::testing::CliResult run(const std::string& arguments) const {
    return palpate::testing::run_palpate(arguments, dir_);
  }

  std::string path(const std::string& name) const { return palpate::testing::quoted(dir_ / name); }

  /// The bad-input contract, naming `expected`, and no mesh.ply.
  void expect_bad_input(const std::string& arguments, const std::string& expected) const {
    SCOPED_TRACE(arguments);
    palpate::testing::expect_rejected(run("reconstruct " + arguments), expected, dir_ / "mesh.ply");
  }

  fs::path dir_;
};

TEST_F(ReconstructCli, EveryMethodWritesAMeshThatEvaluateScores) {
  const std::pair<const char*, const char*> cases[] = {
      {"poisson", "mesh.ply"}, {"alpha-wrap", "mesh.obj"}, {"afsr", "mesh.stl"}, {"gp3", "mesh.ply"}};
  for (const auto& [method, file] : cases) {
    const palpate::testing::CliResult made =
        run("reconstruct " + path("cloud.ply") + " --method " + method + " --out " + path(file));
    ASSERT_EQ(made.exit_code, 0) << method << ": " << made.err;
    EXPECT_THAT(made.out, HasSubstr(" faces, closed "));
    EXPECT_THAT(made.out, HasSubstr("wall time"));
    // The closed methods say so.
    if (std::string(method) == "poisson" || std::string(method) == "alpha-wrap") {
      EXPECT_THAT(made.out, HasSubstr("closed yes, manifold yes")) << method << "\n" << made.out;
    }
    const palpate::testing::CliResult scored = run("evaluate --gt '" + kSpheresYaml + "' --cloud " + path("cloud.ply") + " --mesh " +
                                  path(file) + " --samples 20000 --out " + path("metrics.json"));
    ASSERT_EQ(scored.exit_code, 0) << method << ": " << scored.err;
    const nlohmann::json json = nlohmann::json::parse(palpate::testing::read_text(dir_ / "metrics.json"));
    EXPECT_GE(json["fscore"]["0.005"]["f"].get<double>(), 0.9) << method;
    fs::remove(dir_ / file);
  }
}

TEST_F(ReconstructCli, PoissonGivesTheSameBytesInAnotherProcessLater) {
  // CGAL's default random generator is seeded from the clock (in seconds):
  // palpate reseeds it, so a run a second later writes the same mesh.
  ASSERT_EQ(run("reconstruct " + path("cloud.ply") + " --method poisson --out " + path("first.ply")).exit_code, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  ASSERT_EQ(run("reconstruct " + path("cloud.ply") + " --method poisson --out " + path("second.ply")).exit_code, 0);
  auto bytes = [](const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(dir_ / "first.ply"), bytes(dir_ / "second.ply"));
}

TEST_F(ReconstructCli, BadInputsExitTwoWithOneLineAndNoOutput) {
  const std::string out = " --out " + path("mesh.ply");
  const std::string cloud = path("cloud.ply");
  expect_bad_input(cloud + " --method marching-cubes" + out, "unknown method 'marching-cubes'");
  expect_bad_input(cloud + " --method poisson --out " + path("mesh.vtk"), "unsupported mesh extension '.vtk'");
  expect_bad_input(cloud + out, "--method");
  expect_bad_input(cloud + " --method poisson", "--out");
  expect_bad_input(path("missing.ply") + " --method poisson" + out, "missing.ply");
  expect_bad_input(cloud + " --method alpha-wrap --voxel -1" + out, "--voxel");
  expect_bad_input(cloud + " --method alpha-wrap --relative-alpha 0" + out, "--relative-alpha");

  core::TactileCloud with_nan = spheres_cloud(100);
  with_nan.samples[7].position.y() = std::numeric_limits<double>::quiet_NaN();
  core::write_cloud(with_nan, dir_ / "nan.pcd");
  expect_bad_input(path("nan.pcd") + " --method alpha-wrap" + out, "nan.pcd");

  core::TactileCloud three = spheres_cloud(3);
  core::write_cloud(three, dir_ / "three.pcd");
  expect_bad_input(path("three.pcd") + " --method poisson --voxel 0" + out,
                   "poisson needs at least 7 points after preprocessing, got 3");
  expect_bad_input(path("three.pcd") + " --method afsr --voxel 0" + out, "afsr needs at least 4 points");

  core::write_cloud(spheres_cloud(2000, /*with_normals=*/false), dir_ / "no_normals.pcd");
  expect_bad_input(path("no_normals.pcd") + " --method poisson --no-estimate-normals" + out, "no normals");
  // Estimation on (the default) makes the same cloud work.
  EXPECT_EQ(run("reconstruct " + path("no_normals.pcd") + " --method poisson" + out).exit_code, 0);
  fs::remove(dir_ / "mesh.ply");

  expect_bad_input("--occupancy " + path("no_run"), "no_run");
  expect_bad_input("", "give a CLOUD");
  expect_bad_input(cloud + " --method alpha-wrap --gt '" + kSpheresYaml + "'" + out, "--gt: only with --occupancy");
}

TEST_F(ReconstructCli, OccupancyVolumesOfARun) {
  // A 20 mm cube swept 0.1 m along x past one contact.
  geometry::LinkPrimitive cube;
  cube.link = 0;
  cube.shape = geometry::Box{Eigen::Vector3d::Constant(0.02)};
  reconstruct::OccupancyRecorder recorder({cube}, dir_ / "occupancy.bt");
  std::vector<Eigen::Isometry3d> T_world_link(1, Eigen::Isometry3d::Identity());
  core::Contact contact;
  contact.position = Eigen::Vector3d(0.05, 0.011, 0.0);
  const std::vector<core::Contact> contacts{contact};
  for (int step = 0; step <= 100; ++step) {
    T_world_link[0].translation().x() = 0.001 * step;
    core::StepRecord record;
    record.contacts = contacts;
    record.T_world_link = T_world_link;
    recorder.record(record);
  }
  recorder.finish();

  const palpate::testing::CliResult own_box = run("reconstruct --occupancy " + path(""));
  ASSERT_EQ(own_box.exit_code, 0) << own_box.err;
  EXPECT_THAT(own_box.out, HasSubstr("of the occupied voxels"));
  EXPECT_THAT(own_box.out, HasSubstr("occupied       0.008 cm3 (100.0 %)"));
  const palpate::testing::CliResult object_box = run("reconstruct --occupancy " + path("occupancy.bt") + " --gt '" + kSpheresYaml + "'");
  ASSERT_EQ(object_box.exit_code, 0) << object_box.err;
  EXPECT_THAT(object_box.out, HasSubstr("of the ground truth"));
  EXPECT_THAT(object_box.out, HasSubstr("free"));
  EXPECT_THAT(object_box.out, HasSubstr("unknown"));
}

}  // namespace
}  // namespace palpate
