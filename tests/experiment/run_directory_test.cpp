// The run directory is all-or-nothing, and its run.json reads back as the
// record that was committed.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "palpate/core/input_error.hpp"
#include "palpate/experiment/run_directory.hpp"
#include "palpate/experiment/run_record.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;

TEST(RunDirectory, NothingUnderTheFinalNameUntilCommit) {
  const fs::path dir = testing::fresh_test_dir();
  {
    RunDirectory run(dir / "run");
    std::ofstream(run.file("tactile.pcd")) << "partial";
    EXPECT_TRUE(fs::exists(run.temporary_path()));
    EXPECT_FALSE(fs::exists(dir / "run"));
    // Destroyed without commit (as when the run throws): nothing remains.
  }
  EXPECT_TRUE(fs::is_empty(dir));
  {
    RunDirectory run(dir / "run");
    run.commit(RunRecord{});
  }
  EXPECT_TRUE(fs::exists(dir / "run" / "run.json"));
  EXPECT_THAT([&] { RunDirectory again(dir / "run"); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("already exists")));
  EXPECT_THROW(RunDirectory(dir / "missing" / "run"), core::InputError);
  fs::remove_all(dir);
}

TEST(RunDirectory, CommittedRecordReadsBackWithItsFiles) {
  const fs::path dir = testing::fresh_test_dir();
  RunRecord record;
  record.scene = "/scenes/pressed.yaml";
  record.controller = "active";
  record.seed = 11;
  record.object_mesh = "/objects/plate.ply";
  record.T_world_object.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  record.status = "diverged";
  record.error = "non-finite torque at t = 0.15 s";
  record.wall_s = 2.0;
  record.sim_s = 10.0;
  record.summary.steps_in_contact = 42;
  record.summary.contacts = {3.5, 0.5};
  record.summary.max_force_N = {0.6, 0.1};
  record.events = {{1.5, "yield", "index_tip", 1.25}, {1.502, "retreat", "index_tip", 2.5}};
  record.strategy = "random";
  Eigen::Isometry3d palm_down = Eigen::Isometry3d::Identity();
  palm_down.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  palm_down.translation() = Eigen::Vector3d(0.05, -0.02, 0.23);
  record.approaches = {{0.0, palm_down, std::nullopt, "touched"},
                       {6.25, Eigen::Isometry3d::Identity(), 0.75, "unreachable", "plunge"}};
  {
    RunDirectory run(dir / "run");
    std::ofstream(run.file("tactile.pcd")) << "cloud";
    run.commit(record);
  }
  EXPECT_TRUE(fs::exists(dir / "run" / "tactile.pcd"));
  int entries = 0;  // no temporary sibling left
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);

  const RunRecord read = read_run_record(dir / "run" / "run.json");
  EXPECT_EQ(read.scene, record.scene);
  EXPECT_EQ(read.controller, record.controller);
  EXPECT_EQ(read.seed, record.seed);
  EXPECT_EQ(read.object_mesh, record.object_mesh);
  EXPECT_TRUE(read.T_world_object.isApprox(record.T_world_object, 1e-12));
  EXPECT_EQ(read.status, record.status);
  EXPECT_EQ(read.error, record.error);
  EXPECT_DOUBLE_EQ(read.wall_s, record.wall_s);
  EXPECT_DOUBLE_EQ(read.sim_s, record.sim_s);
  EXPECT_EQ(read.summary.steps_in_contact, 42);
  EXPECT_DOUBLE_EQ(read.summary.contacts.mean, 3.5);
  EXPECT_DOUBLE_EQ(read.summary.max_force_N.std, 0.1);
  EXPECT_EQ(read.events, record.events);
  EXPECT_EQ(read.strategy, "random");
  ASSERT_EQ(read.approaches.size(), 2u);
  EXPECT_TRUE(read.approaches[0].T_world_palm.isApprox(palm_down, 1e-12));
  EXPECT_FALSE(read.approaches[0].score);
  EXPECT_EQ(read.approaches[0].outcome, "touched");
  EXPECT_DOUBLE_EQ(read.approaches[1].t_s, 6.25);
  EXPECT_EQ(read.approaches[1].score, 0.75);
  EXPECT_EQ(read.approaches[1].outcome, "unreachable");
  EXPECT_EQ(read.approaches[0].kind, "touch");
  EXPECT_EQ(read.approaches[1].kind, "plunge");
  // Computed by the writer, not copied from the record.
  EXPECT_DOUBLE_EQ(read.real_time_factor, 5.0);
  EXPECT_GT(read.peak_rss_mb, 0.0);
  EXPECT_FALSE(read.versions.palpate.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace palpate::experiment
