// `palpate view` run as a user would on small run directories made here:
// the page holds its data and scripts (nothing to fetch), two views of one run
// are byte-identical, and bad input is one error line naming the file, exit
// code 2 and no page written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/link_trajectory.hpp"
#include "palpate/experiment/run_record.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::expect_rejected;
using palpate::testing::quoted;

/// A run directory as palpate explore writes it: cup1 at the origin, a cloud
/// of 3 samples and a two-link robot recorded over 3 frames.
void write_run(const fs::path& dir) {
  fs::create_directories(dir);
  palpate::experiment::RunRecord record;
  record.scene = "scenes/exp2-cup1.yaml";
  record.controller = "active";
  record.seed = 1;
  record.sim_s = 0.04;
  record.object_mesh = (fs::path(PALPATE_DATA_DIR) / "objects/cup1.ply").string();
  palpate::experiment::write_run_record(dir / "run.json", record);
  palpate::core::TactileCloud cloud;
  for (int i = 0; i < 3; ++i) cloud.samples.push_back({{0.07, 0.0, 0.01 * i}, {-1, 0, 0}, 0.5, 0.02 * i, 1});
  palpate::core::write_cloud(cloud, dir / "tactile.ply");
  palpate::experiment::LinkTrajectory trajectory;
  trajectory.links = {{"palm", -1, false, {{0, Eigen::Isometry3d::Identity(), palpate::geometry::Box{{0.1, 0.1, 0.02}}}}},
                      {"tip", 0, true, {{1, Eigen::Isometry3d::Identity(), palpate::geometry::Sphere{0.01}}}}};
  for (int f = 0; f < 3; ++f) {
    trajectory.t_s.push_back(0.02 * f);
    for (int b = 0; b < 3; ++b) trajectory.T_world_body.push_back(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1 - 0.01 * f)));
  }
  palpate::experiment::write_link_trajectory(trajectory, dir / "links.json", dir / "trajectory.csv");
}

class ViewCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = palpate::testing::fresh_test_dir();
    write_run(dir_ / "run");
  }
  void TearDown() override { fs::remove_all(dir_); }
  palpate::testing::CliResult view(const std::string& arguments) {
    return palpate::testing::run_palpate("view " + arguments, dir_);
  }
  fs::path dir_;
};

TEST_F(ViewCli, WritesOneSelfContainedPageAndTheSameBytesTwice) {
  const auto first = view(quoted(dir_ / "run") + " --out " + quoted(dir_ / "a.html"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("wrote"), std::string::npos);
  const std::string page = palpate::testing::read_text(dir_ / "a.html");
  EXPECT_NE(page.find("id=\"palpate-data\""), std::string::npos);
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("\"name\":\"tip\""), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  const auto second = view(quoted(dir_ / "run") + " --out " + quoted(dir_ / "b.html"));
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(page, palpate::testing::read_text(dir_ / "b.html"));
}

TEST_F(ViewCli, ShowsAReconstructionGivenWithMesh) {
  const auto result = view(quoted(dir_ / "run") + " --mesh " + quoted(fs::path(PALPATE_DATA_DIR) / "objects/cup2.ply") +
                           " --out " + quoted(dir_ / "view.html"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(palpate::testing::read_text(dir_ / "view.html").find("\"reconstruction\":null"), std::string::npos);
}

TEST_F(ViewCli, ARunFromBeforeTheTrajectoryShowsNoHand) {
  fs::remove(dir_ / "run" / "links.json");
  fs::remove(dir_ / "run" / "trajectory.csv");
  const auto result = view(quoted(dir_ / "run") + " --out " + quoted(dir_ / "view.html"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(palpate::testing::read_text(dir_ / "view.html").find("\"frames\":null"), std::string::npos);
}

TEST_F(ViewCli, RejectsAMissingRunDirectory) {
  expect_rejected(view(quoted(dir_ / "nothing") + " --out " + quoted(dir_ / "view.html")), "nothing",
                  dir_ / "view.html");
}

TEST_F(ViewCli, RejectsAMalformedRunRecord) {
  std::ofstream(dir_ / "run" / "run.json") << "{\"scene\": ";
  expect_rejected(view(quoted(dir_ / "run") + " --out " + quoted(dir_ / "view.html")), "run.json", dir_ / "view.html");
}

TEST_F(ViewCli, RejectsAMissingMesh) {
  expect_rejected(view(quoted(dir_ / "run") + " --mesh " + quoted(dir_ / "mesh.ply") + " --out " +
                       quoted(dir_ / "view.html")),
                  "mesh.ply", dir_ / "view.html");
}

TEST_F(ViewCli, RejectsAMalformedTrajectory) {
  std::ofstream(dir_ / "run" / "trajectory.csv", std::ios::app) << "0.06,tip,0,0,0,0,0,0\n";
  expect_rejected(view(quoted(dir_ / "run") + " --out " + quoted(dir_ / "view.html")), "trajectory.csv:11",
                  dir_ / "view.html");
}

TEST_F(ViewCli, RejectsAnOutputInAMissingDirectory) {
  expect_rejected(view(quoted(dir_ / "run") + " --out " + quoted(dir_ / "no" / "view.html")), "no",
                  dir_ / "no" / "view.html");
}

}  // namespace
