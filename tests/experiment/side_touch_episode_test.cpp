// A planner's side touches in a real run on the Exp 3 mailbox
// (data/scenes/exp3-mailbox-hand1.yaml, random side touches only): the hand
// comes down beside the region, goes level into it with the palm's face
// leading, and its links feel the mailbox's walls, which the planner was
// never given and which touches from above leave untouched; the forces stay
// bounded.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

// The mailbox (data/objects/mailbox.yaml): flat walls 0.450 m (x) by 0.170 m
// (y) up to z = 0.135 m under its roof.
constexpr double kHalfLength_m = 0.225, kHalfWidth_m = 0.085, kWallTop_m = 0.135;

TEST(SideTouchEpisode, SideTouchesFeelTheWallsWithBoundedForces) {
  Scene scene = load_scene(std::filesystem::path(PALPATE_DATA_DIR) / "scenes/exp3-mailbox-hand1.yaml");
  Scene::Exploration& exploring = scene.exploration.value();  // throws without one: the test fails
  exploring.touch.side_fraction = 1.0;
  ExploreSettings settings;
  settings.strategy = "random";
  settings.budget_s = 20.0;
  settings.occupancy = false;
  const std::filesystem::path dir = testing::fresh_dir("side_touch_episode");
  const ExploreResult result = explore(scene, dir / "run", settings);
  ASSERT_EQ(result.info.status, "completed") << result.info.error;
  const std::vector<RunApproach>& approaches = read_run_record(result.run_dir / "run.json").approaches;
  int touched = 0;
  for (const RunApproach& approach : approaches) {
    EXPECT_EQ(approach.kind, "side");
    if (approach.outcome == "touched") ++touched;
  }
  EXPECT_GE(touched, 1);

  // Samples on a wall: level normals, below the roof, a wall's few
  // millimetres from the mailbox's outline (placed within 5 mm).
  std::set<int> links;
  int on_walls = 0;
  for (const core::TactileSample& sample : core::read_cloud(result.run_dir / "tactile.ply").samples) {
    const Eigen::Vector3d& p = sample.position;
    const double out_of_outline_m = std::max(std::abs(p.x()) - kHalfLength_m, std::abs(p.y()) - kHalfWidth_m);
    if (std::abs(sample.normal.z()) < 0.3 && p.z() < kWallTop_m && std::abs(out_of_outline_m) < 0.015) {
      links.insert(sample.link);
      ++on_walls;
    }
  }
  EXPECT_GE(on_walls, 50) << "samples on the walls";
  EXPECT_GE(links.size(), 2u) << "the face leads with several links";
  double peak_N = 0.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(result.run_dir / "timeseries.csv"))
    peak_N = std::max(peak_N, row.max_force_N);
  EXPECT_LT(peak_N, 3.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace palpate::experiment
