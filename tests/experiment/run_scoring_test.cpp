// A run directory scored against the ground truth beside its object's mesh:
// the table's scan, moved with the table, is scored on the table's `top` and
// its bump found where the run put it; palpate report's record then carries
// both scores. A run without ground truth, or without contacts, is left alone.

#include "palpate/experiment/run_scoring.hpp"
#include "palpate/experiment/run_record.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/experiment_table.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kData = PALPATE_DATA_DIR;

/// A run directory of `mesh` with `cloud` and a two-step time series; the
/// object at (0.05, 0.02) turned 0.3 rad.
fs::path make_run(const std::string& name, const fs::path& mesh, core::TactileCloud cloud) {
  const fs::path dir = palpate::testing::fresh_dir("run_scoring_" + name);
  const Eigen::Isometry3d T = Eigen::Translation3d(0.05, 0.02, 0.0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  for (core::TactileSample& sample : cloud.samples) {
    sample.position = T * sample.position;
    sample.normal = T.linear() * sample.normal;
  }
  core::write_cloud(cloud, dir / "tactile.pcd");
  const std::vector<core::TimeSeriesRow> rows{{0.0, 1, 0.5, 0.5, 0}, {0.001, 2, 0.6, 0.5, 0}};
  core::write_time_series_csv(rows, dir / "timeseries.csv");
  RunRecord record;
  record.scene = "/x/exp1-table.yaml";
  record.controller = "active";
  record.seed = 4;
  record.sim_s = 0.002;
  record.wall_s = 0.0004;
  record.object_mesh = mesh.string();
  record.T_world_object = T;
  write_run_record(dir / "run.json", record);
  return dir;
}

TEST(RunScoring, ScoresTheTableOnItsTopAndFindsItsBump) {
  const core::TactileCloud scan = core::read_cloud(kData / "examples/table-bump-scan.pcd");
  const fs::path dir = make_run("table", kData / "objects/table-bump.ply", scan);
  const std::optional<RunScores> scores = score_run(dir);
  ASSERT_TRUE(scores);
  EXPECT_EQ(scores->ground_truth, kData / "objects/table-bump.yaml");
  EXPECT_EQ(scores->region, "top");
  EXPECT_LT(scores->metrics.accuracy.mean_m, 1e-4);  // placed where the run put the table
  ASSERT_TRUE(scores->bump && scores->bump->truth);
  EXPECT_TRUE(scores->bump->truth->hit);
  EXPECT_TRUE(fs::exists(dir / "metrics.json"));
  EXPECT_TRUE(fs::exists(dir / "bump.json"));

  const ReportedRun record = read_reported_run(dir);
  ASSERT_TRUE(record.coverage_5mm);
  EXPECT_NEAR(*record.coverage_5mm, scores->metrics.coverage.at(0.005), 1e-12);
  EXPECT_EQ(record.coverage_region, "top");
  ASSERT_TRUE(record.bump_hit && record.bump_center_error_m);
  EXPECT_TRUE(*record.bump_hit);
  EXPECT_NEAR(*record.bump_center_error_m, *scores->bump->truth->center_error_m, 1e-12);
  const std::string per_run = runs_markdown(std::vector<ReportedRun>{record});
  EXPECT_NE(per_run.find(" % of top |"), std::string::npos) << per_run;
  EXPECT_NE(per_run.find(" mm, hit |"), std::string::npos) << per_run;
}

TEST(RunScoring, LeavesARunWithoutGroundTruthOrContactsAlone) {
  const core::TactileCloud scan = core::read_cloud(kData / "examples/table-bump-scan.pcd");
  const fs::path elsewhere = palpate::testing::fresh_dir("run_scoring_mesh") / "table.ply";
  fs::copy_file(kData / "objects/table-bump.ply", elsewhere);
  const fs::path no_truth = make_run("no_truth", elsewhere, scan);
  std::string why;
  EXPECT_FALSE(score_run(no_truth, &why));
  EXPECT_NE(why.find("no ground-truth YAML beside"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(no_truth / "metrics.json"));

  const fs::path empty = make_run("empty", kData / "objects/table-bump.ply", core::TactileCloud{});
  EXPECT_FALSE(score_run(empty, &why));
  EXPECT_EQ(why, "no contact was sensed");
  EXPECT_FALSE(fs::exists(empty / "metrics.json"));
  EXPECT_FALSE(read_reported_run(empty).coverage_5mm);
}

/// An object with regions of these names (their meshes do not matter here).
core::GroundTruthObject object_with_regions(const std::vector<std::string>& names) {
  core::GroundTruthObject object;
  for (const std::string& name : names) object.regions[name] = core::TriangleMesh{};
  return object;
}

TEST(RunScoring, PrefersTheObjectsOwnRegionThenExposedThenAll) {
  // `exposed` sorts before `inside` and `top`: name order alone would pick it.
  EXPECT_EQ(scored_region(object_with_regions({"exposed", "inside"})), "inside");
  EXPECT_EQ(scored_region(object_with_regions({"exposed", "top"})), "top");
  EXPECT_EQ(scored_region(object_with_regions({"exposed", "rim", "inside"})), "inside");  // first in name order
  EXPECT_EQ(scored_region(object_with_regions({"exposed"})), "exposed");
  EXPECT_EQ(scored_region(object_with_regions({})), "all");
  // The committed objects: the cups keep `inside`, the objects without one of their own score `exposed`.
  EXPECT_EQ(scored_region(core::load_ground_truth(kData / "objects/cup1.yaml")), "inside");
  EXPECT_EQ(scored_region(core::load_ground_truth(kData / "objects/mailbox.yaml")), "exposed");
}

}  // namespace
}  // namespace palpate::experiment
