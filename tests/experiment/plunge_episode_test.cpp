// A planner's plunges in a real run on cup4 (data/scenes/exp2-cup4.yaml, its
// closed finger row, random plunges only, over a region about the opening's
// middle): the closed hand comes down past the rim, which it was never given,
// to the inside, the open hand's links feel the inner wall and bottom well
// below the rim, and the forces stay bounded; the turn after the opening
// sweeps the open hand's links along the wall.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

// cup4 (data/objects/cup4.yaml): rim top z 0.123, inner radius 0.0675 at
// the waist to 0.0775; the planner knows none of it.
constexpr double kRimTop_m = 0.123;

/// 12 s of random plunges only into cup4, over 4 cm about its axis: every
/// plunge fits the opening (0.155 m; the waist 0.135 m).
ExploreResult plunge_into_cup4(const std::filesystem::path& dir, double turn_rad) {
  Scene scene = load_scene(std::filesystem::path(PALPATE_DATA_DIR) / "scenes/exp2-cup4.yaml");
  Scene::Exploration& exploring = scene.exploration.value();  // throws without one: the test fails
  EXPECT_FALSE(exploring.plunge_posture.empty());
  exploring.touch.plunge_fraction = 1.0;
  exploring.touch.plunge_turn_rad = turn_rad;
  exploring.region.value().size_m.head<2>().setConstant(0.04);
  ExploreSettings settings;
  settings.strategy = "random";
  settings.budget_s = 12.0;
  settings.occupancy = false;
  return explore(scene, dir / "run", settings);
}

TEST(PlungeEpisode, APlungeEntersTheCupPastItsRimAndFeelsItsInside) {
  const std::filesystem::path dir = testing::fresh_dir("plunge_episode");
  const ExploreResult result = plunge_into_cup4(dir, TouchOptions{}.plunge_turn_rad);
  ASSERT_EQ(result.info.status, "completed") << result.info.error;
  const std::vector<RunApproach>& approaches = read_run_record(result.run_dir / "run.json").approaches;
  ASSERT_FALSE(approaches.empty());
  for (const RunApproach& approach : approaches) EXPECT_EQ(approach.kind, "plunge");
  EXPECT_EQ(approaches.front().outcome, "touched");

  const core::TactileCloud cloud = core::read_cloud(result.run_dir / "tactile.ply");
  std::set<int> links_inside;
  int deep = 0;
  for (const core::TactileSample& sample : cloud.samples) {
    const bool inside = sample.position.head<2>().norm() < 0.078;
    if (inside && sample.position.z() < kRimTop_m - 0.03) {
      links_inside.insert(sample.link);
      ++deep;
    }
  }
  EXPECT_GE(deep, 50) << "samples of the inside, 3 cm and more below the rim";
  EXPECT_GE(links_inside.size(), 2u);
  double peak_N = 0.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(result.run_dir / "timeseries.csv"))
    peak_N = std::max(peak_N, row.max_force_N);
  EXPECT_LT(peak_N, 5.0);
  std::filesystem::remove_all(dir);
}

/// The 10° sectors of cup4's wall (about its axis) that a run's samples
/// 3 cm and more below the rim touch.
int wall_sectors_felt(double turn_rad, const std::string& name) {
  const std::filesystem::path dir = testing::fresh_dir(name);
  const ExploreResult result = plunge_into_cup4(dir, turn_rad);
  EXPECT_EQ(result.info.status, "completed") << result.info.error;
  std::set<int> sectors;
  for (const core::TactileSample& sample : core::read_cloud(result.run_dir / "tactile.ply").samples) {
    const Eigen::Vector2d radial = sample.position.head<2>();
    if (radial.norm() > 0.05 && radial.norm() < 0.078 && sample.position.z() < kRimTop_m - 0.03)
      sectors.insert(static_cast<int>(std::floor((std::atan2(radial.y(), radial.x()) + std::numbers::pi) / (std::numbers::pi / 18.0))));
  }
  std::filesystem::remove_all(dir);
  return static_cast<int>(sectors.size());
}

TEST(PlungeEpisode, TheTurnSweepsTheOpenHandsLinksAlongTheWall) {
  const int still = wall_sectors_felt(0.0, "plunge_unturned"), turned = wall_sectors_felt(0.8, "plunge_turned");
  // Deep in the cup the arm cannot reach a turned pose: the rise turns
  // instead (0.8 rad is 4.6 sectors for each link on the wall).
  EXPECT_GE(turned, still + 2) << still << " sectors without the turn";
}

}  // namespace
}  // namespace palpate::experiment
