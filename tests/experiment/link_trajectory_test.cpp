// The robot's recorded motion: the recorder keeps a frame every 20 ms of
// simulated time, the files read back what was written (to their resolution),
// equal trajectories give equal bytes, and a malformed file is refused naming
// the file and line.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "palpate/core/input_error.hpp"
#include "palpate/experiment/link_pose_recorder.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<TrajectoryLink> two_links() {
  Eigen::Isometry3d T_link_shape = Eigen::Isometry3d::Identity();
  T_link_shape.translate(Eigen::Vector3d(0, 0, 0.02));
  T_link_shape.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  return {{"palm", -1, false, {{0, Eigen::Isometry3d::Identity(), geometry::Box{{0.1, 0.08, 0.02}}}}},
          {"tip", 0, true,
           {{1, T_link_shape, geometry::Cylinder{0.01, 0.04}}, {1, Eigen::Isometry3d::Identity(), geometry::Sphere{0.012}}}}};
}

/// Feeds the recorder `steps` steps of 1 ms from t = 0, the tip turning about z.
void run_steps(LinkPoseRecorder& recorder, int steps) {
  recorder.begin(steps);
  std::vector<Eigen::Isometry3d> poses(2, Eigen::Isometry3d::Identity());
  for (int i = 0; i < steps; ++i) {
    core::StepRecord step;
    step.t_s = 1e-3 * i;
    poses[1] = Eigen::Isometry3d::Identity();
    poses[1].translate(Eigen::Vector3d(0.001 * i, -0.5, 0.25));
    poses[1].rotate(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()));
    step.T_world_link = poses;
    recorder.record(step);
  }
}

TEST(LinkTrajectory, TheRecorderKeepsAFrameEvery20msWithTheObject) {
  const fs::path dir = testing::fresh_test_dir();
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
  T_world_object.translate(Eigen::Vector3d(0.3, 0.0, 0.0));
  LinkPoseRecorder recorder(two_links(), T_world_object, 1e-3, dir / "links.json", dir / "trajectory.csv");
  run_steps(recorder, 101);  // t = 0 … 0.100 s
  const LinkTrajectory& trajectory = recorder.trajectory();
  ASSERT_EQ(trajectory.frames(), 6u);
  for (std::size_t f = 0; f < 6; ++f) EXPECT_NEAR(trajectory.t_s[f], 0.02 * static_cast<double>(f), 1e-12);
  EXPECT_TRUE(trajectory.pose(5, 2).isApprox(T_world_object));
  EXPECT_NEAR(trajectory.pose(5, 1).translation().x(), 0.1, 1e-12);
  recorder.finish();

  const LinkTrajectory read = read_link_trajectory(dir);
  ASSERT_EQ(read.links.size(), 2u);
  EXPECT_EQ(read.links[1].name, "tip");
  EXPECT_EQ(read.links[1].parent, 0);
  EXPECT_TRUE(read.links[1].tactile);
  ASSERT_EQ(read.links[1].shapes.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<geometry::Cylinder>(read.links[1].shapes[0].shape).length_m, 0.04);
  EXPECT_TRUE(read.links[1].shapes[0].T_link_shape.isApprox(two_links()[1].shapes[0].T_link_shape, 1e-8));
  ASSERT_EQ(read.frames(), 6u);
  for (std::size_t f = 0; f < read.frames(); ++f)
    for (std::size_t b = 0; b < read.bodies(); ++b) {
      EXPECT_LT((read.pose(f, b).translation() - trajectory.pose(f, b).translation()).norm(), 1e-6);
      EXPECT_LT(Eigen::AngleAxisd(read.pose(f, b).rotation().transpose() * trajectory.pose(f, b).rotation()).angle(), 1e-6);
    }
  EXPECT_NE(read_text(dir / "trajectory.csv").find("\n0.100000,object,0.300000,"), std::string::npos);
  fs::remove_all(dir);
}

TEST(LinkTrajectory, TheLastStepEndsTheTrajectory) {
  const fs::path dir = testing::fresh_test_dir();
  LinkPoseRecorder recorder(two_links(), Eigen::Isometry3d::Identity(), 1e-3, dir / "links.json", dir / "trajectory.csv");
  run_steps(recorder, 51);  // t = 0 … 0.050 s: marks at 0, 20 and 40 ms, then the last step
  recorder.finish();
  const LinkTrajectory& trajectory = recorder.trajectory();
  ASSERT_EQ(trajectory.frames(), 4u);
  EXPECT_NEAR(trajectory.t_s.back(), 0.05, 1e-12);
  EXPECT_NEAR(trajectory.pose(3, 1).translation().x(), 0.05, 1e-12);
  fs::remove_all(dir);
}

TEST(LinkTrajectory, EqualTrajectoriesGiveEqualBytes) {
  const fs::path dir = testing::fresh_test_dir();
  for (const char* name : {"a", "b"}) {
    fs::create_directories(dir / name);
    LinkPoseRecorder recorder(two_links(), Eigen::Isometry3d::Identity(), 1e-3, dir / name / "links.json",
                              dir / name / "trajectory.csv");
    run_steps(recorder, 50);
    recorder.finish();
  }
  EXPECT_EQ(read_text(dir / "a" / "trajectory.csv"), read_text(dir / "b" / "trajectory.csv"));
  EXPECT_EQ(read_text(dir / "a" / "links.json"), read_text(dir / "b" / "links.json"));
  fs::remove_all(dir);
}

/// The error read_link_trajectory throws after `edit` of a good trajectory.
std::string error_after(const std::function<void(const fs::path&)>& edit) {
  const fs::path dir = testing::fresh_test_dir();
  LinkPoseRecorder recorder(two_links(), Eigen::Isometry3d::Identity(), 1e-3, dir / "links.json", dir / "trajectory.csv");
  run_steps(recorder, 41);
  recorder.finish();
  edit(dir);
  std::string message;
  try {
    static_cast<void>(read_link_trajectory(dir));
  } catch (const core::InputError& error) {
    message = error.what();
  }
  fs::remove_all(dir);
  return message;
}

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_text(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(file, std::ios::binary) << text;
}

TEST(LinkTrajectory, MalformedFilesAreRefusedNamingTheFileAndLine) {
  EXPECT_NE(error_after([](const fs::path& d) { fs::remove(d / "links.json"); }).find("links.json: no such file"),
            std::string::npos);
  EXPECT_NE(error_after([](const fs::path& d) { replace_in(d / "links.json", "\"sphere\"", "\"cone\""); })
                .find("links[1].shapes[1].type: unknown shape 'cone'"),
            std::string::npos);
  EXPECT_NE(error_after([](const fs::path& d) { replace_in(d / "links.json", "0.012", "-0.012"); })
                .find("radius_m: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(error_after([](const fs::path& d) { replace_in(d / "trajectory.csv", "t,body", "time,body"); })
                .find("trajectory.csv:1:"),
            std::string::npos);
  // Line 3 is frame 0's tip; the rows follow links.json's order.
  EXPECT_NE(error_after([](const fs::path& d) { replace_in(d / "trajectory.csv", "0.000000,tip,", "0.000000,palm,"); })
                .find("trajectory.csv:3: body 'palm' where links.json's order has 'tip'"),
            std::string::npos);
  EXPECT_NE(error_after([](const fs::path& d) { replace_in(d / "trajectory.csv", "0.020000,tip,0.020000", "0.020000,tip,0.02x"); })
                .find("trajectory.csv:6: expected a time, a body and 7 numbers"),
            std::string::npos);
  EXPECT_NE(error_after([](const fs::path& d) { std::ofstream(d / "trajectory.csv", std::ios::app) << "0.060000,palm,0,0,0,0,0,0,1\n"; })
                .find("the last frame lacks bodies"),
            std::string::npos);
  EXPECT_NE(error_after([](const fs::path& d) { std::ofstream(d / "trajectory.csv", std::ios::app) << "0.060000,palm,0,0,0,0,0,0,2\n"; })
                .find("trajectory.csv:11: not a unit quaternion"),
            std::string::npos);
}

}  // namespace
}  // namespace palpate::experiment
