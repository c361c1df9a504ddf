// The episode loop: determinism, and divergence that stops the run cleanly
// with every recorder finished.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/tactile_cloud_recorder.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/sim/episode.hpp"
#include "sim_test_scenes.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::sim {
namespace {

namespace fs = std::filesystem;

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Presses like test::PressController, then returns NaN torques from nan_after_s on.
class FailingController final : public control::Controller {
 public:
  FailingController(int tip, double nan_after_s) : press_(tip, 0.5), nan_after_s_(nan_after_s) {}
  void compute(const control::Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
               Eigen::Ref<Eigen::VectorXd> tau_N_m) override {
    press_.compute(dynamics, contacts, t_s, tau_N_m);
    if (t_s >= nan_after_s_) tau_N_m[2] = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  test::PressController press_;
  double nan_after_s_;
};

/// One run of the pressed fingertip on a flat mesh into `dir`: noisy sensor
/// seeded with `seed`, the controller's NaN from nan_after_s (never by default).
/// Returns the divergence message, empty when the run completed.
std::string run_press_episode(const fs::path& dir, std::uint64_t seed, double duration_s,
                              double nan_after_s = std::numeric_limits<double>::infinity()) {
  const test::PalmDownHand scene;
  WorldOptions options;
  World world(scene.hand, scene.T_world_base, options);
  MultibodyDynamics dynamics(scene.hand, scene.T_world_base, options.gravity_m_s2);
  world.set_state(scene.q0, Eigen::VectorXd::Zero(scene.hand.num_dofs()));
  world.add_static_mesh(test::flat_square(0.08, 8), scene.plane_below_tip(0.001));
  const SensorModel sensor{.position_noise_m = 2e-4, .normal_noise = 0.02, .force_noise_N = 0.01};
  TactileSkin skin(scene.hand, sensor, options.time_step_s, seed);
  FailingController controller(scene.tip, nan_after_s);

  fs::create_directories(dir);
  core::TactileCloudRecorder cloud({dir / "tactile.pcd", dir / "tactile.ply"});
  core::TimeSeriesRecorder series(dir / "timeseries.csv");
  Episode episode(scene.hand, world, dynamics, skin, controller);
  episode.add_recorder(cloud);
  episode.add_recorder(series);
  try {
    episode.run(EpisodeOptions{.duration_s = duration_s});
  } catch (const SimulationDiverged& diverged) {
    return diverged.what();
  }
  return "";
}

TEST(Episode, SameSeedWritesByteIdenticalFilesAndAnotherSeedDiffers) {
  const fs::path dir = testing::fresh_test_dir();
  ASSERT_EQ(run_press_episode(dir / "a", 11, 0.3), "");
  ASSERT_EQ(run_press_episode(dir / "b", 11, 0.3), "");
  ASSERT_EQ(run_press_episode(dir / "c", 12, 0.3), "");
  for (const char* name : {"tactile.pcd", "tactile.ply", "timeseries.csv"}) {
    const std::string a = file_bytes(dir / "a" / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, file_bytes(dir / "b" / name)) << name;
  }
  EXPECT_NE(file_bytes(dir / "a" / "tactile.pcd"), file_bytes(dir / "c" / "tactile.pcd"));
  const core::TactileCloud cloud = core::read_cloud(dir / "a" / "tactile.pcd");
  EXPECT_GT(cloud.size(), 250u);
  EXPECT_EQ(cloud.size(), core::read_cloud(dir / "a" / "tactile.ply").size());
  const std::string csv = file_bytes(dir / "a" / "timeseries.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,n_contacts,max_force,mean_force,reference_index");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 301);  // header + 300 steps
  // Nothing left beside the three runs' directories.
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 3);
}

TEST(Episode, NanTorqueStopsTheRunNamingTimeAndJointAndKeepsWhatWasRecorded) {
  const fs::path dir = testing::fresh_test_dir() / "run";
  const std::string error = run_press_episode(dir, 3, 1.0, 0.15);
  EXPECT_THAT(error, ::testing::HasSubstr("t = 0.15"));
  EXPECT_THAT(error, ::testing::HasSubstr("index_joint_2"));
  EXPECT_THAT(error, ::testing::HasSubstr("non-finite torque"));
  const core::TactileCloud cloud = core::read_cloud(dir / "tactile.pcd");
  EXPECT_EQ(core::find_cloud_defect(cloud), "");
  ASSERT_GT(cloud.size(), 100u);
  EXPECT_LT(cloud.samples.back().t_s, 0.15);
  const std::string csv = file_bytes(dir / "timeseries.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 151);  // header + the steps at t = 0 … 0.149 s
}

/// Returns τ = 1e4 N·m on every joint: with the effort limits lifted, the joint runs away.
class HugeTorque final : public control::Controller {
 public:
  void compute(const control::Dynamics&, std::span<const core::Contact>, double, Eigen::Ref<Eigen::VectorXd> tau_N_m) override {
    tau_N_m.setConstant(1e4);
  }
};

TEST(Episode, RunawayJointStopsTheRunAndRecordersStillFinish) {
  std::string urdf = test::pendulum_urdf();
  urdf.replace(urdf.find("effort=\"100\""), 12, "effort=\"1e6\"");
  urdf.replace(urdf.find("lower=\"-3\" upper=\"3\""), 20, "lower=\"-1e3\" upper=\"1e3\"");
  const RobotModel model = parse_urdf(urdf, "pendulum.urdf");
  World world(model, Eigen::Isometry3d::Identity(), WorldOptions{});
  MultibodyDynamics dynamics(model, Eigen::Isometry3d::Identity(), WorldOptions{}.gravity_m_s2);
  TactileSkin skin(model, SensorModel{}, 1e-3, 1);
  HugeTorque controller;
  core::TimeSeriesRecorder series;
  struct FinishCounter final : core::StepRecorder {
    long long begun = -1;
    int finished = 0;
    void begin(long long steps) override { begun = steps; }
    void record(const core::StepRecord&) override {}
    void finish() override { ++finished; }
  } counter;
  Episode episode(model, world, dynamics, skin, controller);
  episode.add_recorder(series);
  episode.add_recorder(counter);
  try {
    episode.run(EpisodeOptions{.duration_s = 1.0});
    FAIL() << "no divergence";
  } catch (const SimulationDiverged& diverged) {
    EXPECT_EQ(diverged.joint(), "hinge");
    EXPECT_GT(diverged.t_s(), 0.0);
    EXPECT_LT(diverged.t_s(), 0.1);
    EXPECT_THAT(diverged.what(), ::testing::HasSubstr("ran away"));
    EXPECT_EQ(static_cast<double>(series.rows().size()), std::round(diverged.t_s() / 1e-3) - 1);
  }
  EXPECT_EQ(counter.begun, 1000);
  EXPECT_EQ(counter.finished, 1);
}

TEST(Episode, OptionsNameTheBadField) {
  EXPECT_THAT([] { EpisodeOptions{.duration_s = 0.0}.validate(); },
              ::testing::ThrowsMessage<core::OptionError>(::testing::HasSubstr("EpisodeOptions::duration_s")));
  EXPECT_THAT([] { EpisodeOptions{.max_joint_speed_rad_s = -1.0}.validate(); },
              ::testing::ThrowsMessage<core::OptionError>(::testing::HasSubstr("EpisodeOptions::max_joint_speed_rad_s")));
}

}  // namespace
}  // namespace palpate::sim
